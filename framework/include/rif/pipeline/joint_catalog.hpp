#pragma once
/// @file A joint catalog made from joints.* plugin names: each type made by its plugin with its
/// default options. The planner makes its catalog so, and a plan keeps only the types' names,
/// so the stages after it (part solids, fabrication files) make the same catalog from those.
///
/// ```cpp
/// const rif::pipeline::JointCatalog catalog =
///     rif::pipeline::make_joint_catalog(ctx.registry(), {"joints.mortise_tenon"}, "exporters.meshes");
/// build_part_solids(plan, catalog.entries);
/// ```

#include <memory>
#include <string>
#include <vector>

#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::pipeline {

/// The types, and the plugin objects that own them (entries point into `owned`).
struct JointCatalog {
  /// The plugin objects.
  std::vector<std::unique_ptr<Plugin>> owned;
  /// The catalog, in the order of the names given.
  std::vector<JointCatalogEntry> entries;
};

/// Makes each of `names` with its default options. `who` names the stage asking, for the
/// messages; `config_file` is the experiment's file, for diagnostics. Throws
/// std::runtime_error naming the type when one is not a registered joints.* plugin or cannot
/// be made.
JointCatalog make_joint_catalog(const Registry& registry, const std::vector<std::string>& names, const std::string& who,
                                const std::string& config_file = "");

}  // namespace rif::pipeline
