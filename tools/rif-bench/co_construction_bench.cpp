// rif-bench: joint planning (interlocking.co_construction) on every paper experiment of Table 1,
// through the real pipeline (configs/<experiment>.yaml: plane_grid cages, the co-decomposition,
// then the plan), timing the planning stage alone (manual time). The fewer-keys search is off:
// this is the time to the first valid plan, the paper's T-co-C.
//   build/tools/rif-bench/rif-bench --benchmark_filter=CoConstruction
// The stage's geometric acceptance test (building the exact part solids of a complete plan and
// checking them as `rif verify` does) is part of the stage's time but not of the paper's
// T-co-C, whose joints were made afterwards: it is taken out of the timed figure and reported
// as geometry_seconds (per run) and geometry_tests.
// Counters: paper_seconds (Table 1's T-co-C), percent_of_paper (the target is at most 1),
// max_keys (largest key count of any design), association_breaks, decomposition_rank; and, in
// the same run, random_b2 (the paper's baseline B2, one random solution per subgraph, on the
// same decomposition with its associated poses) up to its first valid plan (at most 1e6 trials
// or 20 s): b2_first_valid_seconds and co_over_b2 (co_construction's time over it; 0 when B2
// found nothing).

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "rif/analysis/random_trials.hpp"
#include "rif/config/constraints.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/pipeline/interlocking_stage.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"

#ifndef RIF_SOURCE_DIR
#define RIF_SOURCE_DIR "."
#endif

namespace {

using PlanExperiment = rif::bench::PaperExperiment;

const std::vector<PlanExperiment>& plan_experiments() { return rif::bench::paper_experiments(); }

void BM_CoConstruction(benchmark::State& state) {
  const PlanExperiment& e = plan_experiments().at(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(e.config);
  const rif::Registry& registry = rif::bench::registry();
  const std::string config = std::string(RIF_SOURCE_DIR) + "/configs/" + e.config + ".yaml";
  double seconds = 0, runs = 0, keys = 0, breaks = 0, rank = 0, geometry_seconds = 0, geometry_tests = 0;
  std::unique_ptr<rif::pipeline::ExperimentRun> last;
  for (auto _ : state) {
    rif::pipeline::RunOptions options;
    options.output_dir = "/tmp/rif-bench-co-construction";
    rif::pipeline::ExperimentRun run = rif::pipeline::run_experiment(
        config, {"pipeline.plan.options.minimize_keys=false"}, registry, options, "plan");
    double plan_seconds = 0;
    for (const auto& t : run.timings)
      if (t.id == "plan") plan_seconds = t.seconds;
    const rif::JointPlan& plan = run.context->get<rif::JointPlan>();
    const double geometry = plan.stats.figure("geometry_seconds").value_or(0.0);
    plan_seconds -= geometry;
    geometry_seconds += geometry;
    geometry_tests = plan.stats.figure("geometry_tests").value_or(0.0);
    state.SetIterationTime(plan_seconds);
    seconds += plan_seconds;
    runs += 1;
    keys = static_cast<double>(plan.stats.max_keys);
    breaks = static_cast<double>(plan.stats.association_breaks);
    rank = static_cast<double>(plan.stats.decomposition_rank);
    last = std::make_unique<rif::pipeline::ExperimentRun>(std::move(run));
  }
  // B2 on the same decomposition, same catalog and rules as the stage's defaults.
  const rif::Decomposition& d = last->context->get<rif::Decomposition>();
  const rif::pipeline::JointCatalog catalog = rif::pipeline::make_joint_catalog(
      registry, rif::pipeline::InterlockingCommon{}.joints, "rif-bench");
  rif::config::Diagnostics diags;
  const rif::config::FunctionalStability fs = rif::config::load_functional_stability(last->config, diags);
  const rif::JointGraphModel model = rif::build_joint_graph(d, catalog.entries);
  rif::PlanCheckOptions co;
  co.max_keys = 3;
  co.forbidden = rif::pipeline::forbidden_masks(d, fs);
  co.keys_stay_put = fs.keys_stay_put;
  const rif::PlanChecker checker(d, model, co);
  rif::RandomTrialOptions ro;
  ro.trials = 1'000'000;
  ro.stop_at_first_valid = true;
  ro.time_budget = 20.0;
  const rif::RandomTrialResult b2 = rif::run_random_trials(d, model, checker, rif::BaselineMode::B2, ro);
  const bool found = b2.first_valid_trial != rif::RandomTrialResult::npos;
  state.counters["b2_trials"] = static_cast<double>(b2.trials);
  state.counters["b2_first_valid_seconds"] = found ? b2.first_valid_seconds : 0.0;
  state.counters["co_over_b2"] = found && b2.first_valid_seconds > 0 ? (seconds / runs) / b2.first_valid_seconds : 0.0;
  state.counters["paper_seconds"] = e.table1().construction_seconds;
  state.counters["geometry_seconds"] = runs > 0 ? geometry_seconds / runs : 0.0;
  state.counters["geometry_tests"] = geometry_tests;
  state.counters["percent_of_paper"] = runs > 0 ? 100.0 * (seconds / runs) / e.table1().construction_seconds : 0.0;
  state.counters["max_keys"] = keys;
  state.counters["association_breaks"] = breaks;
  state.counters["decomposition_rank"] = rank;
}

}  // namespace

BENCHMARK(BM_CoConstruction)->DenseRange(0, 6)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
