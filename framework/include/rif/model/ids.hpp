#pragma once
/// @file Strong integer ids, so that a PartId can never be passed where a HalfJointId is meant.

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace rif {

/// A dense index (0, 1, 2, ...) tagged with what it indexes.
template <class Tag>
struct StrongId {
  using value_type = std::uint32_t;
  static constexpr value_type kInvalid = std::numeric_limits<value_type>::max();

  value_type value = kInvalid;

  constexpr StrongId() = default;
  constexpr explicit StrongId(value_type v) : value(v) {}
  constexpr bool valid() const { return value != kInvalid; }
  constexpr auto operator<=>(const StrongId&) const = default;
};

using PartId = StrongId<struct PartTag>;            ///< A common part (shared by designs).
using HalfJointId = StrongId<struct HalfJointTag>;  ///< A half joint on a common part.
using DesignId = StrongId<struct DesignTag>;        ///< An input design.
using CageId = StrongId<struct CageTag>;            ///< A cage (box) of one design.
using InstanceId = StrongId<struct InstanceTag>;    ///< One placed instance of a part in a design.

}  // namespace rif

template <class Tag>
struct std::hash<rif::StrongId<Tag>> {
  std::size_t operator()(const rif::StrongId<Tag>& id) const noexcept {
    return std::hash<std::uint32_t>{}(id.value);
  }
};
