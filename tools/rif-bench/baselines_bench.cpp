// rif-bench, the paper's baselines B1 and B2 (section 7, Table 2) on the five experiments of the
// table: configs/<experiment>.yaml run up to its "decomp" stage, the half-joint model built with
// the three-type catalog (mortise and tenon, halved, dovetail), at most 3 keys per design.
//   rif-bench --benchmark_filter=Baseline                  1e6 trials per case
//   RIF_BENCH_TRIALS=1e7 rif-bench --benchmark_filter=Baseline   the paper's figure
// Every trial is run (no stop at the first valid plan), on all cores. Each case prints its
// Table 2 row (trials, non-compatible, non-interlocking, non-assemblable, valid, time) with the
// trials per second and when the first valid plan turned up; the same figures are counters.
// RIF_BENCH_THREADS sets the thread count (default: all cores; the counts do not depend on it).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bench_support.hpp"
#include "rif/analysis/plan_check.hpp"
#include "rif/analysis/random_trials.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"

#ifndef RIF_SOURCE_DIR
#define RIF_SOURCE_DIR "."
#endif

namespace {

struct TableRow {
  const char* experiment;
  // Table 2, B2 row: non-interlocking, non-assemblable, valid (of 10^7), minutes.
  double paper_valid;
  double paper_minutes;
};

const std::vector<TableRow>& table2() {
  static const std::vector<TableRow> rows = {
      {"bookshelves", 715029, 159.8},
      {"step_ladder_chair", 59, 192.0},
      {"bed_cot_desk", 26, 93.5},
      {"ladder_stool_hand_truck", 5, 690.4},
      {"bookshelf_table_chairs", 0, 783.5},
  };
  return rows;
}

std::size_t env_size(const char* name, std::size_t fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  // strtod so that "1e7" works as well as "10000000".
  const double x = std::strtod(v, nullptr);
  return x >= 1 ? static_cast<std::size_t>(x) : fallback;
}

const rif::Registry& registry() { return rif::bench::registry(); }

// One experiment's decomposition, model and checker, made once per process.
struct Problem {
  rif::Decomposition decomposition;
  std::vector<std::unique_ptr<rif::Plugin>> joint_plugins;
  rif::JointGraphModel model;
  std::unique_ptr<rif::PlanChecker> checker;
};

const Problem& problem(const std::string& experiment) {
  static std::map<std::string, std::unique_ptr<Problem>> cache;
  std::unique_ptr<Problem>& slot = cache[experiment];
  if (slot) return *slot;
  auto p = std::make_unique<Problem>();
  rif::pipeline::RunOptions options;
  options.output_dir = std::string("/tmp/rif-bench-baselines-") + experiment;
  const rif::pipeline::ExperimentRun run = rif::pipeline::run_experiment(
      std::string(RIF_SOURCE_DIR) + "/configs/" + experiment + ".yaml", {}, registry(), options, "decomp");
  p->decomposition = run.context->get<rif::Decomposition>();
  std::vector<rif::JointCatalogEntry> catalog;
  for (const char* name : {"joints.mortise_tenon", "joints.halved", "joints.dovetail"}) {
    rif::config::Diagnostics diags;
    p->joint_plugins.push_back(registry().get(name).create(YAML::Node(), "", name, diags));
    diags.throw_if_any();
    catalog.push_back({name, dynamic_cast<const rif::JointType*>(p->joint_plugins.back().get())});
  }
  p->model = rif::build_joint_graph(p->decomposition, catalog);
  rif::PlanCheckOptions check;
  check.max_keys = 3;
  p->checker = std::make_unique<rif::PlanChecker>(p->decomposition, p->model, check);
  slot = std::move(p);
  return *slot;
}

void BM_Baseline(benchmark::State& state) {
  const TableRow& row = table2().at(static_cast<std::size_t>(state.range(0)));
  const rif::BaselineMode mode = state.range(1) == 1 ? rif::BaselineMode::B1 : rif::BaselineMode::B2;
  state.SetLabel(std::string(row.experiment) + " " + std::string(rif::to_string(mode)));
  const Problem& p = problem(row.experiment);
  rif::RandomTrialOptions o;
  o.trials = env_size("RIF_BENCH_TRIALS", 1'000'000);
  o.threads = static_cast<int>(env_size("RIF_BENCH_THREADS", 0));
  o.seed = 1;
  rif::RandomTrialResult r;
  for (auto _ : state) {
    r = rif::run_random_trials(p.decomposition, p.model, *p.checker, mode, o);
    benchmark::DoNotOptimize(r.valid);
  }
  state.counters["trials"] = static_cast<double>(r.trials);
  state.counters["non_compatible"] = static_cast<double>(r.non_compatible);
  state.counters["non_interlocking"] = static_cast<double>(r.non_interlocking);
  state.counters["non_assemblable"] = static_cast<double>(r.non_assemblable);
  state.counters["unstable"] = static_cast<double>(r.unstable);
  state.counters["valid"] = static_cast<double>(r.valid);
  state.counters["trials_per_s"] = r.trials_per_second;
  state.counters["first_valid_s"] = r.first_valid.empty() ? -1.0 : r.first_valid_seconds;
  state.counters["half_joints"] = static_cast<double>(p.model.half_joints.size());
  state.counters["subgraphs"] = static_cast<double>(p.model.subgraphs.size());
  // Subgraphs without any Eq. 3 solution (m = 0): B2 draws them B1-style, so it cannot be valid.
  state.counters["infeasible_subgraphs"] = static_cast<double>(p.model.search.infeasible_subgraphs);
  std::printf(
      "[table 2] %-24s %s  trials %zu  non-compatible %zu  non-interlocking %zu  non-assemblable %zu  "
      "unstable %zu  valid %zu  time %.2f s  (%.3g trials/s; first valid: %s; %zu half joints, %zu subgraphs, "
      "%zu with m = 0)  paper B2 valid %.0f of 1e7 in %.1f min\n",
      row.experiment, std::string(rif::to_string(mode)).c_str(), r.trials, r.non_compatible, r.non_interlocking,
      r.non_assemblable, r.unstable, r.valid, r.seconds, r.trials_per_second,
      r.first_valid.empty() ? "none"
                            : (("trial " + std::to_string(r.first_valid_trial) + " at " +
                                std::to_string(r.first_valid_seconds) + " s")
                                   .c_str()),
      p.model.half_joints.size(), p.model.subgraphs.size(), p.model.search.infeasible_subgraphs, row.paper_valid,
      row.paper_minutes);
  std::fflush(stdout);
}
// One iteration per case: a case is a whole Table 2 run (1e6 trials by default).
BENCHMARK(BM_Baseline)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2}})
    ->ArgNames({"experiment", "B"})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
