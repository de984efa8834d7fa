#pragma once
// The exhaustive search of interlocking.tiled over type-level subgraph choices (see tiled.hpp).

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rif/analysis/plan_check.hpp"
#include "rif/model/joint_graph.hpp"

namespace rif::plugins::interlocking {

/// What a design must show to be accepted.
struct DesignDemand {
  /// When set, its keys must be exactly these cages (sorted).
  std::optional<std::vector<CageId>> keys;
};

/// A complete plan the search found, with the keys of each design.
struct FoundPlan {
  std::vector<DirectionCode> codes;
  std::vector<std::vector<CageId>> keys;  // per design
};

/// How the search ended.
struct TypeSearchResult {
  /// The complete plans found, in search order.
  std::vector<FoundPlan> plans;
  /// Design checks made.
  std::size_t nodes = 0;
  /// The search visited every choice (no budget or plan limit stopped it).
  bool exhausted = false;
  /// Per design, how many of its checks failed, by verdict (index: PlanVerdict; index 5: valid
  /// but with other keys than demanded).
  std::vector<std::vector<std::size_t>> failures;
};

/// Depth-first over `designs` in the order given: at each design, every choice of the subgraphs
/// it is the first to touch, each judged by checker.check_design on that design; stops after
/// `max_plans` complete plans or `node_budget` checks. Half joints no design touches get their
/// subgraph's first solution.
TypeSearchResult search_type_choices(const JointGraphModel& model, const PlanChecker& checker,
                                     const std::vector<std::size_t>& designs, const std::vector<DesignDemand>& demands,
                                     std::size_t max_plans, std::size_t node_budget);

}  // namespace rif::plugins::interlocking
