// decomposers.bipartite and exporters.decomposition in a pipeline: registration and options,
// the demo experiment end to end (files written, warnings given), the command line, and the
// configuration errors the stage reports.

#include "support/fixtures.hpp"
#include "rif/pipeline/pipeline.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "plugins/exporters/decomposition/decomposition.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/config/experiment.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using test::builtin_registry;

namespace fs = std::filesystem;

TEST(DecompositionPipeline, StagesAreRegisteredWithDocumentedOptions) {
  const Registry registry = builtin_registry();
  const PluginInfo* stage = registry.find("decomposers.bipartite");
  const PluginInfo* exporter = registry.find("exporters.decomposition");
  ASSERT_NE(stage, nullptr);
  ASSERT_NE(exporter, nullptr);
  EXPECT_EQ(stage->kind, PluginKind::Decomposer);
  EXPECT_EQ(exporter->kind, PluginKind::Exporter);
  for (const auto& o : stage->options) EXPECT_FALSE(o.doc.empty()) << o.name;
  const auto option = [&](const std::string& name) -> const config::OptionDoc* {
    for (const auto& o : stage->options) {
      if (o.name == name) return &o;
    }
    return nullptr;
  };
  ASSERT_NE(option("alpha"), nullptr);
  EXPECT_EQ(option("alpha")->default_value, "0.2");
  EXPECT_EQ(option("sigma")->default_value, "0.85");
  EXPECT_EQ(option("beta")->default_value, "0.5");
  EXPECT_EQ(option("gamma")->default_value, "5");
  EXPECT_EQ(option("weights")->default_value, "[1, 0.5, 0.3]");
  EXPECT_EQ(option("runs")->default_value, "32");
  EXPECT_EQ(option("keep")->default_value, "10");
  EXPECT_EQ(option("insert_extra_parts")->default_value, "false");
}

TEST(DecompositionPipeline, DemoExperimentRunsAndWritesTheReport) {
  const Registry registry = builtin_registry();
  pipeline::Prepared prepared =
      pipeline::prepare(test::source_path("configs/experiments/decomp_demo.yaml"), {}, registry);
  const std::string out = test::scratch_dir("decomp-demo");
  pipeline::RunOptions options;
  options.output_dir = out;
  options.registry = &registry;
  options.threads = 2;
  pipeline::Context ctx(prepared.config, options);
  prepared.pipeline.run(ctx);

  const Decomposition& d = ctx.get<Decomposition>();
  EXPECT_EQ(d.designs.size(), 2u);
  EXPECT_TRUE(check_decomposition(d, ctx.get<CageSet>(), 0.2).empty());
  // The demo's cages are not made to match: what stays unmatched is said, in warnings too.
  EXPECT_FALSE(d.unmatched.empty());
  std::size_t decomposer_warnings = 0;
  for (const std::string& w : ctx.warnings()) decomposer_warnings += w.rfind("decomposers.bipartite: ", 0) == 0;
  EXPECT_EQ(decomposer_warnings, d.unmatched.size());

  ASSERT_TRUE(fs::is_regular_file(out + "/decomposition.yaml"));
  ASSERT_TRUE(fs::is_regular_file(out + "/decomposition.md"));
  const YAML::Node y = YAML::LoadFile(out + "/decomposition.yaml");
  EXPECT_EQ(y["format"].as<std::string>(), "rif-decomposition/1");
  EXPECT_EQ(y["summary"]["common_parts"].as<std::size_t>(), d.stats.common_parts);
  EXPECT_EQ(y["summary"]["unmatched"].as<std::size_t>(), d.unmatched.size());
  EXPECT_EQ(y["summary"]["parts_used"]["chair"].as<std::size_t>(), d.designs[1].parts_used());
  EXPECT_EQ(y["parts"].size(), d.parts.size());
  ASSERT_EQ(y["designs"].size(), 2u);
  EXPECT_EQ(y["designs"][0]["name"].as<std::string>(), "step_ladder");
  EXPECT_EQ(y["designs"][0]["cages"].size(), d.designs[0].cages.size());
  EXPECT_EQ(y["designs"][0]["cages"][0]["origin"].as<std::string>(), "side_front_left");
  EXPECT_EQ(y["unmatched"].size(), d.unmatched.size());
  EXPECT_FALSE(y["unmatched"][0]["reason"].as<std::string>().empty());
  EXPECT_EQ(y["alternatives"].size(), d.alternatives.size());
  const std::string md = test::read_text(out + "/decomposition.md");
  EXPECT_NE(md.find("| common parts (#C) | " + std::to_string(d.stats.common_parts) + " |"), std::string::npos);
  EXPECT_NE(md.find("## chair"), std::string::npos);
  EXPECT_NE(md.find("## Unmatched cages"), std::string::npos);
}

TEST(DecompositionPipeline, CommandLineRunsTheDemo) {
  const std::string out = test::scratch_dir("decomp-cli") + "/out";
  const test::CommandResult r =
      test::run_rif("run " + test::source_path("configs/experiments/decomp_demo.yaml") + " -o " + out + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out + "/decomposition.yaml"));
  EXPECT_NE(r.err.find("warning: decomposers.bipartite:"), std::string::npos) << r.err;
}

TEST(DecompositionPipeline, ThreadCountDoesNotChangeTheWrittenResult) {
  std::string first;
  for (const char* threads : {"1", "2", "4"}) {
    const std::string out = test::scratch_dir(std::string("decomp-threads-") + threads) + "/out";
    const test::CommandResult r = test::run_rif("run " + test::source_path("configs/experiments/decomp_demo.yaml") +
                                                " -o " + out + " --quiet --threads " + threads);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string text = test::read_text(out + "/decomposition.yaml");
    // Everything but the wall-clock time.
    const auto at = text.find("  seconds: ");
    text.erase(at, text.find('\n', at) - at);
    if (first.empty()) first = text;
    EXPECT_EQ(text, first) << threads;
  }
}

TEST(DecompositionPipeline, BadOptionsAreReportedBeforeAnythingRuns) {
  const std::string dir = test::scratch_dir("decomp-bad");
  std::ofstream(dir + "/a.yaml") << "cages:\n  - { name: base, box: [[0, 0, 0], [400, 300, 20]] }\n";
  std::ofstream(dir + "/x.yaml")
      << "name: x\n"
         "designs: [{ name: a, cages: a.yaml }, { name: b, cages: a.yaml }]\n"
         "pipeline:\n"
         "  - { type: cage_fitters.yaml }\n"
         "  - { type: decomposers.bipartite, options: { weights: [1, 2], together: [\"a c\"] } }\n"
         "  - { type: exporters.decomposition }\n";
  const Registry registry = builtin_registry();
  config::Diagnostics diags;
  const config::ExperimentConfig cfg = config::load_experiment(dir + "/x.yaml", {}, diags);
  pipeline::Pipeline::build(cfg, registry, diags);
  const std::string text = diags.format();
  EXPECT_NE(text.find("options.weights has 2 entries, must have 3"), std::string::npos) << text;
  EXPECT_NE(text.find("options.together names 'c', which is not a design of the experiment"), std::string::npos)
      << text;

  config::Diagnostics range;
  const config::ExperimentConfig bad =
      config::load_experiment(dir + "/x.yaml", {"pipeline.1.options={alpha: 0, sigma: 1}"}, range);
  pipeline::Pipeline::build(bad, registry, range);
  EXPECT_NE(range.format().find("options.alpha = 0, must be > 0"), std::string::npos) << range.format();
  EXPECT_NE(range.format().find("options.sigma = 1, must be < 1"), std::string::npos) << range.format();
}

TEST(DecompositionPipeline, ExporterNeedsADecomposition) {
  const std::string dir = test::scratch_dir("decomp-needs");
  std::ofstream(dir + "/a.yaml") << "cages:\n  - { name: base, box: [[0, 0, 0], [400, 300, 20]] }\n";
  std::ofstream(dir + "/x.yaml") << "name: x\n"
                                    "designs: [{ name: a, cages: a.yaml }]\n"
                                    "pipeline:\n"
                                    "  - { type: cage_fitters.yaml }\n"
                                    "  - { type: exporters.decomposition }\n";
  const Registry registry = builtin_registry();
  config::Diagnostics diags;
  const config::ExperimentConfig cfg = config::load_experiment(dir + "/x.yaml", {}, diags);
  pipeline::Pipeline::build(cfg, registry, diags);
  EXPECT_NE(diags.format().find("needs 'decomposition', which no earlier stage provides"), std::string::npos)
      << diags.format();
}

}  // namespace
}  // namespace rif
