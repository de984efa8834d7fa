// rif-bench: extensible cupboards (generators.cupboard + interlocking.tiled) by size, stage by
// stage, on grids of unit cells of about 100, 300, 1000 and 3000 parts (with the certificate
// windows, as the generator makes them):
//   build/tools/rif-bench/rif-bench --benchmark_filter=Cupboard
// Each benchmark reports `parts` and `exponent`: the growth exponent of its time against the
// next smaller size (log(t1 / t0) / log(n1 / n0)); 1 is linear. The exponent is taken on the
// thread's CPU time (every stage here runs on one thread), so that a busy machine does not
// bend it.

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "plugins/interlocking/tiled/type_search.hpp"
#include "rif/analysis/plan_check.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/cupboard.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/pipeline/joint_catalog.hpp"

namespace {

// Seconds of CPU time this thread has used.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Grids with about 100, 300, 1000 and 3000 boards: columns * (4 rows + 1).
constexpr int kGrids[][2] = {{4, 6}, {6, 12}, {10, 25}, {17, 44}};

const std::vector<rif::ConnectionRule>& rules() {
  static const std::vector<rif::ConnectionRule> r{rif::side_by_side_rule(), rif::stacked_rule()};
  return r;
}

rif::TiledCupboards make_set(int size) {
  const rif::CupboardUnit unit{400'000, 400'000, 300'000, 18'000, true};
  return rif::make_cupboards(unit, {rif::grid_layout("grid", kGrids[size][0], kGrids[size][1])}, rules(),
                             rif::certificate_windows(rules()));
}

const rif::pipeline::JointCatalog& catalog() {
  static const rif::pipeline::JointCatalog c = rif::pipeline::make_joint_catalog(
      rif::bench::registry(), {"joints.mortise_tenon", "joints.halved", "joints.dovetail", "joints.dowel"}, "bench");
  return c;
}

rif::PlanCheckOptions check_options() {
  rif::PlanCheckOptions o;
  o.max_keys = 64;
  o.keys_stay_put = true;
  return o;
}

// The interlocking.tiled search: windows first with their top shelves as keys, then the grid.
rif::plugins::interlocking::TypeSearchResult search(const rif::TiledCupboards& set, const rif::JointGraphModel& model,
                                                    const rif::PlanChecker& checker) {
  std::vector<std::size_t> order;
  std::vector<rif::plugins::interlocking::DesignDemand> demands;
  for (std::size_t w = 0; w < set.windows.designs.size(); ++w) {
    order.push_back(set.windows.designs[w].value);
    std::vector<rif::CageId> keys = set.windows.expected_keys[w];
    std::sort(keys.begin(), keys.end());
    demands.push_back({keys});
  }
  order.push_back(0);
  demands.push_back({});
  return rif::plugins::interlocking::search_type_choices(model, checker, order, demands, 1, 1'000'000);
}

// Everything a stage needs, made once per size.
struct Prepared {
  rif::TiledCupboards set;
  rif::JointGraphModel model;
  std::unique_ptr<rif::PlanChecker> checker;
  std::vector<rif::DirectionCode> codes;
  std::size_t parts = 0;
};

const Prepared& prepared(int size) {
  static std::map<int, Prepared> cache;
  auto it = cache.find(size);
  if (it != cache.end()) return it->second;
  Prepared p;
  p.set = make_set(size);
  p.parts = p.set.decomposition.designs.front().cages.size();
  p.model = rif::build_joint_graph(p.set.decomposition, catalog().entries);
  p.checker = std::make_unique<rif::PlanChecker>(p.set.decomposition, p.model, check_options());
  const auto found = search(p.set, p.model, *p.checker);
  if (found.plans.empty()) throw std::logic_error("rif-bench: the cupboard grid has no plan");
  p.codes = found.plans.front().codes;
  return cache.emplace(size, std::move(p)).first->second;
}

// Mean seconds per iteration of each benchmark by size, for the exponents.
std::map<std::string, std::map<int, std::pair<double, double>>>& timings() {
  static std::map<std::string, std::map<int, std::pair<double, double>>> t;
  return t;
}

template <class F>
void timed(benchmark::State& state, const std::string& name, F&& body) {
  const int size = static_cast<int>(state.range(0));
  const double parts = static_cast<double>(prepared(size).parts);
  double total = 0;
  std::size_t runs = 0;
  for (auto _ : state) {
    const double start = thread_seconds();
    body(size);
    total += thread_seconds() - start;
    ++runs;
  }
  const double mean = total / static_cast<double>(std::max<std::size_t>(runs, 1));
  auto& mine = timings()[name];
  mine[size] = {parts, mean};
  state.counters["parts"] = parts;
  if (auto prev = mine.find(size - 1); prev != mine.end() && prev->second.second > 0)
    state.counters["exponent"] = std::log(mean / prev->second.second) / std::log(parts / prev->second.first);
}

void BM_CupboardGenerate(benchmark::State& state) {
  timed(state, "generate", [](int size) { benchmark::DoNotOptimize(make_set(size)); });
}

void BM_CupboardJointModel(benchmark::State& state) {
  timed(state, "model", [](int size) {
    benchmark::DoNotOptimize(rif::build_joint_graph(prepared(size).set.decomposition, catalog().entries));
  });
}

void BM_CupboardChecker(benchmark::State& state) {
  timed(state, "checker", [](int size) {
    const Prepared& p = prepared(size);
    benchmark::DoNotOptimize(rif::PlanChecker(p.set.decomposition, p.model, check_options()));
  });
}

void BM_CupboardSearch(benchmark::State& state) {
  timed(state, "search", [](int size) {
    const Prepared& p = prepared(size);
    benchmark::DoNotOptimize(search(p.set, p.model, *p.checker));
  });
}

// The plan with the general analyzer's keys, verdict and straight-line disassembly per design.
void BM_CupboardAnalyzedPlan(benchmark::State& state) {
  timed(state, "plan", [](int size) {
    const Prepared& p = prepared(size);
    benchmark::DoNotOptimize(rif::make_joint_plan(p.set.decomposition, p.model, p.codes, catalog().entries));
  });
}

#define RIF_CUPBOARD_SIZES DenseRange(0, 3)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_CupboardGenerate)->RIF_CUPBOARD_SIZES;
BENCHMARK(BM_CupboardJointModel)->RIF_CUPBOARD_SIZES;
BENCHMARK(BM_CupboardChecker)->RIF_CUPBOARD_SIZES;
BENCHMARK(BM_CupboardSearch)->RIF_CUPBOARD_SIZES;
BENCHMARK(BM_CupboardAnalyzedPlan)->RIF_CUPBOARD_SIZES;

}  // namespace
