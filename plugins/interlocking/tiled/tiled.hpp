#pragma once
/// @file `interlocking.tiled`: joint planning for sets of tileable parts (generators.*, paper
/// section 7, "Extensible and hierarchical assemblies"). A half joint belongs to a part, not to
/// an instance, so one free direction per half joint is the same on every instance and a
/// subgraph of the half-joint graph is a type-level choice: what is planned holds for every
/// tiling the designs contain. The stage searches the subgraphs' choices exhaustively, design
/// by design from the smallest (the certificate windows of rif/model/cupboard.hpp first, whose
/// keys must be exactly their top shelves), each design's new subgraphs at a time, every
/// design judged whole by the plan checker (compatibility, straight-line assemblability,
/// interlocking with at most max_keys keys, functional stability). Among the complete plans
/// found (up to `plans`), it keeps the one with the fewest keys in its worst design, then the
/// fewest in all, then the fewest keys that leave towards the back (+y: a cupboard stands
/// against a wall), then the least undesirable (unused half joints on outer and floor faces,
/// tenons standing out of them), and of those, the first whose part solids hold. The search is bounded by a count of design checks, so that a
/// seed gives the same plan on any machine; when it ends within the bound having found no
/// plan, no plan exists with the catalog and the rules given, and the stage says so.

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/interlocking_stage.hpp"

namespace rif::plugins::interlocking {

/// The stage (see the file comment).
class Tiled : public pipeline::InterlockingStage {
 public:
  /// The stage's options.
  struct Options {
    /// Most keys a design may have (a cupboard has one per column of exposed top shelves).
    std::size_t max_keys = 64;
    /// The joint catalog, in order of preference; joints.dowel is the one genderless type, the
    /// only one a half joint meeting itself on a mirrored instance can be.
    std::vector<std::string> joints = {"joints.mortise_tenon", "joints.halved", "joints.dovetail", "joints.dowel"};
    /// Judge the plan by its part solids too.
    bool geometry_check = true;
    /// Most design checks the search may make.
    std::size_t node_budget = 2'000'000;
    /// Most complete plans compared before the best is kept.
    std::size_t plans = 64;
  };

  /// Makes the stage.
  explicit Tiled(Options options);
  /// The schema of Options.
  static const config::Schema<Options>& schema();

 protected:
  pipeline::PlanOutcome plan(std::shared_ptr<const pipeline::PlanningProblem> problem,
                             pipeline::Context& ctx) const override;

 private:
  Options options_;
};

}  // namespace rif::plugins::interlocking
