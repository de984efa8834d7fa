#pragma once
/// @file What every interlocking.* stage shares: it needs "decomposition", provides "plan"
/// (rif/model/joint_plan.hpp), builds the half-joint model with the joint catalog named in its
/// options, reads the experiment's functional-stability rules, and has the general analyzer
/// judge the plan it found before publishing it. A plan the analyzer rejects is never
/// published: the stage throws NoSolutionError (exit 1) naming the objections.
///
/// A strategy derives from InterlockingStage, keeps `max_keys`, `joints` and `geometry_check`
/// among its Options (declared with add_common_fields), and implements plan().
///
/// ## Geometric acceptance
/// With `geometry_check` on, a plan is also judged by the part solids it would get
/// (rif/model/plan_geometry.hpp: exact boxes, then the independent check behind `rif verify`),
/// with the clearance and mortise/tenon swapping of the pipeline's exporters.meshes stage (its
/// options when the pipeline has one, else their defaults). Strategies test their complete
/// plans with PlanningProblem::geometry_problem and go on searching when one fails; the stage
/// settles the final plan (rif::settle_plan_geometry: a design whose joint-model disassembly
/// runs into joint material gets a sequence planned on its solids) and never publishes one
/// that fails (NoSolutionError, exit 1, naming the finding).
///
/// ```cpp
/// class MyStrategy : public rif::pipeline::InterlockingStage {
///   PlanOutcome plan(const PlanningProblem& p, Context& ctx) const override { ... }
/// };
/// ```

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rif/analysis/plan_check.hpp"
#include "rif/config/constraints.hpp"
#include "rif/config/schema.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/plan_geometry.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/pipeline/joint_catalog.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::pipeline {

/// Options every interlocking strategy has.
struct InterlockingCommon {
  /// Most global keys per design (the paper's multi-key model; its baselines use 3).
  std::size_t max_keys = 3;
  /// The joint catalog: joints.* plugins, in order of preference.
  std::vector<std::string> joints = {"joints.mortise_tenon", "joints.halved", "joints.dovetail"};
  /// Judge plans by their part solids too (see the file comment).
  bool geometry_check = true;
};

/// Declares `max_keys`, `joints` and `geometry_check` on a strategy's schema, so that every
/// strategy documents them alike. Options must have the fields `std::size_t max_keys`,
/// `std::vector<std::string> joints` and `bool geometry_check` (defaults as in
/// InterlockingCommon, except where a strategy says otherwise).
template <class Options>
void add_common_fields(config::Schema<Options>& s) {
  s.field("max_keys", &Options::max_keys, "most global keys per design (multi-key interlocking)").ge(1).le(64);
  s.field("joints", &Options::joints, "joint catalog: joints.* plugins, in order of preference");
  s.field("geometry_check", &Options::geometry_check,
          "also judge complete plans by their part solids (exact boxes, the rif verify check) and reject those "
          "that fail");
}

/// Everything a strategy plans with. Built once per decomposition tried.
struct PlanningProblem {
  /// The decomposition being planned (one of the K results, possibly with flipped poses),
  /// without its alternatives and its pair graphs (DesignPairGraph, the co-decomposition's
  /// working state).
  Decomposition decomposition;
  /// Its half-joint model, built with the catalog.
  JointGraphModel model;
  /// The fast checker, with max_keys and the stability rules.
  std::shared_ptr<const PlanChecker> checker;
  /// When `checker` carries corrections of the joint model (PlanCheckOptions::extra_free, e.g.
  /// learned from part solids), the checker of the uncorrected model, whose verdicts and keys
  /// are what a plan's result.json claims; null otherwise.
  std::shared_ptr<const PlanChecker> uncorrected;
  /// The checker of the uncorrected model: `uncorrected`, or `checker` when there is none.
  const PlanChecker& plain_checker() const { return uncorrected ? *uncorrected : *checker; }
  /// The catalog (types owned by the stage).
  std::vector<JointCatalogEntry> catalog;
  /// The experiment's functional-stability rules.
  config::FunctionalStability stability;
  /// max_keys.
  std::size_t max_keys = 3;
  /// Which of the co-decomposition's results this is (0: the best).
  std::size_t decomposition_rank = 0;
  /// The solid options of the geometric acceptance test; empty when geometry_check is off.
  std::optional<SolidOptions> geometry;
  /// The geometric acceptance test of a complete plan (one code per half joint of `model`):
  /// rif::settle_plan_geometry on its JointPlan; no problem when the test is off.
  PlanGeometryVerdict geometry_problem(std::span<const DirectionCode> codes) const;
};

/// What a strategy returns.
struct PlanOutcome {
  /// One code per half joint of problem.model, all assigned, or empty when the strategy
  /// found no plan.
  std::vector<DirectionCode> codes;
  /// The problem the codes are for (a strategy may re-plan on a changed decomposition).
  std::shared_ptr<const PlanningProblem> problem;
  /// Tree and LIGs, when the strategy has them (TreeNode list; LIG groups per design).
  std::vector<TreeNode> tree;
  /// Per design (may be empty).
  std::vector<std::vector<LigGroup>> ligs;
  /// Search figures (strategy, seconds, ... filled by the strategy; the stage adds the rest).
  PlanSearchStats stats;
  /// Why no plan was found, when codes is empty.
  std::string failure;
  /// The strategy tested exactly `codes` with PlanningProblem::geometry_problem and they passed
  /// with the joint model's own disassembly (no design replanned): the stage does not build the
  /// same solids again.
  bool solids_hold = false;
};

/// The base of interlocking.* stages (see the file comment).
class InterlockingStage : public Stage {
 public:
  /// {"decomposition"}.
  std::vector<std::string> needs() const override;
  /// {"plan"}.
  std::vector<std::string> provides() const override;
  /// Checks that every `joints` entry is a registered joints.* plugin and that the experiment's
  /// `constraints:` are valid (located diagnostics).
  void validate(const ValidationContext& check) const override;
  /// Builds the problem for the decomposition artifact, calls plan(), judges and publishes.
  void run(Context& ctx) override;

  /// The problem for `d` (model with the catalog, checker with stability rules). Strategies
  /// that try other decompositions or flipped poses call it again.
  std::shared_ptr<const PlanningProblem> make_problem(const Decomposition& d, std::size_t rank) const;

 protected:
  /// `full_name` is the plugin's "interlocking.<name>"; the rest are the common options.
  InterlockingStage(std::string full_name, std::size_t max_keys, std::vector<std::string> joints,
                    bool geometry_check);

  /// The strategy. `problem` is for the best decomposition; the strategy may build others with
  /// make_problem (the alternatives are in problem.decomposition.alternatives).
  virtual PlanOutcome plan(std::shared_ptr<const PlanningProblem> problem, Context& ctx) const = 0;

  /// The stage's full name ("interlocking.co_construction").
  const std::string& full_name() const { return full_name_; }

 private:
  std::string full_name_;
  std::size_t max_keys_;
  std::vector<std::string> joint_names_;
  bool geometry_check_ = true;
  // Filled at the start of run (needs the registry and the config).
  mutable JointCatalog catalog_;
  mutable config::FunctionalStability stability_;
  mutable SolidOptions solid_options_;
};

/// The forbidden-direction masks of `d` under `fs` (per design, per cage; keys are not known
/// here, so only the region rules), for PlanCheckOptions::forbidden.
std::vector<std::vector<std::uint8_t>> forbidden_masks(const Decomposition& d, const config::FunctionalStability& fs);

}  // namespace rif::pipeline
