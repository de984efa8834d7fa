#pragma once
// Hand-made decompositions and plans for the solids tests: parts and cages given in mm, merged
// joint locations as the decomposer computes them, and a plan from a chosen free direction per
// subgraph (every pose here is a translation, so a part's direction is its world direction).

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/joint_type.hpp"
#include "support/decomposition_fixtures.hpp"
#include "support/fixtures.hpp"

namespace rif::solids_test {

using test::box;
using test::mm;

struct Builder {
  Decomposition d;

  // A part of extent (sx, sy, sz) mm; returns its index.
  std::size_t part(double sx, double sy, double sz) {
    test::add_part(d, sx, sy, sz);
    return d.parts.size() - 1;
  }

  // A new design; returns its index.
  std::size_t design(const std::string& name) {
    test::add_design(d, name);
    return d.designs.size() - 1;
  }

  // A cage of `design` at `b` filled by `part` turned by `r`.
  void cage(std::size_t design, const std::string& label, const Box& b, std::size_t part, const Rotation& r = {}) {
    test::add_cage(d, design, label, b, part, r);
  }

  // Fills the parts' joint locations and returns the decomposition.
  Decomposition done() {
    test::fill_joint_locations(d);
    return d;
  }
};

// A plan on `d` with `catalog`: for each subgraph the first solution for which `prefer` (if
// given) holds of its first half joint's direction, else its first solution.
inline JointPlan plan_for(const Decomposition& d, const std::vector<JointCatalogEntry>& catalog,
                          std::optional<Direction> prefer_first = std::nullopt) {
  JointGraphModel model = build_joint_graph(d, catalog);
  std::vector<DirectionCode> codes(model.half_joints.size(), -1);
  for (const JointSubgraph& sub : model.subgraphs) {
    EXPECT_FALSE(sub.solutions.empty()) << "a subgraph has no direction the catalog allows";
    if (sub.solutions.empty()) continue;
    std::size_t pick = 0;
    if (prefer_first) {
      for (std::size_t s = 0; s < sub.solutions.size(); ++s)
        if (sub.solutions[s][0] == *prefer_first) {
          pick = s;
          break;
        }
    }
    for (std::size_t t = 0; t < sub.half_joints.size(); ++t)
      codes[sub.half_joints[t].value] = static_cast<DirectionCode>(index(sub.solutions[pick][t]));
  }
  return make_joint_plan(d, std::move(model), codes, catalog);
}

// Two parts in one design, A at `a` and B at `b` (mm boxes already in units).
inline Decomposition pair_of(const Box& a, const Box& b) {
  Builder k;
  const Vec3i sa = a.size(), sb = b.size();
  k.d.parts.push_back({});
  k.d.parts.back().id = PartId(0);
  k.d.parts.back().name = "P1";
  k.d.parts.back().size = sa;
  k.d.parts.push_back({});
  k.d.parts.back().id = PartId(1);
  k.d.parts.back().name = "P2";
  k.d.parts.back().size = sb;
  const std::size_t design = k.design("pair");
  k.cage(design, "a", a, 0);
  k.cage(design, "b", b, 1);
  return k.done();
}

// "table": a leg P1 (40 x 40 x 300 mm) standing on the floor under a top P2 (200 x 200 x 20).
// "tall": the same leg and top standing on a base plate P3 (200 x 200 x 20), so the leg's
// bottom end meets the plate's top face. The leg's bottom half joint is used in "tall" only;
// in "table" its face is on the floor.
inline Decomposition leg_on_the_ground() {
  Builder k;
  const std::size_t leg = k.part(40, 40, 300);
  const std::size_t top = k.part(200, 200, 20);
  const std::size_t plate = k.part(200, 200, 20);
  const std::size_t table = k.design("table");
  k.cage(table, "leg", box(80, 80, 0, 120, 120, 300), leg);
  k.cage(table, "top", box(0, 0, 300, 200, 200, 320), top);
  const std::size_t tall = k.design("tall");
  k.cage(tall, "plate", box(0, 0, 0, 200, 200, 20), plate);
  k.cage(tall, "leg", box(80, 80, 20, 120, 120, 320), leg);
  k.cage(tall, "top", box(0, 0, 320, 200, 200, 340), top);
  return k.done();
}

}  // namespace rif::solids_test
