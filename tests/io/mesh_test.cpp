// rif::io::read_mesh: every format, units, every documented repair and every documented error,
// and robustness against files that are not meshes at all.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "rif/config/diagnostics.hpp"
#include "rif/geometry/mesh_query.hpp"
#include "rif/io/mesh.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) { return test::source_path("tests/data/meshes/" + name); }

// The diagnostics of a read that must fail; fails the test when the read succeeds.
std::vector<config::Diagnostic> errors_of(const std::string& path, const std::string& units = "mm") {
  try {
    io::read_mesh(path, units);
  } catch (const config::ConfigError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << path << " was read without error";
  return {};
}

// All messages of a failing read, one per line.
std::string messages_of(const std::string& path, const std::string& units = "mm") {
  std::string out;
  for (const config::Diagnostic& d : errors_of(path, units)) {
    EXPECT_EQ(d.mark.file, path) << "every diagnostic names the mesh file";
    out += d.message + "\n";
  }
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// A binary STL of the 10 mm cube (84-byte header and count, 50 bytes per facet).
std::string binary_stl(const TriangleMesh& mesh, std::uint32_t claimed_count) {
  std::string out(80, ' ');
  out.replace(0, 20, "binary cube for rif ");
  out.append(reinterpret_cast<const char*>(&claimed_count), 4);
  for (const auto& t : mesh.triangles) {
    float normal[3] = {0, 0, 0};
    out.append(reinterpret_cast<const char*>(normal), 12);
    for (std::uint32_t v : t) {
      const float p[3] = {static_cast<float>(mesh.vertices[v][0]), static_cast<float>(mesh.vertices[v][1]),
                          static_cast<float>(mesh.vertices[v][2])};
      out.append(reinterpret_cast<const char*>(p), 12);
    }
    out.append(2, '\0');
  }
  return out;
}

void expect_cube(const io::MeshReadResult& r, double side) {
  EXPECT_EQ(r.mesh.vertices.size(), 8u);
  EXPECT_EQ(r.mesh.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(r.mesh), side * side * side, 1e-9 * side * side * side);
  const BoundsD b = mesh_bounds(r.mesh);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(b.extent(a), side, 1e-9 * side);
}

TEST(MeshRead, ReadsEveryFormat) {
  for (const char* name : {"cube.obj", "cube_quads.obj", "cube.off", "cube.ply", "cube_ascii.stl"}) {
    SCOPED_TRACE(name);
    const io::MeshReadResult r = io::read_mesh(fixture(name));
    expect_cube(r, 10);
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
  }
}

TEST(MeshRead, ReadsBinaryStl) {
  const TriangleMesh cube = io::read_mesh(fixture("cube.obj")).mesh;
  const std::string dir = test::scratch_dir("mesh-stl");
  const std::string path = dir + "/cube_binary.stl";
  std::ofstream(path, std::ios::binary) << binary_stl(cube, 12);
  const io::MeshReadResult r = io::read_mesh(path);
  expect_cube(r, 10);
  EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
}

TEST(MeshRead, ReadsUpperCaseExtensions) {
  const std::string dir = test::scratch_dir("mesh-case");
  fs::copy_file(fixture("cube.obj"), dir + "/CUBE.OBJ");
  expect_cube(io::read_mesh(dir + "/CUBE.OBJ"), 10);
}

TEST(MeshRead, ScalesByUnits) {
  expect_cube(io::read_mesh(fixture("cube.obj"), "mm"), 10);
  expect_cube(io::read_mesh(fixture("cube.obj"), "cm"), 100);
  expect_cube(io::read_mesh(fixture("cube.obj"), "in"), 254);
  expect_cube(io::read_mesh(fixture("cube.obj"), "m"), 10'000);
  EXPECT_NE(messages_of(fixture("cube.obj"), "ft").find("unknown units 'ft'"), std::string::npos);
  EXPECT_DOUBLE_EQ(io::mm_per_unit("in"), 25.4);
  EXPECT_EQ(io::mm_per_unit("yd"), 0.0);
}

TEST(MeshRead, MissingFileIsAnError) {
  const std::string path = fixture("no_such_mesh.obj");
  const auto d = errors_of(path);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].format(), path + ": cannot open mesh file: no such file");
}

TEST(MeshRead, UnsupportedExtensionIsAnError) {
  EXPECT_NE(messages_of(fixture("cube.xyz")).find("unsupported mesh format '.xyz'; supported: .obj, .off, .stl"),
            std::string::npos);
}

TEST(MeshRead, EmptyAndUnreadableFilesAreErrors) {
  const std::string dir = test::scratch_dir("mesh-empty");
  const std::string empty = test::write_file(dir, "empty.stl", "");
  EXPECT_NE(messages_of(empty).find("the mesh file is empty"), std::string::npos);
  EXPECT_NE(messages_of(fixture("empty.obj")).find("the mesh has no faces"), std::string::npos);
  EXPECT_NE(messages_of(fixture("garbage.ply")).find("cannot read the mesh as ply"), std::string::npos);
}

TEST(MeshRead, NonFiniteCoordinatesAreAnError) {
  EXPECT_EQ(messages_of(fixture("nan.obj")), "vertex 3 (line 4) has a non-finite coordinate 'nan'\n");
  const std::string dir = test::scratch_dir("mesh-nan");
  const std::string off = test::write_file(dir, "nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n");
  EXPECT_EQ(messages_of(off), "vertex 3 has a non-finite coordinate 'inf' (line 5)\n");
  // Binary STL stores floats, so a NaN reaches rif's own check.
  TriangleMesh cube = io::read_mesh(fixture("cube.obj")).mesh;
  cube.vertices[2][1] = std::numeric_limits<double>::quiet_NaN();
  const std::string stl = dir + "/nan.stl";
  std::ofstream(stl, std::ios::binary) << binary_stl(cube, 12);
  const std::string m = messages_of(stl);
  EXPECT_EQ(m, "vertex 3 of facet 1 has a non-finite coordinate\n");
}

TEST(MeshRead, MissingVertexIsAnError) {
  const std::string m = messages_of(fixture("bad_index.obj"));
  EXPECT_NE(m.find("refers to vertex 7, but the mesh has 3 vertices"), std::string::npos) << m;
}

TEST(MeshRead, OpenMeshIsAnError) {
  const std::string m = messages_of(fixture("cube_open.obj"));
  EXPECT_NE(m.find("the mesh is open: 4 boundary edges (used by one triangle only) in 1 hole, e.g. the edge from"),
            std::string::npos)
      << m;
}

TEST(MeshRead, NonManifoldEdgesAreAnError) {
  const std::string m = messages_of(fixture("edge_touching.obj"));
  EXPECT_NE(m.find("non-manifold edge"), std::string::npos) << m;
  EXPECT_NE(m.find("(4 triangles)"), std::string::npos) << m;
}

TEST(MeshRead, NonManifoldVertexIsAnErrorAndSoAreSeveralComponents) {
  const auto d = errors_of(fixture("corner_touching.obj"));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NE(d[0].message.find("1 non-manifold vertex (where parts of the surface touch at a single point), e.g. at "
                              "(10, 10, 10) mm"),
            std::string::npos)
      << d[0].message;
  EXPECT_NE(d[1].message.find("2 separate components with 12 and 12 triangles"), std::string::npos) << d[1].message;
}

TEST(MeshRead, SeveralComponentsAreAnErrorWithTheirSizes) {
  const std::string m = messages_of(fixture("three_pieces.obj"));
  EXPECT_NE(m.find("the mesh has 3 separate components with 12, 12 and 12 triangles; a design must be one connected "
                   "solid"),
            std::string::npos)
      << m;
}

TEST(MeshRead, AbsurdSizesSuggestUnits) {
  const std::string small = messages_of(fixture("chair_in_metres.obj"), "mm");
  EXPECT_NE(small.find("the mesh is 0.4 x 0.42 x 0.84 mm with units 'mm', smaller than 1 mm; probably the wrong "
                       "units: with units 'm' it would be 840 mm"),
            std::string::npos)
      << small;
  const std::string large = messages_of(fixture("table.obj"), "m");
  EXPECT_NE(large.find("with units 'm', larger than 100 m; probably the wrong units: with units 'mm' it would be 900 "
                       "mm; with units 'cm' it would be 9000 mm"),
            std::string::npos)
      << large;
  // The same file in its right unit is fine.
  EXPECT_NO_THROW(io::read_mesh(fixture("chair_in_metres.obj"), "m"));
}

TEST(MeshRead, MergesDuplicateVertices) {
  const io::MeshReadResult r = io::read_mesh(fixture("cube_duplicates.obj"));
  expect_cube(r, 10);
  EXPECT_EQ(joined(r.warnings), "merged 28 duplicate vertices (same position)\n");
}

TEST(MeshRead, DropsUnusedVertices) {
  const io::MeshReadResult r = io::read_mesh(fixture("cube_unused.obj"));
  expect_cube(r, 10);
  EXPECT_EQ(joined(r.warnings), "ignored 2 vertices that no face uses\n");
}

TEST(MeshRead, RemovesDegenerateTriangles) {
  const io::MeshReadResult r = io::read_mesh(fixture("cube_degenerate.obj"));
  expect_cube(r, 10);
  EXPECT_EQ(joined(r.warnings), "removed 2 degenerate triangles (zero area or repeated corners)\n");
}

TEST(MeshRead, FlipsInwardFacingMeshes) {
  const io::MeshReadResult r = io::read_mesh(fixture("cube_inward.obj"));
  expect_cube(r, 10);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("the mesh faced inwards (negative volume -1000 mm^3); flipped all triangles"),
            std::string::npos);
}

TEST(MeshRead, FixesInconsistentOrientation) {
  const io::MeshReadResult r = io::read_mesh(fixture("cube_mixed_orientation.obj"));
  expect_cube(r, 10);
  EXPECT_EQ(joined(r.warnings), "inconsistent orientation fixed: flipped 3 triangles to agree with their neighbours\n");
}

TEST(MeshRead, RepairsCanBeTurnedOffAndChecksRelaxed) {
  io::MeshReadOptions keep;
  keep.fix_orientation = false;
  const io::MeshReadResult r = io::read_mesh(fixture("cube_inward.obj"), "mm", keep);
  EXPECT_LT(signed_volume(r.mesh), 0);
  io::MeshReadOptions lenient;
  lenient.require_closed = false;
  lenient.require_single_component = false;
  lenient.require_manifold = false;
  EXPECT_EQ(io::read_mesh(fixture("cube_open.obj"), "mm", lenient).mesh.triangles.size(), 10u);
  EXPECT_EQ(io::read_mesh(fixture("three_pieces.obj"), "mm", lenient).mesh.triangles.size(), 36u);
}

// Nothing a file contains may crash the reader: truncations and corruptions of every fixture in
// every format, random bytes, and a binary STL whose header claims a billion facets.
TEST(MeshRead, NeverCrashesOnGarbage) {
  const std::string dir = test::scratch_dir("mesh-garbage");
  std::vector<std::string> sources;
  for (const auto& entry : fs::directory_iterator(test::source_path("tests/data/meshes"))) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    sources.push_back(s.str());
  }
  const TriangleMesh cube = io::read_mesh(fixture("cube.obj")).mesh;
  sources.push_back(binary_stl(cube, 12));
  sources.push_back(binary_stl(cube, 1'000'000'000));
  std::mt19937 rng(7);
  int files = 0;
  for (const std::string& text : sources) {
    std::vector<std::string> variants{text, text.substr(0, text.size() / 2), text.substr(0, text.size() / 3)};
    std::string corrupted = text;
    for (int k = 0; k < 8 && !corrupted.empty(); ++k) {
      corrupted[rng() % corrupted.size()] = static_cast<char>(rng() % 256);
    }
    variants.push_back(corrupted);
    std::string noise(200, '\0');
    for (char& c : noise) c = static_cast<char>(rng() % 256);
    variants.push_back(noise);
    for (const std::string& variant : variants) {
      for (const char* ext : {".obj", ".off", ".stl", ".ply"}) {
        const std::string path = test::write_file(dir, "g" + std::to_string(files++) + ext, variant);
        try {
          io::read_mesh(path);
        } catch (const config::ConfigError& e) {
          ASSERT_FALSE(e.diagnostics().empty());
          EXPECT_EQ(e.diagnostics()[0].mark.file, path);
        }
      }
    }
  }
}

TEST(MeshRead, ReadsFromSeveralThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::vector<int> ok(8, 0);
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&ok, i] {
      const char* names[] = {"cube.obj", "cube.off", "cube_ascii.stl", "cube.ply"};
      for (int k = 0; k < 10; ++k) {
        const io::MeshReadResult r = io::read_mesh(fixture(names[(i + k) % 4]));
        ok[static_cast<std::size_t>(i)] += r.mesh.triangles.size() == 12u ? 1 : 0;
      }
    });
  }
  for (auto& t : threads) t.join();
  for (int n : ok) EXPECT_EQ(n, 10);
}

}  // namespace
}  // namespace rif
