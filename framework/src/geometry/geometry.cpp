#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/geometry/vec.hpp"

namespace rif {

std::string to_string(const Vec3i& v) {
  return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "]";
}

std::string_view to_string(Direction d) {
  static constexpr std::string_view names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return names[index(d)];
}

std::optional<Direction> parse_direction(std::string_view text) {
  int sgn = 1;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    sgn = text[0] == '-' ? -1 : 1;
    text.remove_prefix(1);
  }
  if (text.size() != 1) return std::nullopt;
  switch (text[0]) {
    case 'x': case 'X': return make_direction(0, sgn);
    case 'y': case 'Y': return make_direction(1, sgn);
    case 'z': case 'Z': return make_direction(2, sgn);
    default: return std::nullopt;
  }
}

Length Box::volume() const {
  const Vec3i s = size();
  if (s.x <= 0 || s.y <= 0 || s.z <= 0) return 0;
  return s.x * s.y * s.z;
}

bool Box::overlaps_interior(const Box& o) const {
  for (int a = 0; a < 3; ++a) {
    if (std::max(min[a], o.min[a]) >= std::min(max[a], o.max[a])) return false;
  }
  return true;
}

Box Box::united(const Box& o) const {
  Box r;
  for (int a = 0; a < 3; ++a) {
    r.min[a] = std::min(min[a], o.min[a]);
    r.max[a] = std::max(max[a], o.max[a]);
  }
  return r;
}

Box Box::extended(Direction d, Length length) const {
  Box r = *this;
  if (sign(d) > 0) r.max[axis(d)] += length;
  else r.min[axis(d)] -= length;
  return r;
}

Box Box::intersected(const Box& o) const {
  Box r;
  for (int a = 0; a < 3; ++a) {
    r.min[a] = std::max(min[a], o.min[a]);
    r.max[a] = std::min(max[a], o.max[a]);
  }
  return r;
}

bool Box::overlaps_by_more_than(const Box& o, Length tolerance) const {
  for (int a = 0; a < 3; ++a)
    if (std::min(max[a], o.max[a]) - std::max(min[a], o.min[a]) <= tolerance) return false;
  return true;
}

std::optional<BoxContact> face_contact(const Box& a, const Box& b) {
  // Exactly one axis may have the boxes meeting at a plane; the other two must overlap with
  // positive length so that the contact patch has positive area.
  int touching_axis = -1;
  int sgn = 0;
  Box rect;
  for (int ax = 0; ax < 3; ++ax) {
    const Length lo = std::max(a.min[ax], b.min[ax]);
    const Length hi = std::min(a.max[ax], b.max[ax]);
    if (lo < hi) {
      rect.min[ax] = lo;
      rect.max[ax] = hi;
      continue;
    }
    if (lo > hi || touching_axis != -1) return std::nullopt;  // apart, or only an edge/corner
    touching_axis = ax;
    sgn = (a.max[ax] == b.min[ax]) ? 1 : -1;
    rect.min[ax] = rect.max[ax] = lo;
  }
  if (touching_axis == -1) return std::nullopt;  // interiors overlap
  return BoxContact{make_direction(touching_axis, sgn), rect};
}

std::vector<IndexedContact> face_contacts(const std::vector<Box>& boxes) {
  std::vector<IndexedContact> out;
  // Per axis, the boxes by the coordinate of their lower face; a box's upper face can only
  // touch the lower faces on its own plane.
  for (int ax = 0; ax < 3; ++ax) {
    std::vector<std::pair<Length, std::size_t>> lower;
    lower.reserve(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) lower.emplace_back(boxes[i].min[ax], i);
    std::sort(lower.begin(), lower.end());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Length plane = boxes[i].max[ax];
      auto it = std::lower_bound(lower.begin(), lower.end(), std::make_pair(plane, std::size_t{0}));
      for (; it != lower.end() && it->first == plane; ++it) {
        const std::size_t j = it->second;
        if (j == i) continue;
        if (const auto c = face_contact(boxes[std::min(i, j)], boxes[std::max(i, j)]))
          out.push_back({std::min(i, j), std::max(i, j), *c});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const IndexedContact& x, const IndexedContact& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> overlapping_projections(const std::vector<Box>& boxes, int axis) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (boxes.size() < 2) return out;
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
  // Cells about as large as a typical box (the median extent), so that a box covers few cells.
  const auto median_extent = [&](int ax) {
    std::vector<Length> e;
    e.reserve(boxes.size());
    for (const Box& b : boxes) e.push_back(b.max[ax] - b.min[ax]);
    std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2), e.end());
    return std::max<Length>(1, e[e.size() / 2]);
  };
  const Length cu = median_extent(u), cv = median_extent(v);
  const auto cell = [](Length x, Length size) { return x >= 0 ? x / size : -((-x + size - 1) / size); };
  // (cell u, cell v, box) for every cell a box's projection covers; a pair is listed from the
  // one cell holding the lower corner of the two projections' overlap, so that it comes once.
  struct Entry {
    Length cu, cv;
    std::size_t box;
    bool operator<(const Entry& o) const { return std::tie(cu, cv, box) < std::tie(o.cu, o.cv, o.box); }
  };
  std::vector<Entry> entries;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    if (b.max[u] <= b.min[u] || b.max[v] <= b.min[v]) continue;
    for (Length x = cell(b.min[u], cu); x <= cell(b.max[u] - 1, cu); ++x)
      for (Length y = cell(b.min[v], cv); y <= cell(b.max[v] - 1, cv); ++y) entries.push_back({x, y, i});
  }
  std::sort(entries.begin(), entries.end());
  for (std::size_t s = 0; s < entries.size();) {
    std::size_t e = s;
    while (e < entries.size() && entries[e].cu == entries[s].cu && entries[e].cv == entries[s].cv) ++e;
    for (std::size_t i = s; i < e; ++i) {
      const Box& a = boxes[entries[i].box];
      for (std::size_t j = i + 1; j < e; ++j) {
        const Box& b = boxes[entries[j].box];
        const Length lu = std::max(a.min[u], b.min[u]), lv = std::max(a.min[v], b.min[v]);
        if (lu >= std::min(a.max[u], b.max[u]) || lv >= std::min(a.max[v], b.max[v])) continue;
        if (cell(lu, cu) != entries[s].cu || cell(lv, cv) != entries[s].cv) continue;
        out.emplace_back(entries[i].box, entries[j].box);
      }
    }
    s = e;
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool in_swept_path(const Box& moving, Direction d, const Box& obstacle) {
  // The swept volume is the moving box stretched to infinity along d; intersect open interiors.
  const int ax = axis(d);
  for (int a = 0; a < 3; ++a) {
    if (a == ax) continue;
    if (std::max(moving.min[a], obstacle.min[a]) >= std::min(moving.max[a], obstacle.max[a])) {
      return false;
    }
  }
  return sign(d) > 0 ? obstacle.max[ax] > moving.min[ax] : obstacle.min[ax] < moving.max[ax];
}

double patch_iou(const Box& a, const Box& b, int flat_axis) {
  double inter = 1.0;
  double area_a = 1.0;
  double area_b = 1.0;
  for (int ax = 0; ax < 3; ++ax) {
    if (ax == flat_axis) continue;
    const Length lo = std::max(a.min[ax], b.min[ax]);
    const Length hi = std::min(a.max[ax], b.max[ax]);
    inter *= hi > lo ? static_cast<double>(hi - lo) : 0.0;
    area_a *= static_cast<double>(a.max[ax] - a.min[ax]);
    area_b *= static_cast<double>(b.max[ax] - b.min[ax]);
  }
  const double uni = area_a + area_b - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

std::string to_string(const Box& b) { return "[" + to_string(b.min) + ", " + to_string(b.max) + "]"; }

// ---------------------------------------------------------------------------------------------
// Rotations

Rotation Rotation::from_matrix(const std::array<std::array<int, 3>, 3>& m) {
  int det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
            m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  for (int r = 0; r < 3; ++r) {
    int nonzero = 0;
    for (int c = 0; c < 3; ++c) {
      if (m[r][c] != 0 && m[r][c] != 1 && m[r][c] != -1) det = 0;
      nonzero += m[r][c] != 0;
    }
    if (nonzero != 1) det = 0;
  }
  if (det != 1) {
    throw std::invalid_argument("rotation must be a signed permutation matrix with determinant +1");
  }
  Rotation r;
  r.m_ = m;
  return r;
}

const std::array<Rotation, 24>& Rotation::all() {
  static const std::array<Rotation, 24> rotations = [] {
    std::array<Rotation, 24> out;
    int n = 0;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms) {
      for (int signs = 0; signs < 8; ++signs) {
        std::array<std::array<int, 3>, 3> m{};
        for (int r = 0; r < 3; ++r) m[r][p[r]] = (signs >> r & 1) ? -1 : 1;
        try {
          out[n] = from_matrix(m);
          ++n;
        } catch (const std::invalid_argument&) {
          // det -1: a reflection, not a rotation.
        }
      }
    }
    return out;
  }();
  return rotations;
}

Rotation Rotation::about_axis(int ax, int turns) {
  turns = ((turns % 4) + 4) % 4;
  const int u = (ax + 1) % 3;
  const int v = (ax + 2) % 3;
  std::array<std::array<int, 3>, 3> q{};
  q[ax][ax] = 1;
  q[v][u] = 1;   // u -> v
  q[u][v] = -1;  // v -> -u
  Rotation step = from_matrix(q);
  Rotation r;
  for (int i = 0; i < turns; ++i) r = step * r;
  return r;
}

Vec3i Rotation::apply(const Vec3i& v) const {
  Vec3i out;
  for (int r = 0; r < 3; ++r) out[r] = m_[r][0] * v.x + m_[r][1] * v.y + m_[r][2] * v.z;
  return out;
}

Direction Rotation::apply(Direction d) const {
  const Vec3i v = apply(unit(d));
  for (int a = 0; a < 3; ++a) {
    if (v[a] != 0) return make_direction(a, static_cast<int>(v[a]));
  }
  return d;  // unreachable for a valid rotation
}

Box Rotation::apply(const Box& b) const {
  const Vec3i p = apply(b.min);
  const Vec3i q = apply(b.max);
  Box out;
  for (int a = 0; a < 3; ++a) {
    out.min[a] = std::min(p[a], q[a]);
    out.max[a] = std::max(p[a], q[a]);
  }
  return out;
}

Rotation Rotation::operator*(const Rotation& o) const {
  Rotation r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      int s = 0;
      for (int k = 0; k < 3; ++k) s += m_[i][k] * o.m_[k][j];
      r.m_[i][j] = s;
    }
  }
  return r;
}

Rotation Rotation::inverse() const {
  Rotation r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m_[i][j] = m_[j][i];
  }
  return r;
}

Transform Transform::operator*(const Transform& o) const {
  return {rotation * o.rotation, rotation.apply(o.translation) + translation};
}

Transform Transform::inverse() const {
  const Rotation inv = rotation.inverse();
  return {inv, -inv.apply(translation)};
}

}  // namespace rif
