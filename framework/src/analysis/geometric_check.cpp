#include "rif/analysis/geometric_check.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "rif/geometry/rotation.hpp"

namespace rif {

GeometricInputError::GeometricInputError(std::string file, std::string reason)
    : std::runtime_error(file + ": " + reason), file_(std::move(file)), reason_(std::move(reason)) {}

namespace {

using i128 = VolumeUm3;
namespace fs = std::filesystem;

// Coordinates beyond 1 km cannot be furniture; the bound also keeps every exact product below
// (signed volume, orientation tests on scaled probes) well inside 128 bits.
constexpr double kMaxCoordinateMm = 1e6;

// ---------------------------------------------------------------------------------------------
// Formatting

std::string mm_text(Length um) {
  // Exact decimal of a micrometre count in mm, trailing zeros dropped.
  const bool negative = um < 0;
  const std::uint64_t a = negative ? static_cast<std::uint64_t>(-(um + 1)) + 1 : static_cast<std::uint64_t>(um);
  std::string s = std::to_string(a / 1000);
  std::uint64_t frac = a % 1000;
  if (frac != 0) {
    std::string f = std::to_string(frac);
    f = std::string(3 - f.size(), '0') + f;
    while (!f.empty() && f.back() == '0') f.pop_back();
    s += "." + f;
  }
  return negative ? "-" + s : s;
}

double mm3(i128 um3) { return static_cast<double>(um3) / 1e9; }

std::string mm3_text(i128 um3) {
  std::ostringstream os;
  os.precision(6);
  os << mm3(um3);
  return os.str();
}

std::string point_text(const Vec3i& p) { return "(" + mm_text(p.x) + ", " + mm_text(p.y) + ", " + mm_text(p.z) + ")"; }

std::string box_text(const Box& b) {
  return "[[" + mm_text(b.min.x) + ", " + mm_text(b.min.y) + ", " + mm_text(b.min.z) + "], [" + mm_text(b.max.x) +
         ", " + mm_text(b.max.y) + ", " + mm_text(b.max.z) + "]]";
}

std::string list_text(const std::vector<std::string>& names) {
  std::string s = "[";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s + "]";
}

// ---------------------------------------------------------------------------------------------
// STL reading

struct RawFacet {
  std::array<std::array<double, 3>, 3> corners;
  int line = 0;  // ASCII only; 0 for binary
};

std::uint32_t read_le32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big)
    v = (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
  return v;
}

float read_le_float(const char* p) { return std::bit_cast<float>(read_le32(p)); }

// A binary STL is recognised by its size (84 + 50 n bytes for the n triangles its header
// announces), not by its first bytes: many binary writers start the header with "solid".
bool looks_binary(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  const std::uint64_t n = read_le32(bytes.data() + 80);
  return 84 + 50 * n == bytes.size();
}

std::vector<RawFacet> parse_binary(const std::string& bytes) {
  const std::uint32_t n = read_le32(bytes.data() + 80);
  std::vector<RawFacet> facets(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    const char* p = bytes.data() + 84 + 50 * static_cast<std::size_t>(f) + 12;  // skip the normal
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a) facets[f].corners[c][a] = read_le_float(p + 12 * c + 4 * a);
  }
  return facets;
}

class AsciiTokens {
 public:
  explicit AsciiTokens(const std::string& text) : s_(text) {}
  // The next whitespace-separated token; false at the end.
  bool next(std::string_view& tok) {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= s_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    tok = std::string_view(s_).substr(start, pos_ - start);
    tok_line_ = line_;
    return true;
  }
  int line() const { return tok_line_; }

 private:
  const std::string& s_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int tok_line_ = 1;
};

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::vector<RawFacet> parse_ascii(const std::string& text, const std::string& name) {
  AsciiTokens t(text);
  std::string_view tok;
  const auto fail = [&](const std::string& why) -> GeometricInputError {
    return GeometricInputError(name, "line " + std::to_string(t.line()) + ": " + why);
  };
  const auto expect = [&](std::string_view word) {
    if (!t.next(tok)) throw GeometricInputError(name, "unexpected end of file, expected '" + std::string(word) + "'");
    if (!iequals(tok, word)) throw fail("expected '" + std::string(word) + "', found '" + std::string(tok) + "'");
  };
  const auto number = [&]() -> double {
    if (!t.next(tok)) throw GeometricInputError(name, "unexpected end of file, expected a number");
    std::string_view v = tok;
    if (!v.empty() && v.front() == '+') v.remove_prefix(1);
    double x = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (ec != std::errc() || end != v.data() + v.size())
      throw fail("expected a number, found '" + std::string(tok) + "'");
    return x;
  };
  std::vector<RawFacet> facets;
  if (!t.next(tok) || !iequals(tok, "solid"))
    throw GeometricInputError(name, "not an STL file (neither binary nor 'solid ...')");
  // The solid's name runs to the end of its line.
  const int solid_line = t.line();
  bool have = t.next(tok);
  while (have && t.line() == solid_line && !iequals(tok, "facet") && !iequals(tok, "endsolid")) have = t.next(tok);
  for (;;) {
    if (!have) throw GeometricInputError(name, "unexpected end of file, expected 'facet' or 'endsolid'");
    if (iequals(tok, "facet")) {
      RawFacet f;
      f.line = t.line();
      expect("normal");
      for (int a = 0; a < 3; ++a) number();
      expect("outer");
      expect("loop");
      for (int c = 0; c < 3; ++c) {
        expect("vertex");
        for (int a = 0; a < 3; ++a) f.corners[c][a] = number();
      }
      if (!t.next(tok)) throw GeometricInputError(name, "unexpected end of file, expected 'endloop'");
      if (iequals(tok, "vertex")) throw fail("a facet with more than three vertices");
      if (!iequals(tok, "endloop")) throw fail("expected 'endloop', found '" + std::string(tok) + "'");
      expect("endfacet");
      facets.push_back(f);
      have = t.next(tok);
    } else if (iequals(tok, "endsolid")) {
      const int end_line = t.line();
      have = t.next(tok);
      while (have && t.line() == end_line) have = t.next(tok);
      if (!have) break;
      // Several solids in one file: read them all as one surface.
      if (!iequals(tok, "solid"))
        throw fail("expected 'solid' or the end of the file, found '" + std::string(tok) + "'");
      const int line = t.line();
      have = t.next(tok);
      while (have && t.line() == line && !iequals(tok, "facet") && !iequals(tok, "endsolid")) have = t.next(tok);
    } else {
      throw fail("expected 'facet' or 'endsolid', found '" + std::string(tok) + "'");
    }
  }
  return facets;
}

struct Triangle {
  std::array<Vec3i, 3> v;
  int plane_axis = 0;  // the axis on which all three corners agree
};

i128 cross_dot(const Vec3i& a, const Vec3i& b, const Vec3i& c) {
  // a . (b x c), exact.
  const i128 bx = b.x, by = b.y, bz = b.z, cx = c.x, cy = c.y, cz = c.z;
  return a.x * (by * cz - bz * cy) + a.y * (bz * cx - bx * cz) + a.z * (bx * cy - by * cx);
}

bool zero_area(const Triangle& t) {
  const Vec3i u = t.v[1] - t.v[0], w = t.v[2] - t.v[0];
  const i128 cx = static_cast<i128>(u.y) * w.z - static_cast<i128>(u.z) * w.y;
  const i128 cy = static_cast<i128>(u.z) * w.x - static_cast<i128>(u.x) * w.z;
  const i128 cz = static_cast<i128>(u.x) * w.y - static_cast<i128>(u.y) * w.x;
  return cx == 0 && cy == 0 && cz == 0;
}

std::string facet_where(std::size_t index, const RawFacet& f) {
  return "facet " + std::to_string(index + 1) + (f.line ? " (line " + std::to_string(f.line) + ")" : "");
}

std::vector<Length> distinct(std::vector<Length> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Orientation of p relative to the directed 2D segment a -> b (coordinates already scaled).
i128 orient2(i128 ay, i128 az, i128 by, i128 bz, i128 py, i128 pz) {
  return (by - ay) * (pz - az) - (bz - az) * (py - ay);
}

// The cells of the grid spanned by the distinct vertex coordinates are each wholly inside or
// outside the solid, because every facet lies in a plane at a grid coordinate. A ray along +x
// from a point of a yz-cell meets only facets in x-planes; facets in y- and z-planes are
// parallel to it and off it, since the point is strictly inside the cell. The point must also be
// off every triangle edge, which the axis-aligned edges guarantee but triangulation diagonals
// may not (a square face split corner to corner passes through its centre): such a point is
// detected exactly and another point of the cell is tried.
void recover_boxes(const std::vector<Triangle>& tris, StlSolid& out) {
  std::vector<Length> cx, cy, cz;
  for (const Triangle& t : tris)
    for (const Vec3i& v : t.v) {
      cx.push_back(v.x);
      cy.push_back(v.y);
      cz.push_back(v.z);
    }
  const std::vector<Length> xs = distinct(cx), ys = distinct(cy), zs = distinct(cz);
  if (xs.size() < 2 || ys.size() < 2 || zs.size() < 2) return;  // flat: encloses nothing
  const std::size_t nx = xs.size() - 1, ny = ys.size() - 1, nz = zs.size() - 1;
  struct XTri {
    Length x;
    Length ymin, ymax, zmin, zmax;
    std::array<std::array<Length, 2>, 3> yz;
  };
  std::vector<XTri> xtris;
  for (const Triangle& t : tris) {
    if (t.plane_axis != 0) continue;
    XTri x{t.v[0].x, t.v[0].y, t.v[0].y, t.v[0].z, t.v[0].z, {}};
    for (int c = 0; c < 3; ++c) {
      x.yz[c] = {t.v[c].y, t.v[c].z};
      x.ymin = std::min(x.ymin, t.v[c].y);
      x.ymax = std::max(x.ymax, t.v[c].y);
      x.zmin = std::min(x.zmin, t.v[c].z);
      x.zmax = std::max(x.zmax, t.v[c].z);
    }
    xtris.push_back(x);
  }
  constexpr i128 kDen = 4096;
  // Probe fractions of the cell (numerators over kDen): the centre first, then points no
  // diagonal between grid corners is likely to pass through.
  static constexpr std::array<std::array<int, 2>, 8> kProbes = {
      {{2048, 2048}, {1361, 2707}, {2999, 1117}, {617, 3571}, {3203, 1931}, {1811, 389}, {3877, 2473}, {929, 1553}}};
  std::vector<char> inside(nx * ny * nz, 0);
  std::vector<Length> hits;
  for (std::size_t k = 0; k < nz; ++k) {
    for (std::size_t j = 0; j < ny; ++j) {
      bool done = false;
      for (const auto& probe : kProbes) {
        const i128 py = static_cast<i128>(ys[j]) * kDen + static_cast<i128>(ys[j + 1] - ys[j]) * probe[0];
        const i128 pz = static_cast<i128>(zs[k]) * kDen + static_cast<i128>(zs[k + 1] - zs[k]) * probe[1];
        hits.clear();
        bool on_edge = false;
        for (const XTri& t : xtris) {
          if (t.ymin > ys[j] || t.ymax < ys[j + 1] || t.zmin > zs[k] || t.zmax < zs[k + 1]) continue;
          std::array<i128, 3> o;
          for (int c = 0; c < 3; ++c) {
            const auto& a = t.yz[c];
            const auto& b = t.yz[(c + 1) % 3];
            o[c] = orient2(a[0] * kDen, a[1] * kDen, b[0] * kDen, b[1] * kDen, py, pz);
          }
          const bool nonneg = o[0] >= 0 && o[1] >= 0 && o[2] >= 0;
          const bool nonpos = o[0] <= 0 && o[1] <= 0 && o[2] <= 0;
          if (!nonneg && !nonpos) continue;
          if (o[0] == 0 || o[1] == 0 || o[2] == 0) {
            on_edge = true;
            break;
          }
          hits.push_back(t.x);
        }
        if (on_edge) continue;
        if (hits.size() % 2 != 0) {
          const double y = static_cast<double>(py) / static_cast<double>(kDen) / 1000.0;
          const double z = static_cast<double>(pz) / static_cast<double>(kDen) / 1000.0;
          std::ostringstream os;
          os << "the surface is not closed: a ray along +x at y = " << y << ", z = " << z << " mm crosses it "
             << hits.size() << " times (an odd number), so it bounds no solid";
          throw GeometricInputError(out.file, os.str());
        }
        std::sort(hits.begin(), hits.end());
        for (std::size_t i = 0; i < nx; ++i) {
          // Hits lie on grid planes, so those at or beyond the cell's far side are ahead of it.
          const auto ahead = hits.end() - std::lower_bound(hits.begin(), hits.end(), xs[i + 1]);
          inside[(k * ny + j) * nx + i] = static_cast<char>(ahead % 2);
        }
        done = true;
        break;
      }
      if (!done) throw GeometricInputError(out.file, "internal: no probe point off every triangle edge in a grid cell");
    }
  }
  // Greedy merge: grow each unused inside cell along x, then y, then z, as far as the cells stay
  // inside and unused. The boxes are disjoint by construction.
  std::vector<char> used(inside.size(), 0);
  const auto free_cell = [&](std::size_t i, std::size_t j, std::size_t k) {
    const std::size_t c = (k * ny + j) * nx + i;
    return inside[c] && !used[c];
  };
  for (std::size_t k = 0; k < nz; ++k) {
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        if (!free_cell(i, j, k)) continue;
        std::size_t i1 = i, j1 = j, k1 = k;
        while (i1 + 1 < nx && free_cell(i1 + 1, j, k)) ++i1;
        const auto row_free = [&](std::size_t jj, std::size_t kk) {
          for (std::size_t ii = i; ii <= i1; ++ii)
            if (!free_cell(ii, jj, kk)) return false;
          return true;
        };
        while (j1 + 1 < ny && row_free(j1 + 1, k)) ++j1;
        const auto slab_free = [&](std::size_t kk) {
          for (std::size_t jj = j; jj <= j1; ++jj)
            if (!row_free(jj, kk)) return false;
          return true;
        };
        while (k1 + 1 < nz && slab_free(k1 + 1)) ++k1;
        for (std::size_t kk = k; kk <= k1; ++kk)
          for (std::size_t jj = j; jj <= j1; ++jj)
            for (std::size_t ii = i; ii <= i1; ++ii) used[(kk * ny + jj) * nx + ii] = 1;
        out.boxes.push_back({{xs[i], ys[j], zs[k]}, {xs[i1 + 1], ys[j1 + 1], zs[k1 + 1]}});
      }
    }
  }
}

void check_edges(const std::vector<Triangle>& tris, StlSolid& out) {
  // Per undirected edge (smaller endpoint first): uses in that direction and in the reverse one.
  std::map<std::pair<Vec3i, Vec3i>, std::array<int, 2>> edges;
  for (const Triangle& t : tris) {
    for (int c = 0; c < 3; ++c) {
      const Vec3i& a = t.v[c];
      const Vec3i& b = t.v[(c + 1) % 3];
      if (a < b)
        ++edges[{a, b}][0];
      else
        ++edges[{b, a}][1];
    }
  }
  std::size_t open = 0, nonmanifold = 0, misoriented = 0;
  std::optional<Vec3i> open_at, nonmanifold_at, misoriented_at;
  for (const auto& [e, uses] : edges) {
    const int n = uses[0] + uses[1];
    if (n == 1) {
      ++open;
      if (!open_at) open_at = e.first;
    } else if (n > 2) {
      ++nonmanifold;
      if (!nonmanifold_at) nonmanifold_at = e.first;
    } else if (uses[0] != 1) {
      ++misoriented;
      if (!misoriented_at) misoriented_at = e.first;
    }
  }
  out.closed = open == 0 && nonmanifold == 0 && misoriented == 0 && !tris.empty();
  if (open)
    out.messages.push_back(std::to_string(open) + " edges used by one triangle only (the mesh is open), e.g. at " +
                           point_text(*open_at) + " mm");
  if (nonmanifold)
    out.messages.push_back(std::to_string(nonmanifold) +
                           " edges used by three or more triangles (non-manifold), e.g. at " +
                           point_text(*nonmanifold_at) + " mm");
  if (misoriented)
    out.messages.push_back(std::to_string(misoriented) +
                           " edges used twice in the same direction (inconsistent orientation), e.g. at " +
                           point_text(*misoriented_at) + " mm");
}

// ---------------------------------------------------------------------------------------------
// Placed geometry

i128 volume(const Box& b) {
  const Vec3i s = b.size();
  return static_cast<i128>(s.x) * s.y * s.z;
}

// b extended along d by `length` (the region it sweeps moving that far).
struct Placed {
  std::string label;
  std::size_t part = 0;  // index into the report's parts
  std::vector<Box> boxes;
  Box bounds;
};

Box bounds_of(const std::vector<Box>& boxes) {
  Box b = boxes.empty() ? Box{} : boxes[0];
  for (const Box& x : boxes) b = b.united(x);
  return b;
}

// The first box pair of a (swept along d by length) meeting b, if any.
std::optional<Box> sweep_hits(const Placed& a, Direction d, Length length, const Placed& b, Length tol) {
  if (!a.bounds.extended(d, length).overlaps_by_more_than(b.bounds, tol)) return std::nullopt;
  for (const Box& x : a.boxes) {
    const Box s = x.extended(d, length);
    for (const Box& y : b.boxes)
      if (s.overlaps_by_more_than(y, tol)) return s.intersected(y);
  }
  return std::nullopt;
}

// Every node reached from `from` in the graph with adjacency `adj`.
std::vector<char> reach(const std::vector<std::vector<std::size_t>>& adj, std::size_t from) {
  std::vector<char> seen(adj.size(), 0);
  std::vector<std::size_t> stack{from};
  seen[from] = 1;
  while (!stack.empty()) {
    const std::size_t u = stack.back();
    stack.pop_back();
    for (const std::size_t v : adj[u])
      if (!seen[v]) {
        seen[v] = 1;
        stack.push_back(v);
      }
  }
  return seen;
}

// DESIGN.md section 4: interlocking with keys K when, in every G(d), every non-key reaches every
// other non-key. Returns the reason it is not (a split that can happen with a non-key on each
// side), or nothing when it is.
std::optional<std::string> interlocking_failure(const std::vector<std::vector<std::vector<std::size_t>>>& adj,
                                                const std::vector<char>& is_key, const std::vector<Placed>& placed) {
  for (int di = 0; di < kDirectionCount; ++di) {
    for (std::size_t u = 0; u < placed.size(); ++u) {
      if (is_key[u]) continue;
      const std::vector<char> seen = reach(adj[di], u);
      for (std::size_t v = 0; v < placed.size(); ++v) {
        if (is_key[v] || seen[v]) continue;
        // The reached set is closed under G(d): no edge leaves it, so it can move along d.
        std::vector<std::string> group;
        for (std::size_t w = 0; w < placed.size(); ++w)
          if (seen[w]) group.push_back(placed[w].label);
        return "along " + std::string(to_string(direction_from_index(di))) + ", " + placed[u].label +
               " does not reach " + placed[v].label + ": the group " + list_text(group) +
               " can move away together, and it holds a part that is not a key";
      }
    }
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// result.json

using nlohmann::json;

struct JsonIn {
  std::string file;
  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    throw GeometricInputError(file, (path.empty() ? "" : path + ": ") + why);
  }
  Length mm(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number (mm)");
    const double x = v.get<double>();
    if (!std::isfinite(x) || std::fabs(x) > kMaxCoordinateMm) fail(path, "not a finite length under 1 km");
    return static_cast<Length>(std::llround(x * static_cast<double>(kUnitsPerMm)));
  }
};

std::size_t resolve_placement(const JsonIn& in, const json& ref, const std::vector<GeometricPlacement>& placed,
                              const std::string& path) {
  if (ref.is_number_integer()) {
    const long long i = ref.get<long long>();
    if (i < 0 || static_cast<std::size_t>(i) >= placed.size())
      in.fail(path, "placement index " + std::to_string(i) + " out of range (this design has " +
                        std::to_string(placed.size()) + ")");
    return static_cast<std::size_t>(i);
  }
  if (!ref.is_string()) in.fail(path, "expected a part name or a placement index");
  const std::string name = ref.get<std::string>();
  for (std::size_t i = 0; i < placed.size(); ++i)
    if (placed[i].label == name) return i;
  std::vector<std::string> labels;
  for (const GeometricPlacement& p : placed) labels.push_back(p.label);
  in.fail(path, "'" + name + "' is not placed in this design (placements: " + list_text(labels) + ")");
}

json read_json(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw GeometricInputError(path, "cannot open file");
  try {
    return json::parse(f);
  } catch (const json::parse_error& e) {
    throw GeometricInputError(path, "JSON syntax error at byte " + std::to_string(e.byte));
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

StlSolid parse_stl_solid(const std::string& bytes, const std::string& name) {
  StlSolid out;
  out.file = name;
  if (bytes.empty()) throw GeometricInputError(name, "empty file");
  std::vector<RawFacet> raw;
  if (looks_binary(bytes)) {
    out.binary = true;
    raw = parse_binary(bytes);
  } else {
    std::size_t p = 0;
    while (p < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[p]))) ++p;
    if (bytes.compare(p, 5, "solid") != 0)
      throw GeometricInputError(name,
                                "not an STL file: neither binary (its size does not match the triangle count in "
                                "its header) nor ASCII (it does not start with 'solid')");
    raw = parse_ascii(bytes, name);
  }
  out.triangles = raw.size();
  if (raw.empty()) throw GeometricInputError(name, "no triangles");
  std::vector<Triangle> tris;
  tris.reserve(raw.size());
  for (std::size_t f = 0; f < raw.size(); ++f) {
    Triangle t;
    for (int c = 0; c < 3; ++c) {
      for (int a = 0; a < 3; ++a) {
        const double v = raw[f].corners[c][a];
        if (!std::isfinite(v))
          throw GeometricInputError(
              name, facet_where(f, raw[f]) + ": corner " + std::to_string(c + 1) + " has a non-finite coordinate");
        if (std::fabs(v) > kMaxCoordinateMm)
          throw GeometricInputError(name, facet_where(f, raw[f]) + ": coordinate " + std::to_string(v) +
                                              " mm is beyond 1 km; not a furniture part in mm");
        t.v[c][a] = static_cast<Length>(std::llround(v * static_cast<double>(kUnitsPerMm)));
      }
    }
    if (zero_area(t)) {
      ++out.degenerate_triangles;
      continue;
    }
    int plane = -1;
    for (int a = 0; a < 3 && plane < 0; ++a)
      if (t.v[0][a] == t.v[1][a] && t.v[1][a] == t.v[2][a]) plane = a;
    if (plane < 0)
      throw GeometricInputError(name, facet_where(f, raw[f]) + " is not axis-aligned: its corners " +
                                          point_text(t.v[0]) + ", " + point_text(t.v[1]) + ", " + point_text(t.v[2]) +
                                          " mm share no x, y or z coordinate, so the part is not a union of "
                                          "axis-aligned boxes");
    t.plane_axis = plane;
    tris.push_back(t);
  }
  if (out.degenerate_triangles)
    out.messages.push_back(std::to_string(out.degenerate_triangles) + " triangles of zero area ignored");
  check_edges(tris, out);
  for (const Triangle& t : tris) out.signed_volume_x6 += cross_dot(t.v[0], t.v[1], t.v[2]);
  recover_boxes(tris, out);
  for (const Box& b : out.boxes) out.box_volume += volume(b);
  out.volume_matches = out.box_volume > 0 && 6 * out.box_volume == out.signed_volume_x6;
  if (out.box_volume == 0)
    out.messages.push_back("the mesh encloses no volume");
  else if (6 * out.box_volume == -out.signed_volume_x6)
    out.messages.push_back("the mesh is inside out: its triangles face inwards");
  else if (!out.volume_matches)
    out.messages.push_back("the signed volume of the triangles (" + mm3_text(out.signed_volume_x6 / 6) +
                           " mm^3) differs from the volume of the solid they bound (" + mm3_text(out.box_volume) +
                           " mm^3): inconsistent orientation or overlapping shells");
  return out;
}

StlSolid read_stl_solid(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw GeometricInputError(path, "cannot open file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_stl_solid(ss.str(), path);
}

Length blocking_delta(const GeometricCheckOptions& options) {
  if (options.delta > 0) return options.delta;
  const Length clearance = static_cast<Length>(std::llround(options.clearance_mm * static_cast<double>(kUnitsPerMm)));
  return 2 * std::max<Length>(clearance, 0) + std::max<Length>(options.tolerance, 0) + 1;
}

GeometricReport check_output_dir(const std::string& out_dir, const GeometricCheckOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!std::isfinite(options.clearance_mm) || options.clearance_mm < 0 || options.clearance_mm > kMaxCoordinateMm)
    throw GeometricInputError(out_dir, "the clearance must be a finite length >= 0 mm");
  GeometricInput input;

  const std::string result_path = (fs::path(out_dir) / "result.json").string();
  const JsonIn in{result_path};
  const json doc = read_json(result_path);
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != "rif-result/1")
    in.fail("format", "not a rif result (expected \"format\": \"rif-result/1\")");
  if (doc.contains("units") && doc["units"] != "mm") in.fail("units", "expected \"mm\"");

  // Parts: the meshes are the only geometry read.
  std::map<std::string, std::size_t> part_index;
  const auto add_part = [&](const std::string& id, const std::string& mesh) {
    PartMeshReport p;
    p.part = id;
    p.file = mesh;
    const fs::path file = fs::path(mesh).is_absolute() ? fs::path(mesh) : fs::path(out_dir) / mesh;
    p.solid = read_stl_solid(file.string());
    p.ok = p.solid.volume_matches && (!options.require_closed_meshes || p.solid.closed);
    part_index[id] = input.parts.size();
    input.parts.push_back(std::move(p));
  };
  if (doc.contains("parts")) {
    const json& parts = doc["parts"];
    if (!parts.is_array()) in.fail("parts", "expected a list");
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string at = "parts[" + std::to_string(i) + "]";
      const json& p = parts[i];
      if (!p.is_object() || !p.contains("id") || !p["id"].is_string())
        in.fail(at, "expected an object with a string 'id'");
      const std::string id = p["id"].get<std::string>();
      if (part_index.count(id)) in.fail(at + ".id", "part '" + id + "' is listed twice");
      std::string mesh = "parts/" + id + ".stl";
      if (p.contains("mesh")) {
        if (!p["mesh"].is_string()) in.fail(at + ".mesh", "expected a path");
        mesh = p["mesh"].get<std::string>();
      }
      add_part(id, mesh);
    }
  }

  if (!doc.contains("designs") || !doc["designs"].is_array() || doc["designs"].empty())
    in.fail("designs", "expected a non-empty list of designs");
  const json& designs = doc["designs"];
  for (std::size_t di = 0; di < designs.size(); ++di) {
    const json& d = designs[di];
    const std::string at = "designs[" + std::to_string(di) + "]";
    if (!d.is_object()) in.fail(at, "expected an object");
    GeometricDesign cd;
    cd.name =
        d.contains("name") && d["name"].is_string() ? d["name"].get<std::string>() : "design" + std::to_string(di);
    if (!d.contains("placements") || !d["placements"].is_array() || d["placements"].empty())
      in.fail(at + ".placements", "expected a non-empty list of placements");
    std::map<std::string, int> seen;
    for (std::size_t k = 0; k < d["placements"].size(); ++k) {
      const json& p = d["placements"][k];
      const std::string pat = at + ".placements[" + std::to_string(k) + "]";
      if (!p.is_object() || !p.contains("part") || !p["part"].is_string())
        in.fail(pat, "expected an object with a string 'part'");
      const std::string id = p["part"].get<std::string>();
      if (!part_index.count(id)) {
        if (doc.contains("parts")) in.fail(pat + ".part", "unknown part '" + id + "' (not in 'parts')");
        add_part(id, "parts/" + id + ".stl");  // no part list: the conventional file name
      }
      Transform pose;
      if (!p.contains("rotation") || !p["rotation"].is_array() || p["rotation"].size() != 3)
        in.fail(pat + ".rotation", "expected a 3x3 matrix");
      std::array<std::array<int, 3>, 3> m{};
      for (int r = 0; r < 3; ++r) {
        const json& row = p["rotation"][r];
        if (!row.is_array() || row.size() != 3) in.fail(pat + ".rotation", "expected a 3x3 matrix");
        for (int c = 0; c < 3; ++c) {
          if (!row[c].is_number()) in.fail(pat + ".rotation", "expected numbers");
          const double v = row[c].get<double>();
          if (v != -1.0 && v != 0.0 && v != 1.0)
            in.fail(pat + ".rotation",
                    "entry " + std::to_string(v) + " is not -1, 0 or 1: not an axis-aligned rotation");
          m[r][c] = static_cast<int>(v);
        }
      }
      try {
        pose.rotation = Rotation::from_matrix(m);
      } catch (const std::invalid_argument&) {
        in.fail(pat + ".rotation", "not a rotation (a signed permutation matrix with determinant +1)");
      }
      if (!p.contains("translation") || !p["translation"].is_array() || p["translation"].size() != 3)
        in.fail(pat + ".translation", "expected [x, y, z] (mm)");
      for (int a = 0; a < 3; ++a) pose.translation[a] = in.mm(p["translation"][a], pat + ".translation");
      GeometricPlacement placed;
      placed.pose = pose;
      const int n = ++seen[id];
      placed.label = n == 1 ? id : id + "#" + std::to_string(n);
      if (p.contains("instance")) {
        if (p["instance"].is_string())
          placed.label = p["instance"].get<std::string>();
        else if (p["instance"].is_number_integer() && p["instance"].get<long long>() >= 1)
          placed.label =
              p["instance"].get<long long>() == 1 ? id : id + "#" + std::to_string(p["instance"].get<long long>());
        else
          in.fail(pat + ".instance", "expected a name or a positive instance number");
      }
      for (const GeometricPlacement& other : cd.placements)
        if (other.label == placed.label) in.fail(pat, "two placements are both named '" + placed.label + "'");
      placed.part = part_index.at(id);
      cd.placements.push_back(std::move(placed));
    }
    if (d.contains("keys")) {
      if (!d["keys"].is_array()) in.fail(at + ".keys", "expected a list");
      for (std::size_t k = 0; k < d["keys"].size(); ++k) {
        const std::size_t i =
            resolve_placement(in, d["keys"][k], cd.placements, at + ".keys[" + std::to_string(k) + "]");
        if (std::find(cd.keys.begin(), cd.keys.end(), i) == cd.keys.end()) cd.keys.push_back(i);
      }
    }
    if (d.contains("interlocking")) {
      if (!d["interlocking"].is_boolean()) in.fail(at + ".interlocking", "expected true or false");
      cd.interlocking = d["interlocking"].get<bool>();
    }
    if (d.contains("disassembly")) {
      // A list of steps (DESIGN.md section 5), or an object holding them as "moves" (the shape
      // `rif analyze --json` prints).
      const json* steps = &d["disassembly"];
      std::string sat = at + ".disassembly";
      if (steps->is_object() && steps->contains("moves")) {
        steps = &(*steps)["moves"];
        sat += ".moves";
      }
      if (!steps->is_array()) in.fail(sat, "expected a list of steps");
      cd.has_steps = true;
      for (std::size_t s = 0; s < steps->size(); ++s) {
        const json& st = (*steps)[s];
        const std::string spat = sat + "[" + std::to_string(s) + "]";
        if (!st.is_object() || !st.contains("parts") || !st["parts"].is_array() || st["parts"].empty())
          in.fail(spat, "expected { \"parts\": [...], \"direction\": \"+z\" } with at least one part");
        GeometricStep cs;
        for (std::size_t k = 0; k < st["parts"].size(); ++k) {
          const std::size_t i =
              resolve_placement(in, st["parts"][k], cd.placements, spat + ".parts[" + std::to_string(k) + "]");
          if (std::find(cs.parts.begin(), cs.parts.end(), i) == cs.parts.end()) cs.parts.push_back(i);
        }
        if (!st.contains("direction") || !st["direction"].is_string())
          in.fail(spat + ".direction", "expected one of +x -x +y -y +z -z");
        const auto dir = parse_direction(st["direction"].get<std::string>());
        if (!dir) in.fail(spat + ".direction", "expected one of +x -x +y -y +z -z");
        cs.direction = *dir;
        if (st.contains("distance") && !st["distance"].is_null()) {
          const Length len = in.mm(st["distance"], spat + ".distance");
          if (len <= 0) in.fail(spat + ".distance", "expected a positive distance (mm) or null");
          cs.distance = len;
        }
        cd.steps.push_back(std::move(cs));
      }
    }
    input.designs.push_back(std::move(cd));
  }
  GeometricReport report = check_geometry(input, options);
  report.out_dir = out_dir;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

GeometricReport check_geometry(const GeometricInput& input, const GeometricCheckOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!std::isfinite(options.clearance_mm) || options.clearance_mm < 0 || options.clearance_mm > kMaxCoordinateMm)
    throw GeometricInputError("(solids)", "the clearance must be a finite length >= 0 mm");
  GeometricReport report;
  report.delta = blocking_delta(options);
  report.tolerance = std::max<Length>(options.tolerance, 0);
  const Length tol = report.tolerance;
  report.parts = input.parts;

  // The checks.
  for (const GeometricDesign& cd : input.designs) {
    DesignGeometricReport dr;
    dr.name = cd.name;
    std::vector<Placed> placed;
    for (const GeometricPlacement& gp : cd.placements) {
      if (gp.part >= report.parts.size())
        throw GeometricInputError("(solids)", "design " + cd.name + ": placement " + gp.label + " names no part");
      Placed pl;
      pl.label = gp.label;
      pl.part = gp.part;
      for (const Box& b : report.parts[gp.part].solid.boxes) pl.boxes.push_back(gp.pose.apply(b));
      pl.bounds = bounds_of(pl.boxes);
      placed.push_back(std::move(pl));
    }
    const std::size_t n = placed.size();
    const auto index_ok = [&](std::size_t i) {
      if (i >= n) throw GeometricInputError("(solids)", "design " + cd.name + ": a key or step names no placement");
    };
    for (const std::size_t k : cd.keys) index_ok(k);
    for (const GeometricStep& st : cd.steps) {
      if (st.parts.empty()) throw GeometricInputError("(solids)", "design " + cd.name + ": a step moves nothing");
      for (const std::size_t i : st.parts) index_ok(i);
    }
    for (const Placed& p : placed) dr.placements.push_back(p.label);
    bool meshes_ok = true;
    for (const Placed& p : placed) {
      const PartMeshReport& pm = report.parts[p.part];
      if (!pm.ok) {
        meshes_ok = false;
        dr.messages.push_back(p.label + ": its mesh " + pm.file + " is not a clean solid: " +
                              (pm.solid.messages.empty() ? std::string("not closed") : pm.solid.messages.back()));
      }
    }

    // (a) Overlaps.
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) {
        if (!placed[a].bounds.overlaps_by_more_than(placed[b].bounds, tol)) continue;
        OverlapReport o{placed[a].label, placed[b].label, 0, {}};
        bool any = false;
        for (const Box& x : placed[a].boxes)
          for (const Box& y : placed[b].boxes)
            if (x.overlaps_by_more_than(y, tol)) {
              const Box r = x.intersected(y);
              o.volume += volume(r);
              o.region = any ? o.region.united(r) : r;
              any = true;
            }
        if (any) {
          dr.messages.push_back(o.a + " and " + o.b + " overlap by " + mm3_text(o.volume) + " mm^3 within " +
                                box_text(o.region) + " mm");
          dr.overlaps.push_back(o);
        }
      }
    }

    // (b) Blocking graphs, keys, interlocking.
    std::vector<std::vector<std::vector<std::size_t>>> adj(kDirectionCount, std::vector<std::vector<std::size_t>>(n));
    dr.blocking.assign(kDirectionCount, {});
    for (int di = 0; di < kDirectionCount; ++di) {
      const Direction d = direction_from_index(di);
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b)
          if (a != b && sweep_hits(placed[a], d, report.delta, placed[b], tol)) {
            adj[di][a].push_back(b);
            dr.blocking[di].push_back({a, b});
          }
    }
    std::vector<char> is_key(n, 0), is_claimed(n, 0);
    for (std::size_t a = 0; a < n; ++a) {
      std::vector<Direction> free;
      for (int di = 0; di < kDirectionCount; ++di)
        if (adj[di][a].empty()) free.push_back(direction_from_index(di));
      if (!free.empty()) {
        is_key[a] = 1;
        dr.keys_found.push_back(placed[a].label);
        dr.key_directions.push_back(free);
      }
    }
    for (const std::size_t k : cd.keys) dr.keys_claimed.push_back(placed[k].label);
    for (const std::size_t k : cd.keys) is_claimed[k] = 1;
    dr.keys_match = is_key == is_claimed;
    const auto failure_found = interlocking_failure(adj, is_key, placed);
    dr.interlocking = !dr.keys_found.empty() && !failure_found;
    const auto failure_claimed = interlocking_failure(adj, is_claimed, placed);
    dr.interlocking_with_claimed_keys = !cd.keys.empty() && !failure_claimed;
    dr.interlocking_claimed = cd.interlocking;
    if (!dr.keys_match) {
      std::string m =
          "keys: the geometry gives " + list_text(dr.keys_found) + ", result.json claims " + list_text(dr.keys_claimed);
      for (std::size_t a = 0; a < n; ++a) {
        if (is_key[a] && !is_claimed[a]) {
          std::vector<std::string> dirs;
          for (std::size_t i = 0; i < dr.keys_found.size(); ++i)
            if (dr.keys_found[i] == placed[a].label)
              for (const Direction d : dr.key_directions[i]) dirs.emplace_back(to_string(d));
          m += "; " + placed[a].label + " can move alone along " + list_text(dirs);
        } else if (!is_key[a] && is_claimed[a]) {
          m += "; " + placed[a].label + " is blocked along every direction";
        }
      }
      dr.messages.push_back(m);
    }
    if (dr.keys_found.empty() && n > 1)
      dr.messages.push_back("no part can move alone: the design is locked solid and cannot come apart");
    if (failure_found)
      dr.messages.push_back("not interlocking with the keys found " + list_text(dr.keys_found) + ": " + *failure_found);
    if (!dr.keys_match && failure_claimed && dr.interlocking_claimed)
      dr.messages.push_back("not interlocking with the claimed keys " + list_text(dr.keys_claimed) + ": " +
                            *failure_claimed);
    if (dr.interlocking != dr.interlocking_claimed)
      dr.messages.push_back(std::string("result.json claims the design is ") + (dr.interlocking_claimed ? "" : "not ") +
                            "interlocking; the geometry says it is " + (dr.interlocking ? "" : "not"));

    // (c) The claimed disassembly, swept path by swept path. A group taken out to infinity is
    // its own cluster from then on: later steps may take it apart, and only parts of the same
    // cluster can be in each other's way.
    std::vector<Placed> state = placed;
    std::vector<int> cluster(n, 0);
    int clusters = 1;
    bool steps_ok = true;
    dr.steps_total = cd.steps.size();
    for (std::size_t s = 0; s < cd.steps.size() && steps_ok; ++s) {
      const GeometricStep& cs = cd.steps[s];
      StepReport sr;
      sr.direction = cs.direction;
      sr.distance = cs.distance;
      std::vector<char> moving(n, 0);
      for (const std::size_t i : cs.parts) {
        sr.parts.push_back(placed[i].label);
        moving[i] = 1;
      }
      const std::string what = "step " + std::to_string(s + 1) + " (" + list_text(sr.parts) + " along " +
                               std::string(to_string(cs.direction)) +
                               (cs.distance ? " by " + mm_text(*cs.distance) + " mm" : "") + ")";
      const int c = cluster[cs.parts[0]];
      for (const std::size_t i : cs.parts)
        if (cluster[i] != c) sr.problem = what + ": " + placed[i].label + " was already taken away from the others";
      std::size_t members = 0;
      for (std::size_t i = 0; i < n; ++i) members += cluster[i] == c;
      if (sr.problem.empty() && members == cs.parts.size())
        sr.problem = what + ": nothing is left to take " + list_text(sr.parts) + " away from";
      if (sr.problem.empty()) {
        // To infinity: past the far side of everything in the same cluster is far enough.
        Box all = state[cs.parts[0]].bounds;
        for (std::size_t i = 0; i < n; ++i)
          if (cluster[i] == c) all = all.united(state[i].bounds);
        const Length length =
            cs.distance ? *cs.distance : (all.max[axis(cs.direction)] - all.min[axis(cs.direction)]) + 1;
        // Report the obstacle met first along the way, which is the one a reader looks for.
        std::optional<Length> nearest;
        for (std::size_t i = 0; i < n; ++i) {
          if (cluster[i] != c || moving[i]) continue;
          for (const std::size_t m : cs.parts) {
            if (!state[m].bounds.extended(cs.direction, length).overlaps_by_more_than(state[i].bounds, tol)) continue;
            for (const Box& x : state[m].boxes) {
              const Box sw = x.extended(cs.direction, length);
              for (const Box& y : state[i].boxes) {
                if (!sw.overlaps_by_more_than(y, tol)) continue;
                const int ax = axis(cs.direction);
                const Length gap = sign(cs.direction) > 0 ? y.min[ax] - x.max[ax] : x.min[ax] - y.max[ax];
                if (nearest && gap >= *nearest) continue;
                nearest = gap;
                sr.problem = what + ": the path of " + state[m].label + " meets " + state[i].label + " within " +
                             box_text(sw.intersected(y)) + " mm";
              }
            }
          }
        }
      }
      sr.ok = sr.problem.empty();
      if (sr.ok) {
        ++dr.steps_checked;
        if (!cs.distance) ++clusters;
        for (const std::size_t i : cs.parts) {
          if (cs.distance) {
            const Vec3i t = unit(cs.direction) * *cs.distance;
            for (Box& b : state[i].boxes) b = b.translated(t);
            state[i].bounds = state[i].bounds.translated(t);
          } else {
            cluster[i] = clusters - 1;
          }
        }
      } else {
        steps_ok = false;
        dr.first_failing_step = s;
        dr.messages.push_back(sr.problem);
      }
      dr.steps.push_back(std::move(sr));
    }
    // Left in place: the parts never taken away. Still together: every cluster of two or more
    // (a group taken out whole and never taken apart).
    std::vector<std::size_t> size_of(static_cast<std::size_t>(clusters), 0);
    for (std::size_t i = 0; i < n; ++i) ++size_of[static_cast<std::size_t>(cluster[i])];
    std::vector<std::string> together;
    for (std::size_t i = 0; i < n; ++i) {
      if (cluster[i] == 0) dr.remaining.push_back(placed[i].label);
      if (size_of[static_cast<std::size_t>(cluster[i])] > 1) together.push_back(placed[i].label);
    }
    bool disassembled = steps_ok;
    if (!cd.has_steps && n > 1) {
      disassembled = false;
      dr.messages.push_back("result.json gives no disassembly sequence");
    } else if (steps_ok && !together.empty()) {
      disassembled = false;
      dr.messages.push_back("after all " + std::to_string(dr.steps_total) + " steps, " +
                            std::to_string(together.size()) + " parts are still together: " + list_text(together));
    }

    dr.ok = meshes_ok && dr.overlaps.empty() && dr.keys_match && dr.interlocking == dr.interlocking_claimed &&
            (!dr.interlocking_claimed || dr.interlocking_with_claimed_keys) && disassembled;
    report.designs.push_back(std::move(dr));
  }

  report.ok = true;
  for (const PartMeshReport& p : report.parts) report.ok = report.ok && p.ok;
  for (const DesignGeometricReport& d : report.designs) report.ok = report.ok && d.ok;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

std::string to_text(const GeometricReport& r) {
  std::ostringstream os;
  os << "rif verify " << r.out_dir << " (blocking delta " << mm_text(r.delta) << " mm, touching tolerance "
     << mm_text(r.tolerance) << " mm)\n";
  os << "parts: " << r.parts.size() << " meshes\n";
  for (const PartMeshReport& p : r.parts) {
    os << "  " << p.part << "  " << p.file << ": " << (p.solid.binary ? "binary" : "ASCII") << ", " << p.solid.triangles
       << " triangles -> " << p.solid.boxes.size() << " boxes, " << mm3_text(p.solid.box_volume) << " mm^3, "
       << (p.solid.closed ? "closed" : "NOT closed") << (p.ok ? "" : "  FAIL") << "\n";
    for (const std::string& m : p.solid.messages) os << "    - " << m << "\n";
  }
  std::size_t failed = 0;
  for (const DesignGeometricReport& d : r.designs) {
    failed += d.ok ? 0 : 1;
    os << "design " << d.name << ": " << d.placements.size() << " parts, " << (d.ok ? "ok" : "FAIL") << "\n";
    os << "  overlaps: ";
    if (d.overlaps.empty())
      os << "none\n";
    else
      os << d.overlaps.size() << " pairs\n";
    os << "  keys: found " << list_text(d.keys_found);
    if (!d.keys_found.empty()) {
      os << " (";
      for (std::size_t i = 0; i < d.keys_found.size(); ++i) {
        os << (i ? "; " : "") << d.keys_found[i] << ":";
        for (const Direction dir : d.key_directions[i]) os << " " << to_string(dir);
      }
      os << ")";
    }
    os << ", claimed " << list_text(d.keys_claimed) << (d.keys_match ? " - agree" : " - DISAGREE") << "\n";
    os << "  interlocking: " << (d.interlocking ? "yes" : "no") << " (claimed "
       << (d.interlocking_claimed ? "yes" : "no")
       << "; with the claimed keys: " << (d.interlocking_with_claimed_keys ? "yes" : "no") << ")\n";
    os << "  disassembly: " << d.steps_checked << " of " << d.steps_total << " steps free";
    if (d.first_failing_step) os << ", step " << (*d.first_failing_step + 1) << " collides";
    os << "; left: " << list_text(d.remaining) << "\n";
    for (const std::string& m : d.messages) os << "  - " << m << "\n";
  }
  std::size_t bad_parts = 0;
  for (const PartMeshReport& p : r.parts) bad_parts += p.ok ? 0 : 1;
  if (r.ok) {
    os << "verdict: ok, " << r.designs.size() << (r.designs.size() == 1 ? " design passes" : " designs pass") << "\n";
  } else {
    os << "verdict: FAILED, " << failed << " of " << r.designs.size() << " designs fail";
    if (bad_parts) os << ", " << bad_parts << " part meshes are not clean";
    os << "\n";
  }
  return os.str();
}

nlohmann::ordered_json to_json(const GeometricReport& r) {
  using oj = nlohmann::ordered_json;
  const auto mm = [](Length um) { return static_cast<double>(um) / static_cast<double>(kUnitsPerMm); };
  const auto box_json = [&](const Box& b) {
    return oj::array(
        {oj::array({mm(b.min.x), mm(b.min.y), mm(b.min.z)}), oj::array({mm(b.max.x), mm(b.max.y), mm(b.max.z)})});
  };
  oj out;
  out["out"] = r.out_dir;
  out["ok"] = r.ok;
  out["delta_mm"] = mm(r.delta);
  out["tolerance_mm"] = mm(r.tolerance);
  out["seconds"] = r.seconds;
  oj parts = oj::array();
  for (const PartMeshReport& p : r.parts) {
    parts.push_back({{"id", p.part},
                     {"file", p.file},
                     {"format", p.solid.binary ? "binary" : "ascii"},
                     {"triangles", p.solid.triangles},
                     {"boxes", p.solid.boxes.size()},
                     {"volume_mm3", mm3(p.solid.box_volume)},
                     {"closed", p.solid.closed},
                     {"ok", p.ok},
                     {"messages", p.solid.messages}});
  }
  out["parts"] = parts;
  oj designs = oj::array();
  for (const DesignGeometricReport& d : r.designs) {
    oj overlaps = oj::array();
    for (const OverlapReport& o : d.overlaps)
      overlaps.push_back({{"a", o.a}, {"b", o.b}, {"volume_mm3", mm3(o.volume)}, {"region", box_json(o.region)}});
    oj key_dirs = oj::object();
    for (std::size_t i = 0; i < d.keys_found.size(); ++i) {
      oj dirs = oj::array();
      for (const Direction dir : d.key_directions[i]) dirs.push_back(std::string(to_string(dir)));
      key_dirs[d.keys_found[i]] = dirs;
    }
    oj steps = oj::array();
    for (const StepReport& s : d.steps) {
      oj st{{"parts", s.parts}, {"direction", std::string(to_string(s.direction))}};
      st["distance"] = s.distance ? oj(mm(*s.distance)) : oj(nullptr);
      st["ok"] = s.ok;
      if (!s.ok) st["problem"] = s.problem;
      steps.push_back(st);
    }
    oj dis{{"steps", d.steps_total}, {"checked", d.steps_checked}};
    dis["first_failing_step"] = d.first_failing_step ? oj(*d.first_failing_step) : oj(nullptr);
    dis["remaining"] = d.remaining;
    dis["moves"] = steps;
    designs.push_back({{"name", d.name},
                       {"ok", d.ok},
                       {"parts", d.placements},
                       {"overlaps", overlaps},
                       {"keys_found", d.keys_found},
                       {"key_directions", key_dirs},
                       {"keys_claimed", d.keys_claimed},
                       {"keys_match", d.keys_match},
                       {"interlocking", d.interlocking},
                       {"interlocking_claimed", d.interlocking_claimed},
                       {"interlocking_with_claimed_keys", d.interlocking_with_claimed_keys},
                       {"disassembly", dis},
                       {"messages", d.messages}});
  }
  out["designs"] = designs;
  return out;
}

}  // namespace rif
