#pragma once
/// @file `joints.dovetail`: a stopped sliding dovetail. A carries a tail that runs along a
/// contact axis t; B carries the matching socket (groove). The tail widens with depth at
/// `slope` (1:6 is 0.1667) so A cannot be pulled off along -normal, its sides are walled by B
/// across the other contact axis w, and the socket is stopped short of the rectangle's far end,
/// so the tail slides out one way only: along d (a direction of axis t) towards the end where the
/// groove opens out of B. The groove can open only where B does not run past the contact
/// rectangle on that side, so the candidates are the tangent directions d with B flush on the d
/// side; none where B surrounds the contact (e.g. a leg in the middle of a seat).
///
/// The tail is given as axis-aligned boxes: a neck (width `tenon_proportion` of the rectangle
/// across w, the first half of the depth) and a head (the width the slope gives at full depth,
/// the second half), a stepped stand-in for the sloped flanks that locks the same directions.
/// A candidate is refused when the head, with its clearance, would not fit inside the
/// rectangle across w.

#include <optional>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_type.hpp"

namespace rif::plugins::joints {

/// The joint type `joints.dovetail` (see the file comment).
class Dovetail : public JointType {
 public:
  /// The type's options.
  struct Options {
    /// Width of the tail's neck as a fraction of the contact rectangle across the slide
    /// (0 < p < 1); the stop at the closed end is (1 - p) / 2 of the rectangle's length.
    double tenon_proportion = 1.0 / 3.0;
    /// Gap between tail and socket (mm, >= 0).
    double clearance = 0.1;
    /// Flank slope as a ratio, width gained per side per unit depth (0 < s < 1; 1:6 = 0.1667).
    double slope = 1.0 / 6.0;
    /// Tail depth as a fraction of the smaller of B's thickness along the normal and the
    /// rectangle's width across the slide (0 < d < 1).
    double depth_fraction = 0.5;
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A joint type with these options.
  explicit Dovetail(Options options) : options_(options) {}
  /// See the file comment.
  std::vector<Direction> free_directions(const JointContext& ctx) const override;
  /// The tail's neck and head (Add to A, role Tail) and their socket (Remove from B, role Socket).
  std::vector<Cutter> cutters(const JointContext& ctx, Direction free_of_a) const override;

 private:
  // The tail boxes (neck, head) for sliding out along d, or nullopt when they do not fit.
  std::optional<std::vector<Box>> tail(const JointContext& ctx, Direction d) const;
  Options options_;
};

}  // namespace rif::plugins::joints
