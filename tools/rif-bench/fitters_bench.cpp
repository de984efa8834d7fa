// rif-bench, cage fitting: the mesh cage fitters on every shipped design (configs/designs/*.obj).
//   rif-bench --benchmark_filter=Fit                fitting time per design and fitter
//   rif-bench --benchmark_filter=VoxelSize          voxel time and IoU against voxel size
// Benchmarks are registered at start-up from the designs found, so new designs are picked up
// without an edit. Counters: cages (the number fitted), iou (of the cages' union against the
// mesh, sampled on a grid of about 300 points along the longest side), triangles.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bench_support.hpp"
#include "plugins/cage_fitters/plane_grid/plane_grid.hpp"
#include "plugins/cage_fitters/voxel/voxel.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/geometry/mesh_query.hpp"
#include "rif/io/mesh.hpp"
#include "rif/model/cages.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"

namespace {

namespace fs = std::filesystem;
namespace fitters = rif::plugins::cage_fitters;

struct Design {
  std::string name;
  std::string path;
};

std::vector<Design> shipped_designs() {
  std::vector<Design> out;
  const fs::path dir = fs::path(RIF_SOURCE_DIR) / "configs" / "designs";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".obj") out.push_back({e.path().stem().string(), e.path().string()});
  }
  std::sort(out.begin(), out.end(), [](const Design& a, const Design& b) { return a.name < b.name; });
  return out;
}

const rif::Registry& registry() { return rif::bench::registry(); }

// The IoU of the cages' union against the mesh, on cell-centre samples.
double iou(const rif::MeshQuery& mesh, const std::vector<rif::Box>& boxes) {
  rif::BoundsD b = mesh.bounds();
  for (const rif::Box& box : boxes) {
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::size_t>(a);
      b.min[i] = std::min(b.min[i], static_cast<double>(box.min[a]) / 1000.0);
      b.max[i] = std::max(b.max[i], static_cast<double>(box.max[a]) / 1000.0);
    }
  }
  const double step = std::max({b.extent(0), b.extent(1), b.extent(2)}) / 300.0;
  std::array<std::vector<double>, 3> axes;
  for (std::size_t a = 0; a < 3; ++a) {
    for (double c = b.min[a] + step * 0.4987; c < b.max[a]; c += step) axes[a].push_back(c);
  }
  const std::vector<std::uint8_t> in_mesh = mesh.inside_grid(axes[0], axes[1], axes[2]);
  std::vector<std::uint8_t> in_boxes(in_mesh.size(), 0);
  const std::size_t nx = axes[0].size(), ny = axes[1].size();
  for (const rif::Box& box : boxes) {
    std::array<std::pair<std::size_t, std::size_t>, 3> r;
    for (int a = 0; a < 3; ++a) {
      const auto& v = axes[static_cast<std::size_t>(a)];
      r[static_cast<std::size_t>(a)] = {
          static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), static_cast<double>(box.min[a]) / 1000.0) - v.begin()),
          static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), static_cast<double>(box.max[a]) / 1000.0) - v.begin())};
    }
    for (std::size_t k = r[2].first; k < r[2].second; ++k) {
      for (std::size_t j = r[1].first; j < r[1].second; ++j) {
        for (std::size_t i = r[0].first; i < r[0].second; ++i) in_boxes[i + nx * (j + ny * k)] = 1;
      }
    }
  }
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < in_mesh.size(); ++i) {
    both += (in_mesh[i] && in_boxes[i]) ? 1 : 0;
    either += (in_mesh[i] || in_boxes[i]) ? 1 : 0;
  }
  return either == 0 ? 0.0 : static_cast<double>(both) / static_cast<double>(either);
}

// Reading and checking a design mesh (part of every stage run).
void read_mesh(benchmark::State& state, const Design& d) {
  std::size_t triangles = 0;
  for (auto _ : state) triangles = rif::io::read_mesh(d.path).mesh.triangles.size();
  state.counters["triangles"] = static_cast<double>(triangles);
}

// A registered fitter's whole stage (read, check, fit, contacts) on one design, default options.
void fit_stage(benchmark::State& state, const rif::PluginInfo* info, const Design& d) {
  rif::config::Diagnostics diags;
  const std::unique_ptr<rif::Plugin> plugin = info->create(YAML::Node(), "bench", info->full_name(), diags);
  auto* stage = dynamic_cast<rif::pipeline::Stage*>(plugin.get());
  if (!stage) {
    state.SkipWithError("not a stage");
    return;
  }
  rif::config::ExperimentConfig config;
  config.file = "bench";
  rif::config::DesignInput input;
  input.name = d.name;
  input.source = d.path;
  input.source_key = "mesh";
  config.designs.push_back(input);
  std::vector<rif::Box> boxes;
  for (auto _ : state) {
    rif::pipeline::Context ctx(config);
    stage->run(ctx);
    const auto& cages = ctx.get<rif::CageSet>().designs.at(0).cages;
    state.PauseTiming();
    boxes.clear();
    for (const rif::Cage& c : cages) boxes.push_back(c.box);
    state.ResumeTiming();
  }
  const rif::MeshQuery mesh(rif::io::read_mesh(d.path).mesh);
  state.counters["cages"] = static_cast<double>(boxes.size());
  state.counters["iou"] = iou(mesh, boxes);
}

// The fit alone on a mesh read beforehand.
void fit_only(benchmark::State& state, const std::string& fitter, const Design& d) {
  const rif::TriangleMesh mesh = rif::io::read_mesh(d.path).mesh;
  std::vector<rif::Box> boxes;
  for (auto _ : state) {
    boxes = fitter == "plane_grid" ? fitters::fit_plane_grid(mesh, {}).boxes : fitters::fit_voxels(mesh, {}).boxes;
    benchmark::DoNotOptimize(boxes.data());
  }
  state.counters["cages"] = static_cast<double>(boxes.size());
  state.counters["iou"] = iou(rif::MeshQuery(mesh), boxes);
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}

// The voxel fit at one voxel size (tenths of a mm in the argument).
void voxel_size(benchmark::State& state, const Design& d) {
  const rif::TriangleMesh mesh = rif::io::read_mesh(d.path).mesh;
  fitters::VoxelCageFitter::Options o;
  o.voxel_size = static_cast<double>(state.range(0)) / 10.0;
  o.max_voxels = 200'000'000;  // the sweep goes finer than the default limit allows for the bed
  fitters::VoxelFit fit;
  for (auto _ : state) {
    fit = fitters::fit_voxels(mesh, o);
    benchmark::DoNotOptimize(fit.boxes.data());
  }
  state.counters["voxel_mm"] = o.voxel_size;
  state.counters["voxels"] = static_cast<double>(rif::plugins::cage_fitters::voxel_count(rif::mesh_bounds(mesh), o.voxel_size));
  state.counters["cages"] = static_cast<double>(fit.boxes.size());
  state.counters["iou"] = iou(rif::MeshQuery(mesh), fit.boxes);
}

// Registers everything for the designs present when the program starts.
const bool registered = [] {
  const std::vector<Design> designs = shipped_designs();
  for (const Design& d : designs) {
    benchmark::RegisterBenchmark(("BM_ReadMesh/" + d.name).c_str(), read_mesh, d)->Unit(benchmark::kMillisecond);
  }
  for (const rif::PluginInfo* info : registry().list(rif::PluginKind::CageFitter)) {
    if (info->name == "yaml") continue;
    for (const Design& d : designs) {
      benchmark::RegisterBenchmark(("BM_FitStage/" + info->name + "/" + d.name).c_str(), fit_stage, info, d)
          ->Unit(benchmark::kMillisecond);
    }
  }
  for (const std::string fitter : {"plane_grid", "voxel"}) {
    for (const Design& d : designs) {
      benchmark::RegisterBenchmark(("BM_FitOnly/" + fitter + "/" + d.name).c_str(), fit_only, fitter, d)
          ->Unit(benchmark::kMillisecond);
    }
  }
  // The sweep on a few designs of different character: plain boards (bed, bookshelf_1), 18 mm
  // boards off the voxel grid (office_box_1), a relief (chair), rounded corners (table).
  for (const Design& d : designs) {
    if (d.name != "bed" && d.name != "bookshelf_1" && d.name != "office_box_1" && d.name != "chair" &&
        d.name != "table") {
      continue;
    }
    benchmark::RegisterBenchmark(("BM_VoxelSize/" + d.name).c_str(), voxel_size, d)
        ->Arg(25)
        ->Arg(50)
        ->Arg(100)
        ->Arg(200)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
