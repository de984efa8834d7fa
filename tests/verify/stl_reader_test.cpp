// The STL reader of the geometric verifier: exact box recovery, ASCII = binary, and clear
// rejections of what is not a union of axis-aligned boxes.

#include <gtest/gtest.h>

#include <cmath>

#include "rif/analysis/geometric_check.hpp"
#include "support/paths.hpp"
#include "verify/verify_support.hpp"

namespace rif {
namespace {

using test::box_mm;
using test::TestSolid;

std::vector<Box> sorted(std::vector<Box> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Every grid cell of the solid's own definition is inside the recovered boxes exactly when it
// is inside the solid, and the boxes are proper and pairwise disjoint.
void expect_same_solid(const StlSolid& got, const TestSolid& want) {
  for (std::size_t i = 0; i < got.boxes.size(); ++i) {
    EXPECT_TRUE(got.boxes[i].is_proper());
    for (std::size_t j = i + 1; j < got.boxes.size(); ++j)
      EXPECT_FALSE(got.boxes[i].overlaps_interior(got.boxes[j]))
          << to_string(got.boxes[i]) << " " << to_string(got.boxes[j]);
  }
  const auto g = test::grid_of(want);
  std::size_t checked = 0;
  for (std::size_t i = 0; i + 1 < g[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < g[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < g[2].size(); ++k) {
        const Vec3i p2{g[0][i] + g[0][i + 1], g[1][j] + g[1][j + 1], g[2][k] + g[2][k + 1]};
        bool in_boxes = false;
        for (const Box& b : got.boxes) {
          bool in = true;
          for (int a = 0; a < 3; ++a) in = in && 2 * b.min[a] < p2[a] && p2[a] < 2 * b.max[a];
          in_boxes = in_boxes || in;
        }
        EXPECT_EQ(in_boxes, want.contains_x2(p2))
            << "cell centre (" << p2.x / 2.0 << ", " << p2.y / 2.0 << ", " << p2.z / 2.0 << ") um";
        ++checked;
      }
  EXPECT_GT(checked, 0u);
}

TEST(StlReader, SingleBoxComesBackAsOneBox) {
  // Each face of a one-cell cube is split corner to corner, through the cell centre the first
  // probe uses: the reader must step off that diagonal and still see the box.
  const TestSolid cube{{box_mm(0, 0, 0, 12.5, 3, 7)}, {}};
  const StlSolid s = parse_stl_solid(test::ascii_stl(test::mesh_of(cube)), "cube.stl");
  ASSERT_EQ(s.boxes.size(), 1u);
  EXPECT_EQ(s.boxes[0], box_mm(0, 0, 0, 12.5, 3, 7));
  EXPECT_EQ(s.triangles, 12u);
  EXPECT_TRUE(s.closed);
  EXPECT_TRUE(s.volume_matches);
  EXPECT_FALSE(s.binary);
}

TEST(StlReader, BinaryAndAsciiGiveTheSameBoxes) {
  // Part B of the LIG: a block with two pockets, one open on a side face, one on the top.
  const TestSolid b = test::lig_world().b;
  const auto tris = test::mesh_of(b);
  const StlSolid ascii = parse_stl_solid(test::ascii_stl(tris), "b.stl");
  const StlSolid binary = parse_stl_solid(test::binary_stl(tris), "b.stl");
  EXPECT_FALSE(ascii.binary);
  EXPECT_TRUE(binary.binary);
  EXPECT_EQ(ascii.triangles, tris.size());
  EXPECT_EQ(binary.triangles, tris.size());
  EXPECT_EQ(sorted(ascii.boxes), sorted(binary.boxes));
  EXPECT_GT(ascii.boxes.size(), 1u);
  // 1000 mm^3 less the pockets 3.2 x 4.4 x 3.4 and 4.4 x 4.4 x 4.2.
  const VolumeUm3 expected = test::volume_of(b);
  EXPECT_EQ(expected, static_cast<VolumeUm3>(1000'000'000'000) - 47'872'000'000 - 81'312'000'000);
  EXPECT_EQ(ascii.box_volume, expected);
  EXPECT_EQ(binary.box_volume, expected);
  expect_same_solid(ascii, b);
}

TEST(StlReader, RecoveredVolumeEqualsSignedVolume) {
  for (const TestSolid& s :
       {test::lig_world().a, test::lig_world().b, test::lig_world().k, test::lig_world({.slot_open_below = true}).b}) {
    const StlSolid r = parse_stl_solid(test::binary_stl(test::mesh_of(s)), "part.stl");
    EXPECT_TRUE(r.closed) << ::testing::PrintToString(r.messages);
    EXPECT_TRUE(r.volume_matches);
    EXPECT_EQ(6 * r.box_volume, r.signed_volume_x6);
    EXPECT_EQ(r.box_volume, test::volume_of(s));
    expect_same_solid(r, s);
  }
}

TEST(StlReader, TenonsAndNegativeCoordinatesAreExact) {
  // K in its own frame (turned, with tenons below z = 0) and a solid with a through hole.
  const TestSolid k = test::lig_world().k.transformed(test::k_pose().inverse());
  const StlSolid r = parse_stl_solid(test::ascii_stl(test::mesh_of(k)), "k.stl");
  expect_same_solid(r, k);
  EXPECT_EQ(r.box_volume, static_cast<VolumeUm3>(2000 + 64 + 64) * 1'000'000'000);
  const TestSolid ring{{box_mm(-5, -5, -5, 5, 5, 5)}, {box_mm(-2, -2, -6, 2, 2, 6)}};
  const StlSolid rr = parse_stl_solid(test::binary_stl(test::mesh_of(ring)), "ring.stl");
  expect_same_solid(rr, ring);
  EXPECT_EQ(rr.box_volume, static_cast<VolumeUm3>(1000 - 160) * 1'000'000'000);
  EXPECT_TRUE(rr.closed);
}

TEST(StlReader, RotatedFacetIsRejectedNamingTheFile) {
  // A cube turned 10 degrees about z: its side faces are not in axis-aligned planes.
  const double c = std::cos(10 * M_PI / 180), s = std::sin(10 * M_PI / 180);
  std::vector<test::Tri> tris;
  for (test::Tri t : test::mesh_of({{box_mm(0, 0, 0, 10, 10, 10)}, {}})) {
    for (Vec3i& p : t) {
      const double x = static_cast<double>(p.x), y = static_cast<double>(p.y);
      p = {std::llround(c * x - s * y), std::llround(s * x + c * y), p.z};
    }
    tris.push_back(t);
  }
  const std::string dir = test::scratch_dir("stl-rotated");
  test::write_bytes(dir + "/turned.stl", test::ascii_stl(tris));
  try {
    read_stl_solid(dir + "/turned.stl");
    FAIL() << "a turned cube was accepted";
  } catch (const GeometricInputError& e) {
    EXPECT_EQ(e.file(), dir + "/turned.stl");
    EXPECT_NE(e.reason().find("not axis-aligned"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("line "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("turned.stl"), std::string::npos);
  }
}

TEST(StlReader, NonFiniteCoordinateIsRejected) {
  std::string text = test::ascii_stl(test::mesh_of({{box_mm(0, 0, 0, 1, 1, 1)}, {}}));
  const std::size_t at = text.find("vertex ") + 7;
  text.replace(at, text.find(' ', at) - at, "nan");
  try {
    parse_stl_solid(text, "nan.stl");
    FAIL() << "a NaN coordinate was accepted";
  } catch (const GeometricInputError& e) {
    EXPECT_EQ(e.file(), "nan.stl");
    EXPECT_NE(e.reason().find("non-finite"), std::string::npos) << e.what();
  }
  // The same in a binary file.
  auto tris = test::mesh_of({{box_mm(0, 0, 0, 1, 1, 1)}, {}});
  std::string bin = test::binary_stl(tris);
  const float inf = INFINITY;
  std::memcpy(bin.data() + 84 + 50 * 3 + 12 + 4, &inf, 4);
  EXPECT_THROW(parse_stl_solid(bin, "inf.stl"), GeometricInputError);
}

TEST(StlReader, OpenAndInsideOutMeshesAreFlagged) {
  const TestSolid cube{{box_mm(0, 0, 0, 10, 10, 10)}, {}};
  auto tris = test::mesh_of(cube);
  // Drop one triangle of the top face: rays along +x still see the box, the edge check and the
  // signed volume do not (a triangle of the bottom face, through the origin, adds no volume).
  std::vector<test::Tri> open;
  bool dropped = false;
  for (const test::Tri& t : tris) {
    if (!dropped && t[0].z == test::um(10) && t[1].z == t[0].z && t[2].z == t[0].z) {
      dropped = true;
      continue;
    }
    open.push_back(t);
  }
  const StlSolid o = parse_stl_solid(test::ascii_stl(open), "open.stl");
  EXPECT_FALSE(o.closed);
  EXPECT_FALSE(o.volume_matches);
  ASSERT_FALSE(o.messages.empty());
  EXPECT_NE(o.messages[0].find("open"), std::string::npos);
  // Drop one triangle of an x face instead: some ray crosses the surface once.
  std::vector<test::Tri> holed;
  dropped = false;
  for (const test::Tri& t : tris) {
    if (!dropped && t[0].x == t[1].x && t[1].x == t[2].x) {
      dropped = true;
      continue;
    }
    holed.push_back(t);
  }
  try {
    parse_stl_solid(test::ascii_stl(holed), "holed.stl");
    FAIL() << "a holed mesh was accepted";
  } catch (const GeometricInputError& e) {
    EXPECT_NE(e.reason().find("not closed"), std::string::npos) << e.what();
  }
  // Every triangle reversed: the same boxes, a negative signed volume.
  for (test::Tri& t : tris) std::swap(t[1], t[2]);
  const StlSolid inv = parse_stl_solid(test::binary_stl(tris), "inverted.stl");
  ASSERT_EQ(inv.boxes.size(), 1u);
  EXPECT_EQ(inv.signed_volume_x6, -6 * inv.box_volume);
  EXPECT_FALSE(inv.volume_matches);
  EXPECT_TRUE(inv.closed);  // every edge is still used once each way
  ASSERT_FALSE(inv.messages.empty());
  EXPECT_NE(inv.messages.back().find("inside out"), std::string::npos);
}

TEST(StlReader, GarbageIsNotAnStl) {
  EXPECT_THROW(parse_stl_solid("", "empty.stl"), GeometricInputError);
  EXPECT_THROW(parse_stl_solid("hello world", "text.stl"), GeometricInputError);
  EXPECT_THROW(parse_stl_solid("solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0\n", "cut.stl"),
               GeometricInputError);
  EXPECT_THROW(read_stl_solid(test::scratch_dir("stl-missing") + "/none.stl"), GeometricInputError);
}

}  // namespace
}  // namespace rif
