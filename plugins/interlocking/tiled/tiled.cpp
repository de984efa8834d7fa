#include "tiled.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <tuple>

#include "rif/model/build_solids.hpp"
#include "rif/model/cupboard.hpp"
#include "rif/model/plan_geometry.hpp"
#include "type_search.hpp"

namespace rif::plugins::interlocking {

namespace {

using Clock = std::chrono::steady_clock;

// The order designs are searched in: certificate windows first, then by size, so that a choice
// is judged on the smallest design that shows it first.
std::vector<std::size_t> search_order(const Decomposition& d, const std::vector<bool>& window) {
  std::vector<std::size_t> order(d.designs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tuple(!window[a], d.designs[a].cages.size()) < std::tuple(!window[b], d.designs[b].cages.size());
  });
  return order;
}

// How many keys of design `di` leave along `dir` (a key's joints all leave it free the same way).
// A cupboard stands with its back (+y) to a wall: a key that leaves there is out of reach.
std::size_t keys_leaving(const pipeline::PlanningProblem& p, std::size_t di, const FoundPlan& plan, Direction dir) {
  std::size_t n = 0;
  const auto& connections = p.model.connections[di];
  for (const CageId k : plan.keys[di]) {
    for (std::size_t c = 0; c < connections.size(); ++c) {
      const bool at_a = connections[c].cage_a == k, at_b = connections[c].cage_b == k;
      if (!at_a && !at_b) continue;
      const DirectionCode wa = p.checker->joint_direction(di, c, plan.codes);
      if (wa >= 0 && (at_a ? direction_from_index(wa) : opposite(direction_from_index(wa))) == dir) ++n;
      break;
    }
  }
  return n;
}

std::string verdict_counts(const std::vector<std::size_t>& failures) {
  static const char* kNames[] = {"valid", "non-compatible", "non-assemblable", "non-interlocking", "unstable",
                                 "valid with other keys than its top shelves"};
  std::string out;
  for (std::size_t v = 1; v < failures.size(); ++v)
    if (failures[v]) out += (out.empty() ? "" : ", ") + std::to_string(failures[v]) + " " + kNames[v];
  return out;
}

}  // namespace

Tiled::Tiled(Options options)
    : InterlockingStage("interlocking.tiled", options.max_keys, options.joints, options.geometry_check),
      options_(std::move(options)) {}

const config::Schema<Tiled::Options>& Tiled::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("interlocking.tiled options");
    pipeline::add_common_fields(s);
    s.field("node_budget", &Options::node_budget, "most design checks the search may make").ge(1);
    s.field("plans", &Options::plans, "most complete plans compared before the best is kept").ge(1);
    return s;
  }();
  return schema;
}

pipeline::PlanOutcome Tiled::plan(std::shared_ptr<const pipeline::PlanningProblem> problem,
                                  pipeline::Context& ctx) const {
  const Clock::time_point start = Clock::now();
  const Decomposition& d = problem->decomposition;
  pipeline::PlanOutcome out;
  out.stats.strategy = "interlocking.tiled";

  std::vector<bool> window(d.designs.size(), false);
  std::vector<DesignDemand> demand_of(d.designs.size());
  if (ctx.has<TilingWindows>()) {
    const TilingWindows& w = ctx.get<TilingWindows>();
    for (std::size_t i = 0; i < w.designs.size(); ++i) {
      if (w.designs[i].value >= d.designs.size()) continue;
      window[w.designs[i].value] = true;
      std::vector<CageId> keys = w.expected_keys[i];
      std::sort(keys.begin(), keys.end());
      demand_of[w.designs[i].value].keys = std::move(keys);
    }
  }
  const std::vector<std::size_t> order = search_order(d, window);
  std::vector<DesignDemand> demands;
  for (const std::size_t di : order) demands.push_back(demand_of[di]);

  TypeSearchResult found =
      search_type_choices(problem->model, *problem->checker, order, demands, options_.plans, options_.node_budget);
  out.stats.candidates = found.nodes;
  out.stats.figures.emplace_back("subgraphs", static_cast<double>(problem->model.subgraphs.size()));
  out.stats.figures.emplace_back("plans_compared", static_cast<double>(found.plans.size()));
  if (found.plans.empty()) {
    // Where the search got stuck: each design's failed checks, in search order.
    std::string stuck;
    for (const std::size_t di : order) {
      const std::string counts = verdict_counts(found.failures[di]);
      if (!counts.empty()) stuck += (stuck.empty() ? "" : "; ") + d.designs[di].design + ": " + counts;
    }
    out.failure = std::string(found.exhausted ? "proven: no" : "no") + " choice of the " +
                  std::to_string(problem->model.subgraphs.size()) +
                  " type-level subgraphs plans every design (" + std::to_string(found.nodes) + " design checks" +
                  (found.exhausted ? ", search exhausted" : ", node budget spent") + "); failed checks per design: " +
                  stuck;
    out.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
  }

  // The plans by score: fewest keys in the worst design, then in all, then the fewest keys
  // leaving towards the back, then the least undesirable; the first whose part solids hold
  // (when the stage judges them) is the plan.
  UndesirableEstimator estimator(d, problem->model, problem->catalog, found.plans.front().codes);
  std::vector<std::pair<std::tuple<std::size_t, std::size_t, std::size_t, double>, std::size_t>> ranked;
  for (std::size_t i = 0; i < found.plans.size(); ++i) {
    std::size_t most = 0, total = 0, back = 0;
    for (std::size_t di = 0; di < d.designs.size(); ++di) {
      if (window[di]) continue;
      most = std::max(most, found.plans[i].keys[di].size());
      total += found.plans[i].keys[di].size();
      back += keys_leaving(*problem, di, found.plans[i], Direction::PosY);
    }
    ranked.push_back({{most, total, back, estimator.penalty(found.plans[i].codes)}, i});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::size_t best = ranked.front().second, tested = 0;
  std::string rejection;
  bool held = !problem->geometry, clean = false;
  for (const auto& [score, i] : ranked) {
    if (!problem->geometry) break;
    ++tested;
    const PlanGeometryVerdict v = problem->geometry_problem(found.plans[i].codes);
    if (v.problem) {
      if (rejection.empty()) rejection = *v.problem;
      continue;
    }
    // The first plan that holds is kept; one that holds without a disassembly planned on its
    // solids ends the look.
    if (!held) best = i;
    held = true;
    if (v.replanned.empty()) {
      best = i;
      clean = true;
      break;
    }
  }
  out.stats.add_to_figure("geometry_tests", static_cast<double>(tested));
  if (!held) {
    out.failure = "every one of the " + std::to_string(found.plans.size()) +
                  " plans found fails on its part solids; the first: " + rejection;
    out.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
  }
  out.solids_hold = clean;
  out.codes = std::move(found.plans[best].codes);
  out.problem = problem;
  out.stats.fewer_keys_impossible = found.exhausted;
  out.stats.key_bound_note =
      found.exhausted ? "every type-level choice was tried (" + std::to_string(found.nodes) +
                            " design checks): no plan has fewer keys with this catalog, these rules and these parts"
                      : "the best of " + std::to_string(found.plans.size()) + " plans compared (" +
                            std::to_string(found.nodes) + " design checks; not every choice was tried)";
  out.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ctx.info("interlocking.tiled: " + std::to_string(found.plans.size()) + " plans found in " +
           std::to_string(found.nodes) + " design checks" + (found.exhausted ? " (every choice tried)" : ""));
  return out;
}

}  // namespace rif::plugins::interlocking

namespace rif::plugins {

void register_interlocking_tiled(Registry& registry) {
  registry.add_plugin<interlocking::Tiled>(
      PluginKind::Interlocking, "tiled",
      "one free direction per type-level subgraph for tileable parts (cupboards): every tiling planned alike");
}

}  // namespace rif::plugins
