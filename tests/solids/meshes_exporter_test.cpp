// exporters.meshes: the STL files parse (binary and ASCII), hold exactly the part meshes'
// triangles with finite coordinates in mm, in the part's frame or placed in the design; a
// second instance of a part gets its own file; assembly.obj has one object per placed part,
// coloured by common part alike in every design; the options are checked.

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "plugins/exporters/meshes/meshes.hpp"
#include "plugins/joints/mortise_tenon/mortise_tenon.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/geometry/solid_mesh.hpp"
#include "rif/io/mesh.hpp"
#include "rif/io/mesh_write.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/context.hpp"
#include "solids_fixtures.hpp"
#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif::solids_test {
namespace {

namespace fs = std::filesystem;
using plugins::exporters::MeshesExporter;
using plugins::joints::MortiseTenon;

// "bench": two legs P1 (40 x 40 x 300 mm) under the ends of a board P2 (400 x 40 x 20);
// "table": one leg under the board's middle. The second leg of "bench" is "P1#2".
Decomposition bench_and_table() {
  Builder k;
  const std::size_t leg = k.part(40, 40, 300);
  const std::size_t board = k.part(400, 40, 20);
  const std::size_t bench = k.design("bench");
  k.cage(bench, "leg_left", box(0, 0, 0, 40, 40, 300), leg);
  k.cage(bench, "leg_right", box(360, 0, 0, 400, 40, 300), leg);
  k.cage(bench, "board", box(0, 0, 300, 400, 40, 320), board);
  const std::size_t table = k.design("table");
  k.cage(table, "leg", box(180, 0, 0, 220, 40, 300), leg);
  k.cage(table, "board", box(0, 0, 300, 400, 40, 320), board);
  return k.done();
}

struct Exported {
  std::string dir;
  JointPlan plan;
  PartSolids solids;
  std::vector<std::string> warnings;
};

Exported export_plan(const MeshesExporter::Options& options, const std::string& tag) {
  const MortiseTenon type(MortiseTenon::Options{});
  const std::vector<JointCatalogEntry> catalog = {{"joints.mortise_tenon", &type}};
  Exported e;
  e.plan = plan_for(bench_and_table(), catalog);
  e.dir = test::scratch_dir(tag);
  static const Registry registry = test::builtin_registry();
  config::ExperimentConfig config;
  config.name = tag;
  pipeline::RunOptions run;
  run.output_dir = e.dir;
  run.registry = &registry;
  pipeline::Context ctx(config, run);
  ctx.put_value(e.plan);
  MeshesExporter(options).run(ctx);
  EXPECT_TRUE(ctx.has<PartSolids>());
  if (ctx.has<PartSolids>()) e.solids = ctx.get<PartSolids>();
  e.warnings = ctx.warnings();
  return e;
}

std::string read_bytes(const std::string& path) { return test::read_text(path); }

struct Stl {
  std::uint32_t count = 0;
  std::vector<std::array<float, 3>> vertices;  // 3 per triangle
  std::vector<std::array<float, 3>> normals;
};

float f32_at(const std::string& bytes, std::size_t at) {
  std::uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) bits |= std::uint32_t(static_cast<unsigned char>(bytes[at + std::size_t(i)])) << (8 * i);
  float f = 0;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// A binary STL by its definition (80 bytes, a little-endian count, 50 bytes a triangle).
Stl parse_binary_stl(const std::string& bytes) {
  Stl s;
  EXPECT_GE(bytes.size(), 84u);
  if (bytes.size() < 84) return s;
  EXPECT_NE(bytes.substr(0, 5), "solid");
  for (int i = 0; i < 4; ++i) s.count |= std::uint32_t(static_cast<unsigned char>(bytes[80 + std::size_t(i)])) << (8 * i);
  EXPECT_EQ(bytes.size(), 84u + 50u * std::size_t(s.count));
  if (bytes.size() != 84u + 50u * std::size_t(s.count)) return s;
  for (std::size_t t = 0; t < s.count; ++t) {
    const std::size_t at = 84 + 50 * t;
    s.normals.push_back({f32_at(bytes, at), f32_at(bytes, at + 4), f32_at(bytes, at + 8)});
    for (std::size_t v = 0; v < 3; ++v) {
      const std::size_t p = at + 12 + 12 * v;
      s.vertices.push_back({f32_at(bytes, p), f32_at(bytes, p + 4), f32_at(bytes, p + 8)});
    }
  }
  return s;
}

// The extent of an STL's corners, mm.
Box extent_um(const std::vector<std::array<float, 3>>& vs) {
  Box b{{1 << 30, 1 << 30, 1 << 30}, {-(1 << 30), -(1 << 30), -(1 << 30)}};
  for (const auto& v : vs)
    for (int ax = 0; ax < 3; ++ax) {
      EXPECT_TRUE(std::isfinite(v[static_cast<std::size_t>(ax)]));
      const Length u = std::llround(double(v[static_cast<std::size_t>(ax)]) * 1000.0);
      b.min[ax] = std::min(b.min[ax], u);
      b.max[ax] = std::max(b.max[ax], u);
    }
  return b;
}

struct Obj {
  std::vector<std::string> objects;
  std::vector<std::string> materials;  // usemtl, per object
  std::string mtllib;
  std::size_t vertices = 0;
  std::size_t faces = 0;
  bool indices_ok = true;
};

Obj parse_obj(const std::string& text) {
  Obj o;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string tag;
    w >> tag;
    if (tag == "o") {
      std::string n;
      w >> n;
      o.objects.push_back(n);
    } else if (tag == "usemtl") {
      std::string n;
      w >> n;
      o.materials.push_back(n);
    } else if (tag == "mtllib") {
      w >> o.mtllib;
    } else if (tag == "v") {
      double x, y, z;
      if (!(w >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) o.indices_ok = false;
      ++o.vertices;
    } else if (tag == "f") {
      ++o.faces;
      long i = 0;
      int corners = 0;
      while (w >> i) {
        ++corners;
        if (i < 1 || std::size_t(i) > o.vertices) o.indices_ok = false;
      }
      if (corners != 3) o.indices_ok = false;
    }
  }
  return o;
}

// newmtl name -> its Kd line.
std::map<std::string, std::string> parse_mtl(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.rfind("newmtl ", 0) == 0) current = line.substr(7);
    if (line.rfind("Kd ", 0) == 0) out[current] = line;
  }
  return out;
}

TEST(MeshesExporter, WritesEveryPartAsBinaryStlInMm) {
  const Exported e = export_plan({}, "meshes-binary");
  ASSERT_EQ(e.solids.parts.size(), 2u);
  for (const PartSolid& p : e.solids.parts) {
    SCOPED_TRACE(p.name);
    const std::string path = e.dir + "/parts/" + p.name + ".stl";
    ASSERT_TRUE(fs::exists(path));
    const Stl stl = parse_binary_stl(read_bytes(path));
    EXPECT_EQ(stl.count, p.mesh.triangles.size());
    EXPECT_GT(stl.count, 12u);  // joints were cut
    // Own frame in mm: the part's box, and the leg's tenon 10 mm above it (half the board).
    const Box ext = extent_um(stl.vertices);
    EXPECT_EQ(ext, p.solid.bounds());
    for (std::size_t t = 0; t < stl.normals.size(); ++t) {
      const auto& n = stl.normals[t];
      EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5);
    }
    // OpenMesh reads it back as one closed, manifold solid of the same volume.
    const io::MeshReadResult back = io::read_mesh(path, "mm");
    EXPECT_NEAR(signed_volume(back.mesh), double(p.solid.volume()) / 1e9, 1e-6 * double(p.solid.volume()) / 1e9);
  }
  EXPECT_EQ(e.solids.parts[0].solid.bounds(), box(0, 0, 0, 40, 40, 310));
  EXPECT_EQ(e.solids.parts[1].solid.bounds(), box(0, 0, 0, 400, 40, 20));
}

TEST(MeshesExporter, PlacesEachInstanceInItsDesign) {
  const Exported e = export_plan({}, "meshes-placed");
  const std::string bench = e.dir + "/designs/bench/";
  for (const char* f : {"P1.stl", "P1_2.stl", "P2.stl", "assembly.obj", "assembly.mtl"})
    EXPECT_TRUE(fs::exists(bench + f)) << f;
  EXPECT_FALSE(fs::exists(bench + "P1#2.stl"));
  EXPECT_TRUE(fs::exists(e.dir + "/designs/table/P1.stl"));
  EXPECT_FALSE(fs::exists(e.dir + "/designs/table/P1_2.stl"));
  // World frame: the second leg stands at x 360..400 with its tenon in the board.
  const Stl right = parse_binary_stl(read_bytes(bench + "P1_2.stl"));
  EXPECT_EQ(right.count, e.solids.parts[0].mesh.triangles.size());
  EXPECT_EQ(extent_um(right.vertices), box(360, 0, 0, 400, 40, 310));
  const Stl middle = parse_binary_stl(read_bytes(e.dir + "/designs/table/P1.stl"));
  EXPECT_EQ(extent_um(middle.vertices), box(180, 0, 0, 220, 40, 310));
  const Stl board = parse_binary_stl(read_bytes(e.dir + "/designs/table/P2.stl"));
  EXPECT_EQ(extent_um(board.vertices), box(0, 0, 300, 400, 40, 320));
  // No tmp files left behind.
  for (const auto& entry : fs::recursive_directory_iterator(e.dir))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(MeshesExporter, AssemblyObjHasOneObjectPerPartColouredByCommonPart) {
  const Exported e = export_plan({}, "meshes-obj");
  const Obj bench = parse_obj(read_bytes(e.dir + "/designs/bench/assembly.obj"));
  EXPECT_EQ(bench.objects, (std::vector<std::string>{"P1", "P1_2", "P2"}));
  EXPECT_EQ(bench.materials, (std::vector<std::string>{"part_P1", "part_P1", "part_P2"}));
  EXPECT_EQ(bench.mtllib, "assembly.mtl");
  EXPECT_TRUE(bench.indices_ok);
  const std::size_t leg = e.solids.parts[0].mesh.triangles.size(), board = e.solids.parts[1].mesh.triangles.size();
  EXPECT_EQ(bench.faces, 2 * leg + board);
  EXPECT_EQ(bench.vertices, 2 * e.solids.parts[0].mesh.vertices.size() + e.solids.parts[1].mesh.vertices.size());
  const Obj table = parse_obj(read_bytes(e.dir + "/designs/table/assembly.obj"));
  EXPECT_EQ(table.objects, (std::vector<std::string>{"P1", "P2"}));
  EXPECT_EQ(table.faces, leg + board);

  const auto bench_mtl = parse_mtl(read_bytes(e.dir + "/designs/bench/assembly.mtl"));
  const auto table_mtl = parse_mtl(read_bytes(e.dir + "/designs/table/assembly.mtl"));
  ASSERT_EQ(bench_mtl.size(), 2u);
  ASSERT_TRUE(bench_mtl.count("part_P1") && bench_mtl.count("part_P2"));
  EXPECT_EQ(bench_mtl.at("part_P1"), table_mtl.at("part_P1"));
  EXPECT_EQ(bench_mtl.at("part_P2"), table_mtl.at("part_P2"));
  EXPECT_NE(bench_mtl.at("part_P1"), bench_mtl.at("part_P2"));
}

TEST(MeshesExporter, AsciiStlHasExactMillimetres) {
  MeshesExporter::Options o;
  o.stl = "ascii";
  o.clearance = 0.25;
  o.assembly = false;
  const Exported e = export_plan(o, "meshes-ascii");
  EXPECT_FALSE(fs::exists(e.dir + "/designs/bench/assembly.obj"));
  EXPECT_EQ(e.solids.clearance, 250);
  const PartSolid& board = e.solids.parts[1];
  std::istringstream in(read_bytes(e.dir + "/parts/P2.stl"));
  std::string line;
  std::size_t facets = 0, vertices = 0;
  std::vector<std::array<double, 3>> seen;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string tag;
    w >> tag;
    if (tag == "facet") ++facets;
    if (tag == "vertex") {
      std::array<double, 3> v{};
      ASSERT_TRUE(w >> v[0] >> v[1] >> v[2]) << line;
      ++vertices;
      seen.push_back(v);
    }
  }
  EXPECT_EQ(facets, board.mesh.triangles.size());
  EXPECT_EQ(vertices, 3 * facets);
  // Corners in mm, exactly the mesh's micrometres / 1000 (the pockets' 0.25 mm clearance shows
  // as three decimals).
  std::size_t k = 0;
  bool quarter = false;
  for (const auto& t : board.mesh.triangles)
    for (std::uint32_t i : t) {
      for (int ax = 0; ax < 3; ++ax) {
        EXPECT_EQ(std::llround(seen[k][static_cast<std::size_t>(ax)] * 1000.0),
                  std::llround(board.mesh.vertices[i][static_cast<std::size_t>(ax)]));
        if (std::llround(seen[k][static_cast<std::size_t>(ax)] * 1000.0) % 1000 != 0) quarter = true;
      }
      ++k;
    }
  EXPECT_TRUE(quarter);
  EXPECT_EQ(io::mm_text(12500), "12.5");
  EXPECT_EQ(io::mm_text(-250), "-0.25");
  EXPECT_EQ(io::mm_text(40000), "40");
}

TEST(MeshesExporter, NeedsPlanProvidesSolidsAndChecksOptions) {
  const MeshesExporter stage({});
  EXPECT_EQ(stage.needs(), (std::vector<std::string>{"plan"}));
  EXPECT_EQ(stage.provides(), (std::vector<std::string>{"solids"}));
  const Registry registry = test::builtin_registry();
  const PluginInfo& info = registry.get("exporters.meshes");
  for (const char* bad : {"{ clearance: -1 }", "{ stl: obj }", "{ swap_ground_tenons: 3 }", "{ clearence: 1 }"}) {
    config::Diagnostics diags;
    EXPECT_EQ(info.create(YAML::Load(bad), "x.yaml", "pipeline[3] (exporters.meshes)", diags), nullptr) << bad;
    EXPECT_FALSE(diags.empty()) << bad;
  }
  config::Diagnostics diags;
  EXPECT_NE(info.create(YAML::Load("{ clearance: 0, stl: ascii }"), "x.yaml", "p", diags), nullptr) << diags.format();
  EXPECT_EQ(plugins::exporters::instance_stem("P3#2"), "P3_2");
  EXPECT_EQ(plugins::exporters::instance_stem("P12"), "P12");
}

TEST(MeshWrite, BinaryStlHeaderAndCounts) {
  const TriangleMesh cube = box_mesh(box(0, 0, 0, 1, 2, 3));
  const std::string bytes = io::stl_binary(cube, "solid-looking header");
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  EXPECT_NE(bytes.substr(0, 5), "solid");  // would make readers take it for ASCII
  const Stl s = parse_binary_stl(bytes);
  EXPECT_EQ(extent_um(s.vertices), box(0, 0, 0, 1, 2, 3));
  // Normals point out: the triangle with all corners at z = 3 mm faces +z.
  for (std::size_t t = 0; t < 12; ++t)
    if (s.vertices[3 * t][2] == 3.0f && s.vertices[3 * t + 1][2] == 3.0f && s.vertices[3 * t + 2][2] == 3.0f) {
      EXPECT_EQ(s.normals[t][2], 1.0f);
    }
}

}  // namespace
}  // namespace rif::solids_test
