// The plain (non-CGAL) half of rif/geometry/solid_mesh.hpp: box meshes, volumes, the manifold
// check and transforms. Kept out of solid_cgal.cpp so that code needing only these does not
// wait for CGAL to compile.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "rif/geometry/solid_mesh.hpp"

namespace rif {

namespace {

constexpr int kFaces[6][4] = {
    {0, 2, 3, 1},  // -z
    {4, 5, 7, 6},  // +z
    {0, 1, 5, 4},  // -y
    {2, 6, 7, 3},  // +y
    {0, 4, 6, 2},  // -x
    {1, 3, 7, 5},  // +x
};

using I128 = Int128;

bool valid(const TriangleMesh& m, const std::array<std::uint32_t, 3>& t) {
  const std::size_t n = m.vertices.size();
  return t[0] < n && t[1] < n && t[2] < n;
}

}  // namespace

TriangleMesh canonical(const TriangleMesh& m) {
  std::vector<std::uint32_t> order(m.vertices.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return m.vertices[a] < m.vertices[b]; });
  std::vector<std::uint32_t> rank(m.vertices.size());
  TriangleMesh out;
  out.vertices.reserve(m.vertices.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = i;
    out.vertices.push_back(m.vertices[order[i]]);
  }
  out.triangles.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    if (!valid(m, t)) continue;
    std::array<std::uint32_t, 3> r{rank[t[0]], rank[t[1]], rank[t[2]]};
    // Rotating the corners keeps the orientation.
    while (r[0] > r[1] || r[0] > r[2]) r = {r[1], r[2], r[0]};
    out.triangles.push_back(r);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

TriangleMesh box_mesh(const Box& b) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.push_back({double((i & 1) ? b.max.x : b.min.x), double((i & 2) ? b.max.y : b.min.y),
                          double((i & 4) ? b.max.z : b.min.z)});
  }
  for (const auto& f : kFaces) {
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
  }
  return canonical(m);
}

std::optional<Int128> exact_mesh_volume(const TriangleMesh& mesh) {
  // Each term is a 3x3 determinant of coordinates below 2^36: at most 6 * 2^108, so a sum over
  // millions of triangles still fits in 127 bits.
  constexpr double kLimit = 68719476736.0;  // 2^36
  std::vector<std::array<std::int64_t, 3>> v;
  v.reserve(mesh.vertices.size());
  for (const auto& p : mesh.vertices) {
    std::array<std::int64_t, 3> q{};
    for (int k = 0; k < 3; ++k) {
      const double x = p[static_cast<std::size_t>(k)];
      if (!std::isfinite(x) || std::abs(x) >= kLimit || x != std::floor(x)) return std::nullopt;
      q[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(x);
    }
    v.push_back(q);
  }
  I128 six = 0;
  for (const auto& t : mesh.triangles) {
    if (!valid(mesh, t)) return std::nullopt;
    const auto& a = v[t[0]];
    const auto& b = v[t[1]];
    const auto& c = v[t[2]];
    six += I128(a[0]) * (I128(b[1]) * c[2] - I128(b[2]) * c[1]) - I128(a[1]) * (I128(b[0]) * c[2] - I128(b[2]) * c[0]) +
           I128(a[2]) * (I128(b[0]) * c[1] - I128(b[1]) * c[0]);
  }
  if (six % 6 != 0) return std::nullopt;
  return six / 6;
}

double mesh_volume(const TriangleMesh& mesh) {
  if (const auto exact = exact_mesh_volume(mesh)) return static_cast<double>(*exact);
  double six = 0;
  for (const auto& t : mesh.triangles) {
    if (!valid(mesh, t)) continue;
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    six += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return six / 6.0;
}

bool is_closed_manifold(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  const auto key = [](std::uint32_t u, std::uint32_t v) { return (std::uint64_t(u) << 32) | v; };
  std::unordered_map<std::uint64_t, std::uint32_t> directed;  // edge -> count
  directed.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    if (!valid(mesh, t) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    for (int k = 0; k < 3; ++k) {
      if (++directed[key(t[k], t[(k + 1) % 3])] > 1) return false;
    }
  }
  // Each directed edge once, and its reverse present: every undirected edge has exactly two
  // triangles running along it in opposite directions.
  for (const auto& [e, n] : directed) {
    (void)n;
    if (directed.find(key(std::uint32_t(e & 0xffffffffu), std::uint32_t(e >> 32))) == directed.end()) return false;
  }
  // Around a vertex v each triangle (v, a, b) links a to b. With unique directed edges the links
  // form a permutation of v's neighbours; v is a manifold vertex when it is a single cycle.
  struct Link {
    std::uint32_t v, a, b;
  };
  std::vector<Link> links;
  links.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) links.push_back({t[k], t[(k + 1) % 3], t[(k + 2) % 3]});
  std::sort(links.begin(), links.end(), [](const Link& x, const Link& y) { return x.v != y.v ? x.v < y.v : x.a < y.a; });
  std::size_t i = 0;
  std::unordered_map<std::uint32_t, std::uint32_t> next;
  while (i < links.size()) {
    std::size_t j = i;
    next.clear();
    while (j < links.size() && links[j].v == links[i].v) {
      next[links[j].a] = links[j].b;
      ++j;
    }
    // Walk the cycle from the first neighbour; it must visit all of them.
    std::size_t steps = 0;
    std::uint32_t at = links[i].a;
    do {
      const auto it = next.find(at);
      if (it == next.end()) return false;
      at = it->second;
      ++steps;
    } while (at != links[i].a && steps <= next.size());
    if (steps != next.size()) return false;
    i = j;
  }
  return true;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Transform& t) {
  TriangleMesh out;
  out.triangles = mesh.triangles;
  out.vertices.reserve(mesh.vertices.size());
  for (const auto& p : mesh.vertices) {
    std::array<double, 3> q{};
    for (int r = 0; r < 3; ++r) {
      double s = double(t.translation[r]);
      for (int c = 0; c < 3; ++c) s += double(t.rotation.at(r, c)) * p[static_cast<std::size_t>(c)];
      q[static_cast<std::size_t>(r)] = s;
    }
    out.vertices.push_back(q);
  }
  return out;
}

}  // namespace rif
