// Functional-stability constraints: the fixtures in tests/data/configs/constraints/ (values and
// line:col checked by hand against the files) and forbidden_directions on hand-made boxes.

#include "rif/config/constraints.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/paths.hpp"

namespace rif::config {
namespace {

ExperimentConfig load_fixture(const std::string& name) {
  Diagnostics diags;
  ExperimentConfig cfg =
      load_experiment(test::source_path("tests/data/configs/constraints/" + name), {}, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  return cfg;
}

Box box(Length x0, Length y0, Length z0, Length x1, Length y1, Length z1) {
  return Box{Vec3i{x0, y0, z0}, Vec3i{x1, y1, z1}};
}

TEST(FunctionalStability, GoodFixtureInCentimetres) {
  const ExperimentConfig cfg = load_fixture("good.yaml");
  ASSERT_EQ(cfg.units, "cm");
  Diagnostics diags;
  const FunctionalStability fs = load_functional_stability(cfg, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  EXPECT_FALSE(fs.keys_stay_put);
  ASSERT_EQ(fs.rules.size(), 2u);

  // 1 cm = 10 000 um.
  EXPECT_EQ(fs.rules[0].design, "step_ladder");
  EXPECT_EQ(fs.rules[0].region, box(0, 0, 300'000, 600'000, 500'000, 320'000));
  EXPECT_EQ(fs.rules[0].forbid, (std::vector<Direction>{Direction::NegZ, Direction::PosY}));
  EXPECT_EQ(fs.rules[0].mark.line, 11);
  EXPECT_EQ(fs.rules[0].mark.column, 7);
  EXPECT_EQ(fs.rules[0].mark.file, cfg.file);

  // -1.5 cm, 0.0001 cm = 1 um, 2.25 cm, 4e1 cm; "x" is +x.
  EXPECT_EQ(fs.rules[1].design, "chair");
  EXPECT_EQ(fs.rules[1].region, box(-15'000, 1, 0, 22'500, 100'000, 400'000));
  EXPECT_EQ(fs.rules[1].forbid, (std::vector<Direction>{Direction::PosX}));
  EXPECT_EQ(fs.rules[1].mark.line, 12);
  EXPECT_EQ(fs.rules[1].mark.column, 7);
}

TEST(FunctionalStability, AbsentConstraintsGiveDefaults) {
  const ExperimentConfig cfg = load_fixture("absent.yaml");
  Diagnostics diags;
  const FunctionalStability fs = load_functional_stability(cfg, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  EXPECT_TRUE(fs.rules.empty());
  EXPECT_TRUE(fs.keys_stay_put);
}

TEST(FunctionalStability, BadFixtureReportsEveryProblem) {
  const ExperimentConfig cfg = load_fixture("bad.yaml");
  Diagnostics diags;
  const FunctionalStability fs = load_functional_stability(cfg, diags);
  const std::string r = "constraints.functional_stability[";
  const std::vector<std::string> expected = {
      "10:3: constraints: keys_stay_puts: unknown key (did you mean 'keys_stay_put'?); known keys: "
      "functional_stability, keys_stay_put",
      "11:18: constraints: keys_stay_put = \"yes\", expected true or false",
      "13:17: " + r + "0]: design = \"step_lader\", unknown design (did you mean 'step_ladder'?); known "
      "designs: step_ladder, chair",
      "14:32: " + r + "1]: region = [[0, 0, 30], [60, 50]], expected [[x0, y0, z0], [x1, y1, z1]]",
      "15:32: " + r + "2]: region = [[0, 0, 32], [60, 50, 30]], empty or inverted: z0 = 32 is not less "
      "than z1 = 30",
      "16:37: " + r + "3]: region[0][1] = 0.00001, not a whole number of micrometres (units: cm)",
      "16:56: " + r + "3]: region[1][1] = \"abc\", expected a length (a number, in cm)",
      "17:73: " + r + "4]: forbid[1] = \"up\", expected a direction (+x, -x, +y, -y, +z, -z)",
      "17:77: " + r + "4]: forbid[2] = \"-z\", already given as forbid[0]",
      "18:68: " + r + "5]: forbid = \"-z\", expected a non-empty list of directions (+x, -x, +y, -y, +z, -z)",
      "19:74: " + r + "6]: color: unknown key; known keys: design, region, forbid",
      "20:7: " + r + "7]: region: missing required key",
      "21:7: " + r + "8]: same design and region as functional_stability[6]; merge their forbid lists",
      "22:7: " + r + "9]: same design and region as functional_stability[6]; merge their forbid lists",
      "23:7: " + r + "10]: entry = 42, expected a map {design, region, forbid}",
  };
  std::vector<std::string> got;
  for (const Diagnostic& d : diags.all()) {
    EXPECT_EQ(d.mark.file, cfg.file);
    const std::string text = d.format();
    const std::string prefix = cfg.file + ":";
    ASSERT_EQ(text.rfind(prefix, 0), 0u) << text;
    got.push_back(text.substr(prefix.size()));
  }
  EXPECT_EQ(got, expected);
  // Only the rule with an unknown key but otherwise valid contents is kept.
  ASSERT_EQ(fs.rules.size(), 1u);
  EXPECT_EQ(fs.rules[0].design, "chair");
  EXPECT_EQ(fs.rules[0].forbid, (std::vector<Direction>{Direction::PosX}));
  EXPECT_TRUE(fs.keys_stay_put);  // the bad value leaves the default
}

TEST(FunctionalStability, ConstraintsNotAListOfRules) {
  ExperimentConfig cfg = load_fixture("absent.yaml");
  cfg.constraints = YAML::Load("{ functional_stability: { design: chair } }");
  Diagnostics diags;
  const FunctionalStability fs = load_functional_stability(cfg, diags);
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags.all()[0].path, "constraints");
  EXPECT_EQ(diags.all()[0].message,
            "functional_stability = {design: chair}, expected a list of {design, region, forbid}");
  EXPECT_TRUE(fs.rules.empty());
}

FunctionalStability ladder_rules() {
  FunctionalStability fs;
  fs.rules.push_back({"step_ladder", box(0, 0, 300, 600, 500, 320), {Direction::NegZ, Direction::PosY}, {}});
  fs.rules.push_back({"step_ladder", box(0, 400, 0, 600, 500, 1000), {Direction::PosX}, {}});
  fs.rules.push_back({"chair", box(0, 0, 0, 1000, 1000, 1000), {Direction::NegX}, {}});
  return fs;
}

TEST(FunctionalStability, PartInsideARegion) {
  const FunctionalStability fs = ladder_rules();
  EXPECT_EQ(forbidden_directions(fs, "step_ladder", box(10, 10, 305, 100, 100, 315), false),
            (std::vector<Direction>{Direction::PosY, Direction::NegZ}));
}

TEST(FunctionalStability, TouchingOnlyDoesNotCount) {
  const FunctionalStability fs = ladder_rules();
  // On top of the first region (face z = 320), beside it (face x = 600), sharing only an edge.
  EXPECT_TRUE(forbidden_directions(fs, "step_ladder", box(0, 0, 320, 100, 100, 400), false).empty());
  EXPECT_TRUE(forbidden_directions(fs, "step_ladder", box(600, 0, 300, 700, 100, 320), false).empty());
  EXPECT_TRUE(forbidden_directions(fs, "step_ladder", box(600, 0, 320, 700, 100, 400), false).empty());
}

TEST(FunctionalStability, OverlappingTwoRegionsGivesTheUnion) {
  const FunctionalStability fs = ladder_rules();
  // Crosses both step_ladder regions (by 1 um into the first), and the chair rule is ignored.
  EXPECT_EQ(forbidden_directions(fs, "step_ladder", box(-50, 450, 319, 50, 550, 900), false),
            (std::vector<Direction>{Direction::PosX, Direction::PosY, Direction::NegZ}));
  EXPECT_EQ(forbidden_directions(fs, "chair", box(-50, 450, 319, 50, 550, 900), false),
            (std::vector<Direction>{Direction::NegX}));
  EXPECT_TRUE(forbidden_directions(fs, "stool", box(-50, 450, 319, 50, 550, 900), false).empty());
}

TEST(FunctionalStability, KeysStayPut) {
  FunctionalStability fs = ladder_rules();
  const Box away = box(5000, 5000, 5000, 5100, 5100, 5100);
  EXPECT_EQ(forbidden_directions(fs, "step_ladder", away, true), (std::vector<Direction>{Direction::NegZ}));
  EXPECT_TRUE(forbidden_directions(fs, "step_ladder", away, false).empty());
  // Already forbidden by a rule: still once.
  EXPECT_EQ(forbidden_directions(fs, "step_ladder", box(10, 10, 305, 100, 100, 315), true),
            (std::vector<Direction>{Direction::PosY, Direction::NegZ}));
  fs.keys_stay_put = false;
  EXPECT_TRUE(forbidden_directions(fs, "step_ladder", away, true).empty());
}

}  // namespace
}  // namespace rif::config
