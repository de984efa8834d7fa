// rif-bench: co-decomposition (decomposers.bipartite) on every paper experiment of Table 1:
// - BM_DecompositionMeshExperiment: the shipped configs (configs/<experiment>.yaml: the design
//   meshes, plane_grid cages, the stage with the config's options), timing the decomposition
//   stage alone; these are the figures to hold against Table 1 (#C and T-co-D);
// - BM_Decomposition: hand-made cage files (tests/data/decomposition/*.yaml, older and coarser
//   than the meshes' cages) with the stage's default options (32 runs, keep 10, post-processing
//   included), a fixed input for comparing changes of the engine.
//   build/tools/rif-bench/rif-bench --benchmark_filter=Decomposition
// Counters: common_parts (#C of Table 1, to compare with `paper_parts`), the paper's T-co-D in
// seconds (`paper_seconds`), unmatched cages and the objective of Eq. 2. Threads: all cores
// (the result is the same for any thread count; the time is not).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_support.hpp"
#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"

#ifndef RIF_SOURCE_DIR
#define RIF_SOURCE_DIR "."
#endif

namespace {

using Experiment = rif::bench::PaperExperiment;

const std::vector<Experiment>& experiments() { return rif::bench::paper_experiments(); }

rif::CageSet load(const Experiment& e) {
  rif::CageSet set;
  for (const char* name : e.designs) {
    rif::config::Diagnostics diags;
    const std::string path = std::string(RIF_SOURCE_DIR) + "/tests/data/decomposition/" + name + ".yaml";
    set.designs.push_back(rif::plugins::cage_fitters::read_cage_file(path, name, {}, diags));
    diags.throw_if_any();
  }
  return set;
}

void BM_Decomposition(benchmark::State& state) {
  const Experiment& e = experiments().at(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(e.config);
  const rif::CageSet cages = load(e);
  rif::plugins::decomposers::BipartiteDecomposer::Options options;
  options.together = e.together;
  rif::Decomposition d;
  for (auto _ : state) {
    d = rif::plugins::decomposers::decompose(cages, options, 1, 0);
    // Not DoNotOptimize(d.stats.objective): its "+r" constraint on a double lvalue lets GCC
    // hand back garbage; an integer field is as good a sink.
    benchmark::DoNotOptimize(d.stats.common_parts);
  }
  state.counters["common_parts"] = static_cast<double>(d.stats.common_parts);
  state.counters["paper_parts"] = e.table1().common_parts;
  state.counters["paper_seconds"] = e.table1().decomposition_seconds;
  state.counters["unmatched"] = static_cast<double>(d.unmatched.size());
  state.counters["objective"] = d.stats.objective;
}
// CPU is the process's (all threads): on an idle machine the wall time is about CPU / cores.
BENCHMARK(BM_Decomposition)->DenseRange(0, 6)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

// One run of steps 1 to 4 on one thread, without post-processing: the unit the 32 runs share.
void BM_DecompositionSingleRun(benchmark::State& state) {
  const Experiment& e = experiments().at(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(e.config);
  const rif::CageSet cages = load(e);
  rif::plugins::decomposers::BipartiteDecomposer::Options options;
  options.together = e.together;
  options.runs = 1;
  options.keep = 1;
  options.merge_joints = false;
  options.extra_parts = false;
  std::uint64_t seed = 1;
  for (auto _ : state)
    benchmark::DoNotOptimize(rif::plugins::decomposers::decompose(cages, options, seed++, 1).stats.objective);
}
BENCHMARK(BM_DecompositionSingleRun)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

// The shipped config of each experiment, up to its decomposition stage ("decomp").
void BM_DecompositionMeshExperiment(benchmark::State& state) {
  const std::size_t i = static_cast<std::size_t>(state.range(0));
  const Experiment& e = experiments().at(i);
  state.SetLabel(std::string(e.config));
  const rif::Registry& registry = rif::bench::registry();
  const std::string config = std::string(RIF_SOURCE_DIR) + "/configs/" + std::string(e.config) + ".yaml";
  double seconds = 0, runs = 0, parts = 0, unmatched = 0;
  for (auto _ : state) {
    rif::pipeline::RunOptions options;
    options.output_dir = "/tmp/rif-bench-decomposition";
    const rif::pipeline::ExperimentRun run = rif::pipeline::run_experiment(config, {}, registry, options, "decomp");
    double stage = 0;
    for (const auto& t : run.timings)
      if (t.id == "decomp") stage = t.seconds;
    state.SetIterationTime(stage);
    seconds += stage;
    runs += 1;
    const rif::Decomposition& d = run.context->get<rif::Decomposition>();
    parts = static_cast<double>(d.stats.common_parts);
    unmatched = static_cast<double>(d.unmatched.size());
  }
  state.counters["common_parts"] = parts;
  state.counters["paper_parts"] = e.table1().common_parts;
  state.counters["paper_seconds"] = e.table1().decomposition_seconds;
  state.counters["percent_of_paper"] = runs > 0 ? 100.0 * (seconds / runs) / e.table1().decomposition_seconds : 0.0;
  state.counters["unmatched"] = unmatched;
}
BENCHMARK(BM_DecompositionMeshExperiment)->DenseRange(0, 6)->UseManualTime()->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace
