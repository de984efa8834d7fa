#pragma once
/// @file Triangle meshes as plain data, and geometric queries on closed ones (point inside,
/// volume, crossings of axis-parallel lines). The queries are what the mesh cage fitters
/// (cage_fitters.plane_grid, cage_fitters.voxel) and their tests need; CGAL does the work inside
/// one translation unit (mesh_query_cgal.cpp), so this header pulls in no CGAL or OpenMesh.
///
/// ```cpp
/// rif::io::MeshReadResult read = rif::io::read_mesh("configs/designs/chair.obj");
/// rif::MeshQuery q(read.mesh);
/// bool in = q.inside(10, 10, 10);                      // CGAL Side_of_triangle_mesh
/// std::vector<std::uint8_t> cells = q.inside_grid(xs, ys, zs);  // a whole grid at once
/// ```
///
/// Coordinates are doubles in whatever unit the mesh is in (mm for meshes from
/// rif::io::read_mesh). Meshes are meant to be closed (every edge shared by two triangles); on an
/// open mesh the answers are still defined (and never crash) but mean little.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace rif {

/// An indexed triangle mesh: the plain-data form in which meshes cross module boundaries.
struct TriangleMesh {
  /// Vertex positions (x, y, z).
  std::vector<std::array<double, 3>> vertices;
  /// Triangles as 0-based indices into `vertices`, counter-clockwise seen from outside
  /// (the normal (b - a) x (c - a) points out of the solid).
  std::vector<std::array<std::uint32_t, 3>> triangles;

  /// Field-wise equality.
  bool operator==(const TriangleMesh&) const = default;
};

/// An axis-aligned box with double corners (e.g. a mesh's bounding box).
struct BoundsD {
  /// The smallest coordinate on each axis.
  std::array<double, 3> min{0, 0, 0};
  /// The largest coordinate on each axis.
  std::array<double, 3> max{0, 0, 0};

  /// max - min on `axis` (0, 1, 2).
  double extent(int axis) const { return max[static_cast<std::size_t>(axis)] - min[static_cast<std::size_t>(axis)]; }
};

/// The bounding box of the vertices that triangles use (all zeros for a mesh without triangles).
BoundsD mesh_bounds(const TriangleMesh& mesh);

/// The signed volume enclosed by the triangles (positive when they face outwards), by the
/// divergence theorem. Exact for closed meshes up to rounding; meaningless for open ones.
double signed_volume(const TriangleMesh& mesh);

/// The area of every triangle, in triangle order.
std::vector<double> triangle_areas(const TriangleMesh& mesh);

/// Where one axis-parallel line crosses the surface.
struct LineCrossing {
  /// The coordinate along the line's axis.
  double t = 0;
  /// +1 where the line enters the solid (going towards +axis), -1 where it leaves (for an
  /// outward-facing mesh; the signs swap for an inward-facing one).
  int entering = 0;

  /// Field-wise equality.
  bool operator==(const LineCrossing&) const = default;
};

/// Queries on one triangle mesh. Construction copies the mesh and prepares the grid queries
/// (linear time); the AABB tree behind inside() is built on its first call. All queries are
/// const and may be called from several threads at once.
///
/// Two inside tests are offered, which agree on closed meshes away from the surface:
/// - inside(): CGAL's Side_of_triangle_mesh (an AABB tree and ray shooting) on a Surface_mesh,
///   one point at a time. When the triangles do not form a valid polygon mesh (e.g. a
///   non-manifold vertex) it falls back to the crossing count below.
/// - inside_grid() and line_crossings(): lines parallel to an axis are crossed with the surface
///   exactly: the point-in-triangle tests are CGAL's exact 2D orientation predicates on the
///   triangles projected along the line, with a symbolic perturbation of the line (simulation of
///   simplicity) so that a line through an edge or a vertex of the projection is counted once,
///   never twice or not at all. A point is inside when the winding number of the surface around
///   it is not zero. This is how whole grids are classified fast (one line per grid row).
class MeshQuery {
 public:
  /// Prepares queries on `mesh` (copied). Triangles with an index out of range are ignored.
  explicit MeshQuery(const TriangleMesh& mesh);
  /// Frees the queries.
  ~MeshQuery();
  /// Moves the queries; the source may then only be destroyed or assigned to.
  MeshQuery(MeshQuery&&) noexcept;
  /// Moves the queries; the source may then only be destroyed or assigned to.
  MeshQuery& operator=(MeshQuery&&) noexcept;
  /// Not copyable (the AABB tree refers to its own mesh).
  MeshQuery(const MeshQuery&) = delete;
  /// Not copyable.
  MeshQuery& operator=(const MeshQuery&) = delete;

  /// True when (x, y, z) is strictly inside the closed surface (CGAL Side_of_triangle_mesh;
  /// a point on the surface counts as outside).
  bool inside(double x, double y, double z) const;
  /// The enclosed volume, |signed_volume| (the unit cubed).
  double volume() const;
  /// The bounding box of the mesh.
  const BoundsD& bounds() const;
  /// The mesh the queries run on.
  const TriangleMesh& mesh() const;

  /// Classifies every point (xs[i], ys[j], zs[k]) of a grid; the result has xs.size() *
  /// ys.size() * zs.size() entries, entry i + nx * (j + ny * k) is 1 for inside, 0 for outside.
  /// Each of xs, ys, zs must be sorted ascending (std::invalid_argument otherwise). A point on
  /// the surface goes to one side or the other, deterministically. Cost: one line per (j, k),
  /// linear in the triangles plus the crossings found.
  std::vector<std::uint8_t> inside_grid(const std::vector<double>& xs, const std::vector<double>& ys,
                                        const std::vector<double>& zs) const;

  /// The crossings of the line parallel to `axis` (0, 1, 2) through the point whose other two
  /// coordinates are (u, v) = the coordinates on axes (axis + 1) % 3 and (axis + 2) % 3, sorted
  /// by t (ties: leaving before entering). On a closed surface the entering signs sum to zero.
  std::vector<LineCrossing> line_crossings(int axis, double u, double v) const;

  /// The fraction of the box [lo, hi] (lo < hi on every axis) inside the mesh: along x exact
  /// (integrated between crossings), on n x n lines parallel to x at the centres of an n by n
  /// subdivision of the box's y-z section; n >= 1. Throws std::invalid_argument otherwise.
  double fill_ratio(const std::array<double, 3>& lo, const std::array<double, 3>& hi, int n) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rif
