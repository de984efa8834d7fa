#pragma once
/// @file Typed options through a schema (DESIGN.md section 3). A plugin keeps a plain
/// `struct Options` with a comment per field and declares, once, how each YAML key maps to a
/// member and which values are allowed:
///
/// ```cpp
/// struct Options {
///   double plane_tolerance = 0.5;   ///< mm; planes closer than this are merged
///   int min_thickness = 10;         ///< mm; thinner cages are dropped
/// };
/// static const config::Schema<Options>& schema() {
///   static const auto s = [] {
///     config::Schema<Options> s("cage_fitters.plane_grid options");
///     s.field("plane_tolerance", &Options::plane_tolerance, "merge planes closer than this (mm)").gt(0);
///     s.field("min_thickness", &Options::min_thickness, "drop thinner cages (mm)").ge(0);
///     return s;
///   }();
///   return s;
/// }
/// ```
///
/// `load` is strict and never throws: it reports every unknown key (with a "did you mean"),
/// every value of the wrong type, every value out of range and every missing required key as a
/// located Diagnostic, e.g.
/// `configs/chair.yaml:14:7: pipeline[1] (cage_fitters.plane_grid): options.min_thickness = -1, must be >= 0`.
///
/// Supported member types: bool, int, std::int64_t, std::uint64_t (also std::size_t), double,
/// std::string, rif::Direction, std::vector of int / std::int64_t / std::uint64_t / double /
/// std::string / rif::Direction, and YAML::Node (any value, kept as written, for options that a
/// plugin interprets itself).
///
/// Accepted YAML values: a bool field takes only plain `true` / `false`; integer fields take plain
/// decimal integers only (not 1.5, not "3", not 1e3) within the member type's range; double
/// fields take plain numbers (integers, decimals, exponents, .inf); string fields take any
/// scalar (plain or quoted) but not null; direction fields take +x -x +y -y +z -z (x = +x); list
/// fields take a YAML sequence of such values (a single value is not promoted to a list).

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rif/config/diagnostics.hpp"
#include "rif/geometry/direction.hpp"

namespace rif::config {

/// One option as documented by Schema::describe (and printed by `rif plugins`).
struct OptionDoc {
  /// The YAML key, e.g. "min_thickness".
  std::string name;
  /// The value type: bool, int, int64, uint64, double, string, direction, yaml, or list<...>.
  std::string type;
  /// The default written as YAML (strings quoted, lists in flow style); empty for required
  /// options, whose default is never used.
  std::string default_value;
  /// The field's one-line documentation.
  std::string doc;
  /// The allowed values, e.g. ">= 0, < 1" or "one of: mm, cm"; empty when unconstrained. For
  /// list options range and choice constraints hold for each element ("each >= 0").
  std::string constraints;
  /// True when the key must be given.
  bool required = false;
};

namespace detail {

/// The element type of a field, as far as parsing and checking are concerned.
enum class ValueKind : std::uint8_t { Bool, Int, Int64, UInt64, Double, String, Direction, Node };

/// One parsed scalar value (a list field has one per element).
using Value = std::variant<bool, std::int64_t, std::uint64_t, double, std::string, Direction>;

/// A numeric range constraint: value `op` bound.
struct Bound {
  /// The comparison the value must satisfy.
  enum class Op : std::uint8_t { Ge, Gt, Le, Lt };
  /// >=, >, <= or <.
  Op op = Op::Ge;
  /// The bound (long double holds every int64 / uint64 exactly on the platforms rif targets).
  long double value = 0;
  /// The bound as written in messages, e.g. "0" or "0.5".
  std::string text;
};

/// The type-independent description of one field, plus two closures that know the member type.
struct FieldCore {
  /// The YAML key.
  std::string name;
  /// One-line documentation.
  std::string doc;
  /// Element type.
  ValueKind kind = ValueKind::String;
  /// True for std::vector members.
  bool list = false;
  /// Set by FieldRef::required().
  bool required = false;
  /// Set by FieldRef::non_empty().
  bool non_empty = false;
  /// Set by FieldRef::ge/gt/le/lt.
  std::vector<Bound> bounds;
  /// Set by FieldRef::one_of.
  std::vector<std::string> choices;
  /// Stores parsed values (one per element for lists; `raw` for YAML::Node) into the object.
  std::function<void(void* object, const std::vector<Value>& items, const YAML::Node& raw)> assign;
  /// Formats the member of `object` as YAML, for OptionDoc::default_value.
  std::function<std::string(const void* object)> show;
};

/// Shortest text that reads back as the same double ("0.5", "1", "1e-06").
std::string format_double(double value);
/// A value written as YAML (strings double-quoted).
std::string format_value(const Value& value);

/// Text of a numeric bound as given in the schema.
template <class N>
std::string number_text(N n) {
  if constexpr (std::is_floating_point_v<N>) {
    return format_double(static_cast<double>(n));
  } else if constexpr (std::is_signed_v<N>) {
    return std::to_string(static_cast<long long>(n));
  } else {
    return std::to_string(static_cast<unsigned long long>(n));
  }
}

/// Maps a member type to its ValueKind and converts between it and Value. Specialised below for
/// every supported type; an unsupported member type fails to compile here.
template <class F>
struct FieldTraits;

/// Shared implementation of the scalar traits: member type F, parsed as K, held in Value as Stored.
template <class F, ValueKind K, class Stored>
struct ScalarTraits {
  /// How the value is parsed and checked.
  static constexpr ValueKind kind = K;
  /// Scalars are not lists.
  static constexpr bool list = false;
  /// The member value from a parsed value (already range-checked for F by the loader).
  static F from(const Value& v) { return static_cast<F>(std::get<Stored>(v)); }
  /// A parsed value from the member value (for showing defaults).
  static Value to(const F& f) { return Value{static_cast<Stored>(f)}; }
  /// Stores the single parsed value.
  static void assign(F& f, const std::vector<Value>& items, const YAML::Node&) { f = from(items.at(0)); }
  /// The member written as YAML.
  static std::string show(const F& f) { return format_value(to(f)); }
};

/// bool: plain true / false only.
template <>
struct FieldTraits<bool> : ScalarTraits<bool, ValueKind::Bool, bool> {};
/// int: plain decimal integers in int's range.
template <>
struct FieldTraits<int> : ScalarTraits<int, ValueKind::Int, std::int64_t> {};
/// std::int64_t: plain decimal integers.
template <>
struct FieldTraits<std::int64_t> : ScalarTraits<std::int64_t, ValueKind::Int64, std::int64_t> {};
/// std::uint64_t (std::size_t): plain non-negative decimal integers.
template <>
struct FieldTraits<std::uint64_t> : ScalarTraits<std::uint64_t, ValueKind::UInt64, std::uint64_t> {};
/// double: plain numbers.
template <>
struct FieldTraits<double> : ScalarTraits<double, ValueKind::Double, double> {};
/// std::string: any scalar.
template <>
struct FieldTraits<std::string> : ScalarTraits<std::string, ValueKind::String, std::string> {};
/// rif::Direction: +x -x +y -y +z -z.
template <>
struct FieldTraits<Direction> : ScalarTraits<Direction, ValueKind::Direction, Direction> {};

/// Lists of any supported scalar type: each element is parsed and checked like a scalar field.
template <class E>
struct FieldTraits<std::vector<E>> {
  /// The element kind.
  static constexpr ValueKind kind = FieldTraits<E>::kind;
  /// Lists are lists.
  static constexpr bool list = true;
  static_assert(!FieldTraits<E>::list, "nested lists are not supported as options");
  static_assert(kind != ValueKind::Bool, "std::vector<bool> is not supported as an option");
  /// Replaces the member with the parsed elements.
  static void assign(std::vector<E>& f, const std::vector<Value>& items, const YAML::Node&) {
    f.clear();
    f.reserve(items.size());
    for (const Value& v : items) f.push_back(FieldTraits<E>::from(v));
  }
  /// The member as a YAML flow list.
  static std::string show(const std::vector<E>& f) {
    std::string out = "[";
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i > 0) out += ", ";
      out += format_value(FieldTraits<E>::to(f[i]));
    }
    return out + "]";
  }
};

/// Flow-style YAML of a node ("" for an undefined or null node).
std::string format_node(const YAML::Node& node);

/// Any YAML value, kept as written (with its marks) for the plugin to interpret.
template <>
struct FieldTraits<YAML::Node> {
  /// Not parsed.
  static constexpr ValueKind kind = ValueKind::Node;
  /// Not a list (a YAML sequence is kept whole).
  static constexpr bool list = false;
  /// Binds the member to the value node (reset, not assignment, which would write through).
  static void assign(YAML::Node& f, const std::vector<Value>&, const YAML::Node& raw) { f.reset(raw); }
  /// The member in flow style ("" for null).
  static std::string show(const YAML::Node& f) { return format_node(f); }
};

class SchemaBase;

}  // namespace detail

/// A handle on one declared field, for chaining its constraints:
/// `s.field("alpha", &Options::alpha, "...").gt(0).le(1);`. Constraints are checked by
/// Schema::load after the value parsed; each violated one is reported with its own message.
/// Adding a constraint that cannot apply to the field's type (a range on a string, a choice list
/// on a number) is a programming error and throws std::logic_error when the schema is built.
class FieldRef {
 public:
  /// value >= bound (numeric fields; each element of numeric lists).
  template <class N>
  FieldRef& ge(N bound) { return add_bound(detail::Bound::Op::Ge, static_cast<long double>(bound), detail::number_text(bound)); }
  /// value > bound.
  template <class N>
  FieldRef& gt(N bound) { return add_bound(detail::Bound::Op::Gt, static_cast<long double>(bound), detail::number_text(bound)); }
  /// value <= bound.
  template <class N>
  FieldRef& le(N bound) { return add_bound(detail::Bound::Op::Le, static_cast<long double>(bound), detail::number_text(bound)); }
  /// value < bound.
  template <class N>
  FieldRef& lt(N bound) { return add_bound(detail::Bound::Op::Lt, static_cast<long double>(bound), detail::number_text(bound)); }
  /// The key must be present (the member's default is then never used).
  FieldRef& required();
  /// The value must be one of `choices` (string fields; each element of string lists).
  FieldRef& one_of(std::vector<std::string> choices);
  /// A string must not be "", a list must not be [] (string and list fields).
  FieldRef& non_empty();

 private:
  friend class detail::SchemaBase;
  FieldRef(detail::FieldCore* core, const std::string* what) : core_(core), what_(what) {}
  FieldRef& add_bound(detail::Bound::Op op, long double value, std::string text);

  detail::FieldCore* core_;
  const std::string* what_;
};

namespace detail {

/// The non-template part of Schema: the field list and the (strict, collecting) loader.
class SchemaBase {
 public:
  /// What the map holds, used in messages, e.g. "cage_fitters.plane_grid options".
  const std::string& what() const { return what_; }
  /// The declared keys, in declaration order.
  std::vector<std::string> keys() const;

 protected:
  explicit SchemaBase(std::string what) : what_(std::move(what)) {}
  FieldRef add(std::shared_ptr<FieldCore> core);
  void set_key_style(std::string prefix, std::string noun);
  void load_erased(const YAML::Node& map, void* out, const std::string& file,
                   const std::string& path, Diagnostics& diags) const;
  std::vector<OptionDoc> describe_erased(const void* defaults) const;

 private:
  std::string what_;
  std::string prefix_ = "options";
  std::string noun_ = "option";
  // shared_ptr keeps FieldRef pointers stable as the vector grows, and the schema copyable.
  std::vector<std::shared_ptr<FieldCore>> fields_;
};

}  // namespace detail

/// The schema of an options struct T (see the file comment).
template <class T>
class Schema : public detail::SchemaBase {
 public:
  /// `what` names the map in messages, e.g. "cage_fitters.plane_grid options".
  explicit Schema(std::string what) : SchemaBase(std::move(what)) {}

  /// Declares key `name` stored in `member`, documented by `doc`. Returns a handle for chaining
  /// constraints. Throws std::logic_error on a duplicate or empty name.
  template <class F>
  FieldRef field(std::string name, F T::*member, std::string doc) {
    using Traits = detail::FieldTraits<F>;
    auto core = std::make_shared<detail::FieldCore>();
    core->name = std::move(name);
    core->doc = std::move(doc);
    core->kind = Traits::kind;
    core->list = Traits::list;
    core->assign = [member](void* object, const std::vector<detail::Value>& items, const YAML::Node& raw) {
      Traits::assign(static_cast<T*>(object)->*member, items, raw);
    };
    core->show = [member](const void* object) { return Traits::show(static_cast<const T*>(object)->*member); };
    return add(std::move(core));
  }

  /// How keys are named in messages: `prefix.key` ("options.alpha"; just "key" when the prefix
  /// is empty) and what a key is called ("unknown option", "missing required option"). Defaults:
  /// "options" and "option", as fits a plugin's `options:` map.
  Schema& key_style(std::string prefix, std::string noun) {
    set_key_style(std::move(prefix), std::move(noun));
    return *this;
  }

  /// Reads `map` into `out`, leaving a member at its current value when its key is absent or
  /// its value is rejected. A null or absent `map` means "all defaults" (required keys are still
  /// reported missing). Every problem becomes a Diagnostic with `file`, the offending node's mark
  /// (the value node; the key node for unknown and duplicate keys; the map's own mark for missing
  /// keys) and `path`; messages start with the key, e.g. `options.alpha = "abc", expected a
  /// number`. Never throws on bad input.
  void load(const YAML::Node& map, T& out, const std::string& file, const std::string& path,
            Diagnostics& diags) const {
    load_erased(map, &out, file, path, diags);
  }

  /// One OptionDoc per field, in declaration order, with defaults taken from `defaults`.
  std::vector<OptionDoc> describe(const T& defaults = T{}) const { return describe_erased(&defaults); }
};

/// Levenshtein distance between two strings (used for "did you mean" suggestions).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` when it is within edit distance 2 (the first such on a tie),
/// else "".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// How a YAML value is shown in messages: plain numbers, booleans and null as written, other
/// scalars double-quoted, sequences and maps in (shortened) flow style.
std::string show_node(const YAML::Node& node);

}  // namespace rif::config
