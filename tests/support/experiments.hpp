#pragma once
// The shipped paper experiments, run up to the co-decomposition (stage id "decomp") and turned
// into a half-joint model with the default joint catalog, cached per process.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rif/config/diagnostics.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/pipeline/interlocking_stage.hpp"
#include "rif/pipeline/joint_catalog.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"
#include "support/paths.hpp"

namespace rif::test {

// The seven experiments of Table 1, by config name (configs/<name>.yaml).
inline std::vector<std::string> paper_experiments() {
  return {"step_ladder_chair",      "bookshelves",  "bed_cot_desk",         "ladder_stool_hand_truck",
          "bookshelf_table_chairs", "office_boxes", "shoe_rack_laundry_box"};
}

// The default catalog (joints.mortise_tenon, joints.halved, joints.dovetail), owned.
using Catalog = pipeline::JointCatalog;

inline const Registry& shared_registry() { return plugins::builtin_registry(); }

inline const Catalog& default_catalog() {
  static const Catalog catalog =
      pipeline::make_joint_catalog(shared_registry(), pipeline::InterlockingCommon{}.joints, "tests");
  return catalog;
}

struct PlannedExperiment {
  Decomposition decomposition;
  JointGraphModel model;
};

inline const PlannedExperiment& experiment_problem(const std::string& name) {
  static std::map<std::string, std::unique_ptr<PlannedExperiment>> cache;
  auto& slot = cache[name];
  if (!slot) {
    pipeline::RunOptions options;
    options.output_dir = scratch_dir("experiment-" + name);
    pipeline::ExperimentRun run =
        pipeline::run_experiment(source_path("configs/" + name + ".yaml"), {}, shared_registry(), options, "decomp");
    slot = std::make_unique<PlannedExperiment>();
    slot->decomposition = run.context->get<Decomposition>();
    slot->model = build_joint_graph(slot->decomposition, default_catalog().entries);
  }
  return *slot;
}

}  // namespace rif::test
