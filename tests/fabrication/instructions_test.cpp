// exporters.instructions: the assembly order is the disassembly reversed, with every part in
// exactly one step, group moves expanded into sub-assemblies, insertion directions opposite to
// removal, keys marked; the files name every part once; the exploded view is well-formed SVG
// in mm with each part moved along its removal direction by its step.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "fabrication/fabrication_support.hpp"
#include "plugins/exporters/instructions/instructions.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;
using namespace plugins::exporters;
using fab_test::box;

// Four parts (mm): A the base [0,0,0]-[30,10,10]; B [10,0,10]-[20,10,20] and C [20,0,10]-[30,10,20]
// side by side on it, joined so that B leaves C only upwards; D the key [0,0,10]-[10,10,20].
// Disassembly as a planner could give it: D up, then {B, C} together along +x.
DesignPlan hand_design() {
  DesignPlan d;
  d.design = "hand";
  d.assembly.name = "hand";
  d.assembly.parts = {{"P1", box(0, 0, 0, 30, 10, 10)},
                      {"P2", box(10, 0, 10, 20, 10, 20)},
                      {"P2#2", box(20, 0, 10, 30, 10, 20)},
                      {"P3", box(0, 0, 10, 10, 10, 20)}};
  d.assembly.joints = {{1, 2, Direction::PosZ}};
  d.keys = {CageId(3)};
  d.disassembly.status = DisassemblyStatus::Disassembled;
  d.disassembly.moves = {{{3}, Direction::PosZ, std::nullopt}, {{1, 2}, Direction::PosX, std::nullopt}};
  return d;
}

// Every part index in the steps (recursively counting only where a part is put in: top-level
// steps without substeps and the leaves of sub-assemblies).
void leaves(const std::vector<AssemblyStep>& steps, std::vector<std::size_t>& out) {
  for (const AssemblyStep& s : steps) {
    if (s.substeps.empty()) {
      out.insert(out.end(), s.parts.begin(), s.parts.end());
    } else {
      leaves(s.substeps, out);
    }
  }
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST(Instructions, StepsReverseTheDisassembly) {
  const DesignPlan d = hand_design();
  const std::vector<AssemblyStep> steps = assembly_steps(d);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].parts, (std::vector<std::size_t>{0}));
  EXPECT_FALSE(steps[0].direction.has_value());
  EXPECT_FALSE(steps[0].stuck);
  // The group {B, C} left along +x: it goes in along -x, built first (C, then B down onto it:
  // B leaves C only upwards).
  EXPECT_EQ(steps[1].parts, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(steps[1].direction, Direction::NegX);
  ASSERT_EQ(steps[1].substeps.size(), 2u);
  EXPECT_EQ(steps[1].substeps[0].parts, (std::vector<std::size_t>{2}));
  EXPECT_FALSE(steps[1].substeps[0].direction.has_value());
  EXPECT_EQ(steps[1].substeps[1].parts, (std::vector<std::size_t>{1}));
  EXPECT_EQ(steps[1].substeps[1].direction, Direction::NegZ);
  // The key came out first, so it goes in last, downwards.
  EXPECT_EQ(steps[2].parts, (std::vector<std::size_t>{3}));
  EXPECT_EQ(steps[2].direction, Direction::NegZ);
  EXPECT_TRUE(steps[2].key);
  EXPECT_FALSE(steps[1].key);

  std::vector<std::size_t> all;
  leaves(steps, all);
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(Instructions, TextNamesEveryPartOnceInOrder) {
  const DesignPlan d = hand_design();
  const std::string md = instructions_text(d, {"base", "left", "right", "lid"}, true);
  for (const std::string name : {"P1", "P2", "P2#2", "P3"}) EXPECT_EQ(count(md, "**" + name + "**"), 1u) << name << "\n" << md;
  // Order: base, then the sub-assembly (P2#2 then P2), then the key.
  const std::size_t a = md.find("**P1**"), c = md.find("**P2#2**"), b = md.find("**P2**"), k = md.find("**P3**");
  EXPECT_LT(a, c);
  EXPECT_LT(c, b);
  EXPECT_LT(b, k);
  EXPECT_NE(md.find("Insert key **P3** (`lid`): move it along **-z (down)**"), std::string::npos) << md;
  EXPECT_NE(md.find("Then insert the sub-assembly (step 2): move it along **-x**"), std::string::npos) << md;
  EXPECT_NE(md.find("Keys: P3 (step 3). Keys go in last; the last one, P3, locks the design."), std::string::npos) << md;
  EXPECT_NE(md.find("first P3 along +z"), std::string::npos) << md;

  const std::string txt = instructions_text(d, {}, false);
  EXPECT_EQ(txt.find("**"), std::string::npos);
  EXPECT_NE(txt.find("2.1. Place P2#2 first."), std::string::npos) << txt;
  EXPECT_NE(txt.find("2.2. Insert P2: move it along -z (down)."), std::string::npos) << txt;
}

TEST(Instructions, StuckPartsStartTheAssembly) {
  DesignPlan d = hand_design();
  d.disassembly.status = DisassemblyStatus::Deadlocked;
  d.disassembly.moves = {{{3}, Direction::PosZ, std::nullopt}};
  d.disassembly.stuck_parts = {0, 1, 2};
  const auto steps = assembly_steps(d);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_TRUE(steps[0].stuck);
  EXPECT_EQ(steps[0].parts, (std::vector<std::size_t>{0, 1, 2}));
  const std::string md = instructions_text(d, {}, true);
  EXPECT_NE(md.find("**Warning:**"), std::string::npos);
  for (const std::string name : {"P1", "P2", "P2#2", "P3"}) EXPECT_EQ(count(md, "**" + name + "**"), 1u) << name;
}

TEST(Instructions, ExplodedViewMovesPartsAlongTheirRemoval) {
  const DesignPlan d = hand_design();
  const std::string svg = exploded_svg(d, test::mm(10));
  const fab_test::XmlDoc doc = fab_test::parse_xml(svg);
  ASSERT_TRUE(doc.ok) << doc.error;
  const auto& root = doc.elements.front();
  ASSERT_EQ(root.name, "svg");
  EXPECT_GT(fab_test::mm_value(root.attrs.at("width")), 0);
  EXPECT_GT(fab_test::mm_value(root.attrs.at("height")), 0);
  EXPECT_EQ(fab_test::numbers_in(root.attrs.at("viewBox"))[2], fab_test::mm_value(root.attrs.at("width")));
  std::set<std::string> groups;
  for (const auto* g : doc.named("g")) groups.insert(g->attrs.at("id"));
  EXPECT_EQ(groups, (std::set<std::string>{"part-P1", "part-P2", "part-P2-2", "part-P3"}));
  EXPECT_EQ(doc.named("polygon").size(), 12u);  // three visible faces per part

  // Labels sit at the projected centres of the moved boxes: x' = (x - y) cos 30,
  // y' = -(z - (x + y) / 2). P3 (step 3, index 2) moves 2 x 10 mm up: centre (5, 5, 35).
  // P2 (group at index 1 along +x, then index 1 inside it upwards): (15 + 10, 5, 15 + 10).
  // P2#2 (group only): (25 + 10, 5, 15). P1 stays: (15, 5, 5).
  std::map<std::string, std::pair<double, double>> at;
  for (const auto* t : doc.named("text")) {
    if (!t->attrs.count("text-anchor")) continue;
    at[t->text] = {std::stod(t->attrs.at("x")), std::stod(t->attrs.at("y"))};
  }
  const double c = std::sqrt(3.0) / 2;
  const auto expect_at = [&](const std::string& name, double x, double y, double z) {
    ASSERT_TRUE(at.count(name)) << name;
    EXPECT_NEAR(at[name].first, (x - y) * c, 2e-3) << name;
    EXPECT_NEAR(at[name].second, -(z - (x + y) / 2), 2e-3) << name;
  };
  expect_at("P3", 5, 5, 35);
  expect_at("P2", 25, 5, 25);
  expect_at("P2#2", 35, 5, 15);
  expect_at("P1", 15, 5, 5);
  EXPECT_EQ(doc.named("line").size(), 3u) << "an explosion line per moved part";
}

TEST(Instructions, StageWritesEveryDesignOfARealPlan) {
  const JointPlan plan = fab_test::plan_for(fab_test::leg_board_feet());
  const std::string out = test::scratch_dir("fabrication_instructions");
  auto ctx = fab_test::context_in(out, "instructions");
  ctx->put_value(plan);
  InstructionsExporter stage{InstructionsExporter::Options{}};
  EXPECT_EQ(stage.needs(), (std::vector<std::string>{"plan"}));
  stage.run(*ctx);
  for (const DesignPlan& d : plan.designs) {
    const std::string md = test::read_text(out + "/instructions/" + d.design + ".md");
    ASSERT_FALSE(md.empty()) << d.design;
    for (const AssemblyPart& p : d.assembly.parts) EXPECT_EQ(count(md, "**" + p.name + "**"), 1u) << d.design << " " << p.name;
    // Top-level steps are the planned moves backwards, each going in against its removal.
    const auto steps = assembly_steps(d);
    if (d.disassembly.status == DisassemblyStatus::Disassembled) {
      ASSERT_EQ(steps.size(), d.disassembly.moves.size() + 1) << d.design;
      for (std::size_t i = 0; i < d.disassembly.moves.size(); ++i) {
        const DisassemblyMove& m = d.disassembly.moves[d.disassembly.moves.size() - 1 - i];
        std::vector<std::size_t> parts = m.parts;
        std::sort(parts.begin(), parts.end());
        EXPECT_EQ(steps[i + 1].parts, parts) << d.design;
        EXPECT_EQ(steps[i + 1].direction, opposite(m.direction)) << d.design;
      }
    }
    std::vector<std::size_t> all;
    leaves(steps, all);
    std::sort(all.begin(), all.end());
    std::vector<std::size_t> expected(d.assembly.parts.size());
    for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = i;
    EXPECT_EQ(all, expected) << d.design;
    const fab_test::XmlDoc doc = fab_test::parse_xml(test::read_text(out + "/instructions/" + d.design + ".svg"));
    EXPECT_TRUE(doc.ok) << d.design << ": " << doc.error;
  }
  // Plain text, no SVG.
  const std::string out2 = test::scratch_dir("fabrication_instructions_txt");
  auto ctx2 = fab_test::context_in(out2, "instructions");
  ctx2->put_value(plan);
  InstructionsExporter::Options options;
  options.format = "txt";
  options.svg = false;
  InstructionsExporter(options).run(*ctx2);
  EXPECT_TRUE(fs::exists(out2 + "/instructions/tee.txt"));
  EXPECT_FALSE(fs::exists(out2 + "/instructions/tee.svg"));
  EXPECT_FALSE(fs::exists(out2 + "/instructions/tee.md"));
}

}  // namespace
}  // namespace rif
