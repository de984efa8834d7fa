#include <gtest/gtest.h>

#include <filesystem>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;

// Every shipped experiment must load and build (plugins, options, files) without a diagnostic:
// a config in the repo that `rif validate` refuses is a bug.
TEST(Configs, EveryShippedExperimentValidates) {
  std::vector<fs::path> configs;
  for (const char* dir : {"configs", "configs/experiments"}) {
    for (const auto& entry : fs::directory_iterator(test::source_path(dir))) {
      if (entry.path().extension() == ".yaml") configs.push_back(entry.path());
    }
  }
  std::sort(configs.begin(), configs.end());
  ASSERT_GE(configs.size(), 8u);
  for (const fs::path& config : configs) {
    const auto r = test::run_rif("validate '" + config.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << config << "\n" << r.err;
  }
}

}  // namespace
}  // namespace rif
