// The first real pipeline, end to end: the built-in registry, Pipeline::build / run on the demo
// experiment, the validation errors of cage_fitters.yaml, and the `rif` command line itself.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/fixtures.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/config/experiment.hpp"
#include "rif/model/cages.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using test::builtin_registry;

namespace fs = std::filesystem;

const std::string kMeshMessage =
    "design 'lamp' is given as a mesh; cage_fitters.yaml reads only designs given as cages: (boxes in YAML), and "
    "a mesh needs a mesh cage fitter (cage_fitters.plane_grid or cage_fitters.voxel)";
const std::string kOverlapMessage =
    ":4:5: cages[2] (c): overlaps cages[1] (b) in [[15, 5, 5], [20, 10, 10]] mm; cages may touch but not overlap";

TEST(CagesPipeline, BothPluginsAreRegisteredWithOptions) {
  const Registry registry = builtin_registry();
  const PluginInfo* fitter = registry.find("cage_fitters.yaml");
  const PluginInfo* exporter = registry.find("exporters.cages");
  ASSERT_NE(fitter, nullptr);
  ASSERT_NE(exporter, nullptr);
  EXPECT_EQ(fitter->kind, PluginKind::CageFitter);
  EXPECT_EQ(exporter->kind, PluginKind::Exporter);
  ASSERT_EQ(fitter->options.size(), 1u);
  EXPECT_EQ(fitter->options[0].name, "require_connected");
  EXPECT_EQ(fitter->options[0].type, "bool");
  EXPECT_EQ(fitter->options[0].default_value, "true");
  EXPECT_FALSE(fitter->options[0].doc.empty());
  ASSERT_EQ(exporter->options.size(), 5u);
  EXPECT_EQ(exporter->options[1].name, "obj_faces");
  EXPECT_EQ(exporter->options[1].constraints, "one of: quads, triangles");
}

TEST(CagesPipeline, DemoExperimentRunsThroughThePipeline) {
  const Registry registry = builtin_registry();
  pipeline::Prepared prepared =
      pipeline::prepare(test::source_path("configs/experiments/cages_demo.yaml"), {}, registry);
  ASSERT_EQ(prepared.pipeline.size(), 2u);
  EXPECT_EQ(prepared.pipeline.info(0).full_name(), "cage_fitters.yaml");
  EXPECT_EQ(prepared.pipeline.info(1).full_name(), "exporters.cages");

  const std::string out = test::scratch_dir("pipeline-demo");
  pipeline::RunOptions options;
  options.output_dir = out;
  options.registry = &registry;
  pipeline::Context ctx(prepared.config, options);
  const auto timings = prepared.pipeline.run(ctx);
  ASSERT_EQ(timings.size(), 2u);
  EXPECT_EQ(timings[0].id, "cages");

  const CageSet& set = ctx.get<CageSet>();
  ASSERT_EQ(set.designs.size(), 2u);
  EXPECT_EQ(set.designs[0].design, "step_ladder");
  EXPECT_EQ(set.designs[1].design, "chair");
  EXPECT_EQ(set.designs[0].cages.size(), 9u);
  EXPECT_EQ(set.designs[1].cages.size(), 8u);
  ASSERT_NE(set.find("chair"), nullptr);
  EXPECT_EQ(set.find("chair")->contacts.size(), 12u);
  for (const char* design : {"step_ladder", "chair"}) {
    EXPECT_TRUE(fs::is_regular_file(out + "/designs/" + design + "/cages.yaml")) << design;
    EXPECT_TRUE(fs::is_regular_file(out + "/designs/" + design + "/cages.obj")) << design;
  }
  EXPECT_TRUE(ctx.warnings().empty());
}

TEST(CagesPipeline, OverriddenExporterOptionsApply) {
  const Registry registry = builtin_registry();
  pipeline::Prepared prepared = pipeline::prepare(test::source_path("tests/data/cages/good_config.yaml"),
                                                  {"pipeline.out.options.obj=false"}, registry);
  const std::string out = test::scratch_dir("pipeline-override");
  pipeline::RunOptions options;
  options.output_dir = out;
  pipeline::Context ctx(prepared.config, options);
  prepared.pipeline.run(ctx);
  EXPECT_TRUE(fs::exists(out + "/designs/tiny/cages.yaml"));
  EXPECT_FALSE(fs::exists(out + "/designs/tiny/cages.obj"));
}

TEST(CagesPipeline, ValidationReportsMeshDesignsAndBadCageFilesTogether) {
  const Registry registry = builtin_registry();
  const std::string config = test::source_path("tests/data/cages/bad_config.yaml");
  try {
    pipeline::prepare(config, {}, registry);
    FAIL() << "bad_config.yaml was accepted";
  } catch (const config::ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].format(), config + ":6:28: pipeline[0] (cage_fitters.yaml): " + kMeshMessage);
    EXPECT_EQ(e.diagnostics()[1].format(), test::source_path("tests/data/cages/bad_overlap.yaml") + kOverlapMessage);
  }
}

TEST(CagesPipeline, ExporterNeedsCages) {
  const std::string dir = test::scratch_dir("pipeline-needs");
  std::ofstream(dir + "/tiny.yaml") << test::read_text(test::source_path("tests/data/cages/tiny.yaml"));
  std::ofstream(dir + "/x.yaml") << "name: x\n"
                                    "designs: [{ name: tiny, cages: tiny.yaml }]\n"
                                    "pipeline:\n"
                                    "  - { type: exporters.cages, options: { obj_faces: hexagons } }\n"
                                    "  - { type: exporters.cages, id: again }\n";
  const Registry registry = builtin_registry();
  config::Diagnostics diags;
  const config::ExperimentConfig cfg = config::load_experiment(dir + "/x.yaml", {}, diags);
  pipeline::Pipeline::build(cfg, registry, diags);
  EXPECT_EQ(diags.format(),
            dir + "/x.yaml:4:52: pipeline[0] (exporters.cages): options.obj_faces = \"hexagons\", must be one of: quads, "
                  "triangles\n" +
                dir + "/x.yaml:4:5: pipeline[0] (exporters.cages): needs 'cages', which no earlier stage provides\n" +
                dir + "/x.yaml:5:5: pipeline[1] (exporters.cages): needs 'cages', which no earlier stage provides");
}

TEST(CagesPipeline, RunRereadsAndRejectsChangedFiles) {
  // The stage checks again when it runs: a file broken after validation is still caught.
  const std::string dir = test::scratch_dir("pipeline-reread");
  const std::string cages = dir + "/tiny.yaml";
  std::ofstream(cages) << test::read_text(test::source_path("tests/data/cages/tiny.yaml"));
  std::ofstream(dir + "/x.yaml") << "name: x\ndesigns: [{ name: tiny, cages: tiny.yaml }]\n"
                                    "pipeline: [{ type: cage_fitters.yaml }]\n";
  const Registry registry = builtin_registry();
  pipeline::Prepared prepared = pipeline::prepare(dir + "/x.yaml", {}, registry);
  std::ofstream(cages) << test::read_text(test::source_path("tests/data/cages/bad_duplicate.yaml"));
  pipeline::RunOptions options;
  options.output_dir = dir + "/out";
  pipeline::Context ctx(prepared.config, options);
  try {
    prepared.pipeline.run(ctx);
    FAIL() << "the broken file was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), cages + ":3:13: cages[1] (a): name = \"a\", already used by cages[0]");
  }
  EXPECT_FALSE(ctx.has<CageSet>());
}

// ---------------------------------------------------------------------------------------------
// The command line (RIF_CLI is set by ctest to the built binary).

struct CliResult {
  int exit_code = -1;
  std::string err;
};

CliResult run_cli(const std::string& args, const std::string& scratch) {
  const char* cli = std::getenv("RIF_CLI");
  CliResult r;
  if (!cli) return r;
  const std::string err_file = scratch + "/stderr.txt";
  // Relative paths as a user would type them, from the repository root.
  const std::string command = "cd '" + test::source_dir() + "' && '" + cli + "' " + args + " > '" + scratch +
                              "/stdout.txt' 2> '" + err_file + "'";
  const int status = std::system(command.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = test::read_text(err_file);
  return r;
}

TEST(CagesCli, RunWritesTheDemoFiles) {
  if (!std::getenv("RIF_CLI")) GTEST_SKIP() << "RIF_CLI is not set (run through ctest)";
  const std::string scratch = test::scratch_dir("cli-run");
  const std::string out = scratch + "/out";
  const CliResult r = run_cli("run configs/experiments/cages_demo.yaml -o '" + out + "'", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* design : {"step_ladder", "chair"}) {
    EXPECT_TRUE(fs::is_regular_file(out + "/designs/" + design + "/cages.yaml")) << design;
    EXPECT_TRUE(fs::is_regular_file(out + "/designs/" + design + "/cages.obj")) << design;
  }
  EXPECT_NE(test::read_text(out + "/designs/chair/cages.obj").find("o seat\n"), std::string::npos);
}

TEST(CagesCli, ValidateRejectsABadConfigWithLocatedMessages) {
  if (!std::getenv("RIF_CLI")) GTEST_SKIP() << "RIF_CLI is not set (run through ctest)";
  const std::string scratch = test::scratch_dir("cli-validate");
  const CliResult r = run_cli("validate tests/data/cages/bad_config.yaml", scratch);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("tests/data/cages/bad_config.yaml:6:28: pipeline[0] (cage_fitters.yaml): " + kMeshMessage + "\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("tests/data/cages/bad_overlap.yaml" + kOverlapMessage + "\n"), std::string::npos) << r.err;

  const CliResult ok = run_cli("validate configs/experiments/cages_demo.yaml", scratch);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

}  // namespace
}  // namespace rif
