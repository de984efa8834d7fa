#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

TEST(Cli, AnalyzeAssemblyText) {
  const auto r = test::run_rif("analyze " + test::source_path("configs/assemblies/lig3.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("keys: K\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("interlocking: yes"), std::string::npos);
  EXPECT_NE(r.out.find("1. K +z out"), std::string::npos);
}

TEST(Cli, AnalyzeJsonFollowsTheContract) {
  const auto r = test::run_rif("analyze --json " + test::source_path("tests/data/puzzles/two_moves.puz"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parts"], 2);
  EXPECT_EQ(j["keys"], nlohmann::json({"1", "2"}));
  EXPECT_EQ(j["interlocking"], true);
  for (const char* d : {"+x", "-x", "+y", "-y", "+z", "-z"}) EXPECT_TRUE(j["movable"].contains(d)) << d;
  EXPECT_EQ(j["disassembly"]["status"], "disassembled");
  ASSERT_EQ(j["disassembly"]["moves"].size(), 2u);
  EXPECT_EQ(j["disassembly"]["moves"][0], nlohmann::json({{"parts", {"2"}}, {"direction", "+x"}, {"distance", 1}}));
  EXPECT_TRUE(j["disassembly"]["moves"][1]["distance"].is_null());
}

TEST(Cli, AnalyzeDeadlockedAndBounded) {
  const std::string rings = test::source_path("tests/data/puzzles/linked_rings.puz");
  auto j = nlohmann::json::parse(test::run_rif("analyze --json " + rings).out);
  EXPECT_EQ(j["disassembly"]["status"], "deadlocked");
  j = nlohmann::json::parse(test::run_rif("analyze --json --max-states 1 " + rings).out);
  EXPECT_EQ(j["disassembly"]["status"], "not_found");
  EXPECT_EQ(j["disassembly"]["states"], 1);
}

TEST(Cli, BadInputExitsTwoWithItsPlace) {
  const std::string dir = test::scratch_dir("cli-bad");
  const std::string puz = test::write_file(dir, "bad.puz", "2 1 1\n1 q\n");
  auto r = test::run_rif("analyze " + puz);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.puz:2:3: expected an integer, found 'q'"), std::string::npos) << r.err;
  r = test::run_rif("analyze " + dir + "/missing.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.yaml: cannot open file"), std::string::npos) << r.err;
  r = test::run_rif("analyze " + test::write_file(dir, "x.txt", "hello"));
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_rif("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Cli, AnalyzeResultJsonPrintsAList) {
  const std::string dir = test::scratch_dir("cli-result");
  const std::string path = test::write_file(dir, "result.json", R"({"format": "rif-result/1",
    "parts": [ { "id": "P1", "size": [10, 10, 10], "half_joints": [] } ],
    "designs": [ { "name": "one", "placements": [ { "part": "P1", "rotation": [[1,0,0],[0,1,0],[0,0,1]], "translation": [0,0,0] } ], "joints": [] },
                 { "name": "two", "placements": [ { "part": "P1", "rotation": [[1,0,0],[0,1,0],[0,0,1]], "translation": [5,0,0] } ], "joints": [] } ] })");
  const auto r = test::run_rif("analyze --json " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["name"], "two");
}

}  // namespace
}  // namespace rif
