// The CGAL translation unit of the framework's mesh queries (rif/geometry/mesh_query.hpp).
// Everything CGAL stays in here: the header shows plain data only, because CGAL headers take
// long to compile and would otherwise leak into every file that asks "is this point inside?".

#include "rif/geometry/mesh_query.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace rif {

namespace {

// Inexact constructions are enough: the only constructions are the points themselves, and the
// decisions (orientation of projected triangles, side of the mesh) are exact predicates.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using SideOf = CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel>;

bool valid_triangle(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const std::size_t n = mesh.vertices.size();
  return t[0] < n && t[1] < n && t[2] < n;
}

// A triangle seen along one axis: its projection onto the plane of the other two axes, in
// (u, v) = (axis + 1, axis + 2) order so that the projected orientation is the sign of the
// normal's component along the axis.
struct Projected {
  std::array<Point2, 3> p;
  std::array<double, 3> t{};  // the vertices' coordinates along the axis
  int orientation = 0;        // +1 or -1 (degenerate projections are not kept)
  double umin = 0, umax = 0, vmin = 0, vmax = 0;
};

// The side of the directed line a -> b on which the point p + (eps, eps^2) lies, for an
// infinitesimal eps > 0: the exact orientation when it is not zero, else the sign of the
// perturbation's first non-vanishing term, sign((bu - au) eps^2 - (bv - av) eps). The rule is
// antisymmetric (a -> b and b -> a always disagree), so a line through a shared edge or vertex
// of the projection falls in exactly one of the triangles around it.
int side_sos(const Point2& a, const Point2& b, const Point2& p) {
  const CGAL::Orientation o = CGAL::orientation(a, b, p);
  if (o == CGAL::LEFT_TURN) return 1;
  if (o == CGAL::RIGHT_TURN) return -1;
  if (b.y() != a.y()) return a.y() > b.y() ? 1 : -1;
  return b.x() > a.x() ? 1 : -1;
}

// Whether the perturbed point lies in the projected triangle, and if so the crossing's
// coordinate along the axis (interpolated; exactness matters only for the decision).
bool cross(const Projected& tri, const Point2& p, double& t) {
  const int o = tri.orientation;
  if (side_sos(tri.p[0], tri.p[1], p) != o || side_sos(tri.p[1], tri.p[2], p) != o ||
      side_sos(tri.p[2], tri.p[0], p) != o) {
    return false;
  }
  auto area = [](const Point2& a, const Point2& b, const Point2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  const double total = area(tri.p[0], tri.p[1], tri.p[2]);
  const double l0 = area(p, tri.p[1], tri.p[2]) / total;
  const double l1 = area(tri.p[0], p, tri.p[2]) / total;
  const double l2 = 1.0 - l0 - l1;
  t = l0 * tri.t[0] + l1 * tri.t[1] + l2 * tri.t[2];
  // Rounding may push t just outside the triangle's span when p is near an edge.
  const auto [lo, hi] = std::minmax({tri.t[0], tri.t[1], tri.t[2]});
  t = std::clamp(t, lo, hi);
  return true;
}

void sort_crossings(std::vector<LineCrossing>& c) {
  std::sort(c.begin(), c.end(), [](const LineCrossing& a, const LineCrossing& b) {
    return a.t != b.t ? a.t < b.t : a.entering < b.entering;
  });
}

void require_sorted(const std::vector<double>& values, const char* name) {
  if (!std::is_sorted(values.begin(), values.end())) {
    throw std::invalid_argument(std::string("MeshQuery::inside_grid: ") + name + " must be sorted ascending");
  }
}

}  // namespace

BoundsD mesh_bounds(const TriangleMesh& mesh) {
  BoundsD b;
  bool first = true;
  for (const auto& t : mesh.triangles) {
    if (!valid_triangle(mesh, t)) continue;
    for (std::uint32_t vi : t) {
      const auto& v = mesh.vertices[vi];
      for (std::size_t a = 0; a < 3; ++a) {
        if (first) {
          b.min[a] = b.max[a] = v[a];
        } else {
          b.min[a] = std::min(b.min[a], v[a]);
          b.max[a] = std::max(b.max[a], v[a]);
        }
      }
      first = false;
    }
  }
  return b;
}

double signed_volume(const TriangleMesh& mesh) {
  // Tetrahedra from a point near the mesh rather than the origin: a mesh far from the origin
  // would otherwise lose digits to cancellation.
  const BoundsD b = mesh_bounds(mesh);
  const std::array<double, 3> o{(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2};
  double six = 0;
  for (const auto& t : mesh.triangles) {
    if (!valid_triangle(mesh, t)) continue;
    std::array<std::array<double, 3>, 3> p;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t a = 0; a < 3; ++a) p[i][a] = mesh.vertices[t[i]][a] - o[a];
    }
    six += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) - p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
           p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
  }
  return six / 6.0;
}

std::vector<double> triangle_areas(const TriangleMesh& mesh) {
  std::vector<double> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    if (!valid_triangle(mesh, t)) {
      out.push_back(0);
      continue;
    }
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    out.push_back(0.5 * std::sqrt(nx * nx + ny * ny + nz * nz));
  }
  return out;
}

struct MeshQuery::Impl {
  TriangleMesh mesh;
  BoundsD bounds;
  double volume = 0;
  // The triangles projected along each axis, degenerate projections (triangles parallel to the
  // axis) left out: a line parallel to the axis never crosses them.
  std::array<std::vector<Projected>, 3> projected;

  // Built on the first inside() call: most users classify whole grids and never need it.
  std::once_flag side_once;
  SurfaceMesh surface;
  std::unique_ptr<SideOf> side;  // null when the triangles are not a valid polygon mesh

  void build_side() {
    std::vector<Point3> points;
    points.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices) points.emplace_back(v[0], v[1], v[2]);
    std::vector<std::array<std::size_t, 3>> faces;
    faces.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
      if (valid_triangle(mesh, t)) faces.push_back({t[0], t[1], t[2]});
    }
    namespace PMP = CGAL::Polygon_mesh_processing;
    // Side_of_triangle_mesh needs a valid halfedge structure; a soup that is not one (a
    // non-manifold vertex, a repeated face) falls back to counting crossings.
    if (faces.empty() || !PMP::is_polygon_soup_a_polygon_mesh(faces)) return;
    PMP::polygon_soup_to_polygon_mesh(points, faces, surface);
    if (surface.number_of_faces() != faces.size()) return;
    side = std::make_unique<SideOf>(surface);
  }

  // The crossings of every line parallel to x through (ys[j], zs[k]), sorted, at index
  // j + ny * k. Each triangle's projection is rasterised onto the lines instead of asking every
  // line about every triangle: the work is the crossings found plus a binary search per triangle.
  std::vector<std::vector<LineCrossing>> lines(const std::vector<double>& ys, const std::vector<double>& zs) const {
    const std::size_t ny = ys.size(), nz = zs.size();
    std::vector<std::vector<LineCrossing>> out(ny * nz);
    for (const Projected& tri : projected[0]) {
      const auto j0 = static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), tri.umin) - ys.begin());
      const auto j1 = static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), tri.umax) - ys.begin());
      const auto k0 = static_cast<std::size_t>(std::lower_bound(zs.begin(), zs.end(), tri.vmin) - zs.begin());
      const auto k1 = static_cast<std::size_t>(std::lower_bound(zs.begin(), zs.end(), tri.vmax) - zs.begin());
      for (std::size_t k = k0; k < k1; ++k) {
        for (std::size_t j = j0; j < j1; ++j) {
          double t = 0;
          if (cross(tri, Point2(ys[j], zs[k]), t)) out[j + ny * k].push_back({t, tri.orientation < 0 ? 1 : -1});
        }
      }
    }
    for (auto& c : out) sort_crossings(c);
    return out;
  }

  std::vector<LineCrossing> crossings(int axis, double u, double v) const {
    std::vector<LineCrossing> out;
    const Point2 p(u, v);
    for (const Projected& tri : projected[static_cast<std::size_t>(axis)]) {
      // Half-open bounds: the perturbed point p + (eps, eps^2) is in the closed box exactly
      // when u is in [umin, umax) and v in [vmin, vmax).
      if (u < tri.umin || u >= tri.umax || v < tri.vmin || v >= tri.vmax) continue;
      double t = 0;
      if (cross(tri, p, t)) out.push_back({t, tri.orientation < 0 ? 1 : -1});
    }
    sort_crossings(out);
    return out;
  }
};

MeshQuery::MeshQuery(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.mesh = mesh;
  m.bounds = mesh_bounds(mesh);
  m.volume = std::abs(signed_volume(mesh));
  for (int axis = 0; axis < 3; ++axis) {
    const auto a = static_cast<std::size_t>(axis);
    const auto ua = static_cast<std::size_t>((axis + 1) % 3);
    const auto va = static_cast<std::size_t>((axis + 2) % 3);
    auto& list = m.projected[a];
    list.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
      if (!valid_triangle(mesh, t)) continue;
      Projected p;
      for (std::size_t i = 0; i < 3; ++i) {
        const auto& v = mesh.vertices[t[i]];
        p.p[i] = Point2(v[ua], v[va]);
        p.t[i] = v[a];
      }
      const CGAL::Orientation o = CGAL::orientation(p.p[0], p.p[1], p.p[2]);
      if (o == CGAL::COLLINEAR) continue;
      p.orientation = o == CGAL::LEFT_TURN ? 1 : -1;
      p.umin = std::min({p.p[0].x(), p.p[1].x(), p.p[2].x()});
      p.umax = std::max({p.p[0].x(), p.p[1].x(), p.p[2].x()});
      p.vmin = std::min({p.p[0].y(), p.p[1].y(), p.p[2].y()});
      p.vmax = std::max({p.p[0].y(), p.p[1].y(), p.p[2].y()});
      list.push_back(p);
    }
  }
}

MeshQuery::~MeshQuery() = default;
MeshQuery::MeshQuery(MeshQuery&&) noexcept = default;
MeshQuery& MeshQuery::operator=(MeshQuery&&) noexcept = default;

bool MeshQuery::inside(double x, double y, double z) const {
  Impl& m = *impl_;
  std::call_once(m.side_once, [&m] { m.build_side(); });
  if (m.side) return (*m.side)(Point3(x, y, z)) == CGAL::ON_BOUNDED_SIDE;
  int winding = 0;
  for (const LineCrossing& c : m.crossings(0, y, z)) {
    if (c.t < x) winding += c.entering;
  }
  return winding != 0;
}

double MeshQuery::volume() const { return impl_->volume; }

const BoundsD& MeshQuery::bounds() const { return impl_->bounds; }

const TriangleMesh& MeshQuery::mesh() const { return impl_->mesh; }

std::vector<LineCrossing> MeshQuery::line_crossings(int axis, double u, double v) const {
  if (axis < 0 || axis > 2) throw std::invalid_argument("MeshQuery::line_crossings: axis must be 0, 1 or 2");
  return impl_->crossings(axis, u, v);
}

std::vector<std::uint8_t> MeshQuery::inside_grid(const std::vector<double>& xs, const std::vector<double>& ys,
                                                 const std::vector<double>& zs) const {
  require_sorted(xs, "xs");
  require_sorted(ys, "ys");
  require_sorted(zs, "zs");
  const std::size_t nx = xs.size(), ny = ys.size(), nz = zs.size();
  std::vector<std::uint8_t> out(nx * ny * nz, 0);
  if (out.empty()) return out;

  std::vector<std::vector<LineCrossing>> lines = impl_->lines(ys, zs);
  for (std::size_t k = 0; k < nz; ++k) {
    for (std::size_t j = 0; j < ny; ++j) {
      const auto& c = lines[j + ny * k];
      if (c.empty()) continue;
      int winding = 0;
      std::size_t next = 0;
      std::uint8_t* row = out.data() + nx * (j + ny * k);
      for (std::size_t i = 0; i < nx; ++i) {
        while (next < c.size() && c[next].t < xs[i]) winding += c[next++].entering;
        row[i] = winding != 0 ? 1 : 0;
      }
    }
  }
  return out;
}

double MeshQuery::fill_ratio(const std::array<double, 3>& lo, const std::array<double, 3>& hi, int n) const {
  if (n < 1) throw std::invalid_argument("MeshQuery::fill_ratio: n must be >= 1");
  if (!(lo[0] < hi[0]) || !(lo[1] < hi[1]) || !(lo[2] < hi[2])) {
    throw std::invalid_argument("MeshQuery::fill_ratio: the box must have lo < hi on every axis");
  }
  std::vector<double> ys, zs;
  for (int i = 0; i < n; ++i) {
    ys.push_back(lo[1] + (hi[1] - lo[1]) * (i + 0.5) / n);
    zs.push_back(lo[2] + (hi[2] - lo[2]) * (i + 0.5) / n);
  }
  // Along x the inside length is integrated exactly from the crossings: a thin feature in a
  // long cell (a handle on a lid) is measured, not hit or missed by a few sample points.
  double inside = 0;
  for (const std::vector<LineCrossing>& c : impl_->lines(ys, zs)) {
    int winding = 0;
    double from = lo[0];
    for (const LineCrossing& x : c) {
      const double t = std::clamp(x.t, lo[0], hi[0]);
      if (winding != 0) inside += t - from;
      winding += x.entering;
      from = t;
    }
    if (winding != 0) inside += hi[0] - from;
  }
  return inside / ((hi[0] - lo[0]) * static_cast<double>(n) * static_cast<double>(n));
}

}  // namespace rif
