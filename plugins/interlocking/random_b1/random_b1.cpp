#include "random_b1.hpp"

#include <cstdio>
#include <string>
#include <utility>

#include "rif/analysis/random_trials.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::interlocking {

namespace {

constexpr const char* kName = "interlocking.random_b1";

std::string counts_text(const RandomTrialResult& r) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%zu trials: non_compatible %zu, non_interlocking %zu, non_assemblable %zu, unstable %zu, "
                "valid %zu (%.2f s, %.0f trials/s)",
                r.trials, r.non_compatible, r.non_interlocking, r.non_assemblable, r.unstable, r.valid, r.seconds,
                r.trials_per_second);
  return buf;
}

}  // namespace

const config::Schema<RandomB1::Options>& RandomB1::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("interlocking.random_b1 options");
    pipeline::add_common_fields(s);
    s.field("trials", &Options::trials, "number of random trials (the paper: 10^7)").ge(1);
    s.field("stop_at_first_valid", &Options::stop_at_first_valid,
            "stop at the first valid plan (false: run every trial and count them all)");
    s.field("time_budget", &Options::time_budget, "wall-clock budget in seconds (0: none)").ge(0);
    return s;
  }();
  return schema;
}

RandomB1::RandomB1(Options options)
    : pipeline::InterlockingStage(kName, options.max_keys, options.joints), options_(std::move(options)) {}

pipeline::PlanOutcome RandomB1::plan(std::shared_ptr<const pipeline::PlanningProblem> problem,
                                     pipeline::Context& ctx) const {
  RandomTrialOptions o;
  o.trials = options_.trials;
  // The stage's own stream, so that other stages drawing numbers do not change its trials.
  o.seed = ctx.derive_seed(kName);
  o.threads = ctx.threads();
  o.stop_at_first_valid = options_.stop_at_first_valid;
  o.time_budget = options_.time_budget;
  const RandomTrialResult r =
      run_random_trials(problem->decomposition, problem->model, *problem->checker, BaselineMode::B1, o);

  pipeline::PlanOutcome out;
  out.problem = problem;
  out.stats.candidates = r.trials;
  out.stats.figures = {{"trials", static_cast<double>(r.trials)},
                       {"non_compatible", static_cast<double>(r.non_compatible)},
                       {"non_interlocking", static_cast<double>(r.non_interlocking)},
                       {"non_assemblable", static_cast<double>(r.non_assemblable)},
                       {"unstable", static_cast<double>(r.unstable)},
                       {"valid", static_cast<double>(r.valid)},
                       {"seconds", r.seconds},
                       {"trials_per_second", r.trials_per_second}};
  ctx.info(std::string("B1: ") + counts_text(r));
  if (r.first_valid.empty()) {
    out.failure = "baseline B1 found no valid plan in " + counts_text(r);
    if (r.budget_exhausted)
      out.failure += "; the time budget of " + std::to_string(options_.time_budget) + " s ran out first";
    return out;
  }
  ctx.info("B1: first valid plan at trial " + std::to_string(r.first_valid_trial) + " after " +
           std::to_string(r.first_valid_seconds) + " s");
  out.codes = r.first_valid;
  return out;
}

}  // namespace rif::plugins::interlocking

namespace rif::plugins {

void register_interlocking_random_b1(Registry& registry) {
  registry.add_plugin<interlocking::RandomB1>(
      PluginKind::Interlocking, "random_b1",
      "baseline B1 (paper section 7): one random joint-geometry direction per half joint, first valid plan kept");
}

}  // namespace rif::plugins
