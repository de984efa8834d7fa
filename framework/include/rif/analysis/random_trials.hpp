#pragma once
/// @file The paper's baselines B1 and B2 (section 7, Table 2): random joint plans judged by the
/// fast checker (rif/analysis/plan_check.hpp), with the poses T_{k,i} fixed at the ones the
/// orientation association chose (DecomposedCage::pose).
///
/// * B1 gives every half joint an independent, uniformly random free direction among its
///   joint-geometry candidates (b1_candidates) and so is almost never compatible.
/// * B2 gives every disjoint subgraph of the half-joint graph one uniformly random solution of
///   Eq. 3 (JointSubgraph::solutions), so every trial is compatible by construction.
///
/// Each trial is judged by PlanChecker::check; the result holds the Table 2 columns.
///
/// Determinism: trials are cut into chunks of kRandomTrialChunk; chunk c draws from its own
/// generator seeded from (seed, c), and chunks are combined in index order, so the counts and
/// the first valid plan (the one with the lowest trial index) depend on the seed only, never on
/// the number of threads. With stop_at_first_valid the counts cover trials 0 .. the first valid
/// one. Only a time budget that runs out makes the number of trials depend on the machine: the
/// result then covers the longest run of whole chunks from chunk 0 finished in time (a prefix of
/// the same sequence of trials).
///
/// ```cpp
/// rif::PlanChecker checker(d, model, {.max_keys = 3});
/// rif::RandomTrialOptions o;
/// o.trials = 1'000'000;
/// const rif::RandomTrialResult r = rif::run_random_trials(d, model, checker, rif::BaselineMode::B2, o);
/// std::cout << r.valid << " valid of " << r.trials << " in " << r.seconds << " s\n";
/// ```

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "rif/analysis/plan_check.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"

namespace rif {

/// Which baseline of the paper's section 7.
enum class BaselineMode : std::uint8_t {
  B1,  ///< independent random direction per half joint, from its joint-geometry candidates
  B2,  ///< one random Eq. 3 solution per subgraph (always compatible)
};

/// "B1" or "B2".
std::string_view to_string(BaselineMode mode);

/// The number of consecutive trials that share one random generator (see the file comment).
inline constexpr std::size_t kRandomTrialChunk = 4096;

/// How many trials to run and how.
struct RandomTrialOptions {
  /// Number of trials (the paper: 10^7).
  std::size_t trials = 1'000'000;
  /// The root seed; chunk c draws from a generator seeded by (seed, c).
  std::uint64_t seed = 1;
  /// Worker threads; 0 or less: the hardware's count.
  int threads = 0;
  /// Stop at the first valid plan (counts then cover trials 0 .. that trial).
  bool stop_at_first_valid = false;
  /// Wall-clock budget in seconds; 0: none. When it runs out the result covers the whole chunks
  /// from chunk 0 finished in time (RandomTrialResult::budget_exhausted).
  double time_budget = 0.0;
};

/// The outcome of a run of trials: the columns of the paper's Table 2 and the first valid plan.
struct RandomTrialResult {
  /// The baseline run.
  BaselineMode mode = BaselineMode::B2;
  /// Trials judged (the sum of the five verdict counts).
  std::size_t trials = 0;
  /// Trials failing Eq. 3 or the joint geometry on some connection.
  std::size_t non_compatible = 0;
  /// Trials that are compatible but not multi-key interlocking (no key, too many keys, or not
  /// interlocking with them).
  std::size_t non_interlocking = 0;
  /// Trials that are compatible but cannot be taken apart by straight-line removal.
  std::size_t non_assemblable = 0;
  /// Trials passing the three checks of the paper but breaking a functional-stability rule
  /// (beyond the paper's table; 0 without such rules).
  std::size_t unstable = 0;
  /// Valid plans.
  std::size_t valid = 0;
  /// Wall-clock seconds of the whole run (threads started to threads joined).
  double seconds = 0.0;
  /// trials / seconds (0 when no time was measured).
  double trials_per_second = 0.0;
  /// The valid plan with the lowest trial index (one code per half joint); empty when none.
  std::vector<DirectionCode> first_valid;
  /// Its trial index (0-based); npos when none.
  std::size_t first_valid_trial = npos;
  /// Seconds from the start to the moment it was found (on whichever thread found it); 0 when
  /// none.
  double first_valid_seconds = 0.0;
  /// The run stopped at the first valid plan before running every trial asked for.
  bool stopped_at_valid = false;
  /// The time budget ran out before every trial asked for was run.
  bool budget_exhausted = false;

  /// No trial index.
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
};

/// B1's choices: per half joint (indexed by HalfJointId::value), a bit mask (bit index(d)) of the
/// part-frame directions the joint geometry allows on every connection it takes part in. On a
/// connection the world direction w of cage_a (DesignConnection::allowed) is d = R_a^{-1} w for
/// the half joint of cage_a and d = R_b^{-1} (-w) for that of cage_b (R the cages' chosen pose
/// rotations). When the intersection over its connections is empty the union is used instead
/// (such a half joint can never be compatible, which the checker then reports), and all six
/// directions for a half joint in no connection.
std::vector<std::uint8_t> b1_candidates(const Decomposition& d, const JointGraphModel& model);

/// Runs `options.trials` trials of `mode` on `d` and its model, judged by `checker` (which must
/// have been built for the same d and model). For B2, a subgraph without any solution (m = 0:
/// no compatible plan exists at all) is drawn B1-style, so such a problem yields only
/// non_compatible trials. Throws std::invalid_argument when the checker's half-joint count is not
/// the model's.
RandomTrialResult run_random_trials(const Decomposition& d, const JointGraphModel& model, const PlanChecker& checker,
                                    BaselineMode mode, const RandomTrialOptions& options);

}  // namespace rif
