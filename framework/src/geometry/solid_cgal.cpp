// The CGAL translation unit of the part solids (rif/geometry/solid_mesh.hpp): corefinement on
// Surface_mesh with exact constructions, and Nef_polyhedron_3 where corefinement refuses. Kept
// apart from everything else because these headers take long to compile.

#include "rif/geometry/solid_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

namespace rif {

namespace {

// Exact constructions: corefinement creates intersection points, and with an inexact kernel
// coplanar faces (a tenon standing on its part's face, a pocket opening on it) would meet at
// rounded points and leave slivers or refuse.
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;
namespace PMP = CGAL::Polygon_mesh_processing;

// Corner i of a box: x from bit 0, y from bit 1, z from bit 2 (0: min, 1: max). Each face lists
// its corners counter-clockwise seen from outside.
constexpr int kFaces[6][4] = {
    {0, 2, 3, 1},  // -z
    {4, 5, 7, 6},  // +z
    {0, 1, 5, 4},  // -y
    {2, 6, 7, 3},  // +y
    {0, 4, 6, 2},  // -x
    {1, 3, 7, 5},  // +x
};

Vec3i corner(const Box& b, int i) {
  return {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
}

// Appends the box as a closed component of `m`.
void append_box(SurfaceMesh& m, const Box& b) {
  SurfaceMesh::Vertex_index v[8];
  for (int i = 0; i < 8; ++i) {
    const Vec3i c = corner(b, i);
    v[i] = m.add_vertex(Point(double(c.x), double(c.y), double(c.z)));
  }
  for (const auto& f : kFaces) {
    m.add_face(v[f[0]], v[f[1]], v[f[2]]);
    m.add_face(v[f[0]], v[f[2]], v[f[3]]);
  }
}

bool closed_boxes_meet(const Box& a, const Box& b) {
  for (int ax = 0; ax < 3; ++ax)
    if (a.max[ax] < b.min[ax] || b.max[ax] < a.min[ax]) return false;
  return true;
}

// The boxes grouped so that boxes of different groups do not even touch: a group's union can
// then be laid beside the other groups' in one mesh without any Boolean operation, and only
// boxes that touch or overlap are corefined with each other.
std::vector<std::vector<Box>> touching_groups(std::span<const Box> boxes) {
  std::vector<std::size_t> parent(boxes.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (closed_boxes_meet(boxes[i], boxes[j])) parent[find(i)] = find(j);
  std::vector<std::vector<Box>> groups;
  std::vector<std::size_t> group_of(boxes.size(), static_cast<std::size_t>(-1));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::size_t r = find(i);
    if (group_of[r] == static_cast<std::size_t>(-1)) {
      group_of[r] = groups.size();
      groups.emplace_back();
    }
    groups[group_of[r]].push_back(boxes[i]);
  }
  return groups;
}

std::vector<Box> proper_only(std::span<const Box> boxes) {
  std::vector<Box> out;
  for (const Box& b : boxes)
    if (b.is_proper()) out.push_back(b);
  return out;
}

// The union of `boxes` as one mesh (see touching_groups); false when a corefinement refused.
bool merged_mesh(const std::vector<Box>& boxes, SurfaceMesh& out, SolidMeshReport& report) {
  for (const std::vector<Box>& group : touching_groups(boxes)) {
    SurfaceMesh united;
    append_box(united, group.front());
    for (std::size_t i = 1; i < group.size(); ++i) {
      SurfaceMesh next;
      append_box(next, group[i]);
      SurfaceMesh result;
      ++report.corefinements;
      if (!PMP::corefine_and_compute_union(united, next, result)) return false;
      united = std::move(result);
    }
    out += united;
  }
  return true;
}

bool is_integer(const Kernel::FT& x) {
  // Box coordinates are far below 2^53, so an integer value survives the round trip exactly.
  const double d = CGAL::to_double(CGAL::exact(x));
  return d == std::floor(d) && Kernel::FT(d) == x;
}

bool on_grid(const Point& p) { return is_integer(p.x()) && is_integer(p.y()) && is_integer(p.z()); }

// The axis along which a triangle is flat (all its corners share that coordinate), or -1.
int flat_axis(const Point& a, const Point& b, const Point& c) {
  for (int ax = 0; ax < 3; ++ax)
    if (a[ax] == b[ax] && b[ax] == c[ax]) return ax;
  return -1;
}

// The sign of the triangle's orientation seen along `ax` (its corners projected on the other
// two axes, in cyclic order).
int orientation_along(int ax, const Point& a, const Point& b, const Point& c) {
  const int u = (ax + 1) % 3, v = (ax + 2) % 3;
  const Kernel::Point_2 pa(a[u], a[v]), pb(b[u], b[v]), pc(c[u], c[v]);
  return static_cast<int>(CGAL::orientation(pa, pb, pc));
}

// Removes the vertices that corefinement put where a triangle's diagonal crossed another face's
// edge: exact rational points, which would be rounded on output. Every face here is
// axis-aligned, so such a vertex lies inside one flat patch or on a straight crease between
// two; moving it onto a neighbour w that lies in the planes of all its faces (an edge collapse)
// keeps the surface the same set of points as long as no remaining triangle flips, which the
// exact orientations check. Vertices that cannot be moved so stay (the mesh is valid either
// way).
void remove_off_grid_vertices(SurfaceMesh& m) {
  using Halfedge = SurfaceMesh::Halfedge_index;
  for (int round = 0; round < 4; ++round) {
    bool progress = false;
    std::vector<SurfaceMesh::Vertex_index> off;
    for (const auto v : m.vertices())
      if (!on_grid(m.point(v))) off.push_back(v);
    if (off.empty()) return;
    std::sort(off.begin(), off.end(), [&](SurfaceMesh::Vertex_index a, SurfaceMesh::Vertex_index b) {
      return CGAL::compare_xyz(m.point(a), m.point(b)) == CGAL::SMALLER;
    });
    for (const auto v : off) {
      if (m.is_removed(v)) continue;
      const Point pv = m.point(v);
      // Candidates: the outgoing halfedges v -> w, grid neighbours first.
      std::vector<Halfedge> out;
      for (const Halfedge h : CGAL::halfedges_around_target(m.halfedge(v), m)) out.push_back(m.opposite(h));
      // Grid neighbours first, then by position, so that the result does not depend on the
      // order in which corefinement numbered the vertices.
      std::sort(out.begin(), out.end(), [&](Halfedge a, Halfedge b) {
        const Point& pa = m.point(m.target(a));
        const Point& pb = m.point(m.target(b));
        const bool ga = on_grid(pa), gb = on_grid(pb);
        if (ga != gb) return ga;
        return CGAL::compare_xyz(pa, pb) == CGAL::SMALLER;
      });
      for (const Halfedge h : out) {
        const auto w = m.target(h);
        const Point pw = m.point(w);
        const auto e = m.edge(h);
        if (!CGAL::Euler::does_satisfy_link_condition(e, m)) continue;
        bool valid = true;
        for (const auto f : CGAL::faces_around_target(m.halfedge(v), m)) {
          if (f == SurfaceMesh::null_face()) {
            valid = false;
            break;
          }
          // The faces on the edge v-w vanish; every other one has v replaced by w.
          std::array<SurfaceMesh::Vertex_index, 3> c{};
          int k = 0;
          bool has_w = false;
          for (const auto u : CGAL::vertices_around_face(m.halfedge(f), m)) {
            if (k < 3) c[static_cast<std::size_t>(k)] = u;
            ++k;
            has_w = has_w || u == w;
          }
          if (k != 3) {
            valid = false;
            break;
          }
          if (has_w) continue;
          std::array<Point, 3> before{m.point(c[0]), m.point(c[1]), m.point(c[2])};
          std::array<Point, 3> after = before;
          for (std::size_t i = 0; i < 3; ++i)
            if (c[i] == v) after[i] = pw;
          const int ax = flat_axis(before[0], before[1], before[2]);
          if (ax < 0 || pw[ax] != pv[ax]) {
            valid = false;
            break;
          }
          const int o = orientation_along(ax, after[0], after[1], after[2]);
          if (o == 0 || o != orientation_along(ax, before[0], before[1], before[2])) {
            valid = false;
            break;
          }
        }
        if (!valid) continue;
        const auto kept = CGAL::Euler::collapse_edge(e, m);
        m.point(kept) = pw;
        progress = true;
        break;
      }
    }
    if (!progress) return;
  }
}

// The coordinate rounded from its exact value: the lazy kernel's to_double may answer from an
// interval, whose width depends on what was computed before; the exact value does not.
double coordinate(const Kernel::FT& x) { return CGAL::to_double(CGAL::exact(x)); }

TriangleMesh to_triangle_mesh(const SurfaceMesh& m) {
  TriangleMesh out;
  std::vector<std::uint32_t> index(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
  for (const auto v : m.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(out.vertices.size());
    const Point& p = m.point(v);
    out.vertices.push_back({coordinate(p.x()), coordinate(p.y()), coordinate(p.z())});
  }
  for (const auto f : m.faces()) {
    std::vector<std::uint32_t> corners;
    for (const auto v : CGAL::vertices_around_face(m.halfedge(f), m)) corners.push_back(index[v.idx()]);
    // Corefinement outputs triangles; a fan keeps any polygon correct all the same.
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) out.triangles.push_back({corners[0], corners[i], corners[i + 1]});
  }
  return out;
}

Nef nef_of_box(const Box& b) {
  SurfaceMesh m;
  append_box(m, b);
  return Nef(m);
}

// The slow, always-working path: Nef polyhedra represent non-manifold results (two pockets
// meeting along an edge) that a Surface_mesh cannot, so corefinement refuses them.
TriangleMesh nef_solid(const Box& base, const std::vector<Box>& adds, const std::vector<Box>& removes) {
  Nef solid = nef_of_box(base);
  for (const Box& a : adds) solid = solid.join(nef_of_box(a));
  if (!removes.empty()) {
    Nef cut = nef_of_box(removes.front());
    for (std::size_t i = 1; i < removes.size(); ++i) cut = cut.join(nef_of_box(removes[i]));
    solid = solid.difference(cut);
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  CGAL::convert_nef_polyhedron_to_polygon_soup(solid, points, polygons, true);
  TriangleMesh out;
  for (const Point& p : points) out.vertices.push_back({coordinate(p.x()), coordinate(p.y()), coordinate(p.z())});
  for (const auto& poly : polygons)
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      out.triangles.push_back({static_cast<std::uint32_t>(poly[0]), static_cast<std::uint32_t>(poly[i]),
                               static_cast<std::uint32_t>(poly[i + 1])});
  // The conversion's orientation is not documented as outward for every volume; make sure.
  if (mesh_volume(out) < 0)
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

}  // namespace

TriangleMesh box_with_cutters(const Box& base, std::span<const Box> adds_in, std::span<const Box> removes_in,
                              SolidMeshReport* report_out) {
  if (!base.is_proper()) throw std::invalid_argument("box_with_cutters: the base box " + to_string(base) + " is not proper");
  SolidMeshReport report;
  const std::vector<Box> adds = proper_only(adds_in);
  const std::vector<Box> removes = proper_only(removes_in);
  TriangleMesh out;
  bool ok = true;
  SurfaceMesh solid;
  append_box(solid, base);
  if (!adds.empty()) {
    SurfaceMesh merged;
    ok = merged_mesh(adds, merged, report);
    if (ok) {
      SurfaceMesh result;
      ++report.corefinements;
      ok = PMP::corefine_and_compute_union(solid, merged, result);
      if (ok) solid = std::move(result);
    }
  }
  if (ok && !removes.empty()) {
    SurfaceMesh merged;
    ok = merged_mesh(removes, merged, report);
    if (ok) {
      SurfaceMesh result;
      ++report.corefinements;
      ok = PMP::corefine_and_compute_difference(solid, merged, result);
      if (ok) solid = std::move(result);
    }
  }
  if (ok) {
    remove_off_grid_vertices(solid);
    for (const auto v : solid.vertices()) report.off_grid_vertices += on_grid(solid.point(v)) ? 0 : 1;
    out = to_triangle_mesh(solid);
  } else {
    report.nef_fallback = true;
    out = nef_solid(base, adds, removes);
  }
  if (report_out != nullptr) *report_out = report;
  return canonical(out);
}

}  // namespace rif
