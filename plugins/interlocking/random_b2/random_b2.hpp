#pragma once
/// @file `interlocking.random_b2`: the paper's baseline B2 (section 7, Table 2). The poses stay
/// those of the orientation association; every trial gives each disjoint subgraph of the
/// half-joint graph one uniformly random solution of Eq. 3 (so every trial is compatible) and is
/// judged by the fast checker (compatibility, straight-line assemblability, multi-key
/// interlocking with at most `max_keys` keys, functional stability). Runs up to `trials` trials
/// (on ctx.threads() threads, seeded from the run's seed and the stage's name; the same seed
/// gives the same plan on any number of threads) and publishes the first valid plan, with the
/// Table 2 columns as PlanSearchStats::figures (trials, non_compatible, non_interlocking,
/// non_assemblable, unstable, valid, seconds, then trials_per_second). Without a valid plan the
/// stage fails (exit 1) with the counts.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/interlocking_stage.hpp"

namespace rif::plugins::interlocking {

/// The stage `interlocking.random_b2` (see the file comment).
class RandomB2 : public pipeline::InterlockingStage {
 public:
  /// The stage's options.
  struct Options {
    /// Most global keys per design (the paper's baselines: 3).
    std::size_t max_keys = 3;
    /// The joint catalog: joints.* plugins, in order of preference.
    std::vector<std::string> joints = {"joints.mortise_tenon", "joints.halved", "joints.dovetail"};
    /// Number of random trials (the paper: 10^7).
    std::size_t trials = 1'000'000;
    /// Stop at the first valid plan (false: run every trial, to count them all as in Table 2).
    bool stop_at_first_valid = true;
    /// Wall-clock budget in seconds (0: none); when it runs out the trials so far are counted.
    double time_budget = 60.0;
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A stage with checked options.
  explicit RandomB2(Options options);
  /// The options it was made with.
  const Options& options() const { return options_; }

 protected:
  /// Runs the trials on `problem` (see the file comment).
  pipeline::PlanOutcome plan(std::shared_ptr<const pipeline::PlanningProblem> problem,
                             pipeline::Context& ctx) const override;

 private:
  Options options_;
};

}  // namespace rif::plugins::interlocking
