// The only CGAL translation unit of rif-make-designs (CGAL compiles slowly).
#include "mesh.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <stdexcept>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

namespace rif::designs {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EMesh = CGAL::Surface_mesh<EK::Point_3>;
using IMesh = CGAL::Surface_mesh<IK::Point_3>;
using VI = EMesh::Vertex_index;
using FI = EMesh::Face_index;
using HI = EMesh::Halfedge_index;

/// A solid as a closed, outward-oriented prism: its cross-section extruded along its axis.
EMesh make_solid(const Solid& solid) {
  const int axis = extrusion_axis(solid);
  const auto a = static_cast<std::size_t>(axis);
  const auto u = static_cast<std::size_t>((axis + 1) % 3);
  const auto v = static_cast<std::size_t>((axis + 2) % 3);
  const auto section = cross_section(solid);
  const std::size_t n = section.size();
  EMesh mesh;
  std::vector<VI> bottom, top;
  for (const double height : {solid.box.lo[a], solid.box.hi[a]}) {
    for (const auto& p : section) {
      std::array<double, 3> c{};
      c[u] = p[0];
      c[v] = p[1];
      c[a] = height;
      (height == solid.box.lo[a] ? bottom : top).push_back(mesh.add_vertex(EK::Point_3(c[0], c[1], c[2])));
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    mesh.add_face(top[0], top[i], top[i + 1]);
    mesh.add_face(bottom[0], bottom[i + 1], bottom[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    mesh.add_face(bottom[i], bottom[j], top[j]);
    mesh.add_face(bottom[i], top[j], top[i]);
  }
  if (!CGAL::is_closed(mesh) || !PMP::is_outward_oriented(mesh)) {
    throw std::runtime_error("internal error: the prism of '" + solid.name + "' is not a closed outward mesh");
  }
  return mesh;
}

// ----- merging coplanar regions ----------------------------------------------------------------

struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, EK>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, EK>;
using Fb = CGAL::Constrained_triangulation_face_base_2<EK, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<EK, Tds,
                                                      CGAL::No_constraint_intersection_requiring_constructions_tag>;

/// Marks each face of `cdt` with its nesting level: 0 outside, 1 inside the outer loops, 2 in holes, ...
void mark_nesting(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::deque<std::pair<CDT::Face_handle, int>> seeds{{cdt.infinite_face(), 0}};
  while (!seeds.empty()) {
    auto [start, level] = seeds.front();
    seeds.pop_front();
    if (start->info().nesting != -1) continue;
    std::deque<CDT::Face_handle> queue{start};
    start->info().nesting = level;
    while (!queue.empty()) {
      const CDT::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const CDT::Face_handle g = f->neighbor(i);
        if (g->info().nesting != -1) continue;
        if (cdt.is_constrained(CDT::Edge(f, i))) {
          seeds.emplace_back(g, level + 1);
        } else {
          g->info().nesting = level;
          queue.push_back(g);
        }
      }
    }
  }
}

/// Replaces each maximal region of coplanar, equally oriented triangles by a constrained Delaunay
/// triangulation of its boundary, and drops vertices inside a region or in the middle of a straight
/// crease between two regions. Exact throughout, so the surface does not move.
EMesh merge_coplanar(const EMesh& mesh) {
  const std::size_t nf = mesh.number_of_faces();
  std::vector<int> patch(mesh.num_faces(), -1);
  std::vector<EK::Vector_3> normals;
  auto face_normal = [&](FI f) {
    const HI h = mesh.halfedge(f);
    return CGAL::normal(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                        mesh.point(mesh.target(mesh.next(h))));
  };
  for (FI f : mesh.faces()) {
    if (patch[f.idx()] != -1) continue;
    const int id = static_cast<int>(normals.size());
    const EK::Vector_3 n = face_normal(f);
    normals.push_back(n);
    const HI h0 = mesh.halfedge(f);
    const EK::Point_3& p = mesh.point(mesh.source(h0));
    const EK::Point_3& q = mesh.point(mesh.target(h0));
    const EK::Point_3& r = mesh.point(mesh.target(mesh.next(h0)));
    std::vector<FI> stack{f};
    patch[f.idx()] = id;
    while (!stack.empty()) {
      const FI g = stack.back();
      stack.pop_back();
      for (HI h : CGAL::halfedges_around_face(mesh.halfedge(g), mesh)) {
        const FI o = mesh.face(mesh.opposite(h));
        if (o == EMesh::null_face() || patch[o.idx()] != -1) continue;
        const EK::Point_3& w = mesh.point(mesh.target(mesh.next(mesh.opposite(h))));
        if (CGAL::orientation(p, q, r, w) != CGAL::COPLANAR) continue;
        if (CGAL::scalar_product(n, face_normal(o)) <= 0) continue;
        patch[o.idx()] = id;
        stack.push_back(o);
      }
    }
  }
  (void)nf;

  // Vertices to drop: inside a region, or in a straight crease between exactly two regions.
  std::vector<char> removed(mesh.num_vertices(), 0);
  for (VI v : mesh.vertices()) {
    int changes = 0;
    std::vector<VI> crease;
    for (HI h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (patch[mesh.face(h).idx()] != patch[mesh.face(mesh.opposite(h)).idx()]) {
        ++changes;
        crease.push_back(mesh.source(h));
      }
    }
    if (changes == 0) {
      removed[v.idx()] = 1;
    } else if (changes == 2 &&
               CGAL::collinear_are_strictly_ordered_along_line(mesh.point(crease[0]), mesh.point(v),
                                                               mesh.point(crease[1]))) {
      removed[v.idx()] = 1;
    }
  }

  // Boundary loops of each region, without the dropped vertices.
  std::vector<std::vector<std::vector<VI>>> loops(normals.size());
  std::vector<char> visited(mesh.num_halfedges(), 0);
  for (HI h : mesh.halfedges()) {
    const FI f = mesh.face(h);
    const int id = patch[f.idx()];
    if (visited[h.idx()] || id == patch[mesh.face(mesh.opposite(h)).idx()]) continue;
    std::vector<VI> loop;
    HI cur = h;
    do {
      visited[cur.idx()] = 1;
      if (!removed[mesh.target(cur).idx()]) loop.push_back(mesh.target(cur));
      HI next = mesh.next(cur);
      while (patch[mesh.face(mesh.opposite(next)).idx()] == id) next = mesh.next(mesh.opposite(next));
      cur = next;
    } while (cur != h);
    if (loop.size() < 3) throw std::runtime_error("internal error: a planar region has a degenerate boundary");
    loops[static_cast<std::size_t>(id)].push_back(std::move(loop));
  }

  // Triangulate each region in the coordinate plane its normal is closest to.
  std::vector<std::array<std::size_t, 3>> triangles;
  for (std::size_t id = 0; id < normals.size(); ++id) {
    const EK::Vector_3& n = normals[id];
    int k = 0;
    for (int c = 1; c < 3; ++c) {
      if (CGAL::abs(n[c]) > CGAL::abs(n[k])) k = c;
    }
    const bool positive = n[k] > 0;
    const int i0 = (k + 1) % 3;
    const int i1 = (k + 2) % 3;
    CDT cdt;
    for (const auto& loop : loops[id]) {
      std::vector<CDT::Vertex_handle> handles;
      for (VI v : loop) {
        const EK::Point_3& p = mesh.point(v);
        CDT::Vertex_handle vh = cdt.insert(EK::Point_2(p[i0], p[i1]));
        vh->info() = v.idx();
        handles.push_back(vh);
      }
      for (std::size_t i = 0; i < handles.size(); ++i) {
        cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
      }
    }
    mark_nesting(cdt);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info().nesting % 2 != 1) continue;
      std::array<std::size_t, 3> t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
      if (!positive) std::swap(t[1], t[2]);
      triangles.push_back(t);
    }
  }

  // Rebuild, keeping the surviving vertices in their original order.
  EMesh out;
  std::map<std::size_t, VI> index;
  for (VI v : mesh.vertices()) {
    if (!removed[v.idx()]) index.emplace(v.idx(), out.add_vertex(mesh.point(v)));
  }
  for (const auto& t : triangles) {
    auto find = [&](std::size_t i) {
      const auto it = index.find(i);
      if (it == index.end()) throw std::runtime_error("internal error: a triangle uses a dropped vertex");
      return it->second;
    };
    if (out.add_face(find(t[0]), find(t[1]), find(t[2])) == EMesh::null_face()) {
      throw std::runtime_error("internal error: merging coplanar regions made a non-manifold mesh");
    }
  }
  if (!CGAL::is_closed(out)) throw std::runtime_error("internal error: merging coplanar regions opened the mesh");
  return out;
}

/// Breadth-first order of the solids over face contacts, boards before features.
std::vector<std::size_t> union_order(const Spec& spec) {
  const auto& s = spec.solids;
  const std::size_t n = s.size();
  auto touch = [&](std::size_t i, std::size_t j) {
    int positive = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const double lo = std::max(s[i].box.lo[k], s[j].box.lo[k]);
      const double hi = std::min(s[i].box.hi[k], s[j].box.hi[k]);
      if (lo > hi) return false;
      positive += lo < hi ? 1 : 0;
    }
    return positive == 2;
  };
  std::vector<std::size_t> order;
  std::vector<char> seen(n, 0);
  for (const bool features : {false, true}) {
    std::deque<std::size_t> queue;
    for (std::size_t start = 0; start < n; ++start) {
      if (seen[start] || s[start].feature != features) continue;
      if (!order.empty() && !features) continue;  // boards: one BFS from the first board
      queue.push_back(start);
      seen[start] = 1;
      while (!queue.empty()) {
        const std::size_t i = queue.front();
        queue.pop_front();
        order.push_back(i);
        for (std::size_t j = 0; j < n; ++j) {
          if (!seen[j] && s[j].feature == features && touch(i, j)) {
            seen[j] = 1;
            queue.push_back(j);
          }
        }
      }
    }
  }
  // Boards not reached over board-to-board contacts (connected only through a feature) come last.
  for (std::size_t i = 0; i < n; ++i) {
    if (!seen[i]) order.push_back(i);
  }
  return order;
}

}  // namespace

DesignMesh build_design_mesh(const Spec& spec) {
  DesignMesh result;
  for (const auto& s : spec.solids) result.expected_volume += solid_volume(s);

  const std::vector<std::size_t> order = union_order(spec);
  EMesh accumulated = make_solid(spec.solids[order.front()]);
  std::string done = "'" + spec.solids[order.front()].name + "'";
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Solid& solid = spec.solids[order[k]];
    EMesh next = make_solid(solid);
    EMesh merged;
    bool ok = false;
    try {
      ok = PMP::corefine_and_compute_union(accumulated, next, merged);
    } catch (const std::exception& e) {
      throw std::runtime_error("CGAL failed on the union of " + done + " with '" + solid.name + "': " + e.what());
    }
    if (!ok) {
      throw std::runtime_error("CGAL refused the union of " + done + " with '" + solid.name +
                               "' (the result would not be a closed manifold surface)");
    }
    accumulated = merge_coplanar(merged);
    done += ", '" + solid.name + "'";
  }
  accumulated = merge_coplanar(accumulated);

  // To doubles, merging points that round to the same double.
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(accumulated.num_vertices(), -1);
  for (VI v : accumulated.vertices()) {
    const EK::Point_3& p = accumulated.point(v);
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k) {
      c[static_cast<std::size_t>(k)] = CGAL::to_double(CGAL::exact(p[k]));
      if (c[static_cast<std::size_t>(k)] == 0) c[static_cast<std::size_t>(k)] = 0;  // no "-0"
    }
    auto [it, inserted] = index.emplace(c, static_cast<int>(result.vertices.size()));
    if (inserted) {
      result.vertices.push_back(c);
    } else {
      ++result.merged_vertices;
    }
    remap[v.idx()] = it->second;
  }
  for (FI f : accumulated.faces()) {
    std::array<int, 3> t{};
    int i = 0;
    for (VI v : CGAL::vertices_around_face(accumulated.halfedge(f), accumulated)) t[static_cast<std::size_t>(i++)] = remap[v.idx()];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      throw std::runtime_error("a triangle collapsed when converting '" + spec.name + "' to doubles");
    }
    result.triangles.push_back(t);
  }

  // Checks on the mesh that will be written.
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : result.triangles) {
    polygons.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    throw std::runtime_error("the mesh of '" + spec.name + "' is not a manifold polygon mesh after conversion to doubles");
  }
  std::vector<IK::Point_3> points;
  for (const auto& c : result.vertices) points.emplace_back(c[0], c[1], c[2]);
  IMesh check;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, check);
  result.closed = CGAL::is_closed(check);
  std::vector<IMesh::Halfedge_index> cones;
  PMP::non_manifold_vertices(check, std::back_inserter(cones));
  result.manifold = cones.empty();
  result.self_intersecting = PMP::does_self_intersect(check);
  auto component = check.add_property_map<IMesh::Face_index, std::size_t>("f:component", 0).first;
  result.components = static_cast<int>(PMP::connected_components(check, component));
  result.volume = result.closed ? PMP::volume(check) : 0;
  result.outward = result.closed && PMP::is_outward_oriented(check);
  return result;
}

}  // namespace rif::designs
