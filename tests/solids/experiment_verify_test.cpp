// A shipped experiment run for real (the `rif` CLI, with an exporters.meshes stage after the
// plan) must give part solids that pass the independent geometric verification: no mated parts
// overlap, the keys and the interlocking are as result.json claims, and every disassembly step
// is free of the joint geometry (regression for tenons standing out of a partner into a third
// part's way, and for pockets that did not receive a tenon of another design).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rif/analysis/geometric_check.hpp"
#include "support/paths.hpp"

namespace rif::solids_test {
namespace {

namespace fs = std::filesystem;

// configs/<name>.yaml with absolute design paths and, unless it has one, a meshes stage after the plan.
std::string config_with_meshes(const std::string& name) {
  std::ifstream in(test::source_path("configs/" + name + ".yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string out, line;
  const bool has_meshes = text.str().find("type: exporters.meshes") != std::string::npos;
  const std::string designs = test::source_path("configs/designs/");
  while (std::getline(text, line)) {
    for (std::size_t at = line.find("mesh: designs/"); at != std::string::npos; at = line.find("mesh: designs/"))
      line.replace(at, std::string("mesh: designs/").size(), "mesh: " + designs);
    out += line + "\n";
    if (!has_meshes && line.find("id: plan,") != std::string::npos)
      out += "  - { id: meshes, type: exporters.meshes }\n";
  }
  return out;
}

TEST(ExperimentVerify, BedCotDeskPartSolidsPassTheGeometricCheck) {
  const char* cli = std::getenv("RIF_CLI");
  if (cli == nullptr) GTEST_SKIP() << "RIF_CLI is not set";
  const fs::path dir = test::scratch_dir("solids-experiment-verify");
  const fs::path config = dir / "bed_cot_desk.yaml";
  std::ofstream(config) << config_with_meshes("bed_cot_desk");
  const fs::path out = dir / "out";
  fs::remove_all(out);
  fs::remove_all(dir / "out.failed");
  const std::string cmd = std::string(cli) + " run " + config.string() + " -o " + out.string() +
                          " --set pipeline.plan.options.key_search_nodes=50000 --quiet > " + (dir / "log.txt").string() +
                          " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream log(dir / "log.txt");
  std::stringstream log_text;
  log_text << log.rdbuf();
  ASSERT_EQ(rc, 0) << log_text.str();
  ASSERT_TRUE(fs::exists(out / "parts" / "P1.stl"));
  const GeometricReport report = check_output_dir(out.string());
  EXPECT_TRUE(report.ok) << to_text(report);
  EXPECT_EQ(report.designs.size(), 3u);
}

}  // namespace
}  // namespace rif::solids_test
