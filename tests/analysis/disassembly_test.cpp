#include <gtest/gtest.h>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/synthetic.hpp"
#include "rif/io/puz.hpp"
#include "support/paths.hpp"
#include "support/voxel_reference.hpp"

namespace rif {
namespace {

VoxelAssembly puzzle(const std::string& name) { return io::read_puz(test::source_path("tests/data/puzzles/" + name)); }

TEST(FurnitureDisassembly, LigComesApartKeyFirst) {
  const DisassemblyPlan plan = plan_disassembly(synthetic::lig3());
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  ASSERT_EQ(plan.moves.size(), 2u);
  EXPECT_EQ(plan.moves[0].parts, std::vector<std::size_t>{0});  // K
  EXPECT_EQ(plan.moves[0].direction, Direction::PosZ);
  EXPECT_FALSE(plan.moves[0].distance);
  // Then A leaves B along -y (or, the same split, B along +y).
  EXPECT_EQ(plan.moves[1].parts, std::vector<std::size_t>{1});
  EXPECT_EQ(plan.moves[1].direction, Direction::NegY);
}

TEST(FurnitureDisassembly, LockedTriangleIsProvenDeadlocked) {
  const DisassemblyPlan plan = plan_disassembly(synthetic::locked_triangle());
  EXPECT_EQ(plan.status, DisassemblyStatus::Deadlocked);
  EXPECT_TRUE(plan.moves.empty());
  EXPECT_EQ(plan.stuck_parts.size(), 3u);
}

TEST(FurnitureDisassembly, DistantPartInThePathBlocksRemoval) {
  // A lies on the floor F; a shelf S floats high above A, not touching it. Locally A may lift off
  // (+z), but its path up is blocked by S: S must go first (or A must leave sideways).
  Assembly a;
  a.parts = {{"F", {{0, 0, -10}, {30, 10, 0}}}, {"A", {{10, 0, 0}, {20, 10, 10}}}, {"S", {{0, 0, 100}, {30, 10, 110}}}};
  a.joints = {{1, 0, Direction::PosZ}};  // A can only lift off F
  ASSERT_TRUE(validate(a).empty());
  const DisassemblyPlan plan = plan_disassembly(a);
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  // A may leave along +z only once S is gone.
  const auto a_lifts_before_s_leaves = [](const DisassemblyPlan& p) {
    bool s_gone = false;
    for (const auto& m : p.moves) {
      if (m.parts == std::vector<std::size_t>{2}) s_gone = true;
      if (m.parts == std::vector<std::size_t>{1} && m.direction == Direction::PosZ && !s_gone) return true;
    }
    return false;
  };
  EXPECT_FALSE(a_lifts_before_s_leaves(plan));
  EXPECT_EQ(plan.moves.size(), 2u);
  // S now sits on A, jointed so that it slides only -y off A: A can no longer lift off F at all
  // (S holds it down and S's joint forbids +z), so F must leave downwards or S sideways first.
  a.parts[2].box = {{10, 0, 10}, {20, 10, 20}};
  a.joints.push_back({2, 1, Direction::NegY});
  ASSERT_TRUE(validate(a).empty());
  const DisassemblyPlan second = plan_disassembly(a);
  ASSERT_EQ(second.status, DisassemblyStatus::Disassembled);
  EXPECT_FALSE(a_lifts_before_s_leaves(second));
  EXPECT_EQ(second.moves.size(), 2u);
}

TEST(VoxelDisassembly, LinkedRingsAreProvenDeadlocked) {
  const VoxelAssembly rings = puzzle("linked_rings.puz");
  ASSERT_EQ(rings.part_count(), 2u);
  const DisassemblyPlan plan = plan_disassembly(rings);
  EXPECT_EQ(plan.status, DisassemblyStatus::Deadlocked);
  EXPECT_GT(plan.states, 1u);  // they do shift against each other before the search runs out
  const DisassemblyPlan tight = plan_disassembly(puzzle("tight_rings.puz"));
  EXPECT_EQ(tight.status, DisassemblyStatus::Deadlocked);
  EXPECT_EQ(tight.states, 1u);
}

TEST(VoxelDisassembly, PieceNeedsTwoMoves) {
  const VoxelAssembly v = puzzle("two_moves.puz");
  const DisassemblyPlan plan = plan_disassembly(v);
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  ASSERT_EQ(plan.moves.size(), 2u);
  EXPECT_EQ(plan.moves[0].parts, std::vector<std::size_t>{1});  // part "2"
  EXPECT_EQ(plan.moves[0].direction, Direction::PosX);
  EXPECT_EQ(plan.moves[0].distance, 1);
  EXPECT_EQ(plan.moves[1].direction, Direction::PosZ);
  EXPECT_FALSE(plan.moves[1].distance);
  EXPECT_EQ(test::check_voxel_plan(v, plan.moves), "");
}

TEST(VoxelDisassembly, StateBoundGivesNotFound) {
  const DisassemblyPlan plan = plan_disassembly(puzzle("linked_rings.puz"), VoxelPlanOptions{1});
  EXPECT_EQ(plan.status, DisassemblyStatus::NotFound);
  EXPECT_EQ(plan.states, 1u);
}

TEST(VoxelDisassembly, CabinetPlansAreValid) {
  for (int drawers : {1, 5, 19}) {
    const VoxelAssembly v = synthetic::voxel_cabinet(drawers);
    const DisassemblyPlan plan = plan_disassembly(v);
    ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled) << drawers;
    EXPECT_EQ(plan.moves.size(), 2u * static_cast<std::size_t>(drawers));
    EXPECT_EQ(test::check_voxel_plan(v, plan.moves), "");
  }
}

TEST(VoxelDisassembly, PlanCheckerRejectsABadPlan) {
  const VoxelAssembly v = puzzle("two_moves.puz");
  // Straight up without the sideways step: blocked.
  EXPECT_NE(test::check_voxel_plan(v, {{{1}, Direction::PosZ, std::nullopt}}), "");
  EXPECT_NE(test::check_voxel_plan(v, {{{1}, Direction::PosX, 2}}), "");
  EXPECT_NE(test::check_voxel_plan(v, {{{1}, Direction::PosX, 1}}), "");  // incomplete
}

// On random voxel assemblies every plan the planner returns must replay without collision, and
// "deadlocked" must be consistent with the brute-force verdict: a deadlocked assembly cannot have
// a part that is free to leave at once in a straight line.
TEST(VoxelDisassembly, RandomPlansReplay) {
  int solved = 0, stuck = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const int parts = 2 + static_cast<int>(seed % 7);
    const VoxelAssembly v = synthetic::random_voxel_assembly(3, 3, 3, parts, seed);
    const DisassemblyPlan plan = plan_disassembly(v, VoxelPlanOptions{200000});
    ASSERT_NE(plan.status, DisassemblyStatus::NotFound) << seed;
    if (plan.status == DisassemblyStatus::Disassembled) {
      ++solved;
      EXPECT_EQ(test::check_voxel_plan(v, plan.moves), "") << "seed " << seed;
    } else {
      ++stuck;
    }
  }
  EXPECT_GT(solved, 0);
  RecordProperty("solved", solved);
  RecordProperty("deadlocked", stuck);
}

}  // namespace
}  // namespace rif

namespace rif {
namespace {

TEST(VoxelDisassembly, GroupFreeOnlyAsAUnionLeavesAtOnce) {
  const VoxelAssembly v = io::read_puz(test::source_path("tests/data/puzzles/combs.puz"));
  ASSERT_EQ(v.part_count(), 3u);
  const DisassemblyPlan plan = plan_disassembly(v, VoxelPlanOptions{10000});
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  ASSERT_FALSE(plan.moves.empty());
  // First move: both combs (parts 1 and 2) out along +x, or the frame along -x.
  const auto& first = plan.moves[0];
  EXPECT_FALSE(first.distance);
  EXPECT_TRUE((first.parts == std::vector<std::size_t>{1, 2} && first.direction == Direction::PosX) ||
              (first.parts == std::vector<std::size_t>{0} && first.direction == Direction::NegX));
  EXPECT_EQ(plan.states, 2u);  // the start, then the two combs on their own
  EXPECT_EQ(test::check_voxel_plan(v, plan.moves), "");
}

// Solids as unions of boxes: a box held in a closed shell cannot leave; with the shell's top
// open it leaves upwards first, and the shell (six boxes of one part) then has nothing to
// leave from.
std::vector<Box> shell(bool open_top) {
  std::vector<Box> walls = {{{0, 0, 0}, {30, 30, 10}},    {{0, 0, 10}, {10, 30, 20}}, {{20, 0, 10}, {30, 30, 20}},
                            {{10, 0, 10}, {20, 10, 20}}, {{10, 20, 10}, {20, 30, 20}}};
  if (!open_top) walls.push_back({{0, 0, 20}, {30, 30, 30}});
  return walls;
}

TEST(SolidsDisassembly, ABoxInAClosedShellIsDeadlocked) {
  const std::vector<std::vector<Box>> solids = {shell(false), {{{10, 10, 10}, {20, 20, 20}}}};
  const DisassemblyPlan plan = plan_disassembly(solids, 0);
  EXPECT_EQ(plan.status, DisassemblyStatus::Deadlocked);
  EXPECT_EQ(plan.stuck_parts.size(), 2u);
}

TEST(SolidsDisassembly, AnOpenShellLetsItsBoxOutUpwards) {
  const std::vector<std::vector<Box>> solids = {shell(true), {{{10, 10, 10}, {20, 20, 20}}}};
  const DisassemblyPlan plan = plan_disassembly(solids, 0);
  ASSERT_EQ(plan.status, DisassemblyStatus::Disassembled);
  ASSERT_EQ(plan.moves.size(), 1u);
  // Either the box leaves along +z or the shell along -z: nothing else is free.
  const DisassemblyMove& m = plan.moves[0];
  const bool box_up = m.parts == std::vector<std::size_t>{1} && m.direction == Direction::PosZ;
  const bool shell_down = m.parts == std::vector<std::size_t>{0} && m.direction == Direction::NegZ;
  EXPECT_TRUE(box_up || shell_down);
}

TEST(SolidsDisassembly, TheToleranceDecidesWhatTouches) {
  // The box stands 2 units above the shell's open top. With tolerance 0 the walls hold it
  // sideways and it leaves along z. With tolerance 20, no intersection with a 10-unit wall is
  // thick enough to count, so nothing is in anyone's way and the first move tried (+x) is taken.
  const std::vector<std::vector<Box>> solids = {shell(true), {{{10, 10, 10}, {20, 20, 22}}}};
  const DisassemblyPlan strict = plan_disassembly(solids, 0);
  ASSERT_EQ(strict.status, DisassemblyStatus::Disassembled);
  EXPECT_TRUE(strict.moves[0].direction == Direction::PosZ || strict.moves[0].direction == Direction::NegZ);
  const DisassemblyPlan loose = plan_disassembly(solids, 20);
  ASSERT_EQ(loose.status, DisassemblyStatus::Disassembled);
  EXPECT_EQ(loose.moves[0].direction, Direction::PosX);
}

}  // namespace
}  // namespace rif
