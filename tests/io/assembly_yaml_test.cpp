#include <gtest/gtest.h>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/io/assembly_yaml.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

std::vector<std::string> errors_of(const std::string& yaml) {
  const std::string dir = test::scratch_dir("asm");
  const std::string path = test::write_file(dir, "a.yaml", yaml);
  std::vector<std::string> out;
  try {
    io::read_assembly_yaml(path);
  } catch (const config::ConfigError& e) {
    for (const auto& d : e.diagnostics()) {
      std::string s = d.format();
      out.push_back(s.substr(s.find("a.yaml")));
    }
  }
  return out;
}

TEST(AssemblyYaml, ReadsTheShippedLig) {
  const Assembly a = io::read_assembly_yaml(test::source_path("configs/assemblies/lig3.yaml"));
  ASSERT_EQ(a.parts.size(), 3u);
  EXPECT_EQ(a.name, "lig3");
  EXPECT_EQ(a.parts[2].box, (Box{{10000, 0, 0}, {20000, 10000, 10000}}));  // min + size, in um
  ASSERT_EQ(a.joints.size(), 3u);
  EXPECT_EQ(a.joints[2].free_direction_of_a, Direction::NegY);
  EXPECT_EQ(a.declared_keys, std::vector<std::size_t>{0});
  const BlockingGraphs g = blocking_graphs(a);
  EXPECT_EQ(find_keys(g), PartSet(3, {0}));
}

TEST(AssemblyYaml, UnitsAreExactMicrometres) {
  EXPECT_EQ(io::to_micrometres(12.5, "mm"), 12500);
  EXPECT_EQ(io::to_micrometres(1, "in"), 25400);
  EXPECT_EQ(io::to_micrometres(0.1, "cm"), 1000);
  EXPECT_FALSE(io::to_micrometres(1, "um"));
  EXPECT_FALSE(io::to_micrometres(0.0001, "mm"));  // a tenth of a micrometre
  EXPECT_FALSE(io::to_micrometres(1, "furlong"));
}

TEST(AssemblyYaml, EveryProblemWithItsPlace) {
  const auto errors = errors_of(
      "name: bad\n"
      "colour: red\n"
      "parts:\n"
      "  - { name: A, box: [[0, 0, 0], [10, 10, 10]] }\n"
      "  - { name: B, box: [[10, 0, 0], [20, 10, ten]] }\n"
      "  - { name: A, box: [[0, 20, 0], [10, 30, 10]] }\n"
      "joints:\n"
      "  - { a: A, b: C, free: +z }\n"
      "  - { a: A, b: A, free: up }\n");
  const std::vector<std::string> expected = {
      "a.yaml:2:1: unknown key 'colour' (known: format, joints, keys, name, parts, units)",
      "a.yaml:5:43: parts[1].box[1][2]: expected a number",
      "a.yaml:6:13: parts[2].name: part name 'A' is used twice",
      "a.yaml:8:16: joints[0].b: unknown part 'C'",
      "a.yaml:9:25: joints[1].free: expected one of +x -x +y -y +z -z",
  };
  EXPECT_EQ(errors, expected);
}

TEST(AssemblyYaml, GeometryProblems) {
  EXPECT_EQ(errors_of("parts:\n  - { name: A, box: [[0, 0, 0], [10, 10, 10]] }\n  - { name: B, box: [[30, 0, 0], [40, 10, 10]] }\n"
                      "joints:\n  - { a: A, b: B, free: +z }\n"),
            std::vector<std::string>{"a.yaml:5:5: joints[0]: parts 'A' and 'B' do not touch on a face"});
  EXPECT_EQ(errors_of("parts:\n  - { name: A, box: [[0, 0, 0], [10, 10, 10]] }\n  - { name: B, box: [[10, 0, 0], [20, 10, 10]] }\n"
                      "joints:\n  - { a: A, b: B, free: +x }\n"),
            std::vector<std::string>{"a.yaml:5:25: joints[0].free: free direction +x of 'A' points into 'B'"});
  EXPECT_EQ(errors_of("parts:\n  - { name: A, box: [[0, 0, 0], [10, 10, 10]] }\n  - { name: B, box: [[5, 0, 0], [20, 10, 10]] }\n"),
            std::vector<std::string>{"a.yaml: parts 'A' and 'B' overlap"});
  EXPECT_EQ(errors_of("parts:\n  - { name: A, box: [[0, 0, 0], [0, 10, 10]] }\n"),
            std::vector<std::string>{"a.yaml:2:21: parts[0]: box of part 'A' is empty or inverted"});
  EXPECT_EQ(errors_of("parts: [\n"), std::vector<std::string>{"a.yaml:2:1: YAML syntax error: end of sequence flow not found"});
  EXPECT_EQ(errors_of("name: x\n"), std::vector<std::string>{"a.yaml:1:1: parts: missing required key 'parts'"});
}

}  // namespace
}  // namespace rif
