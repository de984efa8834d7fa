#include "rif/pipeline/joint_catalog.hpp"

#include <stdexcept>

#include "rif/config/diagnostics.hpp"

namespace rif::pipeline {

JointCatalog make_joint_catalog(const Registry& registry, const std::vector<std::string>& names, const std::string& who,
                                const std::string& config_file) {
  JointCatalog catalog;
  for (const std::string& name : names) {
    const PluginInfo* info = registry.find(name);
    if (info == nullptr || info->kind != PluginKind::Joint)
      throw std::runtime_error(who + ": joint type '" + name + "' is not a registered joints.* plugin");
    config::Diagnostics diags;
    std::unique_ptr<Plugin> made = info->create(YAML::Node(), config_file, who, diags);
    const auto* type = dynamic_cast<const JointType*>(made.get());
    if (type == nullptr || !diags.empty())
      throw std::runtime_error(who + ": could not make joint type '" + name + "': " + diags.format());
    catalog.entries.push_back({name, type});
    catalog.owned.push_back(std::move(made));
  }
  return catalog;
}

}  // namespace rif::pipeline
