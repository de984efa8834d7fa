#pragma once
/// @file Small generators of assemblies for tests and benchmarks (in the spirit of COLMAP's
/// synthetic.h). Every generator is deterministic given its arguments (and seed).

#include <cstdint>

#include "rif/analysis/voxel.hpp"
#include "rif/model/model.hpp"

namespace rif::synthetic {

/// The 3-part local interlocking group of Fu et al. 2015: parts A and B side by side, key K on
/// top of both. K slides off both along +z; A, relative to B, only along -y. Interlocking with
/// the single key K. With `flip_ab`, the A-B joint's free direction becomes -z (the same as A's
/// at its joint with K), which frees A as well: K is then no longer the only key.
/// Parts are, in order: K, A, B (10 mm cubes, K is 20 x 10 x 10 mm).
Assembly lig3(bool flip_ab = false);

/// Three pairwise-touching parts whose joints all let the "previous" part slide +z relative to
/// the next, around the cycle: no part or group can move, no key exists (locked solid).
Assembly locked_triangle();

/// rows x cols unit boxes in the xy plane (rows * cols even, >= 4). A Hamiltonian cycle through
/// the grid carries joints whose free direction is +z for each part relative to the next along
/// the cycle; the other contacts are plain. Every G(d) is then strongly connected: the worst case
/// of the interlocking test (all six searches reach every part).
Assembly locked_grid(int rows, int cols);

/// n unit boxes in a near-cubic 3D grid, every contact a joint with a random free direction
/// (perpendicular to the contact or pointing away), as a planner might produce mid-search.
Assembly random_joint_grid(std::size_t n, std::uint64_t seed);

/// A random voxel assembly: a nx*ny*nz grid split into `parts` connected pieces grown from random
/// seeds (every cell filled). Requires parts <= nx*ny*nz.
VoxelAssembly random_voxel_assembly(int nx, int ny, int nz, int parts, std::uint64_t seed);

/// A voxel cabinet: one frame part with `drawers` single-cell drawers, each in its own L-shaped
/// pocket, so each drawer comes out in two moves (+x by one cell, then +z out). drawers + 1 parts.
VoxelAssembly voxel_cabinet(int drawers);

}  // namespace rif::synthetic
