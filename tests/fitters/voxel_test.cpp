// cage_fitters.voxel on meshes with hand-known answers, its options and its stage.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "plugins/cage_fitters/voxel/voxel.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/io/mesh.hpp"
#include "rif/pipeline/context.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using plugins::cage_fitters::VoxelCageFitter;
using plugins::cage_fitters::fit_voxels;
using plugins::cage_fitters::voxel_cages;
using plugins::cage_fitters::voxel_count;
using Options = VoxelCageFitter::Options;

std::string fixture(const std::string& name) { return test::source_path("tests/data/meshes/" + name); }
TriangleMesh load(const std::string& name) { return io::read_mesh(fixture(name)).mesh; }

Options sized(double voxel_size) {
  Options o;
  o.voxel_size = voxel_size;
  return o;
}

Length total_volume_mm3(const DesignCages& d) {
  Length v = 0;
  for (const Cage& c : d.cages) v += c.box.volume();
  return v / (kUnitsPerMm * kUnitsPerMm * kUnitsPerMm);
}

void expect_sound(const DesignCages& d) {
  for (const CageProblem& p : validate_cages(d)) ADD_FAILURE() << p.message;
  EXPECT_EQ(contact_pieces(d).size(), 1u);
}

TEST(Voxel, CubeIsOneCage) {
  const DesignCages d = voxel_cages("cube", load("cube.obj"), sized(2.5));
  ASSERT_EQ(d.cages.size(), 1u);
  EXPECT_EQ(d.cages[0].box, (Box{{0, 0, 0}, {10'000, 10'000, 10'000}}));
  // A voxel size that does not divide the cube shrinks to one that does: 4 mm -> 3 steps.
  const auto fit = fit_voxels(load("cube.obj"), sized(4));
  EXPECT_EQ(fit.grid[0], (std::vector<Length>{0, 3333, 6667, 10'000}));
  EXPECT_EQ(fit.inside_voxels, 27u);
  ASSERT_EQ(fit.boxes.size(), 1u);
}

TEST(Voxel, LShapeIsTwoCages) {
  const DesignCages d = voxel_cages("l", load("l_shape.obj"), sized(20));
  expect_sound(d);
  EXPECT_EQ(d.cages.size(), 2u);
  EXPECT_EQ(total_volume_mm3(d), 300 * 40 * 200 + 40 * 260 * 200);
}

TEST(Voxel, AlignedBoardsAreExact) {
  // Every board face of the table is on the 5 mm grid from the bounding box's corner.
  const DesignCages d = voxel_cages("table", load("table.obj"), sized(5));
  expect_sound(d);
  EXPECT_EQ(total_volume_mm3(d), 900 * 600 * 25 + 4 * 40 * 40 * 695);
  EXPECT_EQ(d.bounds(), (Box{{0, 0, 0}, {900'000, 600'000, 720'000}}));
}

TEST(Voxel, CoarseVoxelsStayWithinOneVoxel) {
  const TriangleMesh mesh = load("relief.obj");
  const auto fit = fit_voxels(mesh, sized(30));
  const BoundsD b = mesh_bounds(mesh);
  for (const Box& box : fit.boxes) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(box.min[a], std::llround(b.min[static_cast<std::size_t>(a)] * 1000));
      EXPECT_LE(box.max[a], std::llround(b.max[static_cast<std::size_t>(a)] * 1000));
    }
  }
  EXPECT_FALSE(fit.boxes.empty());
}

TEST(Voxel, SmallBoxesCanBeDropped) {
  Options o = sized(5);
  const auto all = fit_voxels(load("relief.obj"), o);
  o.min_box_voxels = 1'000'000;
  const auto none = fit_voxels(load("relief.obj"), o);
  EXPECT_TRUE(none.boxes.empty());
  EXPECT_EQ(none.dropped_voxels, all.inside_voxels);
}

TEST(Voxel, TooManyVoxelsIsAnError) {
  EXPECT_EQ(voxel_count(mesh_bounds(load("cube.obj")), 1), 1000u);
  Options o = sized(0.01);
  try {
    fit_voxels(load("table.obj"), o);
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("voxel_size = 0.01 mm needs 388800000000000 voxels for this 900 x 600 x 720 mm mesh, more "
                     "than max_voxels = 50000000; use voxel_size >= "),
              std::string::npos)
        << m;
  }
}

TEST(Voxel, StageFitsAndChecks) {
  config::ExperimentConfig c;
  c.file = "test.yaml";
  config::DesignInput d;
  d.name = "table";
  d.source = fixture("table.obj");
  d.source_key = "mesh";
  c.designs.push_back(d);
  pipeline::Context ctx(c);
  VoxelCageFitter stage(Options{});
  stage.run(ctx);
  ASSERT_EQ(ctx.get<CageSet>().designs.size(), 1u);
  EXPECT_FALSE(ctx.get<CageSet>().designs[0].cages.empty());

  pipeline::Context tiny(c);
  try {
    VoxelCageFitter(sized(0.05)).run(tiny);
    ADD_FAILURE() << "expected an error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(e.diagnostics().at(0).message.find("design 'table': voxel_size = 0.05 mm needs"), std::string::npos);
  }
}

}  // namespace
}  // namespace rif
