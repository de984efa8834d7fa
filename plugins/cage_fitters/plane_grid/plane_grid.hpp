#pragma once
/// @file `cage_fitters.plane_grid`: the paper's cage fitting (section 3, Preprocessing, Fig. 4).
/// For every design of the experiment given as `mesh: FILE`, the stage reads the mesh
/// (rif::io::read_mesh, in the experiment's `units:`), fits axis-aligned boxes to it and adds
/// them, with the contacts they make, to the "cages" artifact (rif::CageSet). Designs given as
/// `cages:` are rejected when the pipeline is built (use cage_fitters.yaml for them).
///
/// The fit, step by step (every step deterministic; lengths in mm unless said otherwise):
///
/// 1. **Planes.** Each triangle whose normal is within `normal_tolerance_deg` of a principal
///    axis votes, with its area, for a plane perpendicular to that axis at its centroid's
///    offset. Per axis, the votes are sorted by offset and clustered greedily: a cluster takes
///    votes while they are within `plane_tolerance` of its first vote. A cluster's plane is at
///    the area-weighted median offset of its votes (an offset some triangle really has, so an
///    exact board face stays exact even when the small facets next to a rounded edge join its
///    cluster); its weight is the cluster's area.
/// 2. **Filtering.** Clusters of less than `min_plane_area` mm^2 are dropped: the flat strips
///    of a faceted rounding, scan noise and other tiny facets make no grid lines (the fill test
///    below deals with the cells they pass through). The bounding box's two sides on each axis are added as weightless
///    planes. Then, per axis, while two planes are closer than `min_thickness`, the closest
///    pair (the lower one on a tie) is replaced by its heavier plane (a real plane beats a
///    bounding-box side; of two bounding-box sides the outer stays, else on equal weight the
///    upper): a feature that stands out less than that from a face (a 3 mm
///    relief) cannot make a thin slab of cells, so it is ignored. Offsets are then rounded to multiples of `snap`.
/// 3. **Grid and classification.** The planes of the three axes span a non-uniform grid of
///    cells. A cell is inside when its centre is inside the mesh (rif::MeshQuery::inside_grid,
///    exact crossing counts). A cell that some triangle not lying in a grid plane passes through
///    (a rounded edge, a tilted face, a dropped small plane; judged by the triangle's bounding
///    box) is instead measured: it is inside when at least `min_fill` of its volume is
///    (rif::MeshQuery::fill_ratio on `fill_samples`^2 lines, exact along each line).
///    `fill_samples: 0` keeps the centre test for every cell.
/// 4. **Boxes.** The inside cells are covered by boxes, largest first, with a one-step pilot
///    search. Plain greedy takes the box of unassigned inside cells with the largest volume,
///    marks its cells, and repeats; among boxes of equal volume the one with the smallest min
///    corner (compared z, then y, then x), then the smallest max corner, wins. The largest box is
///    found per pair of cell layers with the maximal-rectangle-in-a-histogram method
///    (O(nx ny) per pair; pairs whose layers the last box did not touch keep their answer).
///    Plain greedy can pierce a board with a larger box that reaches through it (a bed platform
///    running through the headboard cuts the headboard in two), so each step instead looks at
///    the largest few maximal candidate boxes (the best box of every layer pair along each of
///    the three axes; at most 6), finishes the cover greedily after each, and takes the
///    candidate whose cover needs the fewest boxes (ties: the earlier candidate in the order
///    above). The greedy choice is the first candidate, so the result never has more boxes
///    than plain greedy; completions stop as soon as they cannot win, and the search is cut
///    down (fewer candidates, at last plain greedy) when it could visit more than 2e7 cells.
/// 5. **Cages.** The boxes, in integer micrometres (grid planes), sorted by min corner (z, y,
///    x), become cages "cage_1", "cage_2", ... Since all boxes come from one grid, boxes meet
///    exactly: never overlapping, touching neighbours share whole face patches.
///
/// The criteria are the paper's: few cages, each a tight box, neighbours in contact without
/// overlap or gap. Option lengths are in mm whatever the experiment's `units:` (which sets the
/// unit of the mesh files only).

#include <array>
#include <cstddef>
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

/// The stage `cage_fitters.plane_grid` (see the file comment). Needs "designs", provides "cages".
class PlaneGridCageFitter : public pipeline::MeshCageFitter {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// Degrees: a triangle votes for a plane when its normal is within this angle of an axis.
    /// In [0, 45).
    double normal_tolerance_deg = 5.0;
    /// mm: votes within this distance of a cluster's first vote join the cluster (>= 0).
    double plane_tolerance = 0.5;
    /// mm^2: clusters of less area make no plane (>= 0). Extra planes only refine the grid (the
    /// cover merges the cells again); this keeps tiny facets of roundings and scan noise out.
    double min_plane_area = 200.0;
    /// mm: two planes on one axis closer than this are merged into the heavier one, so no cage
    /// is thinner than this unless the whole design is (>= 0; 0 merges nothing).
    double min_thickness = 5.0;
    /// Lines per axis of the section for the fill test of cells that non-grid geometry passes
    /// through (0 to 16; 0 turns the fill test off).
    int fill_samples = 4;
    /// The fraction of a measured cell's volume that must be inside for the cell to be inside,
    /// in (0, 1].
    double min_fill = 0.5;
    /// mm: plane offsets are rounded to multiples of this; 0.001 keeps whole micrometres
    /// (>= 0.001).
    double snap = 0.001;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit PlaneGridCageFitter(Options options);


  /// The options the stage was made with.
  const Options& options() const { return options_; }

 protected:
  std::string_view stage_name() const override;
  DesignCages fit(const std::string& design, const TriangleMesh& mesh) const override;
  std::string no_cages_message() const override;
 private:
  Options options_;
};

/// What fit_plane_grid found, for tests, benchmarks and messages.
struct PlaneGridFit {
  /// The boxes in integer micrometres, sorted by min corner (z, y, x); disjoint, from one grid.
  std::vector<Box> boxes;
  /// The grid planes per axis (micrometres, strictly increasing; the bounding box included).
  std::array<std::vector<Length>, 3> planes;
  /// How many grid cells were found inside.
  std::size_t inside_cells = 0;
  /// How many cells were given the fill test (measured).
  std::size_t sampled_cells = 0;
};

/// Fits boxes to `mesh` (in mm, closed, as from rif::io::read_mesh) by the method in the file
/// comment. Returns no boxes when no cell is inside (an empty or very thin mesh).
PlaneGridFit fit_plane_grid(const TriangleMesh& mesh, const PlaneGridCageFitter::Options& options);

/// fit_plane_grid's boxes as the cages of design `design` (labels cage_1, cage_2, ...), with
/// contacts.
DesignCages plane_grid_cages(const std::string& design, const TriangleMesh& mesh,
                             const PlaneGridCageFitter::Options& options);

}  // namespace rif::plugins::cage_fitters
