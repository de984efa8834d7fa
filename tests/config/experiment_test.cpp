// The experiment loader on the fixtures in tests/data/configs/, together with Pipeline::build
// over test-local plugins (so that option errors are checked through a real schema without
// depending on any real plugin).

#include "rif/config/experiment.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/registry.hpp"
#include "support/paths.hpp"

namespace rif::config {
namespace {

// ---- test-local plugins --------------------------------------------------------------------

class PlaneGrid : public pipeline::Stage {
 public:
  struct Options {
    double plane_tolerance = 0.5;       ///< > 0
    int min_thickness = 10;             ///< >= 0
    std::string mode = "grid";          ///< grid | planes
    std::vector<Direction> directions;  ///< any
    bool merge = true;                  ///< any
  };
  static const Schema<Options>& schema() {
    static const Schema<Options> s = [] {
      Schema<Options> s("cage_fitters.plane_grid options");
      s.field("plane_tolerance", &Options::plane_tolerance, "merge planes closer than this").gt(0);
      s.field("min_thickness", &Options::min_thickness, "drop thinner cages").ge(0);
      s.field("mode", &Options::mode, "how planes are found").one_of({"grid", "planes"});
      s.field("directions", &Options::directions, "directions to scan");
      s.field("merge", &Options::merge, "merge touching cages");
      return s;
    }();
    return s;
  }
  explicit PlaneGrid(Options o) : options(std::move(o)) {}
  void run(pipeline::Context&) override {}
  std::vector<std::string> needs() const override { return {"designs"}; }
  std::vector<std::string> provides() const override { return {"cages"}; }
  Options options;
};

class YamlCages : public pipeline::Stage {
 public:
  struct Options {};
  static const Schema<Options>& schema() {
    static const Schema<Options> s("cage_fitters.yaml options");
    return s;
  }
  explicit YamlCages(Options) {}
  void run(pipeline::Context&) override {}
  std::vector<std::string> needs() const override { return {"designs"}; }
  std::vector<std::string> provides() const override { return {"cages"}; }
};

class Bipartite : public pipeline::Stage {
 public:
  struct Options {
    double alpha = 0.2;  ///< [0, 1]
    int runs = 32;       ///< >= 1
    int keep = 10;       ///< >= 1
  };
  static const Schema<Options>& schema() {
    static const Schema<Options> s = [] {
      Schema<Options> s("decomposers.bipartite options");
      s.field("alpha", &Options::alpha, "weight").ge(0).le(1);
      s.field("runs", &Options::runs, "restarts").ge(1);
      s.field("keep", &Options::keep, "results kept").ge(1);
      return s;
    }();
    return s;
  }
  explicit Bipartite(Options o) : options(o) {}
  void run(pipeline::Context&) override {}
  std::vector<std::string> needs() const override { return {"cages"}; }
  std::vector<std::string> provides() const override { return {"parts"}; }
  Options options;
};

class CageExporter : public pipeline::Stage {
 public:
  struct Options {
    std::string folder = "cages";
  };
  static const Schema<Options>& schema() {
    static const Schema<Options> s = [] {
      Schema<Options> s("exporters.cages options");
      s.field("folder", &Options::folder, "output folder");
      return s;
    }();
    return s;
  }
  explicit CageExporter(Options) {}
  void run(pipeline::Context&) override {}
  std::vector<std::string> needs() const override { return {"cages"}; }
};

class Halved : public Plugin {
 public:
  struct Options {};
  static const Schema<Options>& schema() {
    static const Schema<Options> s("joints.halved options");
    return s;
  }
  explicit Halved(Options) {}
};

Registry test_registry() {
  Registry r;
  r.add_plugin<PlaneGrid>(PluginKind::CageFitter, "plane_grid", "test plane grid");
  r.add_plugin<YamlCages>(PluginKind::CageFitter, "yaml", "test yaml cages");
  r.add_plugin<Bipartite>(PluginKind::Decomposer, "bipartite", "test decomposer");
  r.add_plugin<CageExporter>(PluginKind::Exporter, "cages", "test exporter");
  r.add_plugin<Halved>(PluginKind::Joint, "halved", "test joint");
  return r;
}

// ---- helpers -------------------------------------------------------------------------------

std::string fixture(const std::string& name) { return rif::test::source_path("tests/data/configs/" + name); }

// The formatted diagnostics of loading `name` (and building its pipeline), or {} when fine.
std::vector<std::string> problems(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const Registry registry = test_registry();
  try {
    pipeline::prepare(fixture(name), overrides, registry);
  } catch (const ConfigError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.format());
    return out;
  }
  return {};
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// ---- tests ---------------------------------------------------------------------------------

TEST(Experiment, GoodConfigLoads) {
  const std::string file = fixture("good.yaml");
  const ExperimentConfig cfg = load_experiment(file);
  EXPECT_EQ(cfg.file, file);
  EXPECT_EQ(cfg.name, "test_good");
  EXPECT_EQ(cfg.description, "every top-level key once");
  EXPECT_EQ(cfg.seed, 7u);
  EXPECT_EQ(cfg.units, "mm");
  ASSERT_EQ(cfg.designs.size(), 2u);
  EXPECT_EQ(cfg.designs[0].name, "chair");
  EXPECT_EQ(cfg.designs[0].source, fixture("designs/chair.obj"));
  EXPECT_EQ(cfg.designs[0].source_key, "mesh");
  EXPECT_EQ(cfg.designs[0].mark.line, 7);
  EXPECT_EQ(cfg.designs[0].mark.column, 5);
  EXPECT_EQ(cfg.designs[1].source, fixture("designs/shelf.yaml"));
  EXPECT_EQ(cfg.designs[1].source_key, "cages");
  ASSERT_EQ(cfg.pipeline.size(), 3u);
  EXPECT_EQ(cfg.pipeline[0].id, "cages");
  EXPECT_EQ(cfg.pipeline[0].type, "cage_fitters.plane_grid");
  EXPECT_EQ(cfg.pipeline[0].index, 0);
  EXPECT_EQ(cfg.pipeline[0].type_mark.line, 10);
  EXPECT_EQ(cfg.pipeline[0].type_mark.column, 24);
  EXPECT_EQ(cfg.pipeline[1].id, "decomp");
  EXPECT_EQ(cfg.pipeline[1].mark.line, 11);
  EXPECT_EQ(cfg.pipeline[1].options["runs"].as<int>(), 32);
  EXPECT_EQ(cfg.pipeline[2].id, "exporters.cages");  // default id = type
  EXPECT_EQ(cfg.pipeline[2].path(), "pipeline[2] (exporters.cages)");
  ASSERT_TRUE(cfg.constraints.IsMap());
  EXPECT_TRUE(cfg.constraints["functional_stability"].IsSequence());
  EXPECT_NE(cfg.find_stage("decomp"), nullptr);
  EXPECT_NE(cfg.find_design("shelf"), nullptr);

  const Registry registry = test_registry();
  pipeline::Pipeline p = pipeline::Pipeline::build(cfg, registry);
  ASSERT_EQ(p.size(), 3u);
  const auto& grid = dynamic_cast<const PlaneGrid&>(p.stage(0));
  EXPECT_DOUBLE_EQ(grid.options.plane_tolerance, 0.25);
  EXPECT_EQ(grid.options.min_thickness, 10);
  const auto& decomp = dynamic_cast<const Bipartite&>(p.stage(1));
  EXPECT_DOUBLE_EQ(decomp.options.alpha, 0.2);
  EXPECT_EQ(decomp.options.runs, 32);
}

TEST(Experiment, MissingConfigFile) {
  try {
    load_experiment("no/such/config.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/config.yaml: cannot open config file");
  }
}

TEST(Experiment, UnknownKeys) {
  const std::string f = fixture("bad_unknown_key.yaml");
  EXPECT_EQ(problems("bad_unknown_key.yaml"),
            (std::vector<std::string>{
                f + ":2:1: sed: unknown key (did you mean 'seed'?); known keys: name, description, seed, units, "
                    "designs, pipeline, constraints",
                f + ":4:45: designs[0] (chair): scale: unknown key; known keys: name, mesh, cages",
                f + ":9:7: pipeline[0] (cage_fitters.plane_grid): options.plane_tolerence: unknown option (did you "
                    "mean 'plane_tolerance'?); known options: plane_tolerance, min_thickness, mode, directions, merge",
                f + ":10:7: pipeline[0] (cage_fitters.plane_grid): options.colour: unknown option; known options: "
                    "plane_tolerance, min_thickness, mode, directions, merge",
            }));
}

TEST(Experiment, WrongTypes) {
  const std::string f = fixture("bad_wrong_type.yaml");
  EXPECT_EQ(problems("bad_wrong_type.yaml"),
            (std::vector<std::string>{
                f + ":2:7: seed = -3, expected a non-negative integer",
                f + ":3:8: units = \"km\", must be one of: mm, cm, m, in",
                f + ":7:67: pipeline[0] (cage_fitters.plane_grid): options.merge = \"yes\", expected true or false",
                f + ":11:14: pipeline[1] (decomposers.bipartite): options.alpha = \"abc\", expected a number",
                f + ":12:13: pipeline[1] (decomposers.bipartite): options.runs = 1.5, expected an integer",
                f + ":13:13: pipeline[1] (decomposers.bipartite): options.keep = \"10\", expected an integer",
            }));
}

TEST(Experiment, OutOfRange) {
  const std::string f = fixture("bad_out_of_range.yaml");
  EXPECT_EQ(problems("bad_out_of_range.yaml"),
            (std::vector<std::string>{
                f + ":11:28: pipeline[1] (cage_fitters.plane_grid): options.directions[2] = \"up\", expected a "
                    "direction (+x, -x, +y, -y, +z, -z)",
                f + ":12:13: pipeline[1] (cage_fitters.plane_grid): options.mode = \"mesh\", must be one of: grid, planes",
                f + ":13:22: pipeline[1] (cage_fitters.plane_grid): options.min_thickness = -1, must be >= 0",
                f + ":16:23: pipeline[2] (decomposers.bipartite): options.alpha = 1.5, must be <= 1",
                f + ":16:34: pipeline[2] (decomposers.bipartite): options.runs = 0, must be >= 1",
            }));
}

TEST(Experiment, MissingDesignFile) {
  const std::string f = fixture("bad_missing_design.yaml");
  EXPECT_EQ(problems("bad_missing_design.yaml"),
            (std::vector<std::string>{
                f + ":5:11: designs[1] (table): mesh = \"designs/missing_table.obj\", file not found: " +
                    fixture("designs/missing_table.obj"),
                f + ":6:27: designs[2] (shelf): cages = \"designs/nowhere.yaml\", file not found: " +
                    fixture("designs/nowhere.yaml"),
            }));
}

TEST(Experiment, UnknownPlugin) {
  const std::string f = fixture("bad_unknown_plugin.yaml");
  EXPECT_EQ(problems("bad_unknown_plugin.yaml"),
            (std::vector<std::string>{
                f + ":5:24: pipeline[0] (cage_fitters.foo): unknown plugin 'cage_fitters.foo'; known cage_fitters "
                    "plugins: cage_fitters.plane_grid, cage_fitters.yaml",
                f + ":6:22: pipeline[1] (decomposer.bipartite): unknown plugin 'decomposer.bipartite'; known plugins: "
                    "cage_fitters.plane_grid, cage_fitters.yaml, decomposers.bipartite, exporters.cages, joints.halved",
                f + ":7:24: pipeline[2] (joints.halved): joints.halved is a joint type, not a pipeline stage; list it "
                    "in an interlocking stage's options",
            }));
}

TEST(Experiment, YamlSyntaxError) {
  const std::string f = fixture("bad_syntax.yaml");
  const auto lines = problems("bad_syntax.yaml");
  ASSERT_EQ(lines.size(), 1u) << joined(lines);
  EXPECT_EQ(lines[0], f + ":5:3: YAML syntax error: illegal block entry");
}

TEST(Experiment, DuplicateNamesAndIds) {
  const std::string f = fixture("bad_duplicate_id.yaml");
  EXPECT_EQ(problems("bad_duplicate_id.yaml"),
            (std::vector<std::string>{
                f + ":4:13: designs[1] (chair): name = \"chair\", already used by designs[0]",
                f + ":7:11: pipeline[1] (cage_fitters.yaml): id = \"cages\", already used by pipeline[0]",
                f + ":9:13: pipeline[3] (exporters.cages): id \"exporters.cages\" (the default: the stage's type) is "
                    "already used by pipeline[2]; give the stages their own ids",
            }));
}

TEST(Experiment, StructuralErrors) {
  const std::string dir = rif::test::scratch_dir("experiment-structure");
  const std::string f = dir + "/structure.yaml";
  {
    std::ofstream out(f);
    out << "name: structure\n"
           "units: [mm]\n"
           "designs:\n"
           "  - chair\n"
           "  - { name: a/b, mesh: x.obj, cages: y.yaml }\n"
           "  - { name: c }\n"
           "pipeline:\n"
           "  - { id: a.b, type: cage_fitters.plane_grid }\n"
           "  - { id: p, type: plane_grid }\n"
           "  - { id: q }\n"
           "  - { id: r, type: exporters.cages, options: 3 }\n"
           "constraints: [1]\n";
  }
  const Registry registry = test_registry();
  try {
    pipeline::prepare(f, {}, registry);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    std::vector<std::string> lines;
    for (const auto& d : e.diagnostics()) lines.push_back(d.format());
    EXPECT_EQ(lines, (std::vector<std::string>{
                         f + ":2:8: units = [mm], expected a string",
                         f + ":4:5: designs[0]: expected a map of design settings (name, mesh or cages), got \"chair\"",
                         f + ":5:13: designs[1] (a/b): name = \"a/b\", must contain only letters, digits, '_', '-' and "
                             "'.' and not start with '.'",
                         f + ":5:5: designs[1] (a/b): give exactly one of mesh: and cages:, not both",
                         f + ":6:5: designs[2] (c): missing mesh: or cages: (the design's file)",
                         f + ":8:11: pipeline[0] (cage_fitters.plane_grid): id = \"a.b\", must contain only letters, "
                             "digits, '_' and '-'",
                         f + ":9:20: pipeline[1] (plane_grid): type = \"plane_grid\", expected kind.name (e.g. "
                             "cage_fitters.plane_grid)",
                         f + ":10:5: pipeline[2]: type: missing required key",
                         f + ":12:14: constraints = [1], expected a map",
                         f + ":11:46: pipeline[3] (exporters.cages): options = 3, expected a map of exporters.cages "
                             "options",
                     }))
        << joined(lines);
  }
}

TEST(Experiment, EmptyFileAndMissingPipeline) {
  const std::string dir = rif::test::scratch_dir("experiment-empty");
  {
    std::ofstream(dir + "/empty.yaml") << "# nothing\n";
    std::ofstream(dir + "/nopipe.yaml") << "name: x\npipeline: []\n";
    std::ofstream(dir + "/noname.yaml") << "seed: 2\n";
  }
  const auto what = [](const std::string& file) {
    try {
      load_experiment(file);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(what(dir + "/empty.yaml"),
            dir + "/empty.yaml: config file is empty; expected a map with name, designs and pipeline");
  EXPECT_EQ(what(dir + "/nopipe.yaml"), dir + "/nopipe.yaml:2:11: pipeline = [], must list at least one stage");
  EXPECT_EQ(what(dir + "/noname.yaml"),
            dir + "/noname.yaml:1:1: name: missing required key\n" + dir + "/noname.yaml:1:1: pipeline: missing required key");
}

TEST(Experiment, NeedsDesignsWhenNoneListed) {
  const std::string dir = rif::test::scratch_dir("experiment-nodesigns");
  const std::string f = dir + "/x.yaml";
  std::ofstream(f) << "name: x\npipeline:\n  - { type: cage_fitters.plane_grid }\n";
  const Registry registry = test_registry();
  try {
    pipeline::prepare(f, {}, registry);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), f + ":3:5: pipeline[0] (cage_fitters.plane_grid): needs 'designs', but the config lists no designs");
  }
}

TEST(Experiment, OverrideGood) {
  const std::string file = fixture("good.yaml");
  const ExperimentConfig cfg = load_experiment(file, {"pipeline.decomp.options.runs=64", "seed=11",
                                                      "pipeline.cages.options.min_thickness=3",
                                                      "pipeline.exporters.cages.options.folder=out_cages",
                                                      "pipeline.1.options.alpha=0.75", "units=cm",
                                                      "designs.chair.mesh=designs/chair.obj"});
  EXPECT_EQ(cfg.seed, 11u);
  EXPECT_EQ(cfg.units, "cm");
  const Registry registry = test_registry();
  pipeline::Pipeline p = pipeline::Pipeline::build(cfg, registry);
  const auto& grid = dynamic_cast<const PlaneGrid&>(p.stage(0));
  EXPECT_EQ(grid.options.min_thickness, 3);
  EXPECT_DOUBLE_EQ(grid.options.plane_tolerance, 0.25);  // untouched
  const auto& decomp = dynamic_cast<const Bipartite&>(p.stage(1));
  EXPECT_EQ(decomp.options.runs, 64);
  EXPECT_DOUBLE_EQ(decomp.options.alpha, 0.75);
  EXPECT_EQ(cfg.pipeline[2].options["folder"].as<std::string>(), "out_cages");  // options map created
}

TEST(Experiment, OverrideBad) {
  const std::string file = fixture("good.yaml");
  const Registry registry = test_registry();
  try {
    pipeline::prepare(file,
                      {"seed", "=3", "pipeline.decompx.options.runs=64", "pipeline.decomp.optionz.runs=1",
                       "pipeline.7.options.runs=1", "seed.x=1", "a..b=1", "name=[unclosed",
                       "pipeline.decomp.options.runs=many", "pipeline.cages.options.min_thickness=-2"},
                      registry);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    std::vector<std::string> lines;
    for (const auto& d : e.diagnostics()) lines.push_back(d.format());
    EXPECT_EQ(lines,
              (std::vector<std::string>{
                  "--set seed: expected KEY=VALUE",
                  "--set =3: expected KEY=VALUE, the key is empty",
                  "--set pipeline.decompx.options.runs=64: no stage 'decompx' in 'pipeline' (cages, decomp, "
                  "exporters.cages, or an index 0..2)",
                  "--set pipeline.decomp.optionz.runs=1: 'pipeline.decomp' has no key 'optionz'",
                  "--set pipeline.7.options.runs=1: no stage '7' in 'pipeline' (cages, decomp, exporters.cages, or "
                  "an index 0..2)",
                  "--set seed.x=1: 'seed' is a single value, not a map or list; cannot set 'seed.x'",
                  "--set a..b=1: empty segment in key 'a..b'",
                  "--set name=[unclosed: value is not valid YAML: end of sequence flow not found",
                  // Values set on the command line have no place in the file: they are pointed at
                  // the stage's options map.
                  file + ":10:58: pipeline[0] (cage_fitters.plane_grid): options.min_thickness = -2, must be >= 0",
                  file + ":14:7: pipeline[1] (decomposers.bipartite): options.runs = \"many\", expected an integer",
              }))
        << joined(lines);
  }
}

TEST(Experiment, NonThrowingLoaderCollects) {
  Diagnostics diags;
  const ExperimentConfig cfg = load_experiment(fixture("bad_duplicate_id.yaml"), {}, diags);
  EXPECT_EQ(diags.size(), 3u);
  EXPECT_EQ(cfg.pipeline.size(), 4u);
}

}  // namespace
}  // namespace rif::config
