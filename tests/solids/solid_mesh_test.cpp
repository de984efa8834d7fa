// The CSG meshes of rif/geometry/solid_mesh.hpp and the exact box solids of
// rif/model/part_solids.hpp on hand-computed cases: closed and manifold, exact volumes, the
// Nef fallback on a non-manifold result, the manifold check's refusals, and make_box_solid
// against a point-by-point definition of (base ∪ adds) \ removes.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "rif/geometry/solid_mesh.hpp"
#include "rif/model/part_solids.hpp"
#include "support/fixtures.hpp"

namespace rif {
namespace {

using test::box;
using test::mm;

// Cubic mm to cubic micrometres, exactly.
constexpr Int128 mm3(Int128 v) { return v * 1'000'000'000; }

bool all_integer(const TriangleMesh& m) {
  for (const auto& p : m.vertices)
    for (double x : p)
      if (x != std::floor(x)) return false;
  return true;
}

bool inside_closed(const Box& b, const std::array<double, 3>& p) {
  for (int ax = 0; ax < 3; ++ax)
    if (p[static_cast<std::size_t>(ax)] < double(b.min[ax]) || p[static_cast<std::size_t>(ax)] > double(b.max[ax]))
      return false;
  return true;
}

TEST(SolidMesh, PlainBox) {
  const Box b = box(0, 0, 0, 40, 40, 100);
  SolidMeshReport report;
  const TriangleMesh m = box_with_cutters(b, {}, {}, &report);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(report.corefinements, 0u);
  EXPECT_TRUE(is_closed_manifold(m));
  ASSERT_TRUE(exact_mesh_volume(m).has_value());
  EXPECT_EQ(*exact_mesh_volume(m), mm3(40 * 40 * 100));
  EXPECT_EQ(m, box_mesh(b));
}

TEST(SolidMesh, TenonAndMortiseByHand) {
  // 40 x 40 x 100 mm, a 20 x 20 x 20 tenon on top, a 10 x 30 x 30 mortise in the bottom:
  // 160000 + 8000 - 9000 = 159000 mm³.
  const Box base = box(0, 0, 0, 40, 40, 100);
  const std::vector<Box> adds = {box(10, 10, 100, 30, 30, 120)};
  const std::vector<Box> removes = {box(5, 5, 0, 15, 35, 30)};
  SolidMeshReport report;
  const TriangleMesh m = box_with_cutters(base, adds, removes, &report);
  EXPECT_FALSE(report.nef_fallback);
  EXPECT_EQ(report.corefinements, 2u);  // one union, one difference
  EXPECT_TRUE(is_closed_manifold(m));
  EXPECT_TRUE(all_integer(m));
  ASSERT_TRUE(exact_mesh_volume(m).has_value());
  EXPECT_EQ(*exact_mesh_volume(m), mm3(159000));
  EXPECT_GT(mesh_volume(m), 0);  // outward
  const BoxSolid s = make_box_solid(base, adds, removes);
  EXPECT_EQ(s.volume(), mm3(159000));
  EXPECT_EQ(s.bounds(), box(0, 0, 0, 40, 40, 120));
  // Every vertex lies on the solid's boundary region: inside the bounds.
  for (const auto& p : m.vertices) EXPECT_TRUE(inside_closed(s.bounds(), p));
}

TEST(SolidMesh, OverlappingAndSeparateCuttersAreMergedFirst) {
  // A dovetail-like socket (neck and a wider head that overlap) and a separate hole, plus two
  // tenons on opposite ends: each group is one mesh, so still one union and one difference
  // besides the merge of the two overlapping boxes.
  const Box base = box(0, 0, 0, 100, 40, 40);
  const std::vector<Box> adds = {box(-10, 10, 10, 0, 30, 30), box(100, 15, 15, 110, 25, 25)};
  const std::vector<Box> removes = {box(20, 10, 30, 40, 30, 40), box(15, 5, 20, 45, 35, 31), box(70, 10, 10, 80, 30, 40)};
  SolidMeshReport report;
  const TriangleMesh m = box_with_cutters(base, adds, removes, &report);
  EXPECT_FALSE(report.nef_fallback);
  EXPECT_EQ(report.corefinements, 3u);
  EXPECT_TRUE(is_closed_manifold(m));
  // By hand: 160000 + 4000 + 1000 - (4000 + 30*30*11 - 20*20*1) - 6000 = 160000 + 5000 - 13500 - 6000.
  const Int128 expected = mm3(160000 + 4000 + 1000 - (4000 + 9900 - 400) - 6000);
  EXPECT_EQ(*exact_mesh_volume(m), expected);
  EXPECT_EQ(make_box_solid(base, adds, removes).volume(), expected);
}

TEST(SolidMesh, PocketsMeetingAlongAnEdgeFallBackToNef) {
  // Two square holes through a plate touch along one vertical edge: the result has a
  // non-manifold edge, which a Surface_mesh cannot hold, so corefinement refuses.
  const Box base = box(0, 0, 0, 60, 60, 10);
  const std::vector<Box> removes = {box(10, 10, 0, 30, 30, 10), box(30, 30, 0, 50, 50, 10)};
  SolidMeshReport report;
  const TriangleMesh m = box_with_cutters(base, {}, removes, &report);
  EXPECT_TRUE(report.nef_fallback);
  ASSERT_FALSE(m.triangles.empty());
  ASSERT_TRUE(exact_mesh_volume(m).has_value());
  EXPECT_EQ(*exact_mesh_volume(m), mm3(60 * 60 * 10 - 2 * 20 * 20 * 10));
  EXPECT_EQ(make_box_solid(base, {}, removes).volume(), mm3(60 * 60 * 10 - 2 * 20 * 20 * 10));
}

TEST(SolidMesh, IgnoresFlatCuttersAndRejectsAFlatBase) {
  const Box base = box(0, 0, 0, 10, 10, 10);
  const std::vector<Box> flat = {box(0, 0, 10, 10, 10, 10)};
  EXPECT_EQ(box_with_cutters(base, flat, flat), box_mesh(base));
  EXPECT_THROW(box_with_cutters(box(0, 0, 0, 10, 10, 0), {}, {}), std::invalid_argument);
}

TEST(MeshChecks, RefusesOpenFlippedAndPinchedMeshes) {
  const TriangleMesh cube = box_mesh(box(0, 0, 0, 1, 1, 1));
  EXPECT_TRUE(is_closed_manifold(cube));
  EXPECT_FALSE(is_closed_manifold(TriangleMesh{}));

  TriangleMesh open = cube;
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed_manifold(open));

  TriangleMesh flipped = cube;
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  EXPECT_FALSE(is_closed_manifold(flipped));

  // Two cubes sharing one corner vertex (index-merged): every edge is fine, the vertex is not.
  TriangleMesh pinched = cube;
  const TriangleMesh other = box_mesh(box(1, 1, 1, 2, 2, 2));
  std::vector<std::uint32_t> map(8);
  for (std::uint32_t i = 0; i < 8; ++i) {
    if (i == 0) {
      map[i] = 7;  // other's min corner is cube's max corner
      continue;
    }
    map[i] = static_cast<std::uint32_t>(pinched.vertices.size());
    pinched.vertices.push_back(other.vertices[i]);
  }
  for (const auto& t : other.triangles) pinched.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  EXPECT_FALSE(is_closed_manifold(pinched));
  // Kept apart, the two cubes are two closed components: fine.
  TriangleMesh apart = cube;
  for (const auto& p : other.vertices) apart.vertices.push_back(p);
  for (const auto& t : other.triangles) apart.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  EXPECT_TRUE(is_closed_manifold(apart));

  TriangleMesh bad_index = cube;
  bad_index.triangles[0][0] = 99;
  EXPECT_FALSE(is_closed_manifold(bad_index));
}

TEST(MeshChecks, VolumeSignAndTransforms) {
  const TriangleMesh cube = box_mesh(box(0, 0, 0, 2, 3, 4));
  EXPECT_DOUBLE_EQ(mesh_volume(cube), double(mm3(24)));
  TriangleMesh inward = cube;
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  EXPECT_DOUBLE_EQ(mesh_volume(inward), -double(mm3(24)));
  // Non-integer coordinates: no exact volume, the double one still right.
  TriangleMesh half = cube;
  for (auto& p : half.vertices) p[0] *= 0.5000001;
  EXPECT_FALSE(exact_mesh_volume(half).has_value());
  EXPECT_NEAR(mesh_volume(half), double(mm3(24)) * 0.5000001, 1.0);
  // A quarter turn about z and a shift: same volume, still outward, box moved where expected.
  const Transform t{Rotation::about_axis(2, 1), {mm(10), 0, 0}};
  const TriangleMesh moved = transformed(cube, t);
  EXPECT_TRUE(is_closed_manifold(moved));
  EXPECT_EQ(*exact_mesh_volume(moved), mm3(24));
  const BoundsD b = mesh_bounds(moved);
  const Box expected = t.apply(box(0, 0, 0, 2, 3, 4));
  for (int ax = 0; ax < 3; ++ax) {
    EXPECT_EQ(b.min[static_cast<std::size_t>(ax)], double(expected.min[ax]));
    EXPECT_EQ(b.max[static_cast<std::size_t>(ax)], double(expected.max[ax]));
  }
}

// make_box_solid against the definition, on random boxes of a coarse grid: a cell centre is in
// the solid iff it is in the base or an add and in no remove; the boxes are disjoint.
TEST(BoxSolid, MatchesTheDefinitionOnRandomCutters) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-3, 12);
  const auto random_box = [&] {
    int a[3], b[3];
    for (int ax = 0; ax < 3; ++ax) {
      a[ax] = coord(rng);
      b[ax] = coord(rng);
      if (a[ax] > b[ax]) std::swap(a[ax], b[ax]);
      if (a[ax] == b[ax]) ++b[ax];
    }
    return box(a[0], a[1], a[2], b[0], b[1], b[2]);
  };
  for (int trial = 0; trial < 40; ++trial) {
    const Box base = box(0, 0, 0, 10, 8, 6);
    std::vector<Box> adds, removes;
    for (int i = 0; i < 3; ++i) adds.push_back(random_box());
    for (int i = 0; i < 4; ++i) removes.push_back(random_box());
    const BoxSolid s = make_box_solid(base, adds, removes);
    Int128 cells = 0;
    for (int z = -3; z < 13; ++z)
      for (int y = -3; y < 13; ++y)
        for (int x = -3; x < 13; ++x) {
          const std::array<double, 3> c{double(mm(x + 0.5)), double(mm(y + 0.5)), double(mm(z + 0.5))};
          bool in = inside_closed(base, c);
          for (const Box& a : adds) in = in || inside_closed(a, c);
          for (const Box& r : removes) in = in && !inside_closed(r, c);
          int covered = 0;
          for (const Box& b : s.boxes) covered += inside_closed(b, c) ? 1 : 0;
          ASSERT_EQ(covered, in ? 1 : 0) << "trial " << trial << " cell " << x << "," << y << "," << z;
          cells += in ? 1 : 0;
        }
    EXPECT_EQ(s.volume(), mm3(cells));
    for (std::size_t i = 0; i < s.boxes.size(); ++i) {
      EXPECT_TRUE(s.boxes[i].is_proper());
      for (std::size_t j = i + 1; j < s.boxes.size(); ++j) EXPECT_FALSE(s.boxes[i].overlaps_interior(s.boxes[j]));
    }
  }
}

TEST(BoxSolid, MergesIntoFewBoxesAndMeasuresOverlaps) {
  // A plain box stays one box; a box cut through by a slot is two.
  EXPECT_EQ(make_box_solid(box(0, 0, 0, 10, 10, 10), {}, {}).boxes.size(), 1u);
  const std::vector<Box> slot = {box(4, -1, -1, 6, 11, 11)};
  const BoxSolid two = make_box_solid(box(0, 0, 0, 10, 10, 10), {}, slot);
  EXPECT_EQ(two.boxes.size(), 2u);
  EXPECT_EQ(two.volume(), mm3(800));
  EXPECT_TRUE(make_box_solid(box(0, 0, 0, 10, 10, 0), {}, {}).boxes.empty());
  EXPECT_EQ(make_box_solid(box(0, 0, 0, 10, 10, 0), {}, {}).bounds(), Box{});

  const BoxSolid a = make_box_solid(box(0, 0, 0, 10, 10, 10), {}, {});
  const BoxSolid touching = make_box_solid(box(10, 0, 0, 20, 10, 10), {}, {});
  const BoxSolid overlapping = make_box_solid(box(8, 2, 0, 20, 10, 10), {}, {});
  EXPECT_EQ(overlap_volume(a, touching), 0);
  EXPECT_EQ(overlap_volume(a, overlapping), mm3(2 * 8 * 10));
  EXPECT_EQ(overlap_volume(two, overlapping), mm3(2 * 8 * 10));  // the slot is at x 4..6
  const Transform t{Rotation::about_axis(0, 1), {0, mm(5), 0}};
  EXPECT_EQ(transformed(two, t).volume(), two.volume());
}

}  // namespace
}  // namespace rif
