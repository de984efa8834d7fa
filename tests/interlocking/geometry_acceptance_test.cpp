// The geometric acceptance of plans: rif::check_geometry on solids in memory (the code behind
// `rif verify`), rif::plan_geometry_problem on a plan's own part solids, the `accept` test of
// exhaustive_plan_search, and the co_construction stage passing over plans whose solids fail.

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "rif/analysis/geometric_check.hpp"
#include "rif/analysis/plan_search.hpp"
#include "rif/model/plan_geometry.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "support/experiments.hpp"
#include "support/files.hpp"

namespace rif {
namespace {

pipeline::ExperimentRun plan_of(const std::string& name, const std::vector<std::string>& overrides = {}) {
  pipeline::RunOptions options;
  options.output_dir = test::scratch_dir("geometry-acceptance-" + name);
  return pipeline::run_experiment(test::source_path("configs/" + name + ".yaml"), overrides, test::shared_registry(),
                                  options, "plan");
}

double figure(const JointPlan& plan, const std::string& name) { return plan.stats.figure(name).value_or(-1); }

// Two boards side by side, 100 mm apart in x: placements, keys and steps given by hand.
GeometricInput two_boards(Length gap) {
  GeometricInput in;
  for (const char* id : {"P1", "P2"}) {
    PartMeshReport p;
    p.part = id;
    p.file = "(in memory)";
    p.solid.boxes = {Box{{0, 0, 0}, {100'000, 50'000, 20'000}}};
    p.solid.closed = p.solid.volume_matches = true;
    in.parts.push_back(p);
  }
  GeometricDesign d;
  d.name = "pair";
  Transform second;
  second.translation = {100'000 - gap, 0, 0};
  d.placements = {{0, "P1", Transform{}}, {1, "P2", second}};
  d.keys = {0, 1};
  d.has_steps = true;
  d.steps = {{{1}, Direction::PosZ, std::nullopt}};
  in.designs.push_back(d);
  return in;
}

TEST(GeometryAcceptance, InMemoryCheckJudgesLikeTheVerifier) {
  // Apart (touching): two keys, each free to leave, and the step is free.
  const GeometricReport ok = check_geometry(two_boards(0));
  ASSERT_EQ(ok.designs.size(), 1u);
  EXPECT_TRUE(ok.ok) << to_text(ok);
  EXPECT_EQ(ok.designs[0].keys_found, (std::vector<std::string>{"P1", "P2"}));
  // 1 mm into each other: an overlap, which the check must catch.
  const GeometricReport bad = check_geometry(two_boards(1000));
  EXPECT_FALSE(bad.ok);
  ASSERT_EQ(bad.designs[0].overlaps.size(), 1u);
  EXPECT_EQ(bad.designs[0].overlaps[0].a, "P1");
  // A key or a step naming no placement is bad input, not a verdict.
  GeometricInput broken = two_boards(0);
  broken.designs[0].keys = {5};
  EXPECT_THROW(check_geometry(broken), GeometricInputError);
}

TEST(GeometryAcceptance, ShippedPlansPassOnTheirOwnSolids) {
  const pipeline::ExperimentRun r = plan_of("step_ladder_chair");
  const JointPlan& plan = r.context->get<JointPlan>();
  const auto& catalog = test::default_catalog().entries;
  EXPECT_FALSE(plan_geometry_problem(plan, catalog).has_value());
  // The input names placements as result.json does, and claims the plan's keys.
  const PartSolids solids = build_part_solids(plan, catalog, {.meshes = false});
  const GeometricInput in = geometric_input(plan, solids);
  ASSERT_EQ(in.designs.size(), plan.designs.size());
  for (std::size_t di = 0; di < plan.designs.size(); ++di) {
    ASSERT_EQ(in.designs[di].placements.size(), plan.designs[di].assembly.parts.size());
    for (std::size_t c = 0; c < in.designs[di].placements.size(); ++c)
      EXPECT_EQ(in.designs[di].placements[c].label, plan.designs[di].assembly.parts[c].name);
    EXPECT_EQ(in.designs[di].keys.size(), plan.designs[di].keys.size());
  }
  // The stage tested the plan it published.
  EXPECT_GE(figure(plan, "geometry_tests"), 1.0);
}

TEST(GeometryAcceptance, UnusedTenonsInTheOpenGetAChannelThroughWhatSlidesPast) {
  // In the cot, the platform boards carry the desk's and the bed's tails (half joints the cot
  // does not use) standing up in the open, in the way of the cot's rail as it slides off the
  // platform. The rail gets a channel for each, so the joint model's first plan holds on its
  // solids; without those channels the cot's rail and platform lock solid (every plan then
  // fails, and the planner rejects hundreds).
  const pipeline::ExperimentRun r = plan_of("bed_cot_desk", {"pipeline.plan.options.geometry_check=false",
                                                             "pipeline.plan.options.key_search_nodes=20000"});
  const auto problem = plan_geometry_problem(r.context->get<JointPlan>(), test::default_catalog().entries);
  EXPECT_FALSE(problem.has_value()) << problem.value_or("");
}

TEST(GeometryAcceptance, SearchPassesOverRejectedPlans) {
  const test::PlannedExperiment& e = test::experiment_problem("step_ladder_chair");
  const PlanChecker checker(e.decomposition, e.model);
  PlanSearchOptions so;
  so.max_nodes = 200000;
  const PlanSearchResult first = exhaustive_plan_search(e.model, checker, so);
  ASSERT_EQ(first.status, PlanSearchStatus::Found);
  // Rejecting the first plan found: the search goes on to another valid one.
  std::size_t calls = 0;
  so.accept = [&](std::span<const DirectionCode> codes) {
    ++calls;
    return std::vector<DirectionCode>(codes.begin(), codes.end()) != first.codes;
  };
  const PlanSearchResult second = exhaustive_plan_search(e.model, checker, so);
  ASSERT_EQ(second.status, PlanSearchStatus::Found);
  EXPECT_NE(second.codes, first.codes);
  EXPECT_EQ(checker.check(second.codes), PlanVerdict::Valid);
  EXPECT_EQ(calls, 2u);
  // Rejecting everything: no plan, ever.
  so.accept = [](std::span<const DirectionCode>) { return false; };
  so.max_nodes = 20000;
  EXPECT_NE(exhaustive_plan_search(e.model, checker, so).status, PlanSearchStatus::Found);
}

TEST(GeometryAcceptance, CoConstructionPassesOverPlansWhoseSolidsFail) {
  // step_ladder_chair's first plans hold by joints whose tenons the solids cut back (the step
  // ladder then interlocks for the joint model, not for its solids): without the test the
  // stage publishes one of them, with it the stage goes on to a plan whose solids hold.
  const std::vector<std::string> base = {"pipeline.plan.options.key_search_nodes=20000"};
  std::vector<std::string> off = base;
  off.push_back("pipeline.plan.options.geometry_check=false");
  const auto& catalog = test::default_catalog().entries;
  const pipeline::ExperimentRun unchecked = plan_of("step_ladder_chair", off);
  const auto problem = plan_geometry_problem(unchecked.context->get<JointPlan>(), catalog);
  ASSERT_TRUE(problem.has_value()) << "the unchecked plan's solids hold: this case no longer tests anything";

  const pipeline::ExperimentRun checked = plan_of("step_ladder_chair", base);
  const JointPlan& plan = checked.context->get<JointPlan>();
  EXPECT_FALSE(plan_geometry_problem(plan, catalog).has_value());
  EXPECT_GE(figure(plan, "geometry_rejections"), 1.0);
  EXPECT_TRUE(judge_joint_plan(plan, 3).empty());
}

}  // namespace
}  // namespace rif
