// Conformance of every registered mesh cage fitter (DESIGN.md section 3: one harness for every
// strategy): each runs, through its stage interface and default options, on every shipped
// design mesh (configs/designs/*.obj, picked up as they appear) and on the fitter fixtures of
// tests/data/meshes, and must give sound cages: disjoint proper boxes, every contact a face patch
// of positive area, all cages in one piece, and a union close to the mesh (IoU, voxel-sampled).
// plane_grid must also use no more cages than the design's spec has boards
// (configs/designs/specs/<name>.yaml, the ground truth the mesh was made from).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rif/config/diagnostics.hpp"
#include "rif/geometry/mesh_query.hpp"
#include "rif/io/mesh.hpp"
#include "rif/model/cages.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;

struct Design {
  std::string name;
  std::string mesh;
  int boards = 0;         // from the spec; 0 when there is none
  bool plain = true;      // no rounded boards and no features
};

// The board count and plainness from a spec, read directly (the spec loader is a tool, not a
// library the tests link).
void read_spec(Design& d, const std::string& spec) {
  if (!fs::exists(spec)) return;
  const YAML::Node root = YAML::LoadFile(spec);
  const YAML::Node boards = root["boards"];
  d.boards = boards.IsSequence() ? static_cast<int>(boards.size()) : 0;
  if (root["features"] && root["features"].size() > 0) d.plain = false;
  for (const auto& b : boards) {
    if (b["round"]) d.plain = false;
  }
}

std::vector<Design> designs() {
  std::vector<Design> out;
  const fs::path shipped = test::source_path("configs/designs");
  if (fs::is_directory(shipped)) {
    for (const auto& e : fs::directory_iterator(shipped)) {
      if (e.path().extension() != ".obj") continue;
      Design d{e.path().stem().string(), e.path().string()};
      read_spec(d, (shipped / "specs" / (d.name + ".yaml")).string());
      out.push_back(d);
    }
  }
  // The fixtures with hand-known board counts, always (and alone while no design is shipped).
  out.push_back({"fixture_l_shape", test::source_path("tests/data/meshes/l_shape.obj"), 2, true});
  out.push_back({"fixture_table", test::source_path("tests/data/meshes/table.obj"), 5, true});
  out.push_back({"fixture_relief", test::source_path("tests/data/meshes/relief.obj"), 1, false});
  std::sort(out.begin(), out.end(), [](const Design& a, const Design& b) { return a.name < b.name; });
  return out;
}

// Intersection over union of the cages' union and the mesh, on a grid of about 300 samples
// along the largest side of their common bounding box (sample points at cell centres).
double iou(const MeshQuery& mesh, const DesignCages& cages) {
  BoundsD b = mesh.bounds();
  const Box cb = cages.bounds();
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    b.min[i] = std::min(b.min[i], static_cast<double>(cb.min[a]) / 1000.0);
    b.max[i] = std::max(b.max[i], static_cast<double>(cb.max[a]) / 1000.0);
  }
  const double step = std::max({b.extent(0), b.extent(1), b.extent(2)}) / 300.0;
  std::array<std::vector<double>, 3> axes;
  for (std::size_t a = 0; a < 3; ++a) {
    // An offset of an odd fraction of a step keeps samples off the faces of boards on whole mm.
    for (double c = b.min[a] + step * 0.4987; c < b.max[a]; c += step) axes[a].push_back(c);
  }
  const std::vector<std::uint8_t> in_mesh = mesh.inside_grid(axes[0], axes[1], axes[2]);
  std::vector<std::uint8_t> in_cages(in_mesh.size(), 0);
  const std::size_t nx = axes[0].size(), ny = axes[1].size();
  for (const Cage& c : cages.cages) {
    std::array<std::pair<std::size_t, std::size_t>, 3> r;
    for (int a = 0; a < 3; ++a) {
      const auto& v = axes[static_cast<std::size_t>(a)];
      const double lo = static_cast<double>(c.box.min[a]) / 1000.0, hi = static_cast<double>(c.box.max[a]) / 1000.0;
      r[static_cast<std::size_t>(a)] = {static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), lo) - v.begin()),
                                        static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), hi) - v.begin())};
    }
    for (std::size_t k = r[2].first; k < r[2].second; ++k) {
      for (std::size_t j = r[1].first; j < r[1].second; ++j) {
        for (std::size_t i = r[0].first; i < r[0].second; ++i) in_cages[i + nx * (j + ny * k)] = 1;
      }
    }
  }
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < in_mesh.size(); ++i) {
    both += (in_mesh[i] && in_cages[i]) ? 1 : 0;
    either += (in_mesh[i] || in_cages[i]) ? 1 : 0;
  }
  return either == 0 ? 0.0 : static_cast<double>(both) / static_cast<double>(either);
}

// The least IoU each fitter must reach at its default options: plane_grid on designs made of
// plain boards, and on designs with rounded edges or features; voxel everywhere.
double required_iou(const std::string& fitter, const Design& d) {
  if (fitter == "plane_grid") return d.plain ? 0.97 : 0.95;
  return 0.85;
}

TEST(FitterConformance, EveryMeshFitterOnEveryDesign) {
  Registry registry;
  plugins::register_all(registry);
  const std::vector<Design> all = designs();
  ASSERT_FALSE(all.empty());
  std::size_t fitters = 0;
  std::printf("%-22s %-12s %6s %6s %8s %8s\n", "design", "fitter", "cages", "boards", "IoU", "ms");
  for (const PluginInfo* info : registry.list(PluginKind::CageFitter)) {
    if (info->name == "yaml") continue;  // reads cages, not meshes
    ++fitters;
    for (const Design& d : all) {
      SCOPED_TRACE(info->full_name() + " on " + d.name);
      config::Diagnostics diags;
      std::unique_ptr<Plugin> plugin = info->create(YAML::Node(), "conformance", info->full_name(), diags);
      ASSERT_TRUE(plugin) << diags.format();
      auto* stage = dynamic_cast<pipeline::Stage*>(plugin.get());
      ASSERT_NE(stage, nullptr);
      EXPECT_EQ(stage->provides(), (std::vector<std::string>{CageSet::kArtifact}));

      config::ExperimentConfig config;
      config.file = "conformance";
      config.name = "conformance";
      config::DesignInput input;
      input.name = d.name;
      input.source = d.mesh;
      input.source_key = "mesh";
      config.designs.push_back(input);
      pipeline::Context ctx(config);
      const auto start = std::chrono::steady_clock::now();
      ASSERT_NO_THROW(stage->run(ctx));
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      const CageSet& set = ctx.get<CageSet>();
      ASSERT_EQ(set.designs.size(), 1u);
      const DesignCages& cages = set.designs[0];
      EXPECT_EQ(cages.design, d.name);
      ASSERT_FALSE(cages.cages.empty());

      for (const CageProblem& p : validate_cages(cages)) ADD_FAILURE() << p.message;
      for (const CageContact& c : cages.contacts) EXPECT_GT(c.area(), 0);
      EXPECT_EQ(contact_pieces(cages).size(), 1u) << "the cages fall apart";

      const MeshQuery mesh(io::read_mesh(d.mesh).mesh);
      const double score = iou(mesh, cages);
      EXPECT_GE(score, required_iou(info->name, d));
      if (info->name == "plane_grid" && d.boards > 0) {
        EXPECT_LE(cages.cages.size(), static_cast<std::size_t>(d.boards));
      }
      std::printf("%-22s %-12s %6zu %6d %8.4f %8.2f\n", d.name.c_str(), info->name.c_str(), cages.cages.size(), d.boards,
                  score, ms);
      RecordProperty(info->name + "." + d.name + ".iou", std::to_string(score));
    }
  }
  EXPECT_GE(fitters, 2u) << "plane_grid and voxel at least";
}

TEST(FitterConformance, EveryMeshFitterRejectsCageDesigns) {
  Registry registry;
  plugins::register_all(registry);
  for (const PluginInfo* info : registry.list(PluginKind::CageFitter)) {
    if (info->name == "yaml") continue;
    SCOPED_TRACE(info->full_name());
    config::Diagnostics diags;
    std::unique_ptr<Plugin> plugin = info->create(YAML::Node(), "conformance", info->full_name(), diags);
    auto* stage = dynamic_cast<pipeline::Stage*>(plugin.get());
    ASSERT_NE(stage, nullptr);
    config::ExperimentConfig config;
    config.file = "conformance";
    config::DesignInput input;
    input.name = "chair";
    input.source = test::source_path("configs/cages/chair.yaml");
    input.source_key = "cages";
    config.designs.push_back(input);
    config::StageSpec spec;
    spec.type = info->full_name();
    const std::string path = spec.path();
    config::Diagnostics found;
    stage->validate(pipeline::ValidationContext{registry, config, spec, path, found});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found.all()[0].message.find("design 'chair' is given as cages:"), std::string::npos);
    pipeline::Context ctx(config);
    EXPECT_THROW(stage->run(ctx), config::ConfigError);
  }
}

}  // namespace
}  // namespace rif
