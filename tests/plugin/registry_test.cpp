// The plugin registry: registration, lookup, listing and the messages for unknown names.

#include "rif/plugin/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rif/config/schema.hpp"

namespace rif {
namespace {

class Grid : public Plugin {
 public:
  struct Options {
    double plane_tolerance = 0.5;  ///< > 0
    int runs = 4;                  ///< >= 1
    std::string mode = "grid";     ///< one of grid, planes
    std::string input;             ///< required
  };
  static const config::Schema<Options>& schema() {
    static const config::Schema<Options> s = [] {
      config::Schema<Options> s("cage_fitters.plane_grid options");
      s.field("plane_tolerance", &Options::plane_tolerance, "merge planes closer than this").gt(0);
      s.field("runs", &Options::runs, "how many runs").ge(1);
      s.field("mode", &Options::mode, "how planes are found").one_of({"grid", "planes"});
      s.field("input", &Options::input, "an input").required();
      return s;
    }();
    return s;
  }
  explicit Grid(Options o) : options(std::move(o)) {}
  Options options;
};

class Nothing : public Plugin {
 public:
  struct Options {};
  static const config::Schema<Options>& schema() {
    static const config::Schema<Options> s("nothing options");
    return s;
  }
  explicit Nothing(Options) {}
};

TEST(Kind, RoundTrips) {
  for (PluginKind k : kAllPluginKinds) EXPECT_EQ(parse_plugin_kind(to_string(k)), k);
  EXPECT_EQ(to_string(PluginKind::CageFitter), "cage_fitters");
  EXPECT_EQ(to_string(PluginKind::Decomposer), "decomposers");
  EXPECT_EQ(to_string(PluginKind::Joint), "joints");
  EXPECT_EQ(to_string(PluginKind::Interlocking), "interlocking");
  EXPECT_EQ(to_string(PluginKind::Connection), "connections");
  EXPECT_EQ(to_string(PluginKind::Exporter), "exporters");
  EXPECT_FALSE(parse_plugin_kind("cage_fitter").has_value());
}

TEST(Registry, DuplicateRegistrationThrows) {
  Registry r;
  r.add_plugin<Grid>(PluginKind::CageFitter, "plane_grid", "grid");
  try {
    r.add_plugin<Nothing>(PluginKind::CageFitter, "plane_grid", "again");
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), "duplicate plugin 'cage_fitters.plane_grid'");
  }
  // The same name under another kind is a different plugin.
  EXPECT_NO_THROW(r.add_plugin<Nothing>(PluginKind::Exporter, "plane_grid", "other kind"));
  EXPECT_EQ(r.size(), 2u);
}

TEST(Registry, RejectsMalformedNames) {
  Registry r;
  EXPECT_THROW(r.add_plugin<Nothing>(PluginKind::Joint, "", "x"), std::logic_error);
  EXPECT_THROW(r.add_plugin<Nothing>(PluginKind::Joint, "a.b", "x"), std::logic_error);
  PluginInfo no_create;
  no_create.name = "x";
  EXPECT_THROW(r.add(no_create), std::logic_error);
}

Registry sample() {
  Registry r;
  r.add_plugin<Nothing>(PluginKind::CageFitter, "yaml", "cages from YAML");
  r.add_plugin<Grid>(PluginKind::CageFitter, "plane_grid", "grid of planes");
  r.add_plugin<Nothing>(PluginKind::Exporter, "meshes", "part meshes");
  return r;
}

TEST(Registry, FindAndList) {
  const Registry r = sample();
  ASSERT_NE(r.find("cage_fitters.plane_grid"), nullptr);
  EXPECT_EQ(r.find("cage_fitters.plane_grid")->summary, "grid of planes");
  EXPECT_EQ(r.find("cage_fitters.plane_grid")->full_name(), "cage_fitters.plane_grid");
  EXPECT_EQ(r.find("cage_fitters.nope"), nullptr);
  EXPECT_EQ(r.find("plane_grid"), nullptr);
  const auto all = r.list();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0]->full_name(), "cage_fitters.plane_grid");  // sorted by full name
  EXPECT_EQ(all[1]->full_name(), "cage_fitters.yaml");
  EXPECT_EQ(all[2]->full_name(), "exporters.meshes");
  EXPECT_EQ(r.list(PluginKind::Exporter).size(), 1u);
  EXPECT_TRUE(r.list(PluginKind::Joint).empty());
}

TEST(Registry, UnknownNameListsTheKnownOnes) {
  const Registry r = sample();
  EXPECT_EQ(r.unknown_message("cage_fitters.foo"),
            "unknown plugin 'cage_fitters.foo'; known cage_fitters plugins: cage_fitters.plane_grid, cage_fitters.yaml");
  EXPECT_EQ(r.unknown_message("joints.foo"), "unknown plugin 'joints.foo'; known joints plugins: (none)");
  EXPECT_EQ(r.unknown_message("cagefitters.foo"),
            "unknown plugin 'cagefitters.foo'; known plugins: cage_fitters.plane_grid, cage_fitters.yaml, "
            "exporters.meshes");
  EXPECT_EQ(r.unknown_message("foo"),
            "unknown plugin 'foo'; known plugins: cage_fitters.plane_grid, cage_fitters.yaml, exporters.meshes");
  EXPECT_EQ(Registry().unknown_message("a.b"), "unknown plugin 'a.b'; known plugins: (none)");
  try {
    r.get("cage_fitters.foo");
    FAIL() << "expected UnknownPluginError";
  } catch (const UnknownPluginError& e) {
    EXPECT_EQ(e.name(), "cage_fitters.foo");
    EXPECT_EQ(std::string(e.what()), r.unknown_message("cage_fitters.foo"));
  }
  EXPECT_EQ(r.get("exporters.meshes").name, "meshes");
}

TEST(Registry, DescribeListsOptionsWithDefaults) {
  const Registry r = sample();
  const auto& options = r.get("cage_fitters.plane_grid").options;
  ASSERT_EQ(options.size(), 4u);
  EXPECT_EQ(options[0].name, "plane_tolerance");
  EXPECT_EQ(options[0].type, "double");
  EXPECT_EQ(options[0].default_value, "0.5");
  EXPECT_EQ(options[0].doc, "merge planes closer than this");
  EXPECT_EQ(options[0].constraints, "> 0");
  EXPECT_EQ(options[1].name, "runs");
  EXPECT_EQ(options[1].type, "int");
  EXPECT_EQ(options[1].default_value, "4");
  EXPECT_EQ(options[1].constraints, ">= 1");
  EXPECT_EQ(options[2].default_value, "\"grid\"");
  EXPECT_EQ(options[2].constraints, "one of: grid, planes");
  EXPECT_TRUE(options[3].required);
  EXPECT_EQ(options[3].default_value, "");
  EXPECT_TRUE(r.get("exporters.meshes").options.empty());
}

TEST(Registry, CreateParsesOptions) {
  const Registry r = sample();
  const PluginInfo& info = r.get("cage_fitters.plane_grid");
  config::Diagnostics diags;
  auto plugin = info.create(YAML::Load("{ runs: 9, input: a }"), "f.yaml", "p", diags);
  ASSERT_NE(plugin, nullptr);
  EXPECT_TRUE(diags.empty());
  const auto* grid = dynamic_cast<Grid*>(plugin.get());
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->options.runs, 9);
  EXPECT_EQ(grid->options.input, "a");
  EXPECT_DOUBLE_EQ(grid->options.plane_tolerance, 0.5);

  auto bad = info.create(YAML::Load("{ runs: 0 }"), "f.yaml", "pipeline[0] (cage_fitters.plane_grid)", diags);
  EXPECT_EQ(bad, nullptr);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags.all()[0].format(), "f.yaml:1:9: pipeline[0] (cage_fitters.plane_grid): options.runs = 0, must be >= 1");
  EXPECT_EQ(diags.all()[1].format(),
            "f.yaml:1:1: pipeline[0] (cage_fitters.plane_grid): options.input: missing required option");
}

}  // namespace
}  // namespace rif
