#pragma once
/// @file Fixtures for the geometric verifier's tests: part solids written as unions of boxes
/// minus boxes (micrometres), turned into closed STL meshes (ASCII or binary) by a generator of
/// their own, and OUT/ directories (parts/*.stl + result.json) built from world-frame solids.
///
/// The mesh generator is deliberately unlike the reader it tests: it emits one outward quad for
/// every grid-cell face between an inside and an outside cell (alternating the diagonal), while
/// the reader casts rays; what they share is only the definition of the solid.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rif/analysis/geometric_check.hpp"
#include "rif/geometry/box.hpp"
#include "rif/geometry/rotation.hpp"
#include "support/paths.hpp"

namespace rif::test {

/// mm -> micrometres.
inline Length um(double mm) { return static_cast<Length>(std::llround(mm * 1000.0)); }

/// A box given in mm.
inline Box box_mm(double x0, double y0, double z0, double x1, double y1, double z1) {
  return {{um(x0), um(y0), um(z0)}, {um(x1), um(y1), um(z1)}};
}

/// (union of adds) minus (union of removes).
struct TestSolid {
  std::vector<Box> adds;
  std::vector<Box> removes;

  /// True when the point 2p/2 (coordinates doubled, so that cell centres are integers) is in the
  /// solid; meant for points off every box face.
  bool contains_x2(const Vec3i& p2) const {
    const auto in = [&](const Box& b) {
      for (int a = 0; a < 3; ++a)
        if (!(2 * b.min[a] < p2[a] && p2[a] < 2 * b.max[a])) return false;
      return true;
    };
    return std::any_of(adds.begin(), adds.end(), in) && std::none_of(removes.begin(), removes.end(), in);
  }
  /// The same solid moved by a rigid transform.
  TestSolid transformed(const Transform& t) const {
    TestSolid s;
    for (const Box& b : adds) s.adds.push_back(t.apply(b));
    for (const Box& b : removes) s.removes.push_back(t.apply(b));
    return s;
  }
};

/// The grid of every box coordinate of a solid, per axis.
inline std::array<std::vector<Length>, 3> grid_of(const TestSolid& s) {
  std::array<std::vector<Length>, 3> g;
  for (const auto* list : {&s.adds, &s.removes})
    for (const Box& b : *list)
      for (int a = 0; a < 3; ++a) {
        g[a].push_back(b.min[a]);
        g[a].push_back(b.max[a]);
      }
  for (auto& v : g) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  return g;
}

/// Exact volume of a solid, cubic micrometres (sum over grid cells inside).
inline VolumeUm3 volume_of(const TestSolid& s) {
  const auto g = grid_of(s);
  VolumeUm3 v = 0;
  for (std::size_t i = 0; i + 1 < g[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < g[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < g[2].size(); ++k)
        if (s.contains_x2({g[0][i] + g[0][i + 1], g[1][j] + g[1][j + 1], g[2][k] + g[2][k + 1]}))
          v += static_cast<VolumeUm3>(g[0][i + 1] - g[0][i]) * (g[1][j + 1] - g[1][j]) * (g[2][k + 1] - g[2][k]);
  return v;
}

using Tri = std::array<Vec3i, 3>;

/// A closed, outward-oriented triangle mesh of the solid: two triangles per grid-cell face
/// between inside and outside.
inline std::vector<Tri> mesh_of(const TestSolid& s) {
  const auto g = grid_of(s);
  const std::array<std::size_t, 3> n = {g[0].size() - 1, g[1].size() - 1, g[2].size() - 1};
  const auto inside = [&](long i, long j, long k) {
    const std::array<long, 3> c = {i, j, k};
    for (int a = 0; a < 3; ++a)
      if (c[a] < 0 || c[a] >= static_cast<long>(n[a])) return false;
    return s.contains_x2({g[0][i] + g[0][i + 1], g[1][j] + g[1][j + 1], g[2][k] + g[2][k + 1]});
  };
  std::vector<Tri> tris;
  std::size_t flip = 0;
  for (long i = 0; i < static_cast<long>(n[0]); ++i)
    for (long j = 0; j < static_cast<long>(n[1]); ++j)
      for (long k = 0; k < static_cast<long>(n[2]); ++k) {
        if (!inside(i, j, k)) continue;
        const std::array<long, 3> c = {i, j, k};
        for (int a = 0; a < 3; ++a)
          for (int sg : {-1, 1}) {
            std::array<long, 3> nb = c;
            nb[a] += sg;
            if (inside(nb[0], nb[1], nb[2])) continue;
            const int u = (a + 1) % 3, v = (a + 2) % 3;
            const Length plane = sg > 0 ? g[a][c[a] + 1] : g[a][c[a]];
            const auto corner = [&](int du, int dv) {
              Vec3i p;
              p[a] = plane;
              p[u] = g[u][c[u] + du];
              p[v] = g[v][c[v] + dv];
              return p;
            };
            // e_u x e_v = e_a: this order faces +a; reversed, it faces -a.
            std::array<Vec3i, 4> q = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
            if (sg < 0) std::swap(q[1], q[3]);
            if (flip++ % 2 == 0) {
              tris.push_back({q[0], q[1], q[2]});
              tris.push_back({q[0], q[2], q[3]});
            } else {
              tris.push_back({q[1], q[2], q[3]});
              tris.push_back({q[1], q[3], q[0]});
            }
          }
      }
  return tris;
}

/// ASCII STL text (mm).
inline std::string ascii_stl(const std::vector<Tri>& tris, const std::string& name = "part") {
  std::string s = "solid " + name + "\n";
  const auto mm = [](Length v) { return std::to_string(static_cast<double>(v) / 1000.0); };
  for (const Tri& t : tris) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (const Vec3i& p : t) s += "      vertex " + mm(p.x) + " " + mm(p.y) + " " + mm(p.z) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid " + name + "\n";
}

/// Binary STL bytes (mm, float32, little-endian); the header starts with "solid" on purpose,
/// as many writers' do.
inline std::string binary_stl(const std::vector<Tri>& tris) {
  std::string s(80, ' ');
  std::memcpy(s.data(), "solid binary", 12);
  const auto put32 = [&](std::uint32_t v) {
    for (int b = 0; b < 4; ++b) s.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
  };
  const auto putf = [&](double x) {
    const float f = static_cast<float>(x);
    std::uint32_t v;
    std::memcpy(&v, &f, 4);
    put32(v);
  };
  put32(static_cast<std::uint32_t>(tris.size()));
  for (const Tri& t : tris) {
    for (int i = 0; i < 3; ++i) putf(0);
    for (const Vec3i& p : t)
      for (int a = 0; a < 3; ++a) putf(static_cast<double>(p[a]) / 1000.0);
    s.push_back(0);
    s.push_back(0);
  }
  return s;
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

/// An OUT/ directory in the making: common parts in their own frames and a result.json.
struct OutFixture {
  /// Common part id -> solid in its own frame.
  std::map<std::string, TestSolid> parts;
  /// result.json; designs are added by add_design / place.
  nlohmann::json result = {{"format", "rif-result/1"},
                           {"units", "mm"},
                           {"parts", nlohmann::json::array()},
                           {"designs", nlohmann::json::array()}};

  /// Starts a design and returns its index.
  std::size_t add_design(const std::string& name) {
    result["designs"].push_back({{"name", name}, {"placements", nlohmann::json::array()}});
    return result["designs"].size() - 1;
  }
  nlohmann::json& design(std::size_t i) { return result["designs"][i]; }

  /// Places common part `id` in design `d` so that it occupies `world`; the part's own frame is
  /// world brought back by the inverse of `pose`. A part placed again must come back the same.
  void place(std::size_t d, const std::string& id, const TestSolid& world, const Transform& pose = {}) {
    const TestSolid local = world.transformed(pose.inverse());
    if (auto it = parts.find(id); it != parts.end()) {
      EXPECT_EQ(it->second.adds, local.adds) << id << " placed twice with different shapes";
      EXPECT_EQ(it->second.removes, local.removes) << id << " placed twice with different shapes";
    } else {
      parts[id] = local;
      result["parts"].push_back({{"id", id}, {"mesh", "parts/" + id + ".stl"}});
    }
    nlohmann::json rot = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) rot.push_back({pose.rotation.at(r, 0), pose.rotation.at(r, 1), pose.rotation.at(r, 2)});
    const auto mm = [](Length v) { return static_cast<double>(v) / 1000.0; };
    design(d)["placements"].push_back(
        {{"part", id},
         {"rotation", rot},
         {"translation", {mm(pose.translation.x), mm(pose.translation.y), mm(pose.translation.z)}}});
  }
  /// Sets the claimed keys and disassembly of design d.
  void claim(std::size_t d, const std::vector<std::string>& keys,
             const std::vector<std::pair<std::vector<std::string>, std::string>>& steps) {
    design(d)["keys"] = keys;
    nlohmann::json s = nlohmann::json::array();
    for (const auto& [parts_moved, dir] : steps) s.push_back({{"parts", parts_moved}, {"direction", dir}});
    design(d)["disassembly"] = s;
  }

  /// Writes OUT/ to a fresh scratch folder and returns it. Parts alternate binary and ASCII
  /// unless `format` says "ascii" or "binary".
  std::string write(const std::string& tag, const std::string& format = "mixed") const {
    const std::string dir = scratch_dir(tag);
    std::size_t i = 0;
    for (const auto& [id, solid] : parts) {
      const auto tris = mesh_of(solid);
      const bool binary = format == "binary" || (format == "mixed" && i++ % 2 == 0);
      write_bytes(dir + "/parts/" + id + ".stl", binary ? binary_stl(tris) : ascii_stl(tris, id));
    }
    write_bytes(dir + "/result.json", result.dump(2));
    return dir;
  }
};

/// Clearance per side in the fixtures, mm (the verifier's default).
inline constexpr double kClearance = 0.2;

/// The 3-part local interlocking group, world frame (mm): A = [0,10]^3 and B = [10,20]x[0,10]^2
/// side by side, key K = [0,20]x[0,10]x[10,20] on top. K has two tenons down into mortises of A
/// and B (K free +z); A has a tenon along +x into a mortise of B (A free -x relative to B).
/// Pockets are larger than their tenons by kClearance on every side but the opening.
struct LigWorld {
  TestSolid k, a, b;
};

/// Options for lig_world: the broken variants the tests need.
struct LigVariant {
  /// A has no mortise for K's tenon: they overlap.
  bool a_without_mortise = false;
  /// A's tenon into B runs down to the bottom and B's mortise is open below: A also slides out
  /// along -z, so it becomes a second key.
  bool slot_open_below = false;
};

inline LigWorld lig_world(const LigVariant& v = {}, double dy = 0) {
  const double c = kClearance;
  LigWorld w;
  w.k.adds = {box_mm(0, dy + 0, 10, 20, dy + 10, 20), box_mm(3, dy + 3, 6, 7, dy + 7, 10),
              box_mm(13, dy + 3, 6, 17, dy + 7, 10)};
  w.a.adds = {box_mm(0, dy + 0, 0, 10, dy + 10, 10), box_mm(10, dy + 3, v.slot_open_below ? 0 : 1, 13, dy + 7, 4)};
  if (!v.a_without_mortise) w.a.removes = {box_mm(3 - c, dy + 3 - c, 6 - c, 7 + c, dy + 7 + c, 10)};
  w.b.adds = {box_mm(10, dy + 0, 0, 20, dy + 10, 10)};
  w.b.removes = {box_mm(10, dy + 3 - c, v.slot_open_below ? -1 : 1 - c, 13 + c, dy + 7 + c, 4 + c),
                 box_mm(13 - c, dy + 3 - c, 6 - c, 17 + c, dy + 7 + c, 10)};
  return w;
}

/// K's pose: its own frame is turned a quarter about z, so the verifier must apply rotations.
inline Transform k_pose(double dy = 0) {
  return {Rotation::from_matrix({{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}), {um(20), um(dy), um(10)}};
}

/// OUT/ for one LIG design with the right claims: keys [K], disassembly K +z, A -x.
inline OutFixture lig_out(const LigVariant& v = {}) {
  OutFixture o;
  const LigWorld w = lig_world(v);
  const std::size_t d = o.add_design("lig");
  o.place(d, "K", w.k, k_pose());
  o.place(d, "A", w.a);
  o.place(d, "B", w.b, {Rotation(), {um(10), 0, 0}});
  o.claim(d, {"K"}, {{{"K"}, "+z"}, {{"A"}, "-x"}});
  return o;
}

}  // namespace rif::test
