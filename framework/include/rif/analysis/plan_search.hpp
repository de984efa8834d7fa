#pragma once
/// @file Exhaustive search over the half-joint subgraphs' direction choices (m^g), with sound
/// pruning by PlanChecker::may_complete: the proof side of planning. When it finishes without a
/// plan, no plan exists on that decomposition and those poses under the checker's rules (e.g.
/// "at most one key per design"), which a strategy reports as proven rather than not found.
///
/// Variables are the subgraphs; each takes one of its `solutions`. They are tried in an order
/// that decides whole cages early (a cage's rows are final once all its connections are
/// assigned), which is what makes the pruning bite. The search backjumps (conflict-directed
/// backjumping): each may_complete failure names the connections it rests on (a stuck set's
/// inner joints, a closed set's border, the joints of the sure keys), so when a subgraph runs
/// out of solutions the search returns straight to the deepest subgraph holding one of the
/// connections blamed below it; a complete plan that fails is blamed on every subgraph that
/// touches its failing design. It skips only subtrees without a valid plan: the plans it
/// meets (and shows to `accept`) and the first one it returns are those of plain backtracking
/// in the same order.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "rif/analysis/plan_check.hpp"
#include "rif/model/joint_graph.hpp"

namespace rif {

/// Limits of one search.
struct PlanSearchOptions {
  /// Wall-clock budget in seconds (0: none).
  double seconds = 10.0;
  /// Most search nodes (assignments tried; 0: none).
  std::size_t max_nodes = 0;
  /// The designs judged (indices); empty: all. With one design, an exhausted search proves
  /// that design impossible on its own, whatever the others (used to say which design blocks
  /// a plan).
  std::vector<std::size_t> designs;
  /// A last test of complete plans that the checker calls valid (e.g. the geometry of their
  /// part solids, rif/model/plan_geometry.hpp), only when `designs` is empty; empty: none. A
  /// plan it rejects counts as invalid and the search goes on, so an exhausted search then
  /// proves that no plan passes both the checker and this test.
  std::function<bool(std::span<const DirectionCode>)> accept;
  /// Asked every few nodes; true ends the search as out of budget (e.g. when `accept` has
  /// learned something that calls for a new search). Empty: never.
  std::function<bool()> stop;
  /// Told of the nodes as they are searched, with how many more there are since the last call
  /// (about every 1024 nodes, and the rest at the end), for a progress counter. Empty: never.
  std::function<void(std::size_t)> on_nodes = nullptr;
};

/// How a search ended.
enum class PlanSearchStatus {
  Found,      ///< `codes` is a plan the checker calls valid
  Exhausted,  ///< every assignment was ruled out: no plan exists (proof)
  Budget,     ///< stopped by the budget: unknown
};

/// The outcome.
struct PlanSearchResult {
  /// The status.
  PlanSearchStatus status = PlanSearchStatus::Budget;
  /// The plan when found (one code per half joint).
  std::vector<DirectionCode> codes;
  /// Assignments tried.
  std::size_t nodes = 0;
  /// Seconds spent.
  double seconds = 0.0;
};

/// The subgraph order used by exhaustive_plan_search: greedily the subgraph that completes the
/// most cages, ties to the lower index.
std::vector<std::size_t> decisive_subgraph_order(const JointGraphModel& model);

/// Per subgraph of `model`, the designs (increasing) with a connection at one of its half
/// joints. PlanChecker reads a design's plan only at its connections, so a change of one
/// subgraph's codes leaves every other design's verdicts as they were: a search that checks a
/// state fully once need only re-check these designs after assigning the subgraph.
std::vector<std::vector<std::size_t>> designs_of_subgraphs(const JointGraphModel& model);

/// Depth-first search over every combination of subgraph solutions, pruned by
/// checker.may_complete on every design after each assignment (only the designs the assigned
/// subgraph touches are re-checked, which decides the same), leaves judged by
/// checker.check, with backjumping (see the file comment). `nodes` counts assignments tried. `initial`, when given, fixes the subgraphs whose half joints it assigns (all
/// of a subgraph's half joints, or none): the search is then over the rest.
PlanSearchResult exhaustive_plan_search(const JointGraphModel& model, const PlanChecker& checker,
                                        const PlanSearchOptions& options,
                                        std::span<const DirectionCode> initial = {});

}  // namespace rif
