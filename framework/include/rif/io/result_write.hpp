#pragma once
/// @file Writing `OUT/result.json` (format "rif-result/1", DESIGN.md section 5) from the
/// artifact "plan": the common parts with their half joints (d_{i,j}, type, role, region), and
/// per design the placements (T_{k,i} as rotation + translation, world = R * local + t), the
/// joints, the keys, the co-construction LIGs and the disassembly order; plus the
/// co-construction tree and the run's figures. Lengths in mm. `rif analyze OUT/result.json`
/// reads it back (rif/io/result_json.hpp) and judges every design again.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rif/model/joint_plan.hpp"
#include "rif/pipeline/pipeline.hpp"

namespace rif::io {

/// What the result file says besides the plan.
struct ResultInfo {
  /// The experiment file (absolute path).
  std::string config;
  /// The seed used.
  std::uint64_t seed = 0;
  /// Seconds per stage.
  std::vector<pipeline::StageTiming> timings;
  /// Per part (PartId order), its mesh file relative to OUT ("parts/P1.stl"), or empty.
  std::vector<std::string> part_meshes;
};

/// The document (ordered keys, stable output: the same plan gives the same bytes).
nlohmann::ordered_json result_json(const JointPlan& plan, const ResultInfo& info);

/// Writes result_json to `path` atomically.
void write_result_json(const std::string& path, const JointPlan& plan, const ResultInfo& info);

}  // namespace rif::io
