// cage_fitters.plane_grid on meshes with hand-known answers, its options and its stage.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "plugins/cage_fitters/plane_grid/plane_grid.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/io/mesh.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using plugins::cage_fitters::PlaneGridCageFitter;
using plugins::cage_fitters::fit_plane_grid;
using plugins::cage_fitters::plane_grid_cages;
using Options = PlaneGridCageFitter::Options;

std::string fixture(const std::string& name) { return test::source_path("tests/data/meshes/" + name); }
TriangleMesh load(const std::string& name) { return io::read_mesh(fixture(name)).mesh; }

// A box in mm as micrometres.
Box mm(Length x0, Length y0, Length z0, Length x1, Length y1, Length z1) {
  return Box{{x0 * kUnitsPerMm, y0 * kUnitsPerMm, z0 * kUnitsPerMm}, {x1 * kUnitsPerMm, y1 * kUnitsPerMm, z1 * kUnitsPerMm}};
}

std::vector<Box> boxes_of(const DesignCages& d) {
  std::vector<Box> out;
  for (const Cage& c : d.cages) out.push_back(c.box);
  return out;
}

// Every cage set a fitter returns must be sound: proper, disjoint boxes, in one piece.
void expect_sound(const DesignCages& d) {
  for (const CageProblem& p : validate_cages(d)) ADD_FAILURE() << p.message;
  EXPECT_EQ(contact_pieces(d).size(), 1u);
}

TriangleMesh transformed(TriangleMesh mesh, int rotation, std::array<double, 3> shift) {
  for (auto& v : mesh.vertices) {
    const auto p = v;
    if (rotation == 1) v = {-p[1], p[0], p[2]};  // 90 degrees about z
    if (rotation == 2) v = {p[0], -p[2], p[1]};  // 90 degrees about x
    if (rotation == 3) v = {p[2], p[1], -p[0]};  // 90 degrees about y
    for (std::size_t a = 0; a < 3; ++a) v[a] += shift[a];
  }
  return mesh;
}

// The box sizes, each sorted (so that rotations compare equal), then sorted.
std::vector<std::array<Length, 3>> shapes(const std::vector<Box>& boxes) {
  std::vector<std::array<Length, 3>> out;
  for (const Box& b : boxes) {
    std::array<Length, 3> s{b.size().x, b.size().y, b.size().z};
    std::sort(s.begin(), s.end());
    out.push_back(s);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PlaneGrid, LShapeGivesTwoCages) {
  const DesignCages d = plane_grid_cages("l", load("l_shape.obj"), Options{});
  expect_sound(d);
  ASSERT_EQ(d.cages.size(), 2u);
  Length volume = 0;
  for (const Cage& c : d.cages) volume += c.box.volume() / (kUnitsPerMm * kUnitsPerMm * kUnitsPerMm);
  EXPECT_EQ(volume, 300 * 40 * 200 + 40 * 260 * 200);
  EXPECT_EQ(d.contacts.size(), 1u);
}

TEST(PlaneGrid, TableGivesItsFiveBoards) {
  const DesignCages d = plane_grid_cages("table", load("table.obj"), Options{});
  expect_sound(d);
  EXPECT_EQ(boxes_of(d), (std::vector<Box>{mm(50, 50, 0, 90, 90, 695), mm(810, 50, 0, 850, 90, 695),
                                           mm(50, 510, 0, 90, 550, 695), mm(810, 510, 0, 850, 550, 695),
                                           mm(0, 0, 695, 900, 600, 720)}));
  EXPECT_EQ(d.cages[0].label, "cage_1");
  EXPECT_EQ(d.cages[4].label, "cage_5");
  EXPECT_EQ(d.contacts.size(), 4u);
}

TEST(PlaneGrid, ShallowReliefIsIgnored) {
  const DesignCages d = plane_grid_cages("relief", load("relief.obj"), Options{});
  EXPECT_EQ(boxes_of(d), (std::vector<Box>{mm(0, 0, 0, 400, 20, 400)}));
  // Without the filters the relief makes its own cages.
  Options keep_all;
  keep_all.min_plane_area = 0;
  keep_all.min_thickness = 0;
  const DesignCages all = plane_grid_cages("relief", load("relief.obj"), keep_all);
  expect_sound(all);
  EXPECT_EQ(all.cages.size(), 2u);
  EXPECT_TRUE(all.find("cage_1") != nullptr);
  EXPECT_EQ(all.bounds(), mm(0, -3, 0, 400, 20, 400));
}

TEST(PlaneGrid, CellsCutByDroppedPlanesAreMeasured) {
  // The handle's end faces (30 x 30 mm) make planes at the default min_plane_area.
  EXPECT_EQ(boxes_of(plane_grid_cages("lid", load("lid_handle.obj"), Options{})),
            (std::vector<Box>{mm(0, 0, 0, 500, 350, 18), mm(190, 160, 18, 310, 190, 48)}));
  // Without them the cell above the lid spans the whole width: its centre is in the handle, but
  // only a quarter of it is, so it is not a cage (no 464 mm wide sliver).
  Options coarse;
  coarse.min_plane_area = 1000;
  const auto fit = fit_plane_grid(load("lid_handle.obj"), coarse);
  EXPECT_EQ(fit.boxes, (std::vector<Box>{mm(0, 0, 0, 500, 350, 18)}));
  EXPECT_EQ(fit.sampled_cells, 1u);
  // With the fill test off the centre decides.
  coarse.fill_samples = 0;
  EXPECT_EQ(fit_plane_grid(load("lid_handle.obj"), coarse).boxes.size(), 2u);
}

TEST(PlaneGrid, TranslatedAndRotatedCopiesGiveTheSameCages) {
  for (const char* name : {"l_shape.obj", "table.obj", "relief.obj", "lid_handle.obj"}) {
    const TriangleMesh mesh = load(name);
    const auto reference = shapes(fit_plane_grid(mesh, Options{}).boxes);
    for (int rotation = 0; rotation < 4; ++rotation) {
      SCOPED_TRACE(std::string(name) + " rotation " + std::to_string(rotation));
      const DesignCages d = plane_grid_cages("copy", transformed(mesh, rotation, {123.4, -56.7, 8.9}), Options{});
      expect_sound(d);
      EXPECT_EQ(shapes(boxes_of(d)), reference);
    }
  }
}

TEST(PlaneGrid, SnapRoundsPlanes) {
  Options o;
  o.snap = 1;
  const auto fit = fit_plane_grid(transformed(load("table.obj"), 0, {0.3, 0.2, -0.4}), o);
  for (const auto& planes : fit.planes) {
    for (Length p : planes) EXPECT_EQ(p % 1000, 0) << p;
  }
  EXPECT_EQ(fit.boxes.size(), 5u);
  EXPECT_EQ(fit.boxes.back(), mm(0, 0, 695, 900, 600, 720));
}

TEST(PlaneGrid, ThinPlateStillGivesOneCage) {
  // A 1 mm plate, thinner than min_thickness: the bounding box keeps both its faces.
  TriangleMesh plate = load("cube.obj");
  for (auto& v : plate.vertices) v[2] *= 0.1;
  const auto fit = fit_plane_grid(plate, Options{});
  ASSERT_EQ(fit.boxes.size(), 1u);
  EXPECT_EQ(fit.boxes[0], (Box{{0, 0, 0}, {10'000, 10'000, 1'000}}));
}

TEST(PlaneGrid, RoundedCornersAreSampled) {
  const std::string path = test::source_path("configs/designs/table.obj");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shipped designs";
  const auto fit = fit_plane_grid(io::read_mesh(path).mesh, Options{});
  EXPECT_GT(fit.sampled_cells, 0u);
  // The top keeps its full 900 x 600 footprint although its corners are rounded (r = 20).
  EXPECT_NE(std::find(fit.boxes.begin(), fit.boxes.end(), mm(0, 0, 695, 900, 600, 720)), fit.boxes.end());
}

// The options through the registry, as a config gives them.
std::vector<std::string> option_errors(const std::string& yaml) {
  Registry registry;
  plugins::register_all(registry);
  config::Diagnostics diags;
  const auto plugin = registry.get("cage_fitters.plane_grid").create(YAML::Load(yaml), "x.yaml", "pipeline[0]", diags);
  std::vector<std::string> out;
  for (const auto& d : diags.all()) out.push_back(d.message);
  EXPECT_EQ(plugin == nullptr, !out.empty());
  return out;
}

TEST(PlaneGrid, OptionsAreChecked) {
  EXPECT_TRUE(option_errors("{ plane_tolerance: 0.25, min_plane_area: 500, snap: 0.5 }").empty());
  EXPECT_EQ(option_errors("{ plane_tolerance: -1 }"), (std::vector<std::string>{"options.plane_tolerance = -1, must be >= 0"}));
  EXPECT_EQ(option_errors("{ normal_tolerance_deg: 45 }").size(), 1u);
  EXPECT_EQ(option_errors("{ fill_samples: 17 }").size(), 1u);
  EXPECT_EQ(option_errors("{ min_fill: 0 }").size(), 1u);
  EXPECT_EQ(option_errors("{ snap: 0 }").size(), 1u);
  const auto unknown = option_errors("{ plane_tolerence: 1 }");
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_NE(unknown[0].find("did you mean"), std::string::npos) << unknown[0];
}

config::ExperimentConfig experiment(const std::vector<std::pair<std::string, std::string>>& designs,
                                    const std::string& key = "mesh") {
  config::ExperimentConfig c;
  c.file = "test.yaml";
  c.name = "test";
  for (const auto& [name, path] : designs) {
    config::DesignInput d;
    d.name = name;
    d.source = path;
    d.source_key = key;
    c.designs.push_back(d);
  }
  return c;
}

std::vector<std::string> validation_errors(const config::ExperimentConfig& c) {
  Registry registry;
  plugins::register_all(registry);
  config::StageSpec spec;
  spec.type = "cage_fitters.plane_grid";
  const std::string path = spec.path();
  config::Diagnostics diags;
  PlaneGridCageFitter stage(Options{});
  stage.validate(pipeline::ValidationContext{registry, c, spec, path, diags});
  std::vector<std::string> out;
  for (const auto& d : diags.all()) out.push_back(d.format());
  return out;
}

TEST(PlaneGrid, StageFitsEveryDesign) {
  pipeline::Context ctx(experiment({{"table", fixture("table.obj")}, {"l", fixture("l_shape.obj")}}));
  PlaneGridCageFitter stage(Options{});
  EXPECT_EQ(stage.needs(), (std::vector<std::string>{"designs"}));
  EXPECT_EQ(stage.provides(), (std::vector<std::string>{"cages"}));
  stage.run(ctx);
  const CageSet& set = ctx.get<CageSet>();
  ASSERT_EQ(set.designs.size(), 2u);
  EXPECT_EQ(set.designs[0].design, "table");
  EXPECT_EQ(set.designs[0].cages.size(), 5u);
  EXPECT_EQ(set.designs[1].cages.size(), 2u);
  EXPECT_TRUE(ctx.warnings().empty());
}

TEST(PlaneGrid, StageWarnsAboutRepairs) {
  pipeline::Context ctx(experiment({{"cube", fixture("cube_inward.obj")}}));
  PlaneGridCageFitter(Options{}).run(ctx);
  ASSERT_EQ(ctx.warnings().size(), 1u);
  EXPECT_NE(ctx.warnings()[0].find("design 'cube': "), std::string::npos);
  EXPECT_NE(ctx.warnings()[0].find("faced inwards"), std::string::npos);
  EXPECT_EQ(ctx.get<CageSet>().designs.at(0).cages.size(), 1u);
}

TEST(PlaneGrid, StageRejectsCageDesignsAndBadMeshes) {
  const auto cages = validation_errors(experiment({{"shelf", fixture("table.obj")}}, "cages"));
  ASSERT_EQ(cages.size(), 1u);
  EXPECT_NE(cages[0].find("design 'shelf' is given as cages:"), std::string::npos) << cages[0];
  const std::string open = fixture("cube_open.obj");
  const auto bad = validation_errors(experiment({{"a", open}, {"b", fixture("three_pieces.obj")}, {"c", fixture("table.obj")}}));
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad[0].rfind(open + ": pipeline[0] (cage_fitters.plane_grid): design 'a': the mesh is open", 0), 0u) << bad[0];
  EXPECT_NE(bad[1].find("design 'b': the mesh has 3 separate components"), std::string::npos) << bad[1];
  pipeline::Context ctx(experiment({{"a", open}}));
  try {
    PlaneGridCageFitter(Options{}).run(ctx);
    ADD_FAILURE() << "a bad mesh must stop the stage";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.diagnostics().at(0).mark.file, open);
  }
}

}  // namespace
}  // namespace rif
