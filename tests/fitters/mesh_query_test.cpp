// rif::MeshQuery: the two inside tests agree, lines through edges and vertices of the projection
// are counted exactly once, and bad input never crashes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "rif/geometry/mesh_query.hpp"
#include "rif/io/mesh.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

TriangleMesh load(const std::string& name, const io::MeshReadOptions& options = {}) {
  return io::read_mesh(test::source_path("tests/data/meshes/" + name), "mm", options).mesh;
}

std::vector<double> range(double from, double step, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(from + step * i);
  return out;
}

// Rotates about the axis (1, 2, 3) by 0.7 rad and moves the mesh: every triangle becomes
// general, none parallel to an axis.
TriangleMesh tilted(TriangleMesh mesh) {
  const double angle = 0.7;
  double axis[3] = {1, 2, 3};
  const double len = std::sqrt(14.0);
  for (double& a : axis) a /= len;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double r[3][3] = {{t * axis[0] * axis[0] + c, t * axis[0] * axis[1] - s * axis[2], t * axis[0] * axis[2] + s * axis[1]},
                          {t * axis[0] * axis[1] + s * axis[2], t * axis[1] * axis[1] + c, t * axis[1] * axis[2] - s * axis[0]},
                          {t * axis[0] * axis[2] - s * axis[1], t * axis[1] * axis[2] + s * axis[0], t * axis[2] * axis[2] + c}};
  for (auto& v : mesh.vertices) {
    const std::array<double, 3> p = v;
    for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2] + 17.25 * (i + 1);
  }
  return mesh;
}

// Compares inside_grid with the CGAL inside test on every point of a grid.
void expect_grids_agree(const MeshQuery& q, const std::vector<double>& xs, const std::vector<double>& ys,
                        const std::vector<double>& zs, std::size_t& inside_count) {
  const std::vector<std::uint8_t> grid = q.inside_grid(xs, ys, zs);
  ASSERT_EQ(grid.size(), xs.size() * ys.size() * zs.size());
  inside_count = 0;
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < zs.size(); ++k) {
    for (std::size_t j = 0; j < ys.size(); ++j) {
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const bool g = grid[i + xs.size() * (j + ys.size() * k)] != 0;
        inside_count += g ? 1 : 0;
        if (g != q.inside(xs[i], ys[j], zs[k]) && mismatches++ < 5) {
          ADD_FAILURE() << "grid and CGAL disagree at (" << xs[i] << ", " << ys[j] << ", " << zs[k] << ")";
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(MeshQuery, CubeBasics) {
  const MeshQuery q(load("cube.obj"));
  EXPECT_TRUE(q.inside(5, 5, 5));
  EXPECT_TRUE(q.inside(0.001, 9.999, 5));
  EXPECT_FALSE(q.inside(15, 5, 5));
  EXPECT_FALSE(q.inside(5, -0.001, 5));
  EXPECT_NEAR(q.volume(), 1000, 1e-9);
  EXPECT_EQ(q.bounds().min, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(q.bounds().max, (std::array<double, 3>{10, 10, 10}));
  EXPECT_EQ(q.mesh().triangles.size(), 12u);
  EXPECT_EQ(q.line_crossings(2, 5, 5), (std::vector<LineCrossing>{{0, 1}, {10, -1}}));
  EXPECT_EQ(q.line_crossings(0, 12, 5), (std::vector<LineCrossing>{}));
  EXPECT_THROW(q.line_crossings(3, 0, 0), std::invalid_argument);
}

// A square face is two triangles along a diagonal; lines through the diagonal, through the
// face's centre and through its corners' projections must still cross the face exactly once.
TEST(MeshQuery, LinesThroughEdgesAndVerticesCountOnce) {
  const MeshQuery q(load("cube.obj"));
  const std::vector<double> coords{0.5, 2.5, 5, 7.5, 9.5};
  for (int axis = 0; axis < 3; ++axis) {
    for (double u : coords) {
      for (double v : coords) {
        const auto c = q.line_crossings(axis, u, v);
        ASSERT_EQ(c.size(), 2u) << "axis " << axis << " at (" << u << ", " << v << ")";
        EXPECT_EQ(c[0], (LineCrossing{0, 1}));
        EXPECT_EQ(c[1], (LineCrossing{10, -1}));
      }
    }
  }
  // Lines along the cube's own edges and faces graze the surface: crossings pair up.
  for (double u : {0.0, 10.0}) {
    for (double v : {0.0, 5.0, 10.0}) {
      int sum = 0;
      for (const LineCrossing& c : q.line_crossings(0, u, v)) sum += c.entering;
      EXPECT_EQ(sum, 0);
    }
  }
  const std::vector<std::uint8_t> g = q.inside_grid({-1, 5, 11}, coords, coords);
  for (std::size_t line = 0; line < coords.size() * coords.size(); ++line) {
    EXPECT_EQ(g[3 * line], 0);
    EXPECT_EQ(g[3 * line + 1], 1);
    EXPECT_EQ(g[3 * line + 2], 0);
  }
}

TEST(MeshQuery, GridAgreesWithCgalOnBoards) {
  for (const char* name : {"table.obj", "l_shape.obj", "relief.obj"}) {
    SCOPED_TRACE(name);
    const MeshQuery q(load(name));
    const BoundsD b = q.bounds();
    // Steps of 10 mm from 2.5 mm outside: many lines run through triangle edges and diagonals
    // of the axis-aligned faces, none through a face itself.
    std::vector<double> axes[3];
    for (int a = 0; a < 3; ++a) {
      for (double c = b.min[static_cast<std::size_t>(a)] - 2.5; c < b.max[static_cast<std::size_t>(a)] + 5; c += 10) axes[a].push_back(c);
    }
    std::size_t inside = 0;
    expect_grids_agree(q, axes[0], axes[1], axes[2], inside);
    EXPECT_GT(inside, 0u);
  }
}

TEST(MeshQuery, GridAgreesWithCgalOnTiltedMeshes) {
  const MeshQuery q(tilted(load("table.obj")));
  const BoundsD b = q.bounds();
  std::vector<double> axes[3];
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    axes[a] = range(b.min[i] - 1, (b.extent(a) + 2) / 39, 40);
  }
  std::size_t inside = 0;
  expect_grids_agree(q, axes[0], axes[1], axes[2], inside);
  EXPECT_GT(inside, 0u);
  EXPECT_NEAR(q.volume(), 900.0 * 600 * 25 + 4 * 40.0 * 40 * 695, 1e-3);
}

TEST(MeshQuery, RandomPointsAgree) {
  const MeshQuery q(load("table.obj"));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-10, 910), y(-10, 610), z(-10, 730);
  int inside = 0;
  for (int n = 0; n < 2000; ++n) {
    const double px = x(rng), py = y(rng), pz = z(rng);
    const std::vector<std::uint8_t> g = q.inside_grid({px}, {py}, {pz});
    const bool in = q.inside(px, py, pz);
    EXPECT_EQ(g[0] != 0, in) << px << " " << py << " " << pz;
    inside += in ? 1 : 0;
  }
  EXPECT_GT(inside, 0);
}

TEST(MeshQuery, FillRatio) {
  const MeshQuery q(load("cube.obj"));
  EXPECT_DOUBLE_EQ(q.fill_ratio({5, 0, 0}, {15, 10, 10}, 4), 0.5);
  EXPECT_DOUBLE_EQ(q.fill_ratio({1, 1, 1}, {9, 9, 9}, 3), 1.0);
  EXPECT_DOUBLE_EQ(q.fill_ratio({11, 1, 1}, {19, 9, 9}, 2), 0.0);
  EXPECT_THROW(q.fill_ratio({0, 0, 0}, {1, 1, 1}, 0), std::invalid_argument);
}

TEST(MeshQuery, InwardMeshesAreStillSolid) {
  io::MeshReadOptions keep;
  keep.fix_orientation = false;
  const TriangleMesh inward = load("cube_inward.obj", keep);
  ASSERT_LT(signed_volume(inward), 0);
  const MeshQuery q(inward);
  EXPECT_EQ(q.inside_grid({-1, 5, 11}, {5}, {5}), (std::vector<std::uint8_t>{0, 1, 0}));
  EXPECT_EQ(q.line_crossings(0, 5, 5), (std::vector<LineCrossing>{{0, -1}, {10, 1}}));
  EXPECT_NEAR(q.volume(), 1000, 1e-9);
}

TEST(MeshQuery, BadInputNeverCrashes) {
  io::MeshReadOptions lenient;
  lenient.require_closed = false;
  lenient.require_manifold = false;
  lenient.require_single_component = false;
  // Two cubes touching at a corner are no valid halfedge mesh: inside() falls back to crossings.
  const MeshQuery corner(load("corner_touching.obj", lenient));
  EXPECT_TRUE(corner.inside(5, 5, 5));
  EXPECT_TRUE(corner.inside(15, 15, 15));
  EXPECT_FALSE(corner.inside(15, 5, 5));
  const MeshQuery open(load("cube_open.obj", lenient));
  (void)open.inside(5, 5, 5);
  (void)open.inside_grid({1, 5}, {5}, {5});
  const MeshQuery empty{TriangleMesh{}};
  EXPECT_FALSE(empty.inside(0, 0, 0));
  EXPECT_EQ(empty.inside_grid({0}, {0}, {0}), (std::vector<std::uint8_t>{0}));
  EXPECT_EQ(empty.volume(), 0);
  TriangleMesh bad;
  bad.vertices = {{0, 0, 0}, {1, 0, 0}};
  bad.triangles = {{0, 1, 7}};
  const MeshQuery out_of_range(bad);
  EXPECT_FALSE(out_of_range.inside(0.2, 0.1, 0));
  EXPECT_THROW(empty.inside_grid({1, 0}, {0}, {0}), std::invalid_argument);
}

TEST(MeshQuery, ConcurrentQueries) {
  const MeshQuery q(load("table.obj"));
  std::vector<std::thread> threads;
  std::vector<int> counts(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&q, &counts, t] {
      for (int i = 0; i < 200; ++i) counts[static_cast<std::size_t>(t)] += q.inside(60 + i, 70, 300) ? 1 : 0;
    });
  }
  for (auto& th : threads) th.join();
  for (int c : counts) EXPECT_EQ(c, 30);  // the leg at x in [50, 90] holds x = 60 .. 89
}

}  // namespace
}  // namespace rif
