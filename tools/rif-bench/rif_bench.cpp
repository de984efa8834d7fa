// rif-bench: Google Benchmark figures for the analyzer.
//   build/tools/rif-bench/rif-bench                      all benchmarks
//   build/tools/rif-bench/rif-bench --benchmark_filter=Interlocking
// Assemblies come from rif/analysis/synthetic.hpp, so every figure is reproducible.

#include <benchmark/benchmark.h>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/analysis/synthetic.hpp"

namespace {

// Grids of unit boxes with rows * cols = n, the closest to square.
rif::Assembly locked_grid_of(int n) {
  int rows = 2;
  for (int r = 2; r * r <= n; ++r) {
    if (n % r == 0 && (r * (n / r)) % 2 == 0) rows = r;
  }
  return rif::synthetic::locked_grid(rows, n / rows);
}

// Keys plus the multi-key interlocking verdict on prebuilt blocking graphs, on the worst case
// (every G(d) strongly connected, so all six searches visit every part).
void BM_InterlockingTest(benchmark::State& state) {
  const rif::BlockingGraphs g = rif::blocking_graphs(locked_grid_of(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    const rif::PartSet keys = rif::find_keys(g);
    benchmark::DoNotOptimize(rif::is_interlocking(g, keys));
  }
  state.counters["parts"] = static_cast<double>(g.part_count());
}
BENCHMARK(BM_InterlockingTest)->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Arg(1000);

// The same on random joint grids (what a planner sees mid-search; most are rejected early).
void BM_InterlockingTestRandomJoints(benchmark::State& state) {
  const rif::BlockingGraphs g =
      rif::blocking_graphs(rif::synthetic::random_joint_grid(static_cast<std::size_t>(state.range(0)), 7));
  for (auto _ : state) {
    const rif::PartSet keys = rif::find_keys(g);
    benchmark::DoNotOptimize(rif::is_interlocking(g, keys));
  }
}
BENCHMARK(BM_InterlockingTestRandomJoints)->Arg(20)->Arg(100)->Arg(1000);

// Building the six graphs from boxes and joints (contacts by sort-and-sweep).
void BM_BuildBlockingGraphs(benchmark::State& state) {
  const rif::Assembly a = locked_grid_of(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(rif::blocking_graphs(a));
}
BENCHMARK(BM_BuildBlockingGraphs)->Arg(20)->Arg(100)->Arg(1000);

// The full report (keys, verdict, movable groups through strongly connected components).
void BM_AnalyzeInterlocking(benchmark::State& state) {
  const rif::BlockingGraphs g = rif::blocking_graphs(locked_grid_of(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(rif::analyze_interlocking(g));
}
BENCHMARK(BM_AnalyzeInterlocking)->Arg(20)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Straight-line disassembly of furniture-like assemblies.
void BM_FurnitureDisassembly(benchmark::State& state) {
  const rif::Assembly a = rif::synthetic::random_joint_grid(static_cast<std::size_t>(state.range(0)), 3);
  for (auto _ : state) benchmark::DoNotOptimize(rif::plan_disassembly(a));
}
BENCHMARK(BM_FurnitureDisassembly)->Arg(20)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Multi-step voxel planning: a frame with drawers that each need two moves (parts = arg).
void BM_VoxelDisassembly(benchmark::State& state) {
  const rif::VoxelAssembly v = rif::synthetic::voxel_cabinet(static_cast<int>(state.range(0)) - 1);
  std::size_t states = 0;
  for (auto _ : state) {
    const rif::DisassemblyPlan plan = rif::plan_disassembly(v);
    states = plan.states;
    if (plan.status != rif::DisassemblyStatus::Disassembled) state.SkipWithError("cabinet not disassembled");
  }
  state.counters["states"] = static_cast<double>(states);
}
BENCHMARK(BM_VoxelDisassembly)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

// Voxel planning on random 4x4x4 assemblies of 12 parts (whatever the verdict).
void BM_VoxelDisassemblyRandom(benchmark::State& state) {
  const rif::VoxelAssembly v = rif::synthetic::random_voxel_assembly(4, 4, 4, 12, static_cast<std::uint64_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(rif::plan_disassembly(v, rif::VoxelPlanOptions{100000}));
}
BENCHMARK(BM_VoxelDisassemblyRandom)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
