#pragma once
/// @file Reading the designs of a `result.json` (format "rif-result/1", DESIGN.md section 5) back
/// as joint-level assemblies, so that `rif analyze` can judge a plan independently.
///
/// Each design becomes an Assembly: every placement's part box [0, size] transformed to the world
/// frame (mm -> micrometres), every joint `{a: half joint id, b: half joint id}` a joint whose
/// free direction for a's part is a's half-joint free direction rotated into the world. When a
/// design places one part more than once, a joint names the placement it means with
/// `"a_placement"` / `"b_placement"` (indices into that design's `placements`); otherwise the
/// part's only placement is used. The design's `keys` become the declared keys.

#include <string>
#include <vector>

#include "rif/model/model.hpp"

namespace rif::io {

/// All designs of a result.json. Throws config::ConfigError naming the file and the JSON path of
/// each problem (`result.json: designs[0].joints[3].a: unknown half joint 'J9.1'`).
std::vector<Assembly> read_result_designs(const std::string& path);

}  // namespace rif::io
