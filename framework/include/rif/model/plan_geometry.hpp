#pragma once
/// @file A plan judged by its geometry before anything is written: the part solids a plan
/// would get (rif::build_part_solids, exact boxes only) handed to the independent geometric
/// check (rif::check_geometry, the code behind `rif verify`). The joint model a planner works
/// with (free directions per joint) can disagree with the solids, because build_part_solids
/// cuts tenons back where they would run into third parts or along disassembly paths; a
/// planner that tests its plans here never publishes one that `rif verify` would reject.
///
/// ```cpp
/// const rif::JointPlan plan = rif::make_joint_plan(d, model, codes, catalog);
/// if (auto why = rif::plan_geometry_problem(plan, catalog)) reject(*why);
/// ```

#include <optional>
#include <string>
#include <vector>

#include "rif/analysis/geometric_check.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"

namespace rif {

/// The geometric check's input for `plan` with `solids`: per design one placement per cage,
/// in cage order, with its pose T_{k,i} and the label result.json uses ("P3", "P3#2"); the
/// plan's keys, verdict and disassembly moves as claims. Parts keep PartId order; their files
/// are "(in memory)".
GeometricInput geometric_input(const JointPlan& plan, const PartSolids& solids);

/// What judging a plan by its solids found.
struct PlanGeometryVerdict {
  /// Nothing when every design passes; else the failing designs' first findings, one sentence
  /// each ("desk: not interlocking ...").
  std::optional<std::string> problem;
  /// The designs whose disassembly was replaced by one planned on the solids.
  std::vector<std::string> replanned;
  /// With a problem: the blockings the solids lose in the failing designs (what a planner can
  /// learn from, see rif::find_lost_blockings).
  std::vector<LostBlocking> lost;
};

/// Builds the exact box solids of `plan` (no meshes; `options.meshes` is ignored) and runs the
/// geometric check on them with the same clearance. Where a design fails by its disassembly
/// alone (a step runs into joint material the box model does not see, such as a tenon left
/// standing once its partner has gone) and its solids still come apart by straight-line
/// removal (rif::plan_disassembly on the placed solids), its disassembly becomes that sequence
/// and the solids are built again, since their channels follow the sequence; at most three
/// rounds. Keys, verdicts and joints are never changed.
PlanGeometryVerdict settle_plan_geometry(JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                                         const SolidOptions& options = {});

/// settle_plan_geometry on a copy of `plan`: what its solids fail, or nothing when they pass
/// (possibly with another disassembly sequence).
std::optional<std::string> plan_geometry_problem(const JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                                                 const SolidOptions& options = {});

}  // namespace rif
