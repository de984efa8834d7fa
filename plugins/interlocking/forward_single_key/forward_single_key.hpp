#pragma once
/// @file interlocking.forward_single_key: the forward interlocking construction of Fu et al.
/// 2015, for comparison with interlocking.co_construction (paper section 6.1). For one design
/// at a time it picks a global key and a first local interlocking group (a 3- or 4-cycle) that
/// has that key as its local key, then grows the assembly one cycle at a time, choosing the new
/// joints so that everything built so far stays interlocking with the one key (each new group
/// is immobilized by the previous ones). Depth-first with backtracking within a time budget.
///
/// Designs are planned in order, each bound by the joints the earlier ones fixed (the half
/// joints are shared): the forward model has no way to plan them together, which is why the
/// paper turns to backward and multi-key interlocking. The plan is judged like any other; with
/// several designs it often fails, and says so.

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/interlocking_stage.hpp"

namespace rif::plugins::interlocking {

/// The stage (see the file comment).
class ForwardSingleKey : public pipeline::InterlockingStage {
 public:
  /// The stage's options.
  struct Options {
    /// Keys allowed per design by the final judgement (the construction itself aims at one).
    std::size_t max_keys = 1;
    /// The joint catalog, in order of preference.
    std::vector<std::string> joints = {"joints.mortise_tenon", "joints.halved", "joints.dovetail"};
    /// Judge the plan found by its part solids too (the construction itself does not retry).
    bool geometry_check = true;
    /// Wall-clock budget, seconds, shared by all designs.
    double time_budget = 10.0;
  };

  /// Makes the stage.
  explicit ForwardSingleKey(Options options);
  /// The schema of Options.
  static const config::Schema<Options>& schema();

 protected:
  pipeline::PlanOutcome plan(std::shared_ptr<const pipeline::PlanningProblem> problem,
                             pipeline::Context& ctx) const override;

 private:
  Options options_;
};

}  // namespace rif::plugins::interlocking
