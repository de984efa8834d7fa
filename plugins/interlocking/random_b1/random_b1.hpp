#pragma once
/// @file `interlocking.random_b1`: the paper's baseline B1 (section 7, Table 2). The poses stay
/// those of the orientation association; every trial gives each half joint an independent,
/// uniformly random free direction among those the joint geometry allows on all its connections
/// (rif::b1_candidates), and is judged by the fast checker (compatibility, straight-line
/// assemblability, multi-key interlocking with at most `max_keys` keys, functional stability).
/// Runs up to `trials` trials (on ctx.threads() threads, seeded from the run's seed and the
/// stage's name; the same seed gives the same plan on any number of threads) and publishes the
/// first valid plan, with the Table 2 columns as PlanSearchStats::figures (trials,
/// non_compatible, non_interlocking, non_assemblable, unstable, valid, seconds, then
/// trials_per_second). As in the paper, almost every trial is non-compatible, so the stage
/// usually fails (exit 1) with the counts.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/interlocking_stage.hpp"

namespace rif::plugins::interlocking {

/// The stage `interlocking.random_b1` (see the file comment).
class RandomB1 : public pipeline::InterlockingStage {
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
  explicit RandomB1(Options options);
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
