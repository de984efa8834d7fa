// rif-bench: part solids (exporters.meshes) on the paper's experiments, from the cage files of
// tests/data/decomposition: co-decomposition with decomposers.bipartite's defaults (not timed),
// the half-joint model with the catalog mortise_tenon, halved, dovetail, bridle, and a plan made
// of each subgraph's first direction choice (any plan has the same joints to cut; interlocking
// does not matter for the geometry). Timed: building every part's solid and mesh and writing
// all files (parts/, designs/<name>/ STL and OBJ) into a temporary folder.
//   build/tools/rif-bench/rif-bench --benchmark_filter=Solids
// Target (issue #6): at most 2 s for the largest experiment, bookshelf_table_chairs.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "plugins/exporters/meshes/meshes.hpp"
#include "bench_support.hpp"
#include "plugins/joints/bridle/bridle.hpp"
#include "plugins/joints/dovetail/dovetail.hpp"
#include "plugins/joints/halved/halved.hpp"
#include "plugins/joints/mortise_tenon/mortise_tenon.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/plugin/builtin.hpp"

#ifndef RIF_SOURCE_DIR
#define RIF_SOURCE_DIR "."
#endif

namespace {

using Experiment = rif::bench::PaperExperiment;

const std::vector<Experiment>& experiments() { return rif::bench::paper_experiments(); }

struct Catalog {
  rif::plugins::joints::MortiseTenon mortise_tenon{rif::plugins::joints::MortiseTenon::Options{}};
  rif::plugins::joints::Halved halved{rif::plugins::joints::Halved::Options{}};
  rif::plugins::joints::Dovetail dovetail{rif::plugins::joints::Dovetail::Options{}};
  rif::plugins::joints::Bridle bridle{rif::plugins::joints::Bridle::Options{}};
  std::vector<rif::JointCatalogEntry> entries() const {
    return {{"joints.mortise_tenon", &mortise_tenon},
            {"joints.halved", &halved},
            {"joints.dovetail", &dovetail},
            {"joints.bridle", &bridle}};
  }
};

struct Fixture {
  rif::JointPlan plan;
  std::size_t subgraphs_without_choice = 0;
};

// The plan of one experiment, made once per process.
const Fixture& fixture(std::size_t i) {
  static std::map<std::size_t, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[i];
  if (slot) return *slot;
  const Experiment& e = experiments().at(i);
  rif::CageSet set;
  for (const char* name : e.designs) {
    rif::config::Diagnostics diags;
    set.designs.push_back(rif::plugins::cage_fitters::read_cage_file(
        std::string(RIF_SOURCE_DIR) + "/tests/data/decomposition/" + name + ".yaml", name, {}, diags));
    diags.throw_if_any();
  }
  rif::plugins::decomposers::BipartiteDecomposer::Options options;
  options.together = e.together;
  const rif::Decomposition d = rif::plugins::decomposers::decompose(set, options, 1, 0);
  static const Catalog catalog;
  rif::JointGraphModel model = rif::build_joint_graph(d, catalog.entries());
  slot = std::make_unique<Fixture>();
  std::vector<rif::DirectionCode> codes(model.half_joints.size(), -1);
  for (const rif::JointSubgraph& sub : model.subgraphs) {
    if (sub.solutions.empty()) {
      ++slot->subgraphs_without_choice;
      continue;
    }
    for (std::size_t t = 0; t < sub.half_joints.size(); ++t)
      codes[sub.half_joints[t].value] = static_cast<rif::DirectionCode>(rif::index(sub.solutions[0][t]));
  }
  if (slot->subgraphs_without_choice == 0) slot->plan = rif::make_joint_plan(d, std::move(model), codes, catalog.entries());
  return *slot;
}

void counters(benchmark::State& state, const rif::JointPlan& plan, const rif::PartSolids& s) {
  std::size_t triangles = 0, cutters = 0, rational = 0;
  for (const rif::PartSolid& p : s.parts) {
    triangles += p.mesh.triangles.size();
    cutters += p.cutters.size();
    for (const auto& v : p.mesh.vertices)
      rational += (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || v[2] != std::floor(v[2])) ? 1 : 0;
  }
  // Vertices where corefinement split a face diagonal (exact rationals, rounded to double).
  state.counters["rational_vertices"] = static_cast<double>(rational);
  state.counters["parts"] = static_cast<double>(plan.decomposition.parts.size());
  state.counters["half_joints"] = static_cast<double>(plan.half_joints.size());
  state.counters["cutters"] = static_cast<double>(cutters);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["swaps"] = static_cast<double>(s.swaps);
  state.counters["warnings"] = static_cast<double>(s.warnings.size());
  state.counters["collisions"] = static_cast<double>(s.undesirable.total_collisions());
  std::size_t nef = 0;
  for (const std::string& w : s.warnings) nef += w.find("Nef") != std::string::npos;
  state.counters["nef_fallbacks"] = static_cast<double>(nef);
  // RIF_BENCH_VERBOSE=1 lists the warnings (once per experiment).
  static std::set<const rif::JointPlan*> shown;
  if (std::getenv("RIF_BENCH_VERBOSE") != nullptr && shown.insert(&plan).second)
    for (const std::string& w : s.warnings) std::fprintf(stderr, "  %s\n", w.c_str());
}

// The whole stage: solids, meshes and every file, with `threads` workers.
void BM_SolidsExport(benchmark::State& state) {
  const std::size_t i = static_cast<std::size_t>(state.range(0));
  state.SetLabel(experiments().at(i).config);
  const Fixture& f = fixture(i);
  if (f.subgraphs_without_choice != 0) {
    state.SkipWithError("a subgraph has no direction the catalog allows");
    return;
  }
  const rif::Registry& registry = rif::bench::registry();
  const std::string out = (std::filesystem::temp_directory_path() / "rif-solids-bench").string();
  rif::config::ExperimentConfig config;
  config.name = experiments().at(i).config;
  rif::pipeline::RunOptions run;
  run.output_dir = out;
  run.registry = &registry;
  run.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    rif::pipeline::Context ctx(config, run);
    ctx.put_value(f.plan);
    rif::plugins::exporters::MeshesExporter({}).run(ctx);
    benchmark::DoNotOptimize(ctx.get<rif::PartSolids>().parts.size());
    state.PauseTiming();
    counters(state, f.plan, ctx.get<rif::PartSolids>());
    state.ResumeTiming();
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_SolidsExport)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 6, 1), {1, 2}})
    ->ArgNames({"experiment", "threads"})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The exact box solids and the checks only (what a planner scoring plans would pay).
void BM_SolidsBoxesOnly(benchmark::State& state) {
  const std::size_t i = static_cast<std::size_t>(state.range(0));
  state.SetLabel(experiments().at(i).config);
  const Fixture& f = fixture(i);
  if (f.subgraphs_without_choice != 0) {
    state.SkipWithError("a subgraph has no direction the catalog allows");
    return;
  }
  static const Catalog catalog;
  for (auto _ : state) benchmark::DoNotOptimize(rif::score_undesirable(f.plan, catalog.entries()).penalty());
}
BENCHMARK(BM_SolidsBoxesOnly)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

}  // namespace
