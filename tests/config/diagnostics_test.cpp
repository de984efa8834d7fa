// Diagnostic formatting, ConfigError and mark_of.

#include "rif/config/diagnostics.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace rif::config {
namespace {

Diagnostic make(std::string file, int line, int column, std::string path, std::string message) {
  Diagnostic d;
  d.mark.file = std::move(file);
  d.mark.line = line;
  d.mark.column = column;
  d.path = std::move(path);
  d.message = std::move(message);
  return d;
}

TEST(Diagnostic, FormatOmitsUnknownParts) {
  EXPECT_EQ(make("configs/chair.yaml", 14, 7, "pipeline[1] (cage_fitters.plane_grid)",
                 "options.min_thickness = -1, must be >= 0")
                .format(),
            "configs/chair.yaml:14:7: pipeline[1] (cage_fitters.plane_grid): options.min_thickness = -1, must be >= 0");
  EXPECT_EQ(make("a.yaml", 0, 0, "", "cannot open config file").format(), "a.yaml: cannot open config file");
  EXPECT_EQ(make("a.yaml", 3, 0, "p", "m").format(), "a.yaml:3: p: m");
  EXPECT_EQ(make("", 0, 0, "--set x=1", "m").format(), "--set x=1: m");
}

TEST(Diagnostics, CollectsAndThrowsAll) {
  Diagnostics diags;
  EXPECT_TRUE(diags.empty());
  EXPECT_NO_THROW(diags.throw_if_any());
  diags.error({"a.yaml", 1, 2}, "p", "first");
  diags.error({"a.yaml", 3, 4}, "", "second");
  EXPECT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags.format(), "a.yaml:1:2: p: first\na.yaml:3:4: second");
  try {
    diags.throw_if_any();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "a.yaml:1:2: p: first\na.yaml:3:4: second");
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_EQ(e.diagnostics()[1].message, "second");
  }
}

TEST(MarkOf, IsOneBasedAndUnknownForMissingNodes) {
  const YAML::Node doc = YAML::Load("a: 1\nb:\n  c: [x, y]\n");
  const SourceMark m = mark_of(doc["b"]["c"][1], "f.yaml");
  EXPECT_EQ(m.file, "f.yaml");
  EXPECT_EQ(m.line, 3);
  EXPECT_EQ(m.column, 10);
  const SourceMark missing = mark_of(doc["zz"], "f.yaml");
  EXPECT_EQ(missing.line, 0);
  EXPECT_EQ(missing.file, "f.yaml");
  EXPECT_EQ(mark_of(YAML::Node("built"), "f.yaml").line, 0);
}

}  // namespace
}  // namespace rif::config
