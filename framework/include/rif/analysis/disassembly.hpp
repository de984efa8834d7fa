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

/// One removal to infinity of a plan, with the parts it leaves behind.
struct RemovalStep {
  /// The move (in the plan it came from).
  const DisassemblyMove* move = nullptr;
  /// Per part: 1 when it moves in this step.
  std::vector<char> moving;
  /// The parts that stay behind and could be in the way: those still together with the moving
  /// group when it leaves (a group taken out earlier is a cluster of its own, so only its own
  /// members can be in the way of the moves that take it apart), in increasing order.
  std::vector<std::size_t> staying;
};

/// The removals to infinity of `plan` over `part_count` parts, in order; partial moves
/// (distance set) and moves naming a part index out of range are skipped.
std::vector<RemovalStep> removal_steps(const DisassemblyPlan& plan, std::size_t part_count);

/// Straight-line removal to infinity for a joint-level assembly. A group that leaves whole must
/// come apart as well: its own moves follow once the rest is apart (relative to the group).
DisassemblyPlan plan_disassembly(const Assembly& assembly);

/// The same straight-line removal for solids given as unions of boxes in one world frame (one
/// list per part, e.g. part solids with their joints placed in a design): a group leaves along
/// d when the boxes of its parts, swept to infinity along d, meet no box of a part that stays,
/// where boxes meet when their intersection is thicker than `tolerance` on all three axes (so
/// that parts touching face to face slide along each other). No joint model is used: a tenon
/// holds its partner by its geometry alone.
DisassemblyPlan plan_disassembly(const std::vector<std::vector<Box>>& solids, Length tolerance);

struct VoxelPlanOptions {
  /// Give up ("not_found") after visiting this many configurations in all.
  std::size_t max_states = 1'000'000;
};

/// Multi-step translations of parts and groups for a voxel assembly.
DisassemblyPlan plan_disassembly(const VoxelAssembly& assembly, const VoxelPlanOptions& options = {});

}  // namespace rif
