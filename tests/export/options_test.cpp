// The new exporters' options: each schema rejects what is out of range or misspelt, and every
// exporter needs only the plan.

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "rif/config/diagnostics.hpp"
#include "rif/pipeline/stage.hpp"
#include "support/experiments.hpp"

namespace rif::export_test {
namespace {

struct Case {
  const char* plugin;
  const char* good;
  std::vector<const char*> bad;
};

TEST(ExporterOptions, SchemasRejectBadValues) {
  const std::vector<Case> cases = {
      {"exporters.gltf", "{ step_seconds: 2 }", {"{ step_seconds: 0 }", "{ step_second: 1 }", "{ step_seconds: x }"}},
      {"exporters.3mf", "{ bed_width: 200, bed_depth: 180, spacing: 3, scale: 0.1 }",
       {"{ bed_width: 0 }", "{ scale: -1 }", "{ spacing: -2 }", "{ bed: 200 }"}},
      {"exporters.pictures", "{ width: 640, height: 480, azimuth: 30, elevation: 10, exploded: false }",
       {"{ width: 2 }", "{ elevation: 95 }", "{ exploded: 3 }", "{ size: 1 }"}},
      {"exporters.viewer", "{ title: Chairs }", {"{ title: [a, b] }", "{ colour: red }"}},
  };
  for (const Case& c : cases) {
    const PluginInfo& info = test::shared_registry().get(c.plugin);
    EXPECT_EQ(info.kind, PluginKind::Exporter);
    for (const char* bad : c.bad) {
      config::Diagnostics diags;
      EXPECT_EQ(info.create(YAML::Load(bad), "x.yaml", "pipeline[5]", diags), nullptr) << c.plugin << " " << bad;
      EXPECT_FALSE(diags.empty()) << c.plugin << " " << bad;
    }
    config::Diagnostics diags;
    auto plugin = info.create(YAML::Load(c.good), "x.yaml", "p", diags);
    ASSERT_NE(plugin, nullptr) << c.plugin << ": " << diags.format();
    const auto* stage = dynamic_cast<const pipeline::Stage*>(plugin.get());
    ASSERT_NE(stage, nullptr);
    EXPECT_EQ(stage->needs(), (std::vector<std::string>{"plan"})) << c.plugin;
  }
}

}  // namespace
}  // namespace rif::export_test
