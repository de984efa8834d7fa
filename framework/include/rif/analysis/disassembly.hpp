#pragma once
/// @file Disassembly planning.
///
/// - Furniture (joint-level assemblies): parts and groups leave along straight lines, to
///   infinity. Removal along d is blocked by anything in the swept path and by joints whose free
///   direction is not d. Removing parts only ever frees others, so taking out any removable
///   group at each step is complete: the planner answers "disassembled" or proves "deadlocked".
/// - Voxel puzzles: parts and groups translate cell by cell, possibly several times and in
///   different directions before a group comes free (BurrTools' model). Breadth-first search
///   over relative configurations, bounded by a number of states; a separated group is then
///   planned on its own. "deadlocked" means every reachable configuration was visited.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rif/analysis/voxel.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/model/model.hpp"

namespace rif {

/// One move of a plan: `parts` translate together along `direction`, by `distance` cells (a
/// partial move of a voxel puzzle) or out to infinity (distance empty).
struct DisassemblyMove {
  std::vector<std::size_t> parts;
  Direction direction = Direction::PosZ;
  std::optional<int> distance;
};

enum class DisassemblyStatus {
  Disassembled,  ///< `moves` takes every part away.
  Deadlocked,    ///< proven: the search visited every reachable configuration.
  NotFound,      ///< the state bound was reached first.
};

/// "disassembled", "deadlocked", "not_found".
std::string_view to_string(DisassemblyStatus status);

struct DisassemblyPlan {
  DisassemblyStatus status = DisassemblyStatus::NotFound;
  /// Configurations visited (furniture: groups removed plus the final state).
  std::size_t states = 0;
  /// The moves, in order; on failure, the moves that did succeed before it got stuck.
  std::vector<DisassemblyMove> moves;
  /// On failure, the parts that could not be separated further.
  std::vector<std::size_t> stuck_parts;
};

/// Straight-line removal to infinity for a joint-level assembly. A group that leaves whole must
/// come apart as well: its own moves follow once the rest is apart (relative to the group).
DisassemblyPlan plan_disassembly(const Assembly& assembly);

struct VoxelPlanOptions {
  /// Give up ("not_found") after visiting this many configurations in all.
  std::size_t max_states = 1'000'000;
};

/// Multi-step translations of parts and groups for a voxel assembly.
DisassemblyPlan plan_disassembly(const VoxelAssembly& assembly, const VoxelPlanOptions& options = {});

}  // namespace rif
