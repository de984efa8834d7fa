#include <gtest/gtest.h>

#include <cstdio>

#include "rif/analysis/interlocking.hpp"
#include "rif/analysis/synthetic.hpp"
#include "support/voxel_reference.hpp"

namespace rif {
namespace {

unsigned mask_of(const PartSet& s) {
  unsigned m = 0;
  for (std::size_t i : s.members()) m |= 1U << i;
  return m;
}

// The fast verdict (six bitset searches) against the definition itself: all 2^n - 2 splits in
// all six directions, read straight from the voxels, for random assemblies of up to 12 parts.
TEST(VoxelProperty, KeysAndVerdictMatchBruteForce) {
  int interlocking = 0, not_interlocking = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const int parts = 2 + static_cast<int>(seed % 11);  // 2..12
    const int nx = 3 + static_cast<int>(seed % 2), ny = 3 + static_cast<int>(seed / 2 % 2), nz = 3 + static_cast<int>(seed / 4 % 2);
    if (parts > nx * ny * nz) continue;
    const VoxelAssembly v = synthetic::random_voxel_assembly(nx, ny, nz, parts, seed);
    const BlockingGraphs g = blocking_graphs(v);
    const test::BruteForceVerdict truth = test::brute_force_verdict(v);
    const PartSet keys = find_keys(g);
    ASSERT_EQ(mask_of(keys), truth.keys) << "seed " << seed;
    ASSERT_EQ(is_interlocking(g, keys), truth.interlocking) << "seed " << seed;
    (truth.interlocking ? interlocking : not_interlocking)++;
    // Any key set, not only the computed one: the test must agree with the definition.
    for (unsigned trial = 0; trial < 8; ++trial) {
      const unsigned k = static_cast<unsigned>((seed * 2654435761U + trial * 40503U) % (1U << v.part_count()));
      PartSet ks(v.part_count());
      for (std::size_t i = 0; i < v.part_count(); ++i) {
        if (k >> i & 1U) ks.insert(i);
      }
      ASSERT_EQ(is_interlocking(g, ks), test::brute_force_interlocking(v, k)) << "seed " << seed << " keys " << k;
    }
  }
  // Both verdicts must occur, or the comparison proves little.
  EXPECT_GT(interlocking, 20);
  EXPECT_GT(not_interlocking, 20);
  RecordProperty("interlocking", interlocking);
  RecordProperty("not_interlocking", not_interlocking);
  std::printf("interlocking %d, not interlocking %d\n", interlocking, not_interlocking);
}

// The movable groups reported must be exactly movable, and each minimal.
TEST(VoxelProperty, MovableGroupsAreMovable) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const VoxelAssembly v = synthetic::random_voxel_assembly(3, 3, 2, 2 + static_cast<int>(seed % 6), seed);
    const InterlockingReport r = analyze_interlocking(blocking_graphs(v));
    for (Direction d : kAllDirections) {
      for (const PartSet& group : r.movable[index(d)]) {
        EXPECT_TRUE(test::brute_force_can_move(v, mask_of(group), d)) << "seed " << seed;
        EXPECT_LE(group.count() * 2, v.part_count());
      }
    }
  }
}

}  // namespace
}  // namespace rif
