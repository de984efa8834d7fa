#pragma once
/// @file `exporters.laser`: laser-cutting files for building every common part as a stack of
/// planar sheets of one thickness T (plywood, MDF, acrylic), from the artifacts "plan" and
/// "solids" (rif::PartSolids: each part's exact solid as disjoint integer boxes).
///
/// Each part is cut as layers of thickness T across its thinnest axis (the stacking axis): a
/// part t thick becomes n = round(t / T) layers (at least 1); when t is not within
/// `thickness_tolerance` of n T the run gets a warning and the part is cut as n layers anyway.
/// Joint geometry that sticks out of the part's box along the stacking axis gets layers of T
/// of its own beyond the part's. A layer's shape is the part's cross-section at the layer's
/// mid-plane; joint geometry whose faces across the stacking axis fall inside a layer (farther
/// than `thickness_tolerance` from its boundaries) cannot be cut exactly and is reported as a
/// warning.
///
/// Outline: the boundary of the union of the cross-section's rectangles, as closed rectilinear
/// loops with the material on their left (outer loops counter-clockwise, holes clockwise, in
/// the cross-section's (u, v) frame), then offset outwards from the material by half the kerf
/// (outer loops grow, holes shrink) so that the cut pieces come out at their nominal size.
/// (u, v, stacking axis) is right-handed: z-stacked parts use (x, y), x-stacked (y, z),
/// y-stacked (z, x); the SVG shows the layer seen from the +stacking side, so that layers
/// stack without mirroring.
///
/// Files, below `fabrication/laser/` of the run's output folder:
/// - `P<i>_layer<k>.svg`, one per part and layer (k from 1, lowest along the stacking axis):
///   the layer's outline alone, with `margin` around it;
/// - `sheet<s>.svg`, s from 1: the pieces nested on sheets of `sheet_width` x `sheet_height`,
///   each layer as many times as the set needs the part (the most instances any one design
///   uses), packed by a skyline heuristic with `margin` between pieces and from the sheet's
///   edges, pieces possibly turned by a quarter turn. A piece that fits no sheet either way is an error: the stage writes the
///   per-part files, then fails naming the piece (never dropping it).
///
/// Every SVG has `width`/`height` in mm and a viewBox in mm (one user unit = 1 mm); cuts are
/// `<path fill="none" stroke="#ff0000" stroke-width="0.01">` (red hairlines); part labels, when
/// asked for, are black text to engrave (no stroke).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/geometry/vec.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// A point of the plane, integer units.
struct Point2 {
  /// First coordinate (u, or x on a sheet).
  Length x = 0;
  /// Second coordinate (v, or y on a sheet).
  Length y = 0;
  /// Memberwise comparison.
  auto operator<=>(const Point2&) const = default;
};

/// An axis-aligned rectangle [x0, x1] x [y0, y1] (proper when x0 < x1 and y0 < y1).
struct Rect2 {
  /// Lower x.
  Length x0 = 0;
  /// Lower y.
  Length y0 = 0;
  /// Upper x.
  Length x1 = 0;
  /// Upper y.
  Length y1 = 0;
};

/// A closed rectilinear loop: its corners in order (the last joins the first), no two
/// consecutive edges collinear, the material on the left of every edge.
struct OutlineLoop {
  /// The corners.
  std::vector<Point2> points;
  /// True for a hole (a clockwise loop: the material is outside it).
  bool hole = false;
};

/// The boundary of the union of `rects` (improper ones are ignored), exactly, on the grid of
/// their coordinates: outer loops counter-clockwise, holes clockwise. Rectangles that touch
/// only at a corner stay separate loops. Loops are ordered by their lowest, then leftmost,
/// corner.
std::vector<OutlineLoop> union_outline(std::span<const Rect2> rects);

/// The sum of the loops' edge lengths.
Length outline_perimeter(std::span<const OutlineLoop> loops);

/// The enclosed area in square units: outer loops count positive, holes negative (exact for
/// coordinates below 2^31 units, some 2 km).
std::int64_t outline_area(std::span<const OutlineLoop> loops);

/// The rectangles grown by `distance` on every side. The union of the grown rectangles is the
/// union of the originals offset outwards by `distance` with mitred corners (a Minkowski sum
/// with a square distributes over the union), which is exact for rectilinear outlines: feed
/// it to union_outline for the kerf-compensated outline (outer loops grow, holes shrink, a
/// hole narrower than 2 `distance` closes, pieces closer than that merge).
std::vector<Rect2> grow_rects(std::span<const Rect2> rects, Length distance);

/// The layers one part is cut as.
struct PartLayers {
  /// The stacking axis (0 x, 1 y, 2 z): the part's thinnest (the highest axis among equals).
  int axis = 2;
  /// Layers of the part's own thickness (the rest come from protruding joint geometry).
  std::size_t body_layers = 1;
  /// Per layer, lowest first: the slab [from, to] along the stacking axis.
  struct Layer {
    /// Where the slab starts.
    Length from = 0;
    /// Where it ends.
    Length to = 0;
    /// The cross-section at the mid-plane: disjoint rectangles in (u, v).
    std::vector<Rect2> rects;
    /// Their union's outline (before the kerf offset).
    std::vector<OutlineLoop> outline;
  };
  /// The layers (empty cross-sections left out).
  std::vector<Layer> layers;
  /// What could not be cut exactly, one sentence each.
  std::vector<std::string> warnings;
};

/// Slices `solid` (a part of extent `size`, part frame) into layers of `sheet` thickness (see
/// the file comment); `tolerance` is how far the thickness may be from a multiple of `sheet`,
/// and a face from a layer boundary, without a warning. `name` names the part in warnings.
PartLayers slice_part(const std::string& name, const Vec3i& size, const BoxSolid& solid, Length sheet,
                      Length tolerance);

/// One piece to nest: its bounding box's extents.
struct NestPiece {
  /// A name for messages ("P3 layer 1 (copy 2)").
  std::string name;
  /// Extent along the sheet's x.
  Length width = 0;
  /// Extent along the sheet's y.
  Length height = 0;
};

/// Where one piece went.
struct NestPlacement {
  /// Index into the pieces given.
  std::size_t piece = 0;
  /// The sheet (from 0).
  std::size_t sheet = 0;
  /// The piece's bounding box's top-left corner on the sheet (y grows downwards, as in SVG).
  Length x = 0;
  /// See x.
  Length y = 0;
  /// Turned by a quarter turn (its extents swapped).
  bool rotated = false;
};

/// The result of nesting.
struct NestResult {
  /// One entry per piece placed, in the order placed.
  std::vector<NestPlacement> placements;
  /// The number of sheets used.
  std::size_t sheets = 0;
  /// One sentence per piece that fits no sheet, naming it and its size (such pieces are not
  /// placed; the caller must not ignore this).
  std::vector<std::string> errors;
};

/// Packs `pieces` on sheets of `sheet_width` x `sheet_height` with a skyline (bottom-left)
/// heuristic: pieces go longest side first, each to the first sheet with room, at the spot
/// where its lower edge ends highest (then leftmost), turned by a quarter turn when that is
/// better or the only way it fits; a new sheet opens when none has room. Pieces keep `margin`
/// from each other and from the sheet's edges. Placed pieces never overlap and always lie
/// inside their sheet.
NestResult nest_pieces(std::span<const NestPiece> pieces, Length sheet_width, Length sheet_height, Length margin);

/// The stage `exporters.laser` (see the file comment). Needs "plan" and "solids".
class LaserExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry); lengths in mm.
  struct Options {
    /// Sheet thickness T: each part is cut as layers of this thickness.
    double thickness = 6.0;
    /// How far a part's thickness may be from a multiple of T, and a joint face across the
    /// stacking axis from a layer boundary, before a warning.
    double thickness_tolerance = 0.5;
    /// The laser's kerf (the width of material the beam burns away); outlines are offset by
    /// half of it, outer loops outwards, holes inwards.
    double kerf = 0.1;
    /// Sheet width (along the SVG's x).
    double sheet_width = 600.0;
    /// Sheet height (along the SVG's y).
    double sheet_height = 400.0;
    /// Space between nested pieces and from the sheet's edges (also around a single piece).
    double margin = 5.0;
    /// Engrave each piece's name ("P3.1", part and layer) on the sheets.
    bool labels = true;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit LaserExporter(Options options);

  /// Writes the SVG files below ctx.output_dir(), warning about inexact thicknesses and
  /// layers; throws pipeline::NoSolutionError when a piece fits no sheet (after writing the
  /// per-part files), std::runtime_error when a file cannot be written.
  void run(pipeline::Context& ctx) override;
  /// {"plan", "solids"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

}  // namespace rif::plugins::exporters
