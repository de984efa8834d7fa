// rif-bench: the offscreen pictures (rif/render) of the paper's experiments: a design assembled
// as exporters.pictures renders it (960 x 720, supersampled), and an assembly step as
// exporters.instructions renders it. The experiment is run up to its part solids once, not
// timed.
//   build/tools/rif-bench/rif-bench --benchmark_filter=Render

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "plugins/exporters/pictures/pictures.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/render/pictures.hpp"

#ifndef RIF_SOURCE_DIR
#define RIF_SOURCE_DIR "."
#endif

namespace {

const rif::pipeline::ExperimentRun& solids_of(const std::string& config) {
  static std::map<std::string, std::unique_ptr<rif::pipeline::ExperimentRun>> cache;
  auto& slot = cache[config];
  if (!slot) {
    rif::pipeline::RunOptions options;
    options.output_dir = "/tmp/rif-bench-render";
    slot = std::make_unique<rif::pipeline::ExperimentRun>(rif::pipeline::run_experiment(
        std::string(RIF_SOURCE_DIR) + "/configs/" + config + ".yaml", {}, rif::bench::registry(), options, "meshes"));
  }
  return *slot;
}

void BM_RenderDesignPicture(benchmark::State& state) {
  const auto& e = rif::bench::paper_experiments()[static_cast<std::size_t>(state.range(0))];
  const auto& run = solids_of(e.config);
  const auto& plan = run.context->get<rif::JointPlan>();
  const auto& solids = run.context->get<rif::PartSolids>();
  const rif::render::View view = rif::plugins::exporters::picture_view({});
  for (auto _ : state) benchmark::DoNotOptimize(rif::render::design_picture(plan, 0, &solids, {}, view));
  state.SetLabel(std::string(e.config) + " " + plan.designs[0].design);
}
BENCHMARK(BM_RenderDesignPicture)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

void BM_RenderStepPicture(benchmark::State& state) {
  const auto& run = solids_of("bookshelf_table_chairs");
  const auto& plan = run.context->get<rif::JointPlan>();
  const auto& solids = run.context->get<rif::PartSolids>();
  rif::render::View view;
  view.width = 640;
  view.height = 480;
  view.supersample = 2;
  std::vector<std::size_t> placed;
  for (std::size_t i = 1; i < plan.designs[0].assembly.parts.size(); ++i) placed.push_back(i);
  for (auto _ : state)
    benchmark::DoNotOptimize(rif::render::step_picture(plan, 0, &solids, placed, {0}, rif::Direction::NegZ, view));
}
BENCHMARK(BM_RenderStepPicture)->Unit(benchmark::kMillisecond);

}  // namespace
