#pragma once
/// @file How exporters.3mf lays the parts out: each part turned to lie flat, then the pieces
/// packed in rows on print plates (see 3mf.hpp). Plain data, so that tests can check the
/// layout without reading a 3MF file.

#include <cstddef>
#include <string>
#include <vector>

#include "rif/geometry/mesh_query.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"

namespace rif::plugins::exporters {

/// One common part as printed.
struct PrintObject {
  /// Its name ("P3").
  std::string name;
  /// Its triangles laid flat and scaled, mm, the lowest corner of its bounds at the origin.
  TriangleMesh mesh;
  /// The turn that lays it flat (part frame -> print frame).
  Rotation turn;
  /// Its extents on the plate (x, y) and its height (z), mm.
  double width = 0, depth = 0, height = 0;
};

/// One piece on a plate: a copy of an object.
struct PrintPiece {
  /// Index into PrintLayout::objects.
  std::size_t object = 0;
  /// Which copy (from 1) of how many.
  std::size_t copy = 1, copies = 1;
  /// The plate (from 0).
  std::size_t plate = 0;
  /// Where its lowest corner lies on the plate, mm (from the plate's corner).
  double x = 0, y = 0;
};

/// What to lay out on.
struct PlateOptions {
  double bed_width = 256, bed_depth = 256, spacing = 5, plate_gap = 30;
  /// 0: the largest of kModelScales at which every part fits.
  double scale = 0;
};

/// The scales tried when PlateOptions::scale is 0, largest first.
inline constexpr double kModelScales[] = {1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01};

/// The layout.
struct PrintLayout {
  std::vector<PrintObject> objects;
  std::vector<PrintPiece> pieces;
  std::size_t plates = 0;
  double scale = 1;
  PlateOptions options;
  /// Where plate `plate` starts along x in the file, mm.
  double plate_x(std::size_t plate) const { return static_cast<double>(plate) * (options.bed_width + options.plate_gap); }
  /// The words of the 3MF Description: scale, bed, and what lies on each plate.
  std::string description() const;
};

/// The turn that lays a part flat: the face direction (of the six) with the most mesh area
/// lying on the part's bounds in that direction goes down (-z), ties to the thinner extent
/// along it; then the longer of the other two extents along x.
Rotation lay_flat(const TriangleMesh& mesh);

/// The layout of `plan`'s common parts (with `solids`' meshes, else boxes): copies as in the
/// cut list (rif::copies_needed). Throws std::invalid_argument naming the part, its size and
/// the bed when one does not fit the bed at the scale given (or at the smallest model scale).
PrintLayout lay_out_parts(const JointPlan& plan, const PartSolids* solids, const PlateOptions& options);

}  // namespace rif::plugins::exporters
