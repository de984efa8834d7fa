#include "voxel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "rif/config/diagnostics.hpp"
#include "rif/io/mesh.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::cage_fitters {

namespace {

namespace fs = std::filesystem;

constexpr const char* kStage = "cage_fitters.voxel";

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// Steps along one axis: the fewest equal steps of at most voxel_size (at least one). The small
// slack keeps an extent that is a whole multiple of the size (600 mm at 5 mm) from gaining a
// sliver voxel through rounding.
std::uint64_t steps(double extent, double voxel_size) {
  const double n = std::ceil(extent / voxel_size - 1e-9);
  return n < 1 ? 1 : static_cast<std::uint64_t>(n);
}

// The voxel-count problem for a mesh, or "" when it fits.
std::string too_many(const BoundsD& bounds, const VoxelCageFitter::Options& o) {
  const std::uint64_t count = voxel_count(bounds, o.voxel_size);
  if (count <= static_cast<std::uint64_t>(o.max_voxels)) return "";
  // The volume scales with the cube of the size: suggest the size that fits.
  const double suggested = o.voxel_size * std::cbrt(static_cast<double>(count) / static_cast<double>(o.max_voxels)) * 1.01;
  return "voxel_size = " + num(o.voxel_size) + " mm needs " + std::to_string(count) + " voxels for this " +
         num(bounds.extent(0)) + " x " + num(bounds.extent(1)) + " x " + num(bounds.extent(2)) +
         " mm mesh, more than max_voxels = " + std::to_string(o.max_voxels) + "; use voxel_size >= " +
         num(suggested) + " or raise max_voxels";
}

}  // namespace

std::uint64_t voxel_count(const BoundsD& bounds, double voxel_size) {
  std::uint64_t count = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const std::uint64_t n = steps(bounds.extent(axis), voxel_size);
    // Saturate rather than overflow on absurd sizes; the caller only compares.
    count = n != 0 && count > UINT64_MAX / n ? UINT64_MAX : count * n;
  }
  return count;
}

VoxelFit fit_voxels(const TriangleMesh& mesh, const VoxelCageFitter::Options& o) {
  VoxelFit fit;
  if (mesh.triangles.empty()) return fit;
  const BoundsD bounds = mesh_bounds(mesh);
  if (const std::string problem = too_many(bounds, o); !problem.empty()) throw std::invalid_argument(problem);

  // Step 1: the grid, in micrometres, and the voxel centres in mm.
  std::array<std::vector<double>, 3> centres;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const std::uint64_t n = steps(bounds.extent(static_cast<int>(axis)), o.voxel_size);
    std::vector<Length>& g = fit.grid[axis];
    for (std::uint64_t i = 0; i <= n; ++i) {
      const double mm = i == n ? bounds.max[axis]
                               : bounds.min[axis] + bounds.extent(static_cast<int>(axis)) * static_cast<double>(i) / static_cast<double>(n);
      g.push_back(std::llround(mm * 1000.0));
    }
    g.erase(std::unique(g.begin(), g.end()), g.end());
    if (g.size() < 2) return fit;
    for (std::size_t i = 0; i + 1 < g.size(); ++i) centres[axis].push_back(static_cast<double>(g[i] + g[i + 1]) / 2000.0);
  }

  // Step 2.
  std::vector<std::uint8_t> free = MeshQuery(mesh).inside_grid(centres[0], centres[1], centres[2]);
  const std::size_t nx = centres[0].size(), ny = centres[1].size(), nz = centres[2].size();
  for (std::uint8_t b : free) fit.inside_voxels += b;
  auto at = [&](std::size_t i, std::size_t j, std::size_t k) -> std::uint8_t& { return free[i + nx * (j + ny * k)]; };

  // Step 3: grow x, then y, then z from each unassigned voxel in scan order.
  for (std::size_t k = 0; k < nz; ++k) {
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        if (!at(i, j, k)) continue;
        std::size_t i1 = i + 1;
        while (i1 < nx && at(i1, j, k)) ++i1;
        auto row_free = [&](std::size_t jj, std::size_t kk) {
          for (std::size_t ii = i; ii < i1; ++ii) {
            if (!at(ii, jj, kk)) return false;
          }
          return true;
        };
        std::size_t j1 = j + 1;
        while (j1 < ny && row_free(j1, k)) ++j1;
        std::size_t k1 = k + 1;
        for (; k1 < nz; ++k1) {
          bool all = true;
          for (std::size_t jj = j; jj < j1 && all; ++jj) all = row_free(jj, k1);
          if (!all) break;
        }
        for (std::size_t kk = k; kk < k1; ++kk) {
          for (std::size_t jj = j; jj < j1; ++jj) {
            for (std::size_t ii = i; ii < i1; ++ii) at(ii, jj, kk) = 0;
          }
        }
        const std::size_t voxels = (i1 - i) * (j1 - j) * (k1 - k);
        if (static_cast<std::int64_t>(voxels) < o.min_box_voxels) {
          fit.dropped_voxels += voxels;
          continue;
        }
        const auto& g = fit.grid;
        fit.boxes.push_back(Box{{g[0][i], g[1][j], g[2][k]}, {g[0][i1], g[1][j1], g[2][k1]}});
      }
    }
  }
  // The scan already yields boxes in (z, y, x) order of their min corners.
  return fit;
}

DesignCages voxel_cages(const std::string& design, const TriangleMesh& mesh, const VoxelCageFitter::Options& options) {
  const VoxelFit fit = fit_voxels(mesh, options);
  std::vector<Cage> cages;
  for (std::size_t i = 0; i < fit.boxes.size(); ++i) {
    cages.push_back(Cage{CageId{}, "cage_" + std::to_string(i + 1), fit.boxes[i]});
  }
  return make_design_cages(design, std::move(cages));
}

const config::Schema<VoxelCageFitter::Options>& VoxelCageFitter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("cage_fitters.voxel options");
    s.field("voxel_size", &Options::voxel_size, "mm: the largest voxel side").gt(0);
    s.field("min_box_voxels", &Options::min_box_voxels, "boxes of fewer voxels are dropped").ge(1);
    s.field("max_voxels", &Options::max_voxels, "a design needing more voxels is an error").ge(1);
    return s;
  }();
  return schema;
}

VoxelCageFitter::VoxelCageFitter(Options options) : options_(options) {}

std::string_view VoxelCageFitter::stage_name() const { return kStage; }

std::string VoxelCageFitter::check_mesh(const TriangleMesh& mesh) const { return too_many(mesh_bounds(mesh), options_); }

DesignCages VoxelCageFitter::fit(const std::string& design, const TriangleMesh& mesh) const {
  return voxel_cages(design, mesh, options_);
}

std::string VoxelCageFitter::no_cages_message() const {
  return "no voxel is inside the mesh (voxel_size = " + num(options_.voxel_size) +
         " mm; is the design thinner than half a voxel?)";
}

}  // namespace rif::plugins::cage_fitters

namespace rif::plugins {

void register_cage_fitters_voxel(Registry& registry) {
  registry.add_plugin<cage_fitters::VoxelCageFitter>(
      PluginKind::CageFitter, "voxel",
      "fits axis-aligned boxes to meshes through a uniform voxel grid (for rounded, tilted or scanned shapes)");
}

}  // namespace rif::plugins
