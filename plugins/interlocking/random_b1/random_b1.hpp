#pragma once
/// @file `interlocking.random_b1`: the paper's baseline B1 (section 7, Table 2), the stage body
/// of rif/pipeline/random_baseline_stage.hpp with BaselineMode::B1. Every trial gives each half
/// joint an independent, uniformly random free direction among those the joint geometry allows
/// on all its connections (rif::b1_candidates); as in the paper, almost every trial is
/// non-compatible, so the stage usually fails (exit 1) with the counts.

#include <utility>

#include "rif/pipeline/random_baseline_stage.hpp"

namespace rif::plugins::interlocking {

/// The stage `interlocking.random_b1` (see the file comment).
class RandomB1 : public pipeline::RandomBaselineStage {
 public:
  /// The options' schema.
  static const config::Schema<Options>& schema() { return pipeline::random_baseline_schema(BaselineMode::B1); }
  /// A stage with checked options.
  explicit RandomB1(Options options)
      : RandomBaselineStage(BaselineMode::B1, "interlocking.random_b1", std::move(options)) {}
};

}  // namespace rif::plugins::interlocking
