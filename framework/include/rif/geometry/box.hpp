#pragma once
/// @file Axis-aligned boxes with integer corners: cages, parts and joint regions are all boxes.

#include <optional>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "rif/geometry/direction.hpp"
#include "rif/geometry/vec.hpp"

namespace rif {

/// An axis-aligned box [min, max] with integer corners. A box is proper when min < max on every
/// axis; boxes that are flat on one axis are used for contact rectangles.
struct Box {
  Vec3i min;
  Vec3i max;

  /// max - min.
  constexpr Vec3i size() const { return max - min; }
  /// True when min < max on every axis.
  constexpr bool is_proper() const { return min.x < max.x && min.y < max.y && min.z < max.z; }
  /// Volume (0 for flat boxes). Callers keep boxes small enough not to overflow 64 bits.
  Length volume() const;
  /// True when the open interiors intersect (touching faces do not count).
  bool overlaps_interior(const Box& other) const;
  /// The smallest box containing both.
  Box united(const Box& other) const;
  /// The common part of both (improper when they share no volume).
  Box intersected(const Box& other) const;
  /// True when the common part is thicker than `tolerance` on every axis (with tolerance 0,
  /// overlaps_interior): intersections no thicker than it count as touching.
  bool overlaps_by_more_than(const Box& other, Length tolerance) const;
  /// This box grown by `length` (>= 0) on its d side: the space it sweeps moving that far along d.
  Box extended(Direction d, Length length) const;
  /// This box grown by `length` on every side.
  Box grown(Length length) const { return {min - Vec3i{length, length, length}, max + Vec3i{length, length, length}}; }
  /// This box moved by t.
  Box translated(const Vec3i& t) const { return {min + t, max + t}; }
  constexpr auto operator<=>(const Box&) const = default;
};

/// A face contact between two proper boxes: they touch on a rectangle of positive area.
struct BoxContact {
  /// Normal of the contact pointing from the first box to the second.
  Direction normal;
  /// The contact rectangle (flat along the normal's axis).
  Box rectangle;
};

/// The face contact from a to b, if the boxes touch on a patch of positive area and do not
/// overlap. Boxes that share only an edge or a corner are not in contact.
std::optional<BoxContact> face_contact(const Box& a, const Box& b);

/// One face contact among a list of boxes: boxes `a` < `b` (positions), as face_contact(a, b).
struct IndexedContact {
  /// The box with the smaller position.
  std::size_t a = 0;
  /// The other.
  std::size_t b = 0;
  /// face_contact(boxes[a], boxes[b]).
  BoxContact contact;
};

/// Every face contact among `boxes`, ordered by (a, b): what testing face_contact on every pair
/// gives, found by matching faces that lie on one plane, so that the cost grows with the
/// number of boxes times the number of boxes sharing a plane rather than with its square.
std::vector<IndexedContact> face_contacts(const std::vector<Box>& boxes);

/// Every pair (a, b), a < b by position, of `boxes` whose projections along `axis` (0, 1, 2)
/// share interior points: the pairs where one box may lie in the other's swept path along +axis
/// or -axis (in_swept_path is false for every other pair). Ordered by (a, b). Found through a
/// grid over the other two axes, so that the cost grows with the pairs found rather than with
/// the square of the number of boxes.
std::vector<std::pair<std::size_t, std::size_t>> overlapping_projections(const std::vector<Box>& boxes, int axis);

/// True when moving `moving` along d by any positive distance (up to infinity) makes its interior
/// meet the interior of `obstacle`: the obstacle lies in the swept path.
bool in_swept_path(const Box& moving, Direction d, const Box& obstacle);

/// Area-based intersection over union of two flat patches lying on the same plane: the extent
/// along `flat_axis` is ignored. 0 when either has no area.
double patch_iou(const Box& a, const Box& b, int flat_axis);

/// "[[x0, y0, z0], [x1, y1, z1]]".
std::string to_string(const Box& b);

}  // namespace rif
