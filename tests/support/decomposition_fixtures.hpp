#pragma once
/// @file Hand-made decompositions for tests: parts by size, designs, and cages filled by a part
/// in a given pose (the translation puts the part on the cage's box).

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "rif/model/decomposition.hpp"
#include "support/fixtures.hpp"

namespace rif::test {

/// Adds part P<n+1> of extent (sx, sy, sz) mm.
inline void add_part(Decomposition& d, double sx, double sy, double sz) {
  DecompositionPart p;
  p.id = PartId(static_cast<PartId::value_type>(d.parts.size()));
  p.name = "P" + std::to_string(d.parts.size() + 1);
  p.size = {mm(sx), mm(sy), mm(sz)};
  d.parts.push_back(p);
}

/// Fills every part's merged joint locations from the cages (what the decomposer's
/// post-processing leaves in DecompositionPart::joints).
inline void fill_joint_locations(Decomposition& d) {
  const auto locations = joint_locations(d);
  for (std::size_t p = 0; p < d.parts.size(); ++p) d.parts[p].joints = locations[p];
}

/// Adds an empty design.
inline void add_design(Decomposition& d, const std::string& name) {
  d.designs.push_back(DecomposedDesign{});
  d.designs.back().design = name;
}

/// Adds to `design` a cage `label` on box `b`, filled by `part` under rotation `r`; its
/// candidate poses are every rotation that maps the part's extent onto the box's. Records a test
/// failure when the part does not fit the box in that pose.
inline void add_cage(Decomposition& d, std::size_t design, const std::string& label, const Box& b, std::size_t part,
                     const Rotation& r = Rotation()) {
  DecomposedDesign& dd = d.designs[design];
  DecomposedCage c;
  c.id = CageId(static_cast<CageId::value_type>(dd.cages.size()));
  c.label = label;
  c.box = b;
  c.origin = c.id;
  c.reference = b;
  c.part = PartId(static_cast<PartId::value_type>(part));
  const Vec3i size = d.parts[part].size;
  const Box rotated = r.apply(Box{{0, 0, 0}, size});
  c.pose = Transform{r, b.min - rotated.min};
  EXPECT_EQ(c.pose.apply(Box{{0, 0, 0}, size}), b) << label;
  for (const Rotation& q : Rotation::all()) {
    const Vec3i m = q.apply(size);
    if (Vec3i{std::abs(m.x), std::abs(m.y), std::abs(m.z)} == b.size()) c.candidate_poses.push_back(q);
  }
  dd.cages.push_back(c);
  std::vector<DesignId>& uses = d.parts[part].designs;
  const DesignId id(static_cast<DesignId::value_type>(design));
  if (uses.empty() || uses.back() != id) uses.push_back(id);
}

/// The same for the last design added.
inline void add_cage(Decomposition& d, const std::string& label, const Box& b, std::size_t part,
                     const Rotation& r = Rotation()) {
  add_cage(d, d.designs.size() - 1, label, b, part, r);
}

}  // namespace rif::test
