#include "rif/plugin/registry.hpp"

#include <algorithm>

namespace rif {

namespace {

bool valid_plugin_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::string join_names(const std::vector<const PluginInfo*>& infos) {
  if (infos.empty()) return "(none)";
  std::string out;
  for (std::size_t i = 0; i < infos.size(); ++i) {
    if (i > 0) out += ", ";
    out += infos[i]->full_name();
  }
  return out;
}

}  // namespace

std::string_view to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::CageFitter: return "cage_fitters";
    case PluginKind::Decomposer: return "decomposers";
    case PluginKind::Joint: return "joints";
    case PluginKind::Interlocking: return "interlocking";
    case PluginKind::Connection: return "connections";
    case PluginKind::Generator: return "generators";
    case PluginKind::Exporter: return "exporters";
  }
  return "unknown";
}

std::optional<PluginKind> parse_plugin_kind(std::string_view text) {
  for (PluginKind k : kAllPluginKinds) {
    if (to_string(k) == text) return k;
  }
  return std::nullopt;
}

std::string PluginInfo::full_name() const { return std::string(to_string(kind)) + "." + name; }

void Registry::add(PluginInfo info) {
  if (!valid_plugin_name(info.name)) {
    throw std::logic_error("invalid plugin name '" + info.name + "' (use letters, digits and '_')");
  }
  if (!info.create) throw std::logic_error("plugin '" + info.full_name() + "' has no create function");
  std::string key = info.full_name();
  if (plugins_.count(key)) throw std::logic_error("duplicate plugin '" + key + "'");
  plugins_.emplace(std::move(key), std::move(info));
}

const PluginInfo* Registry::find(std::string_view full_name) const {
  const auto it = plugins_.find(full_name);
  return it == plugins_.end() ? nullptr : &it->second;
}

const PluginInfo& Registry::get(std::string_view full_name) const {
  if (const PluginInfo* info = find(full_name)) return *info;
  throw UnknownPluginError(std::string(full_name), unknown_message(full_name));
}

std::string Registry::unknown_message(std::string_view full_name) const {
  std::string out = "unknown plugin '" + std::string(full_name) + "'; ";
  const auto dot = full_name.find('.');
  const auto kind = parse_plugin_kind(full_name.substr(0, dot));
  // pluginlib's habit: narrow the list to the kind that was meant when it is recognisable, so a
  // typo in the name shows the handful of real alternatives instead of every plugin.
  if (dot != std::string_view::npos && kind) {
    out += "known " + std::string(to_string(*kind)) + " plugins: " + join_names(list(*kind));
  } else {
    out += "known plugins: " + join_names(list());
  }
  return out;
}

std::vector<const PluginInfo*> Registry::list() const {
  std::vector<const PluginInfo*> out;
  out.reserve(plugins_.size());
  for (const auto& [name, info] : plugins_) out.push_back(&info);
  return out;  // std::map keeps them sorted by full name
}

std::vector<const PluginInfo*> Registry::list(PluginKind kind) const {
  std::vector<const PluginInfo*> out;
  for (const auto& [name, info] : plugins_) {
    if (info.kind == kind) out.push_back(&info);
  }
  return out;
}

}  // namespace rif
