#pragma once
/// @file The six principal directions +x -x +y -y +z -z (z is up), the only directions in which
/// rif's parts translate and its joints slide.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "rif/geometry/vec.hpp"

namespace rif {

/// One of the six principal axes. The numeric value is a dense index 0..5 usable in arrays;
/// opposite directions differ only in the lowest bit.
enum class Direction : std::uint8_t { PosX = 0, NegX = 1, PosY = 2, NegY = 3, PosZ = 4, NegZ = 5 };

inline constexpr int kDirectionCount = 6;

/// All six directions in index order (+x -x +y -y +z -z).
inline constexpr std::array<Direction, 6> kAllDirections = {
    Direction::PosX, Direction::NegX, Direction::PosY,
    Direction::NegY, Direction::PosZ, Direction::NegZ};

/// Dense index 0..5.
constexpr int index(Direction d) { return static_cast<int>(d); }
/// The direction with index i (0..5).
constexpr Direction direction_from_index(int i) { return static_cast<Direction>(i); }
/// -d.
constexpr Direction opposite(Direction d) { return static_cast<Direction>(index(d) ^ 1); }
/// Axis 0 (x), 1 (y) or 2 (z).
constexpr int axis(Direction d) { return index(d) >> 1; }
/// +1 or -1.
constexpr int sign(Direction d) { return (index(d) & 1) ? -1 : 1; }
/// The direction along `axis` with the given sign (+1 / -1).
constexpr Direction make_direction(int axis, int sign) {
  return static_cast<Direction>(axis * 2 + (sign < 0 ? 1 : 0));
}
/// Unit vector of d.
constexpr Vec3i unit(Direction d) {
  Vec3i v;
  v[axis(d)] = sign(d);
  return v;
}

/// "+x", "-x", ... "-z".
std::string_view to_string(Direction d);
/// Parses "+x" ... "-z" (also "x" for "+x"); nullopt on anything else.
std::optional<Direction> parse_direction(std::string_view text);

}  // namespace rif
