#pragma once
/// @file The one CGAL translation unit of rif-make-designs: the union of a design's solids as one
/// closed triangle mesh, with plain-data results.

#include <array>
#include <string>
#include <vector>

#include "spec.hpp"

namespace rif::designs {

/// A design's watertight mesh (mm) and the checks it passed.
struct DesignMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< 0-based, counter-clockwise seen from outside
  double volume = 0;                          ///< signed volume of the mesh (positive: outward)
  double expected_volume = 0;                 ///< sum of the solids' volumes
  bool closed = false;
  bool manifold = false;          ///< no non-manifold vertex (edges are manifold by construction)
  bool self_intersecting = true;
  bool outward = false;
  int components = 0;
  int merged_vertices = 0;  ///< distinct exact points that rounded to one double point
};

/// Builds each solid as a prism, unions them all with exact corefinement (boards in face-contact
/// order, then features), merges coplanar regions into few triangles, converts to doubles and
/// checks the result. Throws std::runtime_error, naming the solids, when CGAL refuses a union or
/// a check fails.
DesignMesh build_design_mesh(const Spec& spec);

}  // namespace rif::designs
