// The planners' cheap forms of two plan-wide computations must give exactly what the full ones
// give: JointRoles the roles make_joint_plan writes, UndesirableEstimator the penalty of
// score_undesirable on the plan make_joint_plan builds. Checked on random complete plans of
// every shipped experiment, with the same estimator reused across plans (its caches filled by
// earlier plans must not leak into later ones).

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "rif/analysis/plan_check.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/joint_plan.hpp"
#include "support/experiments.hpp"

namespace rif {
namespace {

TEST(UndesirableEstimator, GivesThePenaltyOfTheFullPlanOnRandomPlans) {
  std::size_t plans = 0;
  std::set<double> penalties;
  for (const std::string& name : test::paper_experiments()) {
    const test::PlannedExperiment& e = test::experiment_problem(name);
    const std::vector<JointCatalogEntry>& catalog = test::default_catalog().entries;
    std::mt19937_64 rng(5);
    std::vector<DirectionCode> codes(e.model.half_joints.size(), kUnassigned);
    bool drawable = true;
    for (const JointSubgraph& sub : e.model.subgraphs) drawable = drawable && !sub.solutions.empty();
    if (!drawable) continue;  // a contradictory subgraph: no complete plan
    const auto draw = [&] {
      for (const JointSubgraph& sub : e.model.subgraphs) assign_solution(sub, rng() % sub.solutions.size(), codes);
    };
    draw();
    UndesirableEstimator estimator(e.decomposition, e.model, catalog, codes);
    JointRoles roles(e.decomposition, e.model, catalog);
    for (int trial = 0; trial < 60; ++trial) {
      draw();
      const JointPlan plan = make_joint_plan(e.decomposition, e.model, codes, catalog);
      ASSERT_EQ(estimator.penalty(codes), score_undesirable(plan).penalty()) << name << " trial " << trial;
      const std::vector<JointRole>& r = roles.of(codes);
      ASSERT_EQ(r.size(), plan.half_joints.size());
      for (std::size_t h = 0; h < r.size(); ++h) ASSERT_EQ(r[h], plan.half_joints[h].role) << name << " half joint " << h;
      penalties.insert(estimator.penalty(codes));
      ++plans;
    }
  }
  std::printf("[undesirable] %zu random plans, %zu distinct penalties\n", plans, penalties.size());
  EXPECT_GT(plans, 250u);
  // Plans differ in their roles, so the penalties must differ too, or the test checks nothing.
  EXPECT_GT(penalties.size(), 10u);
}

}  // namespace
}  // namespace rif
