// exhaustive_plan_search against plain chronological backtracking written here from the
// definition (every subgraph in the decisive order, may_complete after each assignment, the
// checker and the acceptance test at the leaves): the backjumping search must end the same way
// and return the same first plan, in no more nodes, on every shipped experiment.

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "rif/analysis/plan_check.hpp"
#include "rif/analysis/plan_search.hpp"
#include "support/experiments.hpp"

namespace rif {
namespace {

// The reference: depth-first over the decisive order, checking every judged design after each
// assignment; the first complete plan the checker (and `accept`) takes, or nothing.
struct Reference {
  const JointGraphModel& model;
  const PlanChecker& checker;
  std::vector<std::size_t> designs;  // judged; empty: all
  std::function<bool(std::span<const DirectionCode>)> accept;
  std::size_t max_nodes = 0;
  std::vector<std::size_t> order = decisive_subgraph_order(model);
  std::vector<DirectionCode> codes = std::vector<DirectionCode>(model.half_joints.size(), kUnassigned);
  std::size_t nodes = 0;
  bool capped = false;

  std::vector<std::size_t> judged() const {
    if (!designs.empty()) return designs;
    std::vector<std::size_t> all(checker.design_count());
    for (std::size_t di = 0; di < all.size(); ++di) all[di] = di;
    return all;
  }
  bool maybe() const {
    for (const std::size_t di : judged())
      if (!checker.may_complete(di, codes)) return false;
    return true;
  }
  bool leaf() const {
    for (const std::size_t di : judged())
      if (checker.check_design(di, codes).verdict != PlanVerdict::Valid) return false;
    return !accept || accept(codes);
  }
  bool dfs(std::size_t depth) {
    if (depth == order.size()) return leaf();
    const JointSubgraph& sub = model.subgraphs[order[depth]];
    for (std::size_t s = 0; s < sub.solutions.size(); ++s) {
      if (++nodes > max_nodes) {
        capped = true;
        return false;
      }
      assign_solution(sub, s, codes);
      if (maybe() && dfs(depth + 1)) return true;
      if (capped) return false;
    }
    clear_solution(sub, codes);
    return false;
  }
};

PlanCheckOptions keys_at_most(std::size_t n) {
  PlanCheckOptions o;
  o.max_keys = n;
  return o;
}

TEST(PlanSearch, BackjumpingEndsAsPlainBacktrackingWithTheSameFirstPlan) {
  std::size_t compared = 0, found = 0, exhausted = 0, fewer_nodes = 0;
  for (const std::string& name : test::paper_experiments()) {
    const test::PlannedExperiment& e = test::experiment_problem(name);
    for (const std::size_t keys : {1, 2, 3}) {
      const PlanChecker checker(e.decomposition, e.model, keys_at_most(keys));
      // All designs together, then each design on its own.
      std::vector<std::vector<std::size_t>> judged{{}};
      for (std::size_t di = 0; di < checker.design_count(); ++di) judged.push_back({di});
      for (const std::vector<std::size_t>& designs : judged) {
        Reference ref{e.model, checker, designs, {}, 300000};
        const bool ref_found = ref.maybe() && ref.dfs(0);
        if (ref.capped) continue;  // too long to settle by plain backtracking
        PlanSearchOptions so;
        so.seconds = 0;
        so.designs = designs;
        const PlanSearchResult r = exhaustive_plan_search(e.model, checker, so);
        const std::string where = name + " keys<=" + std::to_string(keys) +
                                  (designs.empty() ? " all designs" : " design " + std::to_string(designs[0]));
        ASSERT_EQ(r.status, ref_found ? PlanSearchStatus::Found : PlanSearchStatus::Exhausted) << where;
        if (ref_found) {
          EXPECT_EQ(r.codes, ref.codes) << where;
          ++found;
        } else {
          ++exhausted;
        }
        EXPECT_LE(r.nodes, ref.nodes) << where;
        fewer_nodes += r.nodes < ref.nodes;
        ++compared;
      }
    }
  }
  std::printf("[plan search] %zu searches compared: %zu found, %zu exhausted, %zu in fewer nodes\n", compared, found,
              exhausted, fewer_nodes);
  EXPECT_GT(found, 0u);
  EXPECT_GT(exhausted, 0u);
  // The backjumps happen: some searches skip subtrees plain backtracking walks through.
  EXPECT_GT(fewer_nodes, 0u);
}

TEST(PlanSearch, BackjumpingMeetsTheSameRejectedPlansOfTheAcceptanceTest) {
  // An acceptance test that rejects the first few plans the checker calls valid: both searches
  // must show it the same plans in the same order and take the same one.
  for (const char* name : {"step_ladder_chair", "bed_cot_desk", "shoe_rack_laundry_box"}) {
    const test::PlannedExperiment& e = test::experiment_problem(name);
    const PlanChecker checker(e.decomposition, e.model, keys_at_most(3));
    std::vector<std::vector<DirectionCode>> seen_ref, seen;
    const auto rejecting = [](std::vector<std::vector<DirectionCode>>& log) {
      return [&log](std::span<const DirectionCode> codes) {
        log.emplace_back(codes.begin(), codes.end());
        return log.size() > 3;
      };
    };
    Reference ref{e.model, checker, {}, rejecting(seen_ref), 300000};
    const bool ref_found = ref.maybe() && ref.dfs(0);
    ASSERT_FALSE(ref.capped) << name;
    PlanSearchOptions so;
    so.seconds = 0;
    so.accept = rejecting(seen);
    const PlanSearchResult r = exhaustive_plan_search(e.model, checker, so);
    ASSERT_EQ(r.status == PlanSearchStatus::Found, ref_found) << name;
    EXPECT_EQ(seen, seen_ref) << name;
    if (ref_found) {
      EXPECT_EQ(r.codes, ref.codes) << name;
    }
  }
}

}  // namespace
}  // namespace rif
