#pragma once
/// @file `joints.halved`: halved (lap) joints. Cages touch but do not overlap, so a halving is
/// made by swapping material across the contact. Two cases, derived from which part runs past
/// the contact rectangle where (JointContext::a_past / b_past):
///
/// - Side by side (the two boards share a thickness axis w in the contact plane: both are flush
///   with the rectangle on both sides along w, e.g. a rail butting into the side of another of
///   the same height). The lap slab on each side of the contact (depth `depth_fraction` of the
///   thinner part's thickness along the normal n) is halved across w: for A's free direction
///   s*w, A's lap takes the s half of B's slab and B's lap takes the -s half of A's slab. A then
///   leaves along s*w (perpendicular to both boards' faces); -s*w is blocked by B's material
///   under A's lap and +n by B. Plain laps would also slide apart along -n (nothing stands
///   behind a lap that touches the contact), so the lap lying in the part without shoulders
///   along t is stepped like a dovetail: a neck of half the width along t near the contact, a
///   full-width head deeper, held by the host's material beside the neck. Along
///   the other contact axis t a lap is held only by shoulders, so the case needs one part to run
///   past the rectangle on both sides along t (a T or a crossing). At an L corner (each part
///   past on at most one side along t) a corner lap also slides along t, so it is not offered.
///   Candidates: {+w, -w} (the two choices of the paper's Fig. 10).
/// - Stacked (neither part ends on the contact, e.g. two sticks crossing one over the other):
///   the part that does not run past on both sides along some contact axis v pushes a lap block
///   (the slab of depth `depth_fraction` of the host's thickness; the whole rectangle along v,
///   its central half along the other axis) into a pocket of the part that does (B preferred),
///   walled on all four sides; the only
///   way apart is along the normal, so the candidate is {-n}.
///
/// Elsewhere (e.g. a leg ending in the middle of a seat) the type does not apply.

#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_type.hpp"

namespace rif::plugins::joints {

/// The joint type `joints.halved` (see the file comment).
class Halved : public JointType {
 public:
  /// The type's options.
  struct Options {
    /// Gap around each lap in the pocket that receives it (mm, >= 0).
    double clearance = 0.1;
    /// Lap depth across the contact as a fraction of a thickness along the normal (0 < d < 1;
    /// below 1 so that material stays behind each lap).
    double depth_fraction = 0.5;
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A joint type with these options.
  explicit Halved(Options options) : options_(options) {}
  /// See the file comment.
  std::vector<Direction> free_directions(const JointContext& ctx) const override;
  /// Laps (Add, role Lap) and the pockets receiving them (Remove, role Lap).
  std::vector<Cutter> cutters(const JointContext& ctx, Direction free_of_a) const override;

 private:
  Options options_;
};

}  // namespace rif::plugins::joints
