#pragma once
/// @file The 24 proper rotations of the cube (signed permutation matrices with determinant +1) and
/// rigid transforms built from them: the only poses a rif part can take in a design.

#include <array>
#include <string>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/vec.hpp"

namespace rif {

/// A rotation that maps the principal axes onto principal axes: a signed permutation matrix with
/// determinant +1. Stored as its 3x3 integer matrix, row-major.
class Rotation {
 public:
  /// The identity.
  constexpr Rotation() : m_{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}} {}
  /// From a matrix; throws std::invalid_argument unless it is a signed permutation with det +1.
  static Rotation from_matrix(const std::array<std::array<int, 3>, 3>& m);
  /// All 24 rotations, identity first, in a fixed order.
  static const std::array<Rotation, 24>& all();
  /// The quarter turn (+90 degrees, right-handed) about an axis (0, 1, 2) applied `turns` times.
  static Rotation about_axis(int axis, int turns);

  Vec3i apply(const Vec3i& v) const;
  Direction apply(Direction d) const;
  /// The image of a box: the box spanned by the rotated corners.
  Box apply(const Box& b) const;
  /// this * other (apply other first).
  Rotation operator*(const Rotation& other) const;
  Rotation inverse() const;
  int at(int row, int col) const { return m_[row][col]; }
  const std::array<std::array<int, 3>, 3>& matrix() const { return m_; }
  bool operator==(const Rotation&) const = default;

 private:
  std::array<std::array<int, 3>, 3> m_;
};

/// world = rotation * local + translation.
struct Transform {
  Rotation rotation;
  Vec3i translation;

  Vec3i apply(const Vec3i& v) const { return rotation.apply(v) + translation; }
  Direction apply(Direction d) const { return rotation.apply(d); }
  Box apply(const Box& b) const { return rotation.apply(b).translated(translation); }
  /// this * other (apply other first).
  Transform operator*(const Transform& other) const;
  Transform inverse() const;
  bool operator==(const Transform&) const = default;
};

}  // namespace rif
