#pragma once
/// @file A design's disassembly as motion, for everything that shows it (the browser viewer,
/// the glTF animation, the pictures): the planned straight-line moves (DesignPlan::disassembly)
/// in order, each with how far its parts travel, and the exploded view, all per placement (a
/// part placed twice in a design, "P3" and "P3#2", moves twice).
///
/// The moves are taken as rif::removal_steps reads them: a move takes its parts out of the group
/// they are in (at first, the whole design), and a group that left whole is taken apart later
/// by its own moves, where it went. A move's parts travel along its world direction until their
/// box (the placed solids' bounds) clears the box of the group they leave, plus a margin. A part
/// is *gone* once nothing else is left with it: after the move that takes it out alone, or after
/// the move that takes away the last part it stood with. When the plan takes the design apart
/// completely, every part is gone after the last move.
///
/// ```cpp
/// const rif::render::DesignMotion m = rif::render::design_motion(plan.designs[0], bounds);
/// for (const rif::render::MotionStep& s : m.steps)   // s.offset: where s.placements go, mm
///   ...;
/// ```

#include <array>
#include <cstddef>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"

namespace rif::render {

/// A displacement or a point in mm (double: the motion is for showing, not for checking).
using Vec3d = std::array<double, 3>;

/// One move of the disassembly.
struct MotionStep {
  /// The placements that move (indices into DesignPlan::assembly.parts), increasing.
  std::vector<std::size_t> placements;
  /// The group they leave (the placements left together behind them), increasing.
  std::vector<std::size_t> staying;
  /// The world direction they move in.
  Direction direction = Direction::PosZ;
  /// How far they move, mm (along `direction`).
  double distance = 0;
  /// The placements that are gone once this move is done (see the file comment), increasing.
  std::vector<std::size_t> gone;
};

/// A design's disassembly as motion (see the file comment).
struct DesignMotion {
  /// The moves, in the plan's order.
  std::vector<MotionStep> steps;
  /// Per placement, where the exploded view puts it relative to its place, mm: the same moves
  /// with travels that just clear each group plus a smaller gap, all of them made.
  std::vector<Vec3d> exploded;
  /// True when every placement is gone after the last move (the plan takes the design apart).
  bool complete = false;
};

/// Margins of design_motion, as shares of the largest extent of the design's bounds.
struct MotionOptions {
  /// Travel past clearing the group left behind, in the disassembly.
  double travel_margin = 0.25;
  /// The same in the exploded view.
  double explode_gap = 0.08;
};

/// The motion of `design`'s disassembly; `bounds` gives each placement's world bounds (in
/// units, one per DesignPlan::assembly.parts entry: e.g. placement_bounds()). Moves naming a
/// placement out of range, and partial moves, are skipped.
DesignMotion design_motion(const DesignPlan& design, const std::vector<Box>& bounds, const MotionOptions& options = {});

/// Each placement's world bounds in design `design` of `plan`: its part's solid (with the
/// joints' added material) placed by its pose when `solids` is given, else its box.
std::vector<Box> placement_bounds(const JointPlan& plan, std::size_t design, const PartSolids* solids);

/// Where each placement is after the first `steps` moves of `motion` (offsets in mm, relative
/// to its place), for `count` placements.
std::vector<Vec3d> offsets_after(const DesignMotion& motion, std::size_t steps, std::size_t count);

/// The unit vector of a direction, as doubles.
Vec3d unit_vector(Direction d);

}  // namespace rif::render
