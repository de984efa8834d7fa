#pragma once
/// @file `interlocking.random_b2`: the paper's baseline B2 (section 7, Table 2), the stage body
/// of rif/pipeline/random_baseline_stage.hpp with BaselineMode::B2. Every trial picks one uniformly
/// random Eq. 3 solution per half-joint subgraph, so every trial is compatible.

#include <utility>

#include "rif/pipeline/random_baseline_stage.hpp"

namespace rif::plugins::interlocking {

/// The stage `interlocking.random_b2` (see the file comment).
class RandomB2 : public pipeline::RandomBaselineStage {
 public:
  /// The options' schema.
  static const config::Schema<Options>& schema() { return pipeline::random_baseline_schema(BaselineMode::B2); }
  /// A stage with checked options.
  explicit RandomB2(Options options)
      : RandomBaselineStage(BaselineMode::B2, "interlocking.random_b2", std::move(options)) {}
};

}  // namespace rif::plugins::interlocking
