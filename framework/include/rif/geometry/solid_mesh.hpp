#pragma once
/// @file Closed triangle meshes of box solids with joint cutters (paper section 6.3, end: "adopt
/// the joint geometry onto the associated common part by constructive solid geometry
/// operations"), and checks on triangle meshes. Plain data in and out; CGAL does the Boolean
/// operations inside one translation unit (solid_cgal.cpp), so this header pulls in no CGAL.
///
/// ```cpp
/// const rif::Box part{{0, 0, 0}, {40'000, 40'000, 430'000}};   // micrometres
/// const rif::Box tenon{{13'333, 13'333, 430'000}, {26'666, 26'666, 440'000}};
/// rif::TriangleMesh m = rif::box_with_cutters(part, {&tenon, 1}, {});
/// assert(rif::is_closed_manifold(m) && rif::mesh_volume(m) > 0);
/// ```
///
/// Coordinates are in integer units (micrometres) stored as doubles. The exact solid's corners
/// are all integer points, but corefinement also splits the triangles' diagonals where they
/// cross other faces' edges, at exact rational points. Those vertices are then moved onto a
/// neighbour by edge collapses (every face is axis-aligned, so a collapse within the vertex's
/// planes, checked with exact orientations, leaves the surface the same set of points); the
/// rare ones no collapse can remove stay, rounded to double (SolidMeshReport says how many).

#include <cstddef>
#include <optional>
#include <span>

#include "rif/geometry/box.hpp"
#include "rif/geometry/mesh_query.hpp"
#include "rif/geometry/rotation.hpp"

namespace rif {

/// A 128-bit signed integer, for exact volumes in cubic micrometres (a GCC/Clang extension;
/// `__extension__` keeps -Wpedantic quiet about it).
__extension__ typedef __int128 Int128;

/// How box_with_cutters got its result.
struct SolidMeshReport {
  /// Boolean operations done by corefinement (CGAL::Polygon_mesh_processing).
  std::size_t corefinements = 0;
  /// True when a corefinement refused (its result would not be a manifold surface mesh) and
  /// the whole solid was recomputed with Nef_polyhedron_3 instead. The mesh is then still
  /// closed, but may have non-manifold edges or vertices where two pieces touch along an edge.
  bool nef_fallback = false;
  /// Vertices left off the integer grid (see the file comment); usually 0.
  std::size_t off_grid_vertices = 0;
};

/// (base ∪ adds) minus removes as a closed, outward-oriented triangle mesh (units). Improper
/// (flat or empty) boxes are ignored. The adds are merged into one mesh and united with the
/// base in one corefinement, and the removes are merged into one mesh and subtracted in one
/// corefinement (boxes that touch or overlap are first united among themselves; boxes apart
/// from all others are simply put side by side in the merged mesh), never one cutter at a
/// time. Exact arithmetic throughout (Exact_predicates_exact_constructions_kernel). When a
/// corefinement refuses, the solid is recomputed with Nef polyhedra (see SolidMeshReport).
/// Without any cutter the result is box_mesh(base). The result is in canonical order (see
/// canonical()), so the same input gives the same mesh in every run. Thread-safe (no shared
/// state).
TriangleMesh box_with_cutters(const Box& base, std::span<const Box> adds, std::span<const Box> removes,
                              SolidMeshReport* report = nullptr);

/// The 12 outward triangles of a proper box (8 vertices), in units, in canonical order.
TriangleMesh box_mesh(const Box& box);

/// `mesh` in a canonical order: vertices sorted by position (x, then y, then z), each triangle
/// rotated to start at its smallest index (orientation kept), triangles sorted; triangles with
/// an index out of range are dropped. Two meshes with the same vertices and triangles in any
/// order come out equal. (box_with_cutters returns this form: corefinement's own output order
/// changes from run to run.)
TriangleMesh canonical(const TriangleMesh& mesh);

/// The enclosed volume (signed: positive for outward-facing triangles), by the divergence
/// theorem. Computed exactly in 128-bit integers when every coordinate is an integer (then
/// only the final conversion to double rounds), else in doubles.
double mesh_volume(const TriangleMesh& mesh);

/// The exact enclosed volume when every coordinate is an integer of magnitude below 2^40 and
/// six times the volume is divisible by 6 (always so for axis-aligned solids); nullopt
/// otherwise.
std::optional<Int128> exact_mesh_volume(const TriangleMesh& mesh);

/// True when the triangles form closed, oriented 2-manifolds: every index is in range, no
/// triangle repeats a vertex, every undirected edge is used by exactly two triangles that run
/// along it in opposite directions, and the triangles around each vertex form a single fan.
/// (Several separate closed components are allowed.) An empty mesh is not closed.
bool is_closed_manifold(const TriangleMesh& mesh);

/// `mesh` under `t` (world = R * local + t); the orientation is kept, since R is a proper
/// rotation.
TriangleMesh transformed(const TriangleMesh& mesh, const Transform& t);

}  // namespace rif
