#pragma once
/// @file `joints.mortise_tenon`: where one part ends on the contact (JointContext::a_ends or
/// b_ends: a T such as a leg under a seat, an L, or two ends butted), that "end part" grows a
/// tenon (the central `tenon_proportion` of the contact rectangle on both contact axes, reaching
/// `depth_fraction` of the other part's thickness into it) and the other part gets a closed
/// mortise (the tenon grown by `clearance`, clipped to the part). The mortise is walled on all
/// four sides, so the only way out is straight back along the tenon: A's single free direction
/// is -normal. Where neither part ends (crossings, offsets) the type does not apply.

#include <optional>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_type.hpp"

namespace rif::plugins::joints {

/// The joint type `joints.mortise_tenon` (see the file comment).
class MortiseTenon : public JointType {
 public:
  /// The type's options.
  struct Options {
    /// Tenon size as a fraction of the contact rectangle on each contact axis (0 < p < 1).
    double tenon_proportion = 1.0 / 3.0;
    /// Gap between tenon and mortise walls (mm, >= 0); the mortise is this much larger.
    double clearance = 0.1;
    /// Tenon length as a fraction of the mortised part's thickness along the normal (0 < d <= 1;
    /// 1 is a through tenon).
    double depth_fraction = 0.5;
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A joint type with these options.
  explicit MortiseTenon(Options options) : options_(options) {}
  /// {-normal} where a part ends on the contact, {} otherwise.
  std::vector<Direction> free_directions(const JointContext& ctx) const override;
  /// The tenon (Add, role Tenon, on the end part) and its mortise (Remove, role Mortise, on the
  /// other part).
  std::vector<Cutter> cutters(const JointContext& ctx, Direction free_of_a) const override;
  /// The mirror image across the contact plane: the same tenon (clipped to the end part)
  /// stands on the other part and enters a mortise in the end part's end. Still walled on
  /// all four sides, so the free direction stays -normal.
  std::optional<std::vector<Cutter>> swapped_cutters(const JointContext& ctx, Direction free_of_a) const override;

 private:
  Options options_;
};

}  // namespace rif::plugins::joints
