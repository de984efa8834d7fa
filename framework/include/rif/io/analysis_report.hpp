#pragma once
/// @file One analysis of an assembly (keys, verdict per direction, disassembly plan) and its
/// renderings: the text `rif analyze` prints and the JSON object of DESIGN.md section 5.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/interlocking.hpp"

namespace rif::io {

/// Everything `rif analyze` says about one assembly, with part names resolved.
struct AnalysisReport {
  std::string name;
  std::vector<std::string> part_names;
  InterlockingReport interlocking;
  DisassemblyPlan disassembly;
  /// Keys a planner claimed (empty when none were given) and whether the assembly is interlocking
  /// with exactly those keys.
  std::vector<std::size_t> declared_keys;
  bool interlocking_with_declared_keys = false;
};

/// Analyzes a joint-level assembly (validated by the caller).
AnalysisReport analyze(const Assembly& assembly);
/// Analyzes a voxel assembly with the given search bound.
AnalysisReport analyze(const VoxelAssembly& assembly, const VoxelPlanOptions& options);

/// The JSON object (keys in this order): name, parts, keys, interlocking, movable, disassembly{status, states, moves}.
nlohmann::ordered_json to_json(const AnalysisReport& report);
/// Human-readable text, several lines, ending in a newline.
std::string to_text(const AnalysisReport& report);

}  // namespace rif::io
