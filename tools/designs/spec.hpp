#pragma once
/// @file Furniture design specs for rif-make-designs: a design is a list of axis-aligned boards
/// (optionally with rounded edges) plus small local features, in mm, z up, floor at z = 0.
///
/// Loading checks everything the mesh union relies on and reports every problem at once, each as
/// `file:line:col: path: message` (yaml-cpp marks are 0-based; we print them 1-based):
///   - unknown keys, wrong types, missing keys (reported at the parent map), bad values;
///   - two solids overlapping with positive volume;
///   - two solids touching only along an edge or at a corner where the union would be
///     non-manifold (two diagonally opposite quadrants filled, the other two empty);
///   - solids not all connected by face contacts (contacts of positive area);
///   - a contact on the rounded part of a rounded board;
///   - a design that does not stand on the floor (lowest z must be 0).
/// No CGAL here: this file compiles fast; the union lives in mesh.cpp.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rif::designs {

/// An axis-aligned box, min and max corners (mm).
struct Box {
  std::array<double, 3> lo{};
  std::array<double, 3> hi{};
  double volume() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
};

/// Rounds the four edges of a box parallel to `axis` (0 = x, 1 = y, 2 = z).
struct Rounding {
  double radius = 0;  ///< > 0 and less than half of each cross-section side
  int axis = 2;       ///< 0, 1 or 2
  int segments = 6;   ///< segments per quarter circle, 6..8
};

/// One board or one feature of a design.
struct Solid {
  std::string name;
  Box box;
  std::optional<Rounding> round;
  bool feature = false;  ///< a local feature (unioned on) rather than a board
  std::string type;      ///< feature type ("relief"); empty for boards
  std::string path;      ///< e.g. "boards[3] (seat)", for messages
  int line = 0;          ///< 1-based position of the solid's map in the spec, for messages
  int column = 0;
};

/// One design spec.
struct Spec {
  std::string file;  ///< the path it was read from
  std::string name;
  std::string units;  ///< always "mm"
  std::vector<Solid> solids;  ///< boards first, in file order, then features in file order
  int board_count = 0;
};

/// Reads and checks a spec. On any problem, appends messages to `diagnostics` and returns nothing.
std::optional<Spec> load_spec(const std::string& path, std::vector<std::string>& diagnostics);

/// The cross-section polygon (counter-clockwise, in the (u, v) coordinates of the plane
/// perpendicular to the extrusion axis, with u x v = axis) of a solid: its 4 box corners, or the
/// rounded rectangle with `segments` segments per quarter circle. u, v = (y, z) for axis x,
/// (z, x) for axis y and (x, y) for axis z.
std::vector<std::array<double, 2>> cross_section(const Solid& solid);

/// The extrusion axis used by cross_section(): the rounding axis, or z for a plain box.
int extrusion_axis(const Solid& solid);

/// Exact volume of the polygonal solid that the mesher builds (rounding included).
double solid_volume(const Solid& solid);

}  // namespace rif::designs
