// A classic interlocking voxel puzzle, the six-piece burr ("Chinese cross"), and variants of it,
// written by tools/reference/make_burr.py (see there for the geometry and how the notches were
// chosen). The properties asserted here were derived by hand from the geometry and confirmed by
// the independent Python checker tools/reference/puz_check.py.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/io/puz.hpp"
#include "support/paths.hpp"
#include "support/voxel_reference.hpp"

namespace rif {
namespace {

VoxelAssembly puzzle(const std::string& name) { return io::read_puz(test::source_path("tests/data/puzzles/" + name)); }

unsigned mask_of(const PartSet& s) {
  unsigned m = 0;
  for (std::size_t i : s.members()) m |= 1U << i;
  return m;
}

std::size_t part_named(const VoxelAssembly& v, const std::string& name) {
  for (std::size_t i = 0; i < v.part_count(); ++i) {
    if (v.name(i) == name) return i;
  }
  ADD_FAILURE() << "no part " << name;
  return 0;
}

std::set<Vec3i> cells_of(const VoxelAssembly& v, std::size_t part) {
  return {v.cells()[part].begin(), v.cells()[part].end()};
}

std::string describe(const VoxelAssembly& v, const std::vector<DisassemblyMove>& moves) {
  std::string out;
  for (const DisassemblyMove& m : moves) {
    out += "{";
    for (std::size_t p : m.parts) out += v.name(p) + " ";
    out += std::string(to_string(m.direction)) + " " + (m.distance ? std::to_string(*m.distance) : "out") + "} ";
  }
  return out;
}

// Which moves are removals (distance empty).
std::vector<std::size_t> removals(const std::vector<DisassemblyMove>& moves) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (!moves[i].distance) out.push_back(i);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The solid burr: stick 1 is a plain 2x2x6 stick (the unnotched key), the other five are
// notched so that all 56 central cells are filled.

TEST(ClassicPuzzle, SolidBurrGeometry) {
  const VoxelAssembly v = puzzle("burr_solid.puz");
  ASSERT_EQ(v.part_count(), 6u);
  EXPECT_EQ(v.nx(), 6);
  EXPECT_EQ(v.ny(), 6);
  EXPECT_EQ(v.nz(), 6);
  std::size_t cells = 0;
  for (std::size_t p = 0; p < 6; ++p) {
    EXPECT_EQ(v.name(p), std::to_string(p + 1));
    cells += v.cells()[p].size();
    // Every piece stays within its own uncut 2x2x6 stick.
    const int run = static_cast<int>(p / 2);  // 1, 2 along x; 3, 4 along y; 5, 6 along z
    for (const Vec3i& c : v.cells()[p]) {
      for (int a = 0; a < 3; ++a) {
        if (a == run) continue;
        const int lo = (a == (run + 2) % 3) ? (p % 2 == 0 ? 1 : 3) : 2;
        EXPECT_GE(c[a], lo) << "part " << p + 1;
        EXPECT_LT(c[a], lo + 2) << "part " << p + 1;
      }
    }
  }
  // Solid: 6 sticks of 24 cells, less the 40 overlaps of the crossing = 104 cells, and the
  // central 4x4x4 region full except its 8 corners (which no stick passes through).
  EXPECT_EQ(cells, 104u);
  int central = 0;
  for (int x = 1; x < 5; ++x) {
    for (int y = 1; y < 5; ++y) {
      for (int z = 1; z < 5; ++z) central += v.at(x, y, z) >= 0;
    }
  }
  EXPECT_EQ(central, 56);
  // The key stick is unnotched: the full 2x2x6 stick.
  EXPECT_EQ(v.cells()[part_named(v, "1")].size(), 24u);
}

TEST(ClassicPuzzle, SolidBurrHasOneKeyAndInterlocks) {
  const VoxelAssembly v = puzzle("burr_solid.puz");
  const BlockingGraphs g = blocking_graphs(v);
  const std::size_t key = part_named(v, "1");
  const PartSet keys = find_keys(g);
  EXPECT_EQ(keys, PartSet(6, {key}));
  EXPECT_TRUE(is_interlocking(g, keys));
  // Only the key moves, and only along its own axis (it is fenced in by the four crossing
  // sticks in y and z); it is interlocking with that key and with no smaller key set.
  const InterlockingReport r = analyze_interlocking(g);
  EXPECT_TRUE(r.interlocking);
  for (Direction d : kAllDirections) {
    const bool along_x = axis(d) == 0;
    ASSERT_EQ(r.movable[index(d)].size(), along_x ? 1u : 0u) << to_string(d);
    if (along_x) {
      EXPECT_EQ(r.movable[index(d)][0], PartSet(6, {key})) << to_string(d);
    }
  }
  EXPECT_FALSE(is_interlocking(g, PartSet(6)));
  // The brute force over all 62 splits in six directions agrees.
  const test::BruteForceVerdict truth = test::brute_force_verdict(v);
  EXPECT_EQ(truth.keys, mask_of(keys));
  EXPECT_TRUE(truth.interlocking);
  EXPECT_TRUE(test::brute_force_can_move(v, 1U << key, Direction::PosX));
  EXPECT_TRUE(test::brute_force_can_move(v, 1U << key, Direction::NegX));
}

TEST(ClassicPuzzle, SolidBurrComesApartKeyFirst) {
  const VoxelAssembly v = puzzle("burr_solid.puz");
  const DisassemblyPlan plan = plan_disassembly(v);
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  EXPECT_EQ(test::check_voxel_plan(v, plan.moves), "") << describe(v, plan.moves);
  // Level 1: the unnotched key slides straight out along x, nothing needs to move first.
  ASSERT_FALSE(plan.moves.empty());
  EXPECT_EQ(plan.moves[0].parts, std::vector<std::size_t>{part_named(v, "1")}) << describe(v, plan.moves);
  EXPECT_EQ(axis(plan.moves[0].direction), 0);
  EXPECT_FALSE(plan.moves[0].distance);
  // Six pieces: five removals. After the key, no piece or group of the other five can leave at
  // once (stick 3 must first drop into the room the key left), so at least one partial move
  // comes before the second removal. Seven moves in all is the fewest possible (puz_check.py
  // --fewest-moves, an exhaustive search over every order of separations), e.g.: the key leaves;
  // 3 drops and leaves; 6 leaves; 5 shifts and leaves; 2 and 4 part.
  const std::vector<std::size_t> out = removals(plan.moves);
  EXPECT_EQ(out.size(), 5u);
  ASSERT_GE(out.size(), 2u);
  EXPECT_GE(out[1], 2u) << describe(v, plan.moves);
  EXPECT_GE(plan.moves.size(), 7u) << describe(v, plan.moves);
}

TEST(ClassicPuzzle, SolidBurrRemainderHasLevelTwo) {
  // The five notched sticks alone, as the key leaves them: nothing can leave at once; stick 3
  // may drop (-z, one or two cells, into the key's room) or stick 6 rise (+z), and only after
  // stick 3's drop can something leave (3 itself along -x, or 3 with 6). Level 2.
  const VoxelAssembly full = puzzle("burr_solid.puz");
  std::vector<int> labels(6 * 6 * 6, 0);
  for (std::size_t p = 0; p < full.part_count(); ++p) {
    if (full.name(p) == "1") continue;
    for (const Vec3i& c : full.cells()[p]) labels[static_cast<std::size_t>(c.x + 6 * (c.y + 6 * c.z))] = std::stoi(full.name(p));
  }
  const VoxelAssembly rest = VoxelAssembly::from_labels(6, 6, 6, labels);
  const DisassemblyPlan plan = plan_disassembly(rest);
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  EXPECT_EQ(test::check_voxel_plan(rest, plan.moves), "");
  const std::vector<std::size_t> out = removals(plan.moves);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0], 1u) << describe(rest, plan.moves);  // one partial move, then a removal
  EXPECT_EQ(plan.moves[0].parts, std::vector<std::size_t>{part_named(rest, "3")}) << describe(rest, plan.moves);
  EXPECT_EQ(plan.moves[0].direction, Direction::NegZ);
  EXPECT_TRUE(plan.moves[0].distance == 1 || plan.moves[0].distance == 2);
}

// ---------------------------------------------------------------------------------------------
// The variant: the same burr with a hook cell at each end of the key.

TEST(ClassicPuzzle, HookedKeyLocksTheBurrSolid) {
  const VoxelAssembly v = puzzle("burr_solid_hooked.puz");
  const VoxelAssembly original = puzzle("burr_solid.puz");
  ASSERT_EQ(v.part_count(), 6u);
  // Same burr, two more cells on the key, just outside the frame at its two ends.
  const std::size_t key = part_named(v, "1");
  for (std::size_t p = 0; p < 6; ++p) {
    std::set<Vec3i> expected = cells_of(original, p);
    if (p == key) {
      expected.insert(Vec3i{0, 1, 2});
      expected.insert(Vec3i{5, 1, 2});
    }
    EXPECT_EQ(cells_of(v, p), expected) << "part " << p + 1;
  }
  // The hooks face sticks 3 and 4 (the ends of the key's x slide).
  EXPECT_EQ(v.at(1, 1, 2), static_cast<int>(part_named(v, "3")));
  EXPECT_EQ(v.at(4, 1, 2), static_cast<int>(part_named(v, "4")));
  const BlockingGraphs g = blocking_graphs(v);
  // Added cells only add edges to the blocking graphs; the key's slide along x was the only split
  // that could happen, and the hooks stop it: no key, every split blocked, locked solid.
  const PartSet keys = find_keys(g);
  EXPECT_TRUE(keys.empty());
  EXPECT_TRUE(is_interlocking(g, keys));
  const InterlockingReport r = analyze_interlocking(g);
  for (Direction d : kAllDirections) {
    EXPECT_TRUE(r.movable[index(d)].empty()) << to_string(d);
    // Locked solid: every part reaches every other in every G(d).
    EXPECT_EQ(reachable(g, d, 0), PartSet::full(6)) << to_string(d);
  }
  const test::BruteForceVerdict truth = test::brute_force_verdict(v);
  EXPECT_EQ(truth.keys, 0u);
  EXPECT_TRUE(truth.interlocking);
  // Nothing can move at all: the planner proves it in the first configuration.
  const DisassemblyPlan plan = plan_disassembly(v);
  EXPECT_EQ(plan.status, DisassemblyStatus::Deadlocked);
  EXPECT_EQ(plan.states, 1u);
  EXPECT_TRUE(plan.moves.empty());
}

// ---------------------------------------------------------------------------------------------
// A holey burr of level 6: the same six sticks with 8 of the 32 shared cells left empty.

TEST(ClassicPuzzle, HoleyBurrHasOneKeyAndInterlocks) {
  const VoxelAssembly v = puzzle("burr_holey.puz");
  ASSERT_EQ(v.part_count(), 6u);
  std::size_t cells = 0;
  for (const auto& c : v.cells()) cells += c.size();
  EXPECT_EQ(cells, 96u);  // 104 of the solid burr less 8 empty notch cells
  const BlockingGraphs g = blocking_graphs(v);
  const std::size_t key = part_named(v, "1");
  const PartSet keys = find_keys(g);
  EXPECT_EQ(keys, PartSet(6, {key}));
  EXPECT_TRUE(is_interlocking(g, keys));
  const InterlockingReport r = analyze_interlocking(g);
  for (Direction d : kAllDirections) {
    // The key's only freedom at first: +x, by one cell.
    ASSERT_EQ(r.movable[index(d)].size(), d == Direction::PosX ? 1u : 0u) << to_string(d);
  }
  EXPECT_EQ(r.movable[index(Direction::PosX)][0], PartSet(6, {key}));
  const test::BruteForceVerdict truth = test::brute_force_verdict(v);
  EXPECT_EQ(truth.keys, mask_of(keys));
  EXPECT_TRUE(truth.interlocking);
}

TEST(ClassicPuzzle, HoleyBurrHasLevelSix) {
  const VoxelAssembly v = puzzle("burr_holey.puz");
  const DisassemblyPlan plan = plan_disassembly(v);
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  EXPECT_EQ(test::check_voxel_plan(v, plan.moves), "") << describe(v, plan.moves);
  // Level 6. The first five moves are forced (each of them is the only move that does not undo
  // the one before): the key slides one cell along +x (the only freedom at first: stick 5 is one
  // cell ahead of it), then 4 shifts +y, 6 shifts +x, and the group {2, 4, 6} shifts +y and then
  // +z, each by one cell. Only then can anything leave: stick 3 alone, or {1, 5}, or {2, 4, 6}.
  // The search is breadth-first in moves, so this is also the shortest start (puz_check.py, which
  // moves any group in one move, finds the same level).
  const std::vector<std::size_t> out = removals(plan.moves);
  ASSERT_EQ(out.size(), 5u) << describe(v, plan.moves);
  EXPECT_EQ(out[0], 5u) << describe(v, plan.moves);
  ASSERT_GE(plan.moves.size(), 6u);
  const auto parts = [&](std::initializer_list<const char*> names) {
    std::vector<std::size_t> out;
    for (const char* n : names) out.push_back(part_named(v, n));
    return out;
  };
  // A move of a group along d is the move of the rest along -d: accept either name.
  const auto same_move = [&](const DisassemblyMove& m, std::vector<std::size_t> group, Direction d) {
    std::vector<std::size_t> rest;
    for (std::size_t p = 0; p < 6; ++p) {
      if (std::find(group.begin(), group.end(), p) == group.end()) rest.push_back(p);
    }
    std::vector<std::size_t> moved = m.parts;
    std::sort(moved.begin(), moved.end());
    return m.distance == 1 && ((moved == group && m.direction == d) || (moved == rest && m.direction == opposite(d)));
  };
  const std::string plan_text = describe(v, plan.moves);
  EXPECT_TRUE(same_move(plan.moves[0], parts({"1"}), Direction::PosX)) << plan_text;
  EXPECT_TRUE(same_move(plan.moves[1], parts({"4"}), Direction::PosY)) << plan_text;
  EXPECT_TRUE(same_move(plan.moves[2], parts({"6"}), Direction::PosX)) << plan_text;
  EXPECT_TRUE(same_move(plan.moves[3], parts({"2", "4", "6"}), Direction::PosY)) << plan_text;
  EXPECT_TRUE(same_move(plan.moves[4], parts({"2", "4", "6"}), Direction::PosZ)) << plan_text;
  std::vector<std::size_t> first_out = plan.moves[5].parts;
  std::sort(first_out.begin(), first_out.end());
  const std::vector<std::vector<std::size_t>> can_leave = {parts({"3"}), parts({"1", "2", "4", "5", "6"}), parts({"1", "5"}),
                                                           parts({"2", "3", "4", "6"}), parts({"2", "4", "6"}), parts({"1", "3", "5"})};
  EXPECT_NE(std::find(can_leave.begin(), can_leave.end(), first_out), can_leave.end()) << plan_text;
}

}  // namespace
}  // namespace rif
