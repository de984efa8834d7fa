#pragma once
/// @file `cage_fitters.voxel`: cages from a uniform voxelization, for meshes that are not built
/// of axis-aligned boards (rounded edges, small tilts, scanned shapes) where extracted planes
/// say little. For every design of the experiment given as `mesh: FILE`, the stage reads the
/// mesh (rif::io::read_mesh, in the experiment's `units:`), fits boxes and adds them, with their
/// contacts, to the "cages" artifact (rif::CageSet). Designs given as `cages:` are rejected when
/// the pipeline is built.
///
/// The fit (deterministic):
///
/// 1. **Grid.** On each axis the bounding box is cut into n = ceil(extent / `voxel_size`)
///    equal steps (so a step is at most `voxel_size` and the grid spans the box exactly: outer
///    faces are exact); grid lines are rounded to whole micrometres.
/// 2. **Voxels.** A voxel is inside when its centre is inside the mesh (rif::MeshQuery::
///    inside_grid: exact crossing counts along x, one line per (y, z) row, a parity scanline).
/// 3. **Boxes.** Greedy merging in scan order (x fastest, then y, then z): from the first
///    unassigned inside voxel, grow along +x as long as voxels are free, then along +y as long
///    as the whole row is free, then along +z as long as the whole rectangle is free; mark the
///    box and continue the scan. Boxes of fewer than `min_box_voxels` voxels are dropped (this
///    leaves those voxels uncovered).
/// 4. **Cages.** The boxes, sorted by min corner (z, y, x), become cages "cage_1", ... They come
///    from one grid, so they never overlap and touching neighbours share whole face patches;
///    every face is within one voxel of the mesh's surface.
///
/// Option lengths are in mm whatever the experiment's `units:` (which sets the mesh unit).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/geometry/box.hpp"
#include "rif/geometry/mesh_query.hpp"
#include "rif/model/cages.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/mesh_cage_fitter.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::cage_fitters {

/// The stage `cage_fitters.voxel` (see the file comment). Needs "designs", provides "cages".
class VoxelCageFitter : public pipeline::MeshCageFitter {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// mm: the largest voxel side (> 0). Each axis uses the largest step not above it that
    /// divides the bounding box evenly.
    double voxel_size = 5.0;
    /// Boxes of fewer voxels than this are dropped (>= 1; 1 keeps every box).
    std::int64_t min_box_voxels = 1;
    /// A design needing more voxels than this is an error naming the voxel size that would fit
    /// (>= 1); it bounds memory (one byte per voxel) and time.
    std::int64_t max_voxels = 50'000'000;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit VoxelCageFitter(Options options);


  /// The options the stage was made with.
  const Options& options() const { return options_; }

 protected:
  std::string_view stage_name() const override;
  DesignCages fit(const std::string& design, const TriangleMesh& mesh) const override;
  std::string no_cages_message() const override;
  std::string check_mesh(const TriangleMesh& mesh) const override;
 private:
  Options options_;
};

/// What fit_voxels found.
struct VoxelFit {
  /// The boxes in integer micrometres, sorted by min corner (z, y, x).
  std::vector<Box> boxes;
  /// The grid lines per axis (micrometres, strictly increasing).
  std::array<std::vector<Length>, 3> grid;
  /// Voxels found inside.
  std::size_t inside_voxels = 0;
  /// Inside voxels left uncovered because their box was smaller than min_box_voxels.
  std::size_t dropped_voxels = 0;
};

/// The number of voxels fit_voxels would use for a mesh with these bounds (mm).
std::uint64_t voxel_count(const BoundsD& bounds, double voxel_size);

/// Fits boxes to `mesh` (in mm, closed) by the method in the file comment. Throws
/// std::invalid_argument when the mesh needs more than options.max_voxels voxels.
VoxelFit fit_voxels(const TriangleMesh& mesh, const VoxelCageFitter::Options& options);

/// fit_voxels' boxes as the cages of design `design` (labels cage_1, ...), with contacts.
DesignCages voxel_cages(const std::string& design, const TriangleMesh& mesh, const VoxelCageFitter::Options& options);

}  // namespace rif::plugins::cage_fitters
