#include "rif/pipeline/random_baseline_stage.hpp"

#include <cstdio>
#include <utility>

namespace rif::pipeline {

namespace {

const char* mode_name(BaselineMode mode) { return mode == BaselineMode::B1 ? "B1" : "B2"; }

std::string counts_text(const RandomTrialResult& r) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%zu trials: non_compatible %zu, non_interlocking %zu, non_assemblable %zu, unstable %zu, "
                "valid %zu (%.2f s, %.0f trials/s)",
                r.trials, r.non_compatible, r.non_interlocking, r.non_assemblable, r.unstable, r.valid, r.seconds,
                r.trials_per_second);
  return buf;
}

config::Schema<RandomBaselineOptions> make_schema(const char* what) {
  using Options = RandomBaselineOptions;
  config::Schema<Options> s(what);
  add_common_fields(s);
  s.field("trials", &Options::trials, "number of random trials (the paper: 10^7)").ge(1);
  s.field("stop_at_first_valid", &Options::stop_at_first_valid,
          "stop at the first valid plan (false: run every trial and count them all)");
  s.field("time_budget", &Options::time_budget, "wall-clock budget in seconds (0: none)").ge(0);
  return s;
}

}  // namespace

const config::Schema<RandomBaselineOptions>& random_baseline_schema(BaselineMode mode) {
  static const config::Schema<RandomBaselineOptions> b1 = make_schema("interlocking.random_b1 options");
  static const config::Schema<RandomBaselineOptions> b2 = make_schema("interlocking.random_b2 options");
  return mode == BaselineMode::B1 ? b1 : b2;
}

RandomBaselineStage::RandomBaselineStage(BaselineMode mode, std::string full_name, Options options)
    : InterlockingStage(std::move(full_name), options.max_keys, options.joints, options.geometry_check),
      mode_(mode),
      options_(std::move(options)) {}

PlanOutcome RandomBaselineStage::plan(std::shared_ptr<const PlanningProblem> problem, Context& ctx) const {
  RandomTrialOptions o;
  o.trials = options_.trials;
  // The stage's own stream, so that other stages drawing numbers do not change its trials.
  o.seed = ctx.derive_seed(full_name());
  o.threads = ctx.threads();
  o.stop_at_first_valid = options_.stop_at_first_valid;
  o.time_budget = options_.time_budget;
  const RandomTrialResult r = run_random_trials(problem->decomposition, problem->model, *problem->checker, mode_, o);

  const std::string tag = mode_name(mode_);
  PlanOutcome out;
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
  ctx.info(tag + ": " + counts_text(r));
  if (r.first_valid.empty()) {
    out.failure = "baseline " + tag + " found no valid plan in " + counts_text(r);
    if (r.budget_exhausted)
      out.failure += "; the time budget of " + std::to_string(options_.time_budget) + " s ran out first";
    return out;
  }
  ctx.info(tag + ": first valid plan at trial " + std::to_string(r.first_valid_trial) + " after " +
           std::to_string(r.first_valid_seconds) + " s");
  out.codes = r.first_valid;
  return out;
}

}  // namespace rif::pipeline
