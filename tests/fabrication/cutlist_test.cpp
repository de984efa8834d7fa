// exporters.cutlist on the leg / board / feet plan (fabrication_support.hpp): the headers, one
// row per part and per half joint, quantities (the most instances one design uses), sorted
// extents, joint offsets and sizes in mm read back through an RFC 4180 parser, and quoting.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fabrication/fabrication_support.hpp"
#include "plugins/exporters/cutlist/cutlist.hpp"
#include "rif/plugin/builtin.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;
using plugins::exporters::csv_field;
using plugins::exporters::cutlist_csv;
using plugins::exporters::CutlistExporter;
using plugins::exporters::joints_csv;

const JointPlan& fixture_plan() {
  static const JointPlan plan = fab_test::plan_for(fab_test::leg_board_feet());
  return plan;
}

TEST(Cutlist, FixtureHasTheHandCountedHalfJoints) {
  const JointPlan& plan = fixture_plan();
  ASSERT_EQ(plan.decomposition.parts.size(), 3u);
  ASSERT_EQ(plan.half_joints.size(), 6u);
  std::vector<std::string> labels;
  for (const PlannedHalfJoint& h : plan.half_joints) labels.push_back(h.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"J1.1", "J1.2", "J1.3", "J2.1", "J3.1", "J3.2"}));
  ASSERT_EQ(plan.designs.size(), 2u);
  EXPECT_EQ(plan.designs[0].joints.size(), 2u);
  EXPECT_EQ(plan.designs[1].joints.size(), 3u);
}

TEST(Cutlist, OneRowPerPartWithQuantitiesAndSortedExtents) {
  const JointPlan& plan = fixture_plan();
  const auto rows = fab_test::parse_csv(cutlist_csv(plan, "plywood"));
  ASSERT_EQ(rows.size(), 1u + plan.decomposition.parts.size());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"id", "qty", "length_mm", "width_mm", "thickness_mm", "material", "designs"}));
  // P1 leg 20 x 20 x 100: one per design; P2 board 200 x 20 x 20; P3 foot twice in "pair".
  EXPECT_EQ(rows[1], (std::vector<std::string>{"P1", "1", "100", "20", "20", "plywood", "tee;pair"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"P2", "1", "200", "20", "20", "plywood", "tee;pair"}));
  EXPECT_EQ(rows[3], (std::vector<std::string>{"P3", "2", "100", "20", "20", "plywood", "tee;pair"}));
  EXPECT_EQ(copies_needed(plan.decomposition, PartId(2)), 2u);
  EXPECT_EQ(copies_needed(plan.decomposition, PartId(0)), 1u);
}

TEST(Cutlist, ExtentsAreSortedAndExactInMillimetres) {
  Decomposition d;
  fab_test::add_part(d, 12.5, 400, 0.25);
  fab_test::add_design(d, "only");
  fab_test::add_cage(d, 0, "board", fab_test::box(0, 0, 0, 12.5, 400, 0.25), 0);
  JointPlan plan;
  plan.decomposition = d;
  const auto rows = fab_test::parse_csv(cutlist_csv(plan, "birch"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1], (std::vector<std::string>{"P1", "1", "400", "12.5", "0.25", "birch", "only"}));
}

TEST(Cutlist, OneRowPerHalfJointInThePartFrame) {
  const JointPlan& plan = fixture_plan();
  const auto rows = fab_test::parse_csv(joints_csv(plan));
  ASSERT_EQ(rows.size(), 1u + plan.half_joints.size());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"part", "joint", "type", "role", "face", "offset_x_mm", "offset_y_mm",
                                               "offset_z_mm", "size_x_mm", "size_y_mm", "size_z_mm", "free_direction",
                                               "designs"}));
  std::map<std::string, std::vector<std::string>> by_label;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), rows[0].size()) << "row " << r;
    by_label[rows[r][1]] = rows[r];
  }
  // The leg's top: the 20 x 20 patch at z = 100, used by both designs.
  const auto& top = by_label.at("J1.3");
  EXPECT_EQ(top[0], "P1");
  EXPECT_EQ(top[2], "mortise_tenon");
  EXPECT_EQ(top[4], "+z");
  EXPECT_EQ((std::vector<std::string>(top.begin() + 5, top.begin() + 11)),
            (std::vector<std::string>{"0", "0", "100", "20", "20", "0"}));
  EXPECT_EQ(top[12], "tee;pair");
  // The board's underside patch under the leg, and the second foot's +x end (pair only).
  const auto& under = by_label.at("J2.1");
  EXPECT_EQ(under[0], "P2");
  EXPECT_EQ(under[4], "-z");
  EXPECT_EQ((std::vector<std::string>(under.begin() + 5, under.begin() + 11)),
            (std::vector<std::string>{"0", "0", "0", "20", "20", "0"}));
  const auto& end = by_label.at("J3.1");
  EXPECT_EQ(end[4], "+x");
  EXPECT_EQ((std::vector<std::string>(end.begin() + 5, end.begin() + 11)),
            (std::vector<std::string>{"100", "0", "0", "0", "20", "20"}));
  EXPECT_EQ(end[12], "pair");
  // Role and free direction as planned, for every row.
  for (const PlannedHalfJoint& h : plan.half_joints) {
    const auto& row = by_label.at(h.label);
    EXPECT_EQ(row[3], std::string(to_string(h.role))) << h.label;
    EXPECT_EQ(row[11], std::string(to_string(h.free_direction))) << h.label;
    EXPECT_NE(row[11], row[4]) << h.label << ": a part never slides off along its own face normal";
  }
  // The mortise-and-tenon pairs are one tenon and one mortise.
  EXPECT_NE(by_label.at("J1.3")[3], by_label.at("J2.1")[3]);
}

TEST(Cutlist, FieldsAreQuotedAfterRfc4180) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("oak, oiled"), "\"oak, oiled\"");
  EXPECT_EQ(csv_field("12\" board"), "\"12\"\" board\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  const auto rows = fab_test::parse_csv(cutlist_csv(fixture_plan(), "oak, \"oiled\""));
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), 7u);
    EXPECT_EQ(rows[r][5], "oak, \"oiled\"");
  }
}

TEST(Cutlist, StageWritesBothFiles) {
  const std::string out = test::scratch_dir("fabrication_cutlist");
  auto ctx = fab_test::context_in(out, "cutlist");
  ctx->put_value(fixture_plan());
  CutlistExporter::Options options;
  options.material = "MDF";
  CutlistExporter stage(options);
  EXPECT_EQ(stage.needs(), (std::vector<std::string>{"plan"}));
  stage.run(*ctx);
  const std::string cut = test::read_text(out + "/fabrication/cutlist.csv");
  const std::string joints = test::read_text(out + "/fabrication/joints.csv");
  EXPECT_EQ(cut, cutlist_csv(fixture_plan(), "MDF"));
  EXPECT_EQ(joints, joints_csv(fixture_plan()));
  EXPECT_EQ(fab_test::parse_csv(joints).size(), 7u);

  const std::string out2 = test::scratch_dir("fabrication_cutlist_nojoints");
  auto ctx2 = fab_test::context_in(out2, "cutlist");
  ctx2->put_value(fixture_plan());
  options.joints = false;
  CutlistExporter(options).run(*ctx2);
  EXPECT_TRUE(fs::exists(out2 + "/fabrication/cutlist.csv"));
  EXPECT_FALSE(fs::exists(out2 + "/fabrication/joints.csv"));
}

TEST(Cutlist, OptionsAreChecked) {
  Registry registry;
  plugins::register_all(registry);
  config::Diagnostics diags;
  EXPECT_EQ(registry.get("exporters.cutlist").create(YAML::Load("{ material: '' }"), "x.yaml", "p", diags), nullptr);
  EXPECT_FALSE(diags.empty());
  config::Diagnostics fine;
  EXPECT_NE(registry.get("exporters.cutlist").create(YAML::Load("{ material: oak }"), "x.yaml", "p", fine), nullptr);
  EXPECT_TRUE(fine.empty()) << fine.format();
}

}  // namespace
}  // namespace rif
