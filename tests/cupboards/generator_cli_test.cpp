// generators.cupboard from the command line: bad layouts refused with their place and exit 2
// before anything runs; the shipped cupboard configs plan, and `rif verify` passes on them.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

std::string config_with(const std::string& designs, const std::string& extra = "") {
  return "name: c\npipeline:\n  - id: cupboards\n    type: generators.cupboard\n    options:\n" + extra +
         "      designs:\n" + designs + "  - { id: plan, type: interlocking.tiled }\n";
}

TEST(CupboardCli, BadLayoutsAreRefusedWithTheirPlaceBeforeAnythingRuns) {
  const std::string dir = test::scratch_dir("cupboard-bad");
  const std::string path = test::write_file(dir, "bad.yaml",
                                            config_with("        - { name: holes, layout: [\"AA\", \"B.\"] }\n"
                                                        "        - { name: apart, layout: [\"A.B\"] }\n"
                                                        "        - { name: ell, layout: [\"AB\", \"AA\"] }\n"
                                                        "        - name: ragged\n"
                                                        "          layout: |\n"
                                                        "            AB\n"
                                                        "            C\n",
                                                        "      thickness: 2\n"));
  const test::CommandResult r = test::run_rif("validate '" + path + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:6:7: pipeline[0] (generators.cupboard): options: boards 2 mm thick"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("bad.yaml:8:34: "), std::string::npos) << r.err;  // the row over empty space
  EXPECT_NE(r.err.find("cell A stands over empty space"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:9:34: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cell B is not joined to cell A"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:10:33: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cell A is not a rectangle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:14: "), std::string::npos) << r.err;  // the short row's own line
  EXPECT_NE(r.err.find("this row has 1 units, the first has 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing was run"), std::string::npos);
  // And `rif run` refuses the same before running a stage.
  const test::CommandResult run = test::run_rif("run '" + path + "' -o '" + dir + "/out' --quiet");
  EXPECT_EQ(run.exit_code, 2);
}

TEST(CupboardCli, AnUnknownConnectionIsNamedWithTheKnownOnes) {
  const std::string dir = test::scratch_dir("cupboard-connection");
  const std::string path =
      test::write_file(dir, "c.yaml",
                       config_with("        - { name: a, layout: [\"AB\"] }\n",
                                   "      connections: [connections.side_by_side, connections.glued]\n"));
  const test::CommandResult r = test::run_rif("validate '" + path + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("c.yaml:6:47: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("connections.stacked"), std::string::npos) << r.err;  // listed among the known ones
}

TEST(CupboardCli, TheBasicBoxPlansWithOneKeyFromThreePartsAndVerifies) {
  const std::string dir = test::scratch_dir("cupboard-box");
  const test::CommandResult r =
      test::run_rif("run '" + test::source_path("configs/basic_box.yaml") + "' -o '" + dir + "/out' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json result = nlohmann::json::parse(test::read_text(dir + "/out/result.json"));
  EXPECT_EQ(result["parts"].size(), 3U);
  const nlohmann::json& box = result["designs"][0];
  EXPECT_EQ(box["name"], "box");
  EXPECT_EQ(box["placements"].size(), 5U);
  EXPECT_EQ(box["keys"].size(), 1U);
  EXPECT_TRUE(box["interlocking"].get<bool>());
  const test::CommandResult v = test::run_rif("verify '" + dir + "/out'");
  EXPECT_EQ(v.exit_code, 0) << v.out;
}

}  // namespace
}  // namespace rif
