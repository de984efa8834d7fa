#include "rif/config/schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

namespace rif::config {

namespace {

using detail::Bound;
using detail::FieldCore;
using detail::Value;
using detail::ValueKind;

// yaml-cpp gives quoted scalars the non-specific tag "!" and plain ones "?". A quoted "3" is a
// string in YAML, so numeric and boolean fields refuse it: being strict here is what makes a
// typo like `runs: "32"` visible instead of silently meaning something else.
bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

enum class IntParse { Ok, NotInteger, OutOfRange };

// Plain decimal integers only: YAML's 0x / 0o forms and "1e3" are rejected on purpose, since an
// integer option written that way is far more likely a mistake than a wish.
IntParse parse_int64(std::string_view text, std::int64_t& out) {
  std::string_view digits = text;
  if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) digits.remove_prefix(1);
  if (!all_digits(digits)) return IntParse::NotInteger;
  // from_chars does not take a leading '+'.
  std::string_view body = (!text.empty() && text[0] == '+') ? text.substr(1) : text;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out);
  if (ec == std::errc::result_out_of_range) return IntParse::OutOfRange;
  if (ec != std::errc() || ptr != body.data() + body.size()) return IntParse::NotInteger;
  return IntParse::Ok;
}

IntParse parse_uint64(std::string_view text, std::uint64_t& out) {
  std::string_view body = (!text.empty() && text[0] == '+') ? text.substr(1) : text;
  if (!all_digits(body)) return IntParse::NotInteger;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out);
  if (ec == std::errc::result_out_of_range) return IntParse::OutOfRange;
  if (ec != std::errc() || ptr != body.data() + body.size()) return IntParse::NotInteger;
  return IntParse::Ok;
}

// YAML 1.2 core-schema floats, without NaN (a NaN option cannot satisfy or fail a range check
// meaningfully). std::from_chars alone would also take "inf" and "nan", hence the character check.
bool parse_double(std::string_view text, double& out) {
  std::string_view t = text;
  bool negative = false;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    negative = t[0] == '-';
    t.remove_prefix(1);
  }
  if (t == ".inf" || t == ".Inf" || t == ".INF") {
    out = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return true;
  }
  if (t.empty() || t.find_first_not_of("0123456789.eE+-") != std::string_view::npos) return false;
  if (t.find_first_of("0123456789") == std::string_view::npos) return false;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  if (ec != std::errc() || ptr != t.data() + t.size()) return false;
  if (negative) out = -out;
  return true;
}

bool looks_plain_value(const std::string& s) {
  double d = 0;
  return s == "true" || s == "false" || parse_double(s, d);
}

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

const char* expectation(ValueKind kind) {
  switch (kind) {
    case ValueKind::Bool: return "expected true or false";
    case ValueKind::Int:
    case ValueKind::Int64: return "expected an integer";
    case ValueKind::UInt64: return "expected a non-negative integer";
    case ValueKind::Double: return "expected a number";
    case ValueKind::String: return "expected a string";
    case ValueKind::Direction: return "expected a direction (+x, -x, +y, -y, +z, -z)";
    case ValueKind::Node: return "expected a value";
  }
  return "expected a value";
}

const char* plural(ValueKind kind) {
  switch (kind) {
    case ValueKind::Bool: return "booleans";
    case ValueKind::Int:
    case ValueKind::Int64: return "integers";
    case ValueKind::UInt64: return "non-negative integers";
    case ValueKind::Double: return "numbers";
    case ValueKind::String: return "strings";
    case ValueKind::Direction: return "directions";
    case ValueKind::Node: return "values";
  }
  return "values";
}

std::string type_name(ValueKind kind, bool list) {
  std::string base;
  switch (kind) {
    case ValueKind::Bool: base = "bool"; break;
    case ValueKind::Int: base = "int"; break;
    case ValueKind::Int64: base = "int64"; break;
    case ValueKind::UInt64: base = "uint64"; break;
    case ValueKind::Double: base = "double"; break;
    case ValueKind::String: base = "string"; break;
    case ValueKind::Direction: base = "direction"; break;
    case ValueKind::Node: base = "yaml"; break;
  }
  return list ? "list<" + base + ">" : base;
}

bool is_numeric(ValueKind kind) {
  return kind == ValueKind::Int || kind == ValueKind::Int64 || kind == ValueKind::UInt64 ||
         kind == ValueKind::Double;
}

// Parses one scalar node into `out`. Returns "" on success, else the "expected ..." text.
std::string parse_scalar(ValueKind kind, const YAML::Node& node, Value& out) {
  if (!node.IsScalar()) return expectation(kind);
  const std::string& text = node.Scalar();
  switch (kind) {
    case ValueKind::Bool:
      if (is_quoted(node) || (text != "true" && text != "false")) return expectation(kind);
      out = (text == "true");
      return "";
    case ValueKind::Int: {
      std::int64_t v = 0;
      const IntParse r = is_quoted(node) ? IntParse::NotInteger : parse_int64(text, v);
      if (r == IntParse::NotInteger) return expectation(kind);
      if (r == IntParse::OutOfRange || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
        return "expected an integer in [" + std::to_string(std::numeric_limits<int>::min()) + ", " +
               std::to_string(std::numeric_limits<int>::max()) + "]";
      }
      out = v;
      return "";
    }
    case ValueKind::Int64: {
      std::int64_t v = 0;
      const IntParse r = is_quoted(node) ? IntParse::NotInteger : parse_int64(text, v);
      if (r == IntParse::NotInteger) return expectation(kind);
      if (r == IntParse::OutOfRange) {
        return "expected an integer in [" + std::to_string(std::numeric_limits<std::int64_t>::min()) + ", " +
               std::to_string(std::numeric_limits<std::int64_t>::max()) + "]";
      }
      out = v;
      return "";
    }
    case ValueKind::UInt64: {
      std::uint64_t v = 0;
      const IntParse r = is_quoted(node) ? IntParse::NotInteger : parse_uint64(text, v);
      if (r == IntParse::NotInteger) return expectation(kind);
      if (r == IntParse::OutOfRange) {
        return "expected an integer in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]";
      }
      out = v;
      return "";
    }
    case ValueKind::Double: {
      double v = 0;
      if (is_quoted(node) || !parse_double(text, v)) return expectation(kind);
      out = v;
      return "";
    }
    case ValueKind::String:
      out = text;
      return "";
    case ValueKind::Direction: {
      const auto d = parse_direction(text);
      if (!d) return expectation(kind);
      out = *d;
      return "";
    }
    case ValueKind::Node:
      return "";
  }
  return expectation(kind);
}

long double numeric_of(const Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<long double>(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return static_cast<long double>(*u);
  if (const auto* d = std::get_if<double>(&v)) return static_cast<long double>(*d);
  return 0;
}

const char* op_text(Bound::Op op) {
  switch (op) {
    case Bound::Op::Ge: return ">=";
    case Bound::Op::Gt: return ">";
    case Bound::Op::Le: return "<=";
    case Bound::Op::Lt: return "<";
  }
  return "?";
}

bool satisfies(long double x, const Bound& b) {
  switch (b.op) {
    case Bound::Op::Ge: return x >= b.value;
    case Bound::Op::Gt: return x > b.value;
    case Bound::Op::Le: return x <= b.value;
    case Bound::Op::Lt: return x < b.value;
  }
  return false;
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

// Checks the per-value constraints; returns "" or the "must be ..." text. The first violated
// constraint is enough: a value below the lower bound cannot also be above the upper one.
std::string check_value(const FieldCore& field, const Value& v) {
  if (is_numeric(field.kind)) {
    const long double x = numeric_of(v);
    for (const Bound& b : field.bounds) {
      if (!satisfies(x, b)) return std::string("must be ") + op_text(b.op) + " " + b.text;
    }
  }
  if (const auto* s = std::get_if<std::string>(&v)) {
    if (!field.choices.empty() && std::find(field.choices.begin(), field.choices.end(), *s) == field.choices.end()) {
      return "must be one of: " + join(field.choices, ", ");
    }
    if (!field.list && field.non_empty && s->empty()) return "must not be empty";
  }
  return "";
}

std::string constraints_text(const FieldCore& field) {
  std::vector<std::string> parts;
  const std::string each = field.list ? "each " : "";
  for (const Bound& b : field.bounds) parts.push_back(each + op_text(b.op) + " " + b.text);
  if (!field.choices.empty()) parts.push_back(each + "one of: " + join(field.choices, ", "));
  if (field.non_empty) parts.push_back("non-empty");
  return join(parts, ", ");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Free helpers

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;  // only suggest within distance 2
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string show_node(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (!is_quoted(node) && looks_plain_value(s)) return s;
    return quote(s);
  }
  std::string flow = detail::format_node(node);
  // Long lists or maps would drown the message; the mark already says where the value is.
  constexpr std::size_t kMax = 60;
  if (flow.size() > kMax) flow = flow.substr(0, kMax - 3) + "...";
  return flow;
}

namespace detail {

std::string format_double(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  if (std::isnan(value)) return ".nan";
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return std::to_string(value);
  return std::string(buf, ptr);
}

std::string format_value(const Value& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(std::uint64_t u) const { return std::to_string(u); }
    std::string operator()(double d) const { return format_double(d); }
    std::string operator()(const std::string& s) const { return quote(s); }
    std::string operator()(Direction d) const { return std::string(to_string(d)); }
  };
  return std::visit(Visitor{}, value);
}

std::string format_node(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "";
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

std::vector<std::string> SchemaBase::keys() const {
  std::vector<std::string> out;
  out.reserve(fields_.size());
  for (const auto& f : fields_) out.push_back(f->name);
  return out;
}

FieldRef SchemaBase::add(std::shared_ptr<FieldCore> core) {
  if (core->name.empty()) throw std::logic_error("schema '" + what_ + "': empty field name");
  for (const auto& f : fields_) {
    if (f->name == core->name) throw std::logic_error("schema '" + what_ + "': duplicate field '" + core->name + "'");
  }
  fields_.push_back(std::move(core));
  return FieldRef(fields_.back().get(), &what_);
}

void SchemaBase::set_key_style(std::string prefix, std::string noun) {
  prefix_ = std::move(prefix);
  noun_ = std::move(noun);
}

void SchemaBase::load_erased(const YAML::Node& map, void* out, const std::string& file,
                             const std::string& path, Diagnostics& diags) const {
  const auto key_path = [&](const std::string& key) { return prefix_.empty() ? key : prefix_ + "." + key; };
  const auto report_missing = [&](const std::set<std::string>& present) {
    // A missing key has no mark of its own: the map's mark is the closest place to add it.
    for (const auto& f : fields_) {
      if (f->required && !present.count(f->name)) {
        diags.error(mark_of(map, file), path, key_path(f->name) + ": missing required " + noun_);
      }
    }
  };

  if (!map.IsDefined() || map.IsNull()) {
    report_missing({});
    return;
  }
  if (!map.IsMap()) {
    const std::string shown = show_node(map);
    diags.error(mark_of(map, file), path,
                prefix_.empty() ? "expected a map of " + what_ + ", got " + shown
                                : prefix_ + " = " + shown + ", expected a map of " + what_);
    return;
  }

  const std::vector<std::string> known = keys();
  std::set<std::string> present;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    if (!key.IsScalar()) {
      diags.error(mark_of(key, file), path,
                  (prefix_.empty() ? std::string("keys") : prefix_ + " keys") + " must be names, got " + show_node(key));
      continue;
    }
    const std::string& name = key.Scalar();
    const std::string kp = key_path(name);
    // yaml-cpp keeps both entries of a repeated key and lookups see only the first: say so
    // rather than let one of the two values win silently.
    if (!present.insert(name).second) {
      diags.error(mark_of(key, file), path, kp + ": duplicate key");
      continue;
    }
    const auto found = std::find_if(fields_.begin(), fields_.end(), [&](const auto& f) { return f->name == name; });
    if (found == fields_.end()) {
      std::string message = kp + ": unknown " + noun_;
      const std::string suggestion = closest_match(name, known);
      if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
      message += "; known " + noun_ + "s: " + (known.empty() ? std::string("(none)") : join(known, ", "));
      diags.error(mark_of(key, file), path, message);
      continue;
    }
    const FieldCore& field = **found;

    // An empty value (`alpha:` at the end of a line) is marked by yaml-cpp at the next token,
    // often on the next line; the key is where the reader should look.
    SourceMark value_mark = mark_of(value, file);
    const SourceMark key_mark = mark_of(key, file);
    if ((!value.IsDefined() || value.IsNull()) && (value_mark.line != key_mark.line || !value_mark.known())) {
      value_mark = key_mark;
    }

    if (field.kind == ValueKind::Node) {
      field.assign(out, {}, value);
      continue;
    }

    std::vector<Value> items;
    bool ok = true;
    if (field.list) {
      if (!value.IsSequence()) {
        diags.error(value_mark, path, kp + " = " + show_node(value) + ", expected a list of " + plural(field.kind));
        continue;
      }
      for (std::size_t i = 0; i < value.size(); ++i) {
        const YAML::Node element = value[i];
        const std::string ep = kp + "[" + std::to_string(i) + "]";
        SourceMark element_mark = mark_of(element, file);
        if (!element_mark.known()) element_mark = value_mark;
        Value v;
        std::string problem = parse_scalar(field.kind, element, v);
        if (problem.empty()) problem = check_value(field, v);
        if (!problem.empty()) {
          diags.error(element_mark, path, ep + " = " + show_node(element) + ", " + problem);
          ok = false;
          continue;
        }
        items.push_back(std::move(v));
      }
      if (ok && field.non_empty && items.empty()) {
        diags.error(value_mark, path, kp + " = [], must not be empty");
        ok = false;
      }
    } else {
      Value v;
      std::string problem = parse_scalar(field.kind, value, v);
      if (problem.empty()) problem = check_value(field, v);
      if (!problem.empty()) {
        diags.error(value_mark, path, kp + " = " + show_node(value) + ", " + problem);
        ok = false;
      } else {
        items.push_back(std::move(v));
      }
    }
    if (ok) field.assign(out, items, value);
  }
  report_missing(present);
}

std::vector<OptionDoc> SchemaBase::describe_erased(const void* defaults) const {
  std::vector<OptionDoc> docs;
  docs.reserve(fields_.size());
  for (const auto& f : fields_) {
    OptionDoc d;
    d.name = f->name;
    d.type = type_name(f->kind, f->list);
    d.default_value = f->required ? std::string() : f->show(defaults);
    d.doc = f->doc;
    d.constraints = constraints_text(*f);
    d.required = f->required;
    docs.push_back(std::move(d));
  }
  return docs;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// FieldRef

FieldRef& FieldRef::add_bound(detail::Bound::Op op, long double value, std::string text) {
  if (!is_numeric(core_->kind)) {
    throw std::logic_error("schema '" + *what_ + "': range constraint on non-numeric field '" + core_->name + "'");
  }
  core_->bounds.push_back(detail::Bound{op, value, std::move(text)});
  return *this;
}

FieldRef& FieldRef::required() {
  core_->required = true;
  return *this;
}

FieldRef& FieldRef::one_of(std::vector<std::string> choices) {
  if (core_->kind != ValueKind::String) {
    throw std::logic_error("schema '" + *what_ + "': one_of on non-string field '" + core_->name + "'");
  }
  if (choices.empty()) throw std::logic_error("schema '" + *what_ + "': empty one_of for '" + core_->name + "'");
  core_->choices = std::move(choices);
  return *this;
}

FieldRef& FieldRef::non_empty() {
  if (core_->kind != ValueKind::String && !core_->list) {
    throw std::logic_error("schema '" + *what_ + "': non_empty on field '" + core_->name +
                           "', which is neither a string nor a list");
  }
  core_->non_empty = true;
  return *this;
}

}  // namespace rif::config
