#pragma once
/// @file `joints.bridle`: a T-bridle. One part ends on the side of the other (the "end part"
/// and the "face part", as in rif::end_and_face); the end part's end is forked: two cheeks reach
/// into the face part, one on each side of it across its thickness axis w, and the face part is
/// notched to receive them, keeping a central tongue of `tenon_proportion` of its thickness
/// between the cheeks.
///
/// It applies where the face part is flush with the contact rectangle on both sides along w (so
/// the cheeks can wrap it) and runs past it on both sides along the other contact axis t (so the
/// notches have shoulders that stop sliding along t). The cheeks then hold the tongue across w,
/// the shoulders hold the cheeks along t, the notch floors stop pushing in: A's only free
/// direction is -normal (pull the fork off the tongue). At an L corner the notches would open
/// along t, so it is not offered there.
///
/// This type lives in its own folder and touches nothing else: adding a joint type is one
/// plugin folder.

#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_type.hpp"

namespace rif::plugins::joints {

/// The joint type `joints.bridle` (see the file comment).
class Bridle : public JointType {
 public:
  /// The type's options.
  struct Options {
    /// The face part's tongue between the cheeks, as a fraction of its thickness across the
    /// fork (0 < p < 1); each cheek takes (1 - p) / 2.
    double tenon_proportion = 1.0 / 3.0;
    /// Gap around each cheek in its notch (mm, >= 0).
    double clearance = 0.1;
    /// Cheek length as a fraction of the face part's thickness along the normal (0 < d <= 1).
    double depth_fraction = 1.0;
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A joint type with these options.
  explicit Bridle(Options options) : options_(options) {}
  /// {-normal} where it applies (see the file comment), {} otherwise.
  std::vector<Direction> free_directions(const JointContext& ctx) const override;
  /// The two cheeks (Add to the end part, role Other) and their notches (Remove from the face
  /// part, role Other).
  std::vector<Cutter> cutters(const JointContext& ctx, Direction free_of_a) const override;

 private:
  // The contact-axis index of the fork's axis w, or -1 when the type does not apply.
  static int fork_axis(const JointContext& ctx);
  Options options_;
};

}  // namespace rif::plugins::joints
