#pragma once
/// @file Reference implementations used to check the analyzer: written directly from the
/// definitions on voxels, sharing no code with rif's analysis module.

#include <string>
#include <vector>

#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/voxel.hpp"

namespace rif::test {

/// Whether the parts in `mask` (bit i = part i) can translate one cell along d without entering
/// a cell of another part: straight from the voxels.
bool brute_force_can_move(const VoxelAssembly& v, unsigned mask, Direction d);

struct BruteForceVerdict {
  unsigned keys = 0;          // bit i: part i can move alone in some direction
  bool interlocking = false;  // every movable split has a side made of keys only
};

/// Enumerates all 2^n - 2 splits in all six directions (n <= 20).
BruteForceVerdict brute_force_verdict(const VoxelAssembly& v);
/// Same, for a given key set.
bool brute_force_interlocking(const VoxelAssembly& v, unsigned keys);

/// Replays a plan cell by cell: every partial move must stay collision-free at each step within
/// the group of parts still together, every removal must have a clear path to infinity, and at
/// the end every part must stand alone. Returns "" when valid, else what went wrong.
std::string check_voxel_plan(const VoxelAssembly& v, const std::vector<DisassemblyMove>& moves);

}  // namespace rif::test
