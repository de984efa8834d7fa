#pragma once
/// @file interlocking.co_construction: the paper's co-construction of compatible joints
/// (section 6.3) with the backward and multi-key interlocking models (6.1, 6.2), plus what the
/// paper leaves out.
///
/// 1. Cyclic substructures (3- and 4-cycles) common to several designs with the same half-joint
///    connections (rif/model/substructures.hpp).
/// 2. The co-construction forest: greedy aggregation, substructures common to more designs
///    first, several roots when needed.
/// 3. Breadth-first planning with backtracking. At each node the still-free subgraphs of its
///    half joints are enumerated together (each choice satisfies Eq. 3 and the joint geometry by
///    construction). Every choice must keep every design possible (PlanChecker::may_complete:
///    stability rules, key counts, interlocking and removal bounds). Choices that make the node
///    a local interlocking group (one local key) in every design that has it come first, those
///    that also immobilize the parent's local key (backward dependency) before the others
///    (`dependency: prefer`; `require` keeps only those). With `strict_lig` (the paper's rule)
///    only LIG-forming choices are kept and a node with none is passed over; without it (the
///    default) the other feasible choices follow, so the search is complete and an unsuccessful
///    end is a proof. After the last node the remaining subgraphs are completed exhaustively;
///    past `tree_candidates` the decisive subgraph order (rif/analysis/plan_search.hpp) takes
///    over. The whole plan must pass the checker: each design interlocking with 1 to max_keys
///    keys and disassemblable by straight-line removal.
/// 4. When stuck: break the orientation association of a part instance that the failing nodes
///    involve (flip it by a symmetry of its box, which moves and splits its half joints), then
///    try the co-decomposition's other results, and last the best one with the connectors it
///    proposes inserted (feedback instead of giving up: rif::with_extra_parts).
/// 5. Fewer keys (the paper "may not achieve minimal number of global keys"): a complete
///    search for a plan with at most k - 1 keys per design, k the plan's largest key count, down
///    to 1, within a node budget; an exhausted search is a proof that fewer keys are impossible
///    on that decomposition with those poses.
/// 6. When no plan is found, the designs that are impossible on their own are named (each
///    proven by a search that judges that design alone).
/// 7. Tidiness as a preference (`tidy`): other solutions of each subgraph are tried where the
///    plan stays valid with no more keys, and kept when rif::score_undesirable's estimate
///    (unused half joints and tenons on outer and floor faces) goes down.
/// 8. Plans judged by their part solids (`geometry_check`): the plan found is tested on its
///    exact box solids (the check `rif verify` makes); when they fail, everything is planned
///    again with each complete plan tested. The joint model does not see joint material
///    outside a part's box, so a rejected plan's solids may lose blockings the model counts on
///    (rif::LostBlocking). With `learn_from_solids` each one becomes a correction of the model
///    (PlanCheckOptions::extra_free: that joint, when it takes that direction, also frees that
///    way) and the search starts again on the corrected model, whose plans must also pass the
///    uncorrected checker with the same keys before their solids are built. Searches on a
///    corrected model prove nothing about the uncorrected one and say so.

#include <cstddef>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/interlocking_stage.hpp"

namespace rif::plugins::interlocking {

struct GeometryGate;

/// The stage (see the file comment).
class CoConstruction : public pipeline::InterlockingStage {
 public:
  /// The stage's options.
  struct Options {
    /// Most global keys per design.
    std::size_t max_keys = 3;
    /// The joint catalog, in order of preference.
    std::vector<std::string> joints = {"joints.mortise_tenon", "joints.halved", "joints.dovetail"};
    /// Judge complete plans by their part solids too (exact boxes and the `rif verify` check);
    /// a plan that fails is passed over and the search goes on.
    bool geometry_check = true;
    /// Most plans the geometric test may reject in one search before the search counts as
    /// out of budget (each test builds every part's solid).
    std::size_t geometry_rejections = 500;
    /// Learn from the plans the geometric test rejects: each blocking their part solids lose
    /// (a joint that the solids leave free along a direction the joint model says it holds)
    /// is taken out of the joint model for that joint and direction, and the search starts
    /// again on the corrected model. Searches on a corrected model prove nothing about the
    /// uncorrected one, and say so.
    bool learn_from_solids = true;
    /// Longest cycle taken as a substructure (3 or 4; the paper: 4).
    std::size_t max_cycle = 4;
    /// Backward dependency along tree edges: "prefer" (try such choices first), "require"
    /// (only such choices), "off".
    std::string dependency = "prefer";
    /// Most choices enumerated at one node (the product of its free subgraphs' choices).
    std::size_t node_choices = 4096;
    /// Keep only the choices that make a node an LIG in all its designs (the paper's rule;
    /// a node with none is passed over). Off (default): those choices come first and the other
    /// feasible ones follow, so the search is complete and an unsuccessful one is a proof.
    bool strict_lig = false;
    /// Candidates the tree order may look at before the search switches to the decisive
    /// order (still complete) for the rest of the time; 0: no limit. Most searches on the way
    /// to the first plan end in a proof, which the decisive order with backjumping reaches in
    /// far fewer nodes; where the tree finds a plan it does so early (within 571 candidates on
    /// every shipped experiment), so the budget is small.
    std::size_t tree_candidates = 500;
    /// The same budget for the fewer-keys searches, larger: the tree order's preference for
    /// local interlocking groups finds plans with few keys that the decisive order misses
    /// within key_search_nodes.
    std::size_t key_tree_candidates = 3000;
    /// Search nodes the decisive order may use after the tree order's budget, before the
    /// planner breaks an association instead (0: no limit, i.e. until a proof or the time).
    /// When every break, decomposition and extra part has been tried and time remains, the
    /// first search that ended on this budget goes on without it (figure
    /// found_past_node_budget), so a budget never turns a plan that exists into a failure.
    std::size_t fallback_nodes = 20000;
    /// Wall-clock cap of the whole planning, seconds (the candidate and node budgets above end
    /// the search first in practice; only this cap depends on the machine's speed).
    double time_budget = 60.0;
    /// Break orientation associations when stuck.
    bool break_association = true;
    /// Most association breaks tried per decomposition.
    std::size_t max_association_breaks = 12;
    /// Try the co-decomposition's other results when the best one cannot be planned.
    bool try_alternatives = true;
    /// When none can be planned, insert the connectors the co-decomposition proposes for
    /// parts-graph edges in no 3- or 4-cycle (rif::with_extra_parts) into the best one and plan
    /// again: feedback that asks for extra parts instead of giving up.
    bool extra_parts = true;
    /// Search for plans with fewer keys after the first plan.
    bool minimize_keys = true;
    /// After the key search, one pass over the subgraphs that takes another solution where the
    /// plan stays valid, with no more keys, and the undesirable estimate of rif::score_undesirable
    /// (unused half joints and tenons on outer and floor faces) goes down.
    bool tidy = true;
    /// Most alternative solutions the tidy pass tries.
    std::size_t tidy_candidates = 200;
    /// Search nodes of each fewer-keys search. A count rather than a time, so that the same
    /// seed gives the same plan on any machine.
    std::size_t key_search_nodes = 300000;
    /// Safety cap of each fewer-keys search, seconds; a run that reaches it (rather than the
    /// node count) may differ between machines.
    double key_search_seconds = 30.0;
  };

  /// Makes the stage.
  explicit CoConstruction(Options options);
  /// The schema of Options.
  static const config::Schema<Options>& schema();

 protected:
  pipeline::PlanOutcome plan(std::shared_ptr<const pipeline::PlanningProblem> problem,
                             pipeline::Context& ctx) const override;

 private:
  // One planning pass (every step of the file comment); complete plans also pass `gate` when
  // it is enabled. `resume`, when given, is searched first (a problem an earlier pass solved,
  // reached after `resume_breaks` association breaks).
  pipeline::PlanOutcome plan_pass(std::shared_ptr<const pipeline::PlanningProblem> problem, pipeline::Context& ctx,
                                  GeometryGate& gate, std::shared_ptr<const pipeline::PlanningProblem> resume = nullptr,
                                  std::size_t resume_breaks = 0) const;

  Options options_;
};

}  // namespace rif::plugins::interlocking
