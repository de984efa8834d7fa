#pragma once
/// @file `joints.dowel`: pegs across a contact, in a checkerboard: the contact rectangle is cut
/// into four quadrants along its two axes, and in two diagonal quadrants A carries a peg into a
/// hole in B while in the other two B carries a peg into a hole in A. Each peg is the central
/// `peg_proportion` of its quadrant on both axes and reaches `depth_fraction` of the partner's
/// thickness along the normal; its hole is the peg grown by `clearance`, clipped to the part.
/// The pegs hold the parts against every motion but straight apart, so A's single free
/// direction is -normal. Both parts get the same kind of geometry (a genderless joint): where a
/// half joint meets itself on a mirrored instance of its part (two cupboard sides face to face),
/// the pattern on each is the same in the part's own frame, which a tenon and its mortise, or a
/// tail and its socket, can never be.

#include <optional>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_type.hpp"

namespace rif::plugins::joints {

/// The joint type `joints.dowel` (see the file comment).
class Dowel : public JointType {
 public:
  /// The type's options.
  struct Options {
    /// Peg size as a fraction of its quadrant on each contact axis (0 < p < 1).
    double peg_proportion = 0.5;
    /// Peg length as a fraction of the partner's thickness along the normal (0 < d < 1).
    double depth_fraction = 0.5;
    /// Gap between peg and hole (mm, >= 0).
    double clearance = 0.1;
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A joint type with these options.
  explicit Dowel(Options options) : options_(options) {}
  /// {-normal} at every face contact.
  std::vector<Direction> free_directions(const JointContext& ctx) const override;
  /// Four pegs (Add, role Tenon) and their holes (Remove, role Mortise), two of each per part.
  std::vector<Cutter> cutters(const JointContext& ctx, Direction free_of_a) const override;
  // No swapped_cutters: both parts carry pegs already, so exchanging the roles moves nothing off
  // a face (the default answers nullopt), and a half joint that meets itself must keep one
  // pattern on every instance.

 private:
  Options options_;
};

}  // namespace rif::plugins::joints
