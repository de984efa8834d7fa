#include "rif/model/part_solids.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace rif {

namespace {

Int128 box_volume(const Box& b) {
  if (!b.is_proper()) return 0;
  const Vec3i s = b.size();
  return Int128(s.x) * s.y * s.z;
}

}  // namespace

Int128 BoxSolid::volume() const {
  Int128 v = 0;
  for (const Box& b : boxes) v += box_volume(b);
  return v;
}

Box BoxSolid::bounds() const {
  if (boxes.empty()) return Box{};
  Box r = boxes.front();
  for (const Box& b : boxes) r = r.united(b);
  return r;
}

BoxSolid make_box_solid(const Box& base, std::span<const Box> adds, std::span<const Box> removes) {
  std::vector<Box> solid;
  if (base.is_proper()) solid.push_back(base);
  for (const Box& a : adds)
    if (a.is_proper()) solid.push_back(a);
  BoxSolid out;
  if (solid.empty()) return out;
  Box extent = solid.front();
  for (const Box& b : solid) extent = extent.united(b);
  // Removes only matter inside the material's extent; clipping them there keeps their far
  // coordinates out of the grid.
  std::vector<Box> cuts;
  for (const Box& r : removes) {
    Box c = r;
    for (int ax = 0; ax < 3; ++ax) {
      c.min[ax] = std::max(c.min[ax], extent.min[ax]);
      c.max[ax] = std::min(c.max[ax], extent.max[ax]);
    }
    if (c.is_proper()) cuts.push_back(c);
  }

  // The grid of every coordinate that bounds a box: inside each cell nothing changes, so a cell
  // is wholly in or wholly out.
  std::array<std::vector<Length>, 3> coords;
  for (int ax = 0; ax < 3; ++ax) {
    auto& c = coords[static_cast<std::size_t>(ax)];
    for (const auto* list : {&solid, &cuts})
      for (const Box& b : *list) {
        c.push_back(b.min[ax]);
        c.push_back(b.max[ax]);
      }
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  const std::size_t nx = coords[0].size() - 1, ny = coords[1].size() - 1, nz = coords[2].size() - 1;
  std::vector<std::uint8_t> cell(nx * ny * nz, 0);
  const auto at = [&](std::size_t i, std::size_t j, std::size_t k) -> std::uint8_t& { return cell[i + nx * (j + ny * k)]; };
  const auto range = [&](const Box& b, int ax) {
    const auto& c = coords[static_cast<std::size_t>(ax)];
    const auto lo = static_cast<std::size_t>(std::lower_bound(c.begin(), c.end(), b.min[ax]) - c.begin());
    const auto hi = static_cast<std::size_t>(std::lower_bound(c.begin(), c.end(), b.max[ax]) - c.begin());
    return std::pair{lo, hi};
  };
  const auto paint = [&](const Box& b, std::uint8_t value) {
    const auto [x0, x1] = range(b, 0);
    const auto [y0, y1] = range(b, 1);
    const auto [z0, z1] = range(b, 2);
    for (std::size_t k = z0; k < z1; ++k)
      for (std::size_t j = y0; j < y1; ++j)
        for (std::size_t i = x0; i < x1; ++i) at(i, j, k) = value;
  };
  for (const Box& b : solid) paint(b, 1);
  for (const Box& b : cuts) paint(b, 0);

  // Greedy maximal blocks: from each first uncovered kept cell grow along x, then y, then z as
  // far as every cell of the next row (slab) is kept and uncovered. Kept cells become 2 once
  // covered, so blocks are disjoint.
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        if (at(i, j, k) != 1) continue;
        std::size_t i1 = i + 1;
        while (i1 < nx && at(i1, j, k) == 1) ++i1;
        const auto row_ok = [&](std::size_t jj, std::size_t kk) {
          for (std::size_t ii = i; ii < i1; ++ii)
            if (at(ii, jj, kk) != 1) return false;
          return true;
        };
        std::size_t j1 = j + 1;
        while (j1 < ny && row_ok(j1, k)) ++j1;
        std::size_t k1 = k + 1;
        const auto slab_ok = [&](std::size_t kk) {
          for (std::size_t jj = j; jj < j1; ++jj)
            if (!row_ok(jj, kk)) return false;
          return true;
        };
        while (k1 < nz && slab_ok(k1)) ++k1;
        for (std::size_t kk = k; kk < k1; ++kk)
          for (std::size_t jj = j; jj < j1; ++jj)
            for (std::size_t ii = i; ii < i1; ++ii) at(ii, jj, kk) = 2;
        out.boxes.push_back(Box{{coords[0][i], coords[1][j], coords[2][k]}, {coords[0][i1], coords[1][j1], coords[2][k1]}});
      }
  return out;
}

Int128 overlap_volume(const BoxSolid& a, const BoxSolid& b) {
  if (a.boxes.empty() || b.boxes.empty() || !a.bounds().overlaps_interior(b.bounds())) return 0;
  // Each solid's boxes are disjoint, so the pairwise intersections are too and their volumes add.
  Int128 v = 0;
  for (const Box& x : a.boxes)
    for (const Box& y : b.boxes) {
      Box c;
      for (int ax = 0; ax < 3; ++ax) {
        c.min[ax] = std::max(x.min[ax], y.min[ax]);
        c.max[ax] = std::min(x.max[ax], y.max[ax]);
      }
      v += box_volume(c);
    }
  return v;
}

bool interiors_meet(const BoxSolid& a, const BoxSolid& b, const Vec3i& shift) {
  if (a.boxes.empty() || b.boxes.empty() || !a.bounds().translated(shift).overlaps_interior(b.bounds())) return false;
  for (const Box& x : a.boxes) {
    const Box xs = x.translated(shift);
    for (const Box& y : b.boxes)
      if (xs.overlaps_interior(y)) return true;
  }
  return false;
}

BoxSolid transformed(const BoxSolid& solid, const Transform& t) {
  BoxSolid out;
  out.boxes.reserve(solid.boxes.size());
  for (const Box& b : solid.boxes) out.boxes.push_back(t.apply(b));
  return out;
}

std::size_t UndesirableReport::total_unused_outer() const {
  std::size_t n = 0;
  for (const DesignUndesirable& d : designs) n += d.unused_outer;
  return n;
}

std::size_t UndesirableReport::total_ground_tenons() const {
  std::size_t n = 0;
  for (const DesignUndesirable& d : designs) n += d.ground_tenons;
  return n;
}

std::size_t UndesirableReport::total_outer_tenons() const {
  std::size_t n = 0;
  for (const DesignUndesirable& d : designs) n += d.outer_tenons;
  return n;
}

std::size_t UndesirableReport::total_collisions() const {
  std::size_t n = 0;
  for (const DesignUndesirable& d : designs) n += d.collisions;
  return n;
}

double UndesirableReport::penalty() const {
  double p = 0;
  for (const DesignUndesirable& d : designs)
    p += 100.0 * double(d.collisions) + 10.0 * double(d.ground_tenons) + 2.0 * double(d.outer_tenons) +
         double(d.unused_outer) + d.unused_outer_area_mm2 / 1.0e4;
  return p;
}

JointRole solid_role(const PartSolids& solids, PartId part, HalfJointId half_joint) {
  if (part.value >= solids.parts.size()) return JointRole::Other;
  const std::vector<PartCutter>& cutters = solids.parts[part.value].cutters;
  for (const CutterOp op : {CutterOp::Add, CutterOp::Remove})
    for (const PartCutter& c : cutters)
      if (c.half_joint == half_joint && c.op == op) return c.role;
  return JointRole::Other;
}

}  // namespace rif
