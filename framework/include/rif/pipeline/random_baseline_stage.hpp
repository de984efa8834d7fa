#pragma once
/// @file The paper's baselines B1 and B2 (section 7, Table 2) as one interlocking stage body,
/// shared by the plugins `interlocking.random_b1` and `interlocking.random_b2`, which differ
/// only in the BaselineMode (rif/analysis/random_trials.hpp). The poses stay those of the
/// orientation association; every trial is judged by the fast checker (compatibility,
/// straight-line assemblability, multi-key interlocking with at most `max_keys` keys,
/// functional stability). Runs up to `trials` trials (on ctx.threads() threads, seeded from
/// the run's seed and the stage's name: the same seed gives the same plan on any number of
/// threads) and publishes the first valid plan, with the Table 2 columns as
/// PlanSearchStats::figures (trials, non_compatible, non_interlocking, non_assemblable,
/// unstable, valid, seconds, then trials_per_second); without one it fails (exit 1) with the
/// counts.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "rif/analysis/random_trials.hpp"
#include "rif/config/schema.hpp"
#include "rif/pipeline/interlocking_stage.hpp"

namespace rif::pipeline {

/// The options of both baseline stages.
struct RandomBaselineOptions {
  /// Most global keys per design (the paper's baselines: 3).
  std::size_t max_keys = 3;
  /// The joint catalog: joints.* plugins, in order of preference.
  std::vector<std::string> joints = {"joints.mortise_tenon", "joints.halved", "joints.dovetail"};
  /// Judge the plan found by its part solids too. Off by default: the baselines count trials
  /// under the joint model alone, as the paper's Table 2 does.
  bool geometry_check = false;
  /// Number of random trials (the paper: 10^7).
  std::size_t trials = 1'000'000;
  /// Stop at the first valid plan (false: run every trial, to count them all as in Table 2).
  bool stop_at_first_valid = true;
  /// Wall-clock budget in seconds (0: none); when it runs out the trials so far are counted.
  double time_budget = 60.0;
};

/// The schema of RandomBaselineOptions for the stage of `mode` ("interlocking.random_b1
/// options" or "... random_b2 options").
const config::Schema<RandomBaselineOptions>& random_baseline_schema(BaselineMode mode);

/// The stage body (see the file comment); a plugin derives from it and names its mode.
class RandomBaselineStage : public InterlockingStage {
 public:
  /// The options type the registry parses.
  using Options = RandomBaselineOptions;
  /// The options it was made with.
  const Options& options() const { return options_; }

 protected:
  /// `full_name` is the plugin's "interlocking.<name>".
  RandomBaselineStage(BaselineMode mode, std::string full_name, Options options);
  /// Runs the trials on `problem` (see the file comment).
  PlanOutcome plan(std::shared_ptr<const PlanningProblem> problem, Context& ctx) const override;

 private:
  BaselineMode mode_;
  Options options_;
};

}  // namespace rif::pipeline
