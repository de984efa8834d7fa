#pragma once
/// @file The plugin registry (DESIGN.md section 3): every plugin is registered explicitly by its
/// `void register_<kind>_<name>(rif::Registry&)` (collected in the generated register_all.cpp),
/// under the name "kind.name", with a one-line summary and its documented options. A duplicate
/// name throws; an unknown name is answered with the list of known ones.
///
/// A typical plugin:
/// ```cpp
/// class PlaneGrid : public rif::pipeline::Stage {
///  public:
///   struct Options { double plane_tolerance = 0.5; };  ///< with a comment per field
///   static const rif::config::Schema<Options>& schema();
///   explicit PlaneGrid(Options options);
///   void run(rif::pipeline::Context& ctx) override;
/// };
/// void register_cage_fitters_plane_grid(rif::Registry& r) {
///   r.add_plugin<PlaneGrid>(rif::PluginKind::CageFitter, "plane_grid", "boxes from a grid of planes");
/// }
/// ```

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rif/config/diagnostics.hpp"
#include "rif/config/schema.hpp"

namespace rif {

/// The kinds of plugin, one per folder plugins/<kind>/. Generators are stages that make designs
/// from parameters (e.g. cupboards from a layout) instead of reading them.
enum class PluginKind { CageFitter, Decomposer, Joint, Interlocking, Connection, Exporter, Generator };

/// All kinds, in the order above.
inline constexpr PluginKind kAllPluginKinds[] = {PluginKind::CageFitter, PluginKind::Decomposer,
                                                 PluginKind::Joint,      PluginKind::Interlocking,
                                                 PluginKind::Connection, PluginKind::Exporter,
                                                 PluginKind::Generator};

/// "cage_fitters", "decomposers", "joints", "interlocking", "connections", "exporters",
/// "generators": the
/// folder names and the `kind` part of "kind.name".
std::string_view to_string(PluginKind kind);
/// The kind named by `text` (one of the strings above); nullopt otherwise.
std::optional<PluginKind> parse_plugin_kind(std::string_view text);

/// Base of every plugin instance. Pipeline stages derive from rif::pipeline::Stage; joint types
/// and connections (catalog entries used by interlocking stages) derive from this directly or
/// from their own interfaces.
class Plugin {
 public:
  virtual ~Plugin() = default;
};

/// Everything the registry knows about one plugin.
struct PluginInfo {
  /// Its kind.
  PluginKind kind = PluginKind::CageFitter;
  /// Its name within the kind, e.g. "plane_grid" (letters, digits, '_').
  std::string name;
  /// One line saying what it does (shown by `rif plugins`).
  std::string summary;
  /// Its options, with types, defaults, docs and constraints (shown by `rif plugins`).
  std::vector<config::OptionDoc> options;
  /// Parses `options` (a map, or null/undefined for all defaults), adding a Diagnostic to the
  /// list for every problem (located in `file`, with `path` such as
  /// `pipeline[1] (cage_fitters.plane_grid)`), and makes an instance. Returns nullptr when
  /// diagnostics were added; does not throw on bad options.
  std::function<std::unique_ptr<Plugin>(const YAML::Node& options, const std::string& file,
                                        const std::string& path, config::Diagnostics& diags)>
      create;

  /// "kind.name", e.g. "cage_fitters.plane_grid".
  std::string full_name() const;
};

/// Thrown by Registry::get for a name that is not registered; what() lists the known ones.
class UnknownPluginError : public std::runtime_error {
 public:
  /// `name` is the full name asked for, `message` the registry's unknown_message.
  UnknownPluginError(std::string name, const std::string& message)
      : std::runtime_error(message), name_(std::move(name)) {}
  /// The full name that was asked for.
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

/// The set of plugins a program knows. Not thread-safe for writing; fill it once at start-up
/// (rif::plugins::register_all) and read it from anywhere afterwards.
class Registry {
 public:
  /// Adds a plugin. Throws std::logic_error("duplicate plugin 'kind.name'") when the full name
  /// is taken, and std::logic_error for an empty or malformed name or a missing `create`.
  void add(PluginInfo info);

  /// Adds plugin class P, which must have a default-constructible `struct Options`, a
  /// `static const config::Schema<typename P::Options>& schema()` and an
  /// `explicit P(typename P::Options)` constructor. Its OptionDocs come from the schema with the
  /// defaults of `Options{}`; `create` loads the options through the schema.
  template <class P>
  void add_plugin(PluginKind kind, std::string name, std::string summary) {
    using Options = typename P::Options;
    PluginInfo info;
    info.kind = kind;
    info.name = std::move(name);
    info.summary = std::move(summary);
    info.options = P::schema().describe(Options{});
    info.create = [](const YAML::Node& options, const std::string& file, const std::string& path,
                     config::Diagnostics& diags) -> std::unique_ptr<Plugin> {
      Options parsed{};
      const std::size_t before = diags.size();
      P::schema().load(options, parsed, file, path, diags);
      if (diags.size() != before) return nullptr;
      return std::make_unique<P>(std::move(parsed));
    };
    add(std::move(info));
  }

  /// The plugin with this full name ("kind.name"), or nullptr.
  const PluginInfo* find(std::string_view full_name) const;
  /// The plugin with this full name; throws UnknownPluginError (what() = unknown_message).
  const PluginInfo& get(std::string_view full_name) const;
  /// "unknown plugin 'cage_fitters.foo'; known cage_fitters plugins: cage_fitters.plane_grid,
  /// cage_fitters.yaml". When the kind part is not a known kind: "unknown plugin 'foo.bar';
  /// known plugins: <all>". "(none)" stands for an empty list.
  std::string unknown_message(std::string_view full_name) const;

  /// Every plugin, sorted by full name.
  std::vector<const PluginInfo*> list() const;
  /// The plugins of one kind, sorted by full name.
  std::vector<const PluginInfo*> list(PluginKind kind) const;
  /// How many plugins are registered.
  std::size_t size() const { return plugins_.size(); }

 private:
  std::map<std::string, PluginInfo, std::less<>> plugins_;
};

}  // namespace rif
