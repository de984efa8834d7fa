#pragma once
/// @file Integer 3-vectors. All lengths in rif are integers (micrometres by convention), so that
/// "same dimensions" is an exact comparison and box contacts are decided without tolerances.

#include <compare>
#include <cstdint>
#include <string>

namespace rif {

/// A length in integer units (1 unit = 1 micrometre unless a config says otherwise).
using Length = std::int64_t;

/// Micrometres per millimetre: the conversion used by every reader and writer of mm files.
inline constexpr Length kUnitsPerMm = 1000;

/// An integer point or vector in 3D.
struct Vec3i {
  Length x = 0;
  Length y = 0;
  Length z = 0;

  /// Component by axis index 0, 1, 2 (x, y, z).
  constexpr Length operator[](int axis) const { return axis == 0 ? x : (axis == 1 ? y : z); }
  constexpr Length& operator[](int axis) { return axis == 0 ? x : (axis == 1 ? y : z); }

  constexpr Vec3i operator+(const Vec3i& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3i operator-(const Vec3i& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3i operator-() const { return {-x, -y, -z}; }
  constexpr Vec3i operator*(Length s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3i& operator+=(const Vec3i& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr auto operator<=>(const Vec3i&) const = default;
};

/// "[x, y, z]".
std::string to_string(const Vec3i& v);

}  // namespace rif
