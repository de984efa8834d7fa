#include <gtest/gtest.h>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/io/analysis_report.hpp"
#include "rif/io/result_json.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

// The 3-part LIG as a plan over two common parts: P1 (10 x 20 x 10 mm, placed turned a quarter
// about z as the key K) and P2 (a 10 mm cube, placed twice as A and B, using different half
// joints on each instance). Same world geometry and joints as synthetic::lig3().
const char* kLigResult = R"({
  "format": "rif-result/1", "units": "mm",
  "parts": [
    { "id": "P1", "size": [10, 20, 10], "half_joints": [
        { "id": "J1.1", "type": "halved", "role": "lap", "free_direction": "+z" },
        { "id": "J1.2", "type": "halved", "role": "lap", "free_direction": "+z" } ] },
    { "id": "P2", "size": [10, 10, 10], "half_joints": [
        { "id": "J2.1", "type": "halved", "role": "lap", "free_direction": "-z" },
        { "id": "J2.2", "type": "dovetail", "role": "tail", "free_direction": "-y" },
        { "id": "J2.3", "type": "dovetail", "role": "socket", "free_direction": "+y" } ] } ],
  "designs": [ { "name": "lig",
    "placements": [
      { "part": "P1", "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "translation": [20, 0, 10] },
      { "part": "P2", "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [0, 0, 0] },
      { "part": "P2", "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [10, 0, 0] } ],
    "joints": [
      { "a": "J1.1", "b": "J2.1", "b_placement": 1 },
      { "a": "J1.2", "b": "J2.1", "b_placement": 2 },
      { "a": "J2.2", "a_placement": 1, "b": "J2.3", "b_placement": 2 } ],
    "keys": ["P1"] } ] })";

TEST(ResultJson, DesignsBecomeAssemblies) {
  const std::string path = test::write_file(test::scratch_dir("result"), "result.json", kLigResult);
  const auto designs = io::read_result_designs(path);
  ASSERT_EQ(designs.size(), 1u);
  const Assembly& a = designs[0];
  ASSERT_EQ(a.parts.size(), 3u);
  EXPECT_EQ(a.parts[0].box, (Box{{0, 0, 10000}, {20000, 10000, 20000}}));
  EXPECT_EQ(a.parts[1].name, "P2");
  EXPECT_EQ(a.parts[2].name, "P2#2");
  ASSERT_EQ(a.joints.size(), 3u);
  EXPECT_EQ(a.joints[2].free_direction_of_a, Direction::NegY);
  const io::AnalysisReport r = io::analyze(a);
  EXPECT_EQ(r.interlocking.keys, PartSet(3, {0}));
  EXPECT_TRUE(r.interlocking.interlocking);
  EXPECT_TRUE(r.interlocking_with_declared_keys);
  EXPECT_EQ(r.disassembly.status, DisassemblyStatus::Disassembled);
}

std::string first_error(const std::string& json) {
  const std::string path = test::write_file(test::scratch_dir("result"), "result.json", json);
  try {
    io::read_result_designs(path);
  } catch (const config::ConfigError& e) {
    const std::string s = e.diagnostics().at(0).format();
    return s.substr(s.find("result.json"));
  }
  return "";
}

TEST(ResultJson, ProblemsNameTheirJsonPath) {
  std::string ambiguous = kLigResult;
  ambiguous.replace(ambiguous.find(", \"b_placement\": 1"), std::string(", \"b_placement\": 1").size(), "");
  EXPECT_EQ(first_error(ambiguous),
            "result.json: designs[0].joints[0]: part 'P2' is placed 2 times: say which with 'b_placement'");
  std::string unknown = kLigResult;
  unknown.replace(unknown.find("\"a\": \"J1.1\""), 11, "\"a\": \"J9.9\"");
  EXPECT_EQ(first_error(unknown), "result.json: designs[0].joints[0].a: unknown half joint 'J9.9'");
  std::string reflected = kLigResult;
  reflected.replace(reflected.find("[[0, -1, 0]"), 11, "[[0, 1, 0]");
  EXPECT_EQ(first_error(reflected),
            "result.json: designs[0].placements[0].rotation: rotation must be a signed permutation matrix with determinant +1");
  EXPECT_EQ(first_error("{\"format\": \"other\"}"), "result.json: format: not a rif result (expected \"format\": \"rif-result/1\")");
  EXPECT_NE(first_error("{ not json"), "");
}

}  // namespace
}  // namespace rif
