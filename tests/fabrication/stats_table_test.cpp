// rif::io::stats_markdown: the counts of a hand-made plan (#P cages, #J joints, #K keys per
// design; #C parts and #H half joints in all), the times summed by stage kind, and the paper's
// Table 1 figures beside them for a known experiment (found by name or by its designs).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fabrication/fabrication_support.hpp"
#include "rif/io/stats_table.hpp"

namespace rif {
namespace {

using io::find_paper_experiment;
using io::paper_table1;
using io::stats_markdown;

// Two designs named as the paper's step ladder and chair: 3 parts, 5 half joints; step_ladder
// with 3 cages, 2 joints, 1 key; chair with 4 cages, 5 joints, 2 keys.
JointPlan hand_plan(const std::string& first = "step_ladder", const std::string& second = "chair") {
  JointPlan plan;
  for (int i = 0; i < 3; ++i) fab_test::add_part(plan.decomposition, 10, 20, 30);
  plan.half_joints.resize(5);
  DesignPlan a;
  a.design = first;
  a.assembly.parts.resize(3);
  a.joints.resize(2);
  a.keys = {CageId(2)};
  DesignPlan b;
  b.design = second;
  b.assembly.parts.resize(4);
  b.joints.resize(5);
  b.keys = {CageId(0), CageId(3)};
  plan.designs = {a, b};
  return plan;
}

std::vector<pipeline::StageTiming> timings() {
  return {{"cages", "cage_fitters.plane_grid", 9.0},
          {"decomp", "decomposers.bipartite", 0.25},
          {"decomp2", "decomposers.other", 0.5},
          {"plan", "interlocking.co_construction", 1.125},
          {"out", "exporters.meshes", 7.0}};
}

TEST(StatsTable, CountsAndPaperFiguresSideBySide) {
  const std::string md = stats_markdown(hand_plan(), timings(), "step_ladder_chair");
  EXPECT_NE(md.find("# Statistics: step_ladder_chair"), std::string::npos) << md;
  EXPECT_NE(md.find("| design | #P | #J | #K | paper #P | paper #J | paper #K |"), std::string::npos) << md;
  EXPECT_NE(md.find("| step_ladder | 3 | 2 | 1 | 9 | 14 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| chair | 4 | 5 | 2 | 8 | 17 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| #C (common parts) | 3 | 9 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| #H (half joints) | 5 | 46 |"), std::string::npos) << md;
  // Only decomposers.* and interlocking.* stages count.
  EXPECT_NE(md.find("| T-co-D (s) | 0.750 | 0.4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| T-co-C (s) | 1.125 | 0.7 |"), std::string::npos) << md;
}

TEST(StatsTable, SaysHowMuchOfThePlanningTimeWentToJudgingPlansByTheirSolids) {
  JointPlan plan = hand_plan();
  // Without the figures (a strategy that does not test geometry) there is no such row.
  EXPECT_EQ(stats_markdown(plan, timings(), "step_ladder_chair").find("judged by their solids"), std::string::npos);
  plan.stats.figures = {{"geometry_tests", 16}, {"geometry_seconds", 0.5}};
  const std::string md = stats_markdown(plan, timings(), "step_ladder_chair");
  EXPECT_NE(md.find("| T-co-C (s) | 1.125 | 0.7 |\n| of which plans judged by their solids (s) (16 plans) | 0.500 | - |"),
            std::string::npos)
      << md;
  // Not a paper experiment: no paper column.
  plan = hand_plan("left", "right");
  plan.stats.figures = {{"geometry_tests", 1}, {"geometry_seconds", 0.25}};
  EXPECT_NE(stats_markdown(plan, timings(), "my_set").find("| of which plans judged by their solids (s) (1 plan) | 0.250 |\n"),
            std::string::npos);
}

TEST(StatsTable, MissingStagesAndUnknownExperiments) {
  const std::vector<pipeline::StageTiming> none = {{"cages", "cage_fitters.yaml", 1.0}};
  const std::string md = stats_markdown(hand_plan("left", "right"), none, "my_set");
  EXPECT_EQ(md.find("paper #P"), std::string::npos) << md;
  EXPECT_NE(md.find("| left | 3 | 2 | 1 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| #C (common parts) | 3 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| T-co-D (s) | - |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| T-co-C (s) | - |\n"), std::string::npos) << md;

  // A renamed experiment with the paper's designs still compares; a design the paper does not
  // have gets dashes.
  const std::string renamed = stats_markdown(hand_plan("chair", "step_ladder"), timings(), "my_copy");
  EXPECT_NE(renamed.find("| chair | 3 | 2 | 1 | 8 | 17 | 2 |"), std::string::npos) << renamed;
  const std::string partial = stats_markdown(hand_plan("step_ladder", "sofa"), timings(), "step_ladder_chair");
  EXPECT_NE(partial.find("| sofa | 4 | 5 | 2 | - | - | - |"), std::string::npos) << partial;
}

TEST(StatsTable, PaperTableMatchesTheArticle) {
  const auto& table = paper_table1();
  ASSERT_EQ(table.size(), 7u);
  std::size_t rows = 0;
  for (const io::PaperExperiment& e : table) rows += e.designs.size();
  EXPECT_EQ(rows, 21u);  // 3 + 2 + 4 + 3 + 4 + 3 + 2
  const io::PaperExperiment* ladder = find_paper_experiment("ladder_stool_truck");
  ASSERT_NE(ladder, nullptr);
  EXPECT_EQ(ladder->name, "ladder_stool_hand_truck");
  EXPECT_EQ(ladder->designs[1].design, "stool");
  EXPECT_EQ(ladder->designs[1].keys, 3);
  EXPECT_EQ(ladder->common_parts, 11);
  EXPECT_EQ(ladder->half_joints, 50);
  // The misprinted #C cells.
  EXPECT_EQ(find_paper_experiment("step_ladder_chair")->common_parts, 9);
  EXPECT_EQ(find_paper_experiment("shoe_rack_laundry_box")->common_parts, 10);
  const io::PaperExperiment* big = find_paper_experiment("bookshelf_table_chairs");
  ASSERT_NE(big, nullptr);
  EXPECT_EQ(big->designs[0].parts, 15);
  EXPECT_EQ(big->designs[0].joints, 22);
  EXPECT_DOUBLE_EQ(big->decomposition_seconds, 275.0);
  EXPECT_DOUBLE_EQ(big->construction_seconds, 493.8);
  EXPECT_EQ(find_paper_experiment("office_boxes")->designs[1].joints, 21);
  EXPECT_EQ(find_paper_experiment("nothing"), nullptr);
  EXPECT_EQ(find_paper_experiment("x", {"cot", "desk", "bed"})->name, "bed_cot_desk");
  // Every experiment has a config of the same name.
  for (const io::PaperExperiment& e : table)
    EXPECT_FALSE(test::read_text(test::source_path("configs/" + e.name + ".yaml")).empty()) << e.name;
}

TEST(StatsTable, RealPlanCounts) {
  const JointPlan plan = fab_test::plan_for(fab_test::leg_board_feet());
  const std::string md = stats_markdown(plan, {}, "fixture");
  EXPECT_NE(md.find("| tee | 3 | 2 | " + std::to_string(plan.designs[0].keys.size()) + " |"), std::string::npos) << md;
  EXPECT_NE(md.find("| pair | 4 | 3 | " + std::to_string(plan.designs[1].keys.size()) + " |"), std::string::npos) << md;
  EXPECT_NE(md.find("| #H (half joints) | 6 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace rif
