#pragma once
// Shared fixtures and checks for the joint-type tests: four contact configurations in mm and a
// cell-grid model of two parts after their cutters, used to verify free directions exactly.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include "rif/model/joint_type.hpp"

namespace rif::joints_test {

// A box given in whole millimetres.
inline Box mm_box(Length x0, Length y0, Length z0, Length x1, Length y1, Length z1) {
  const Length k = kUnitsPerMm;
  return Box{{x0 * k, y0 * k, z0 * k}, {x1 * k, y1 * k, z1 * k}};
}

// One fixture: a name and the two boxes (A first).
struct Fixture {
  std::string name;
  Box a;
  Box b;
};

// A leg ending in the middle of a seat's underside (T, normal +z).
inline Fixture leg_under_seat() {
  return {"leg_under_seat", mm_box(180, 180, 0, 220, 220, 430), mm_box(0, 0, 430, 400, 400, 450)};
}
// Two rails of equal height meeting at a corner, B's end on A's side at A's end (L, normal +y).
inline Fixture rail_corner() {
  return {"rail_corner", mm_box(0, 0, 0, 400, 20, 50), mm_box(0, 20, 0, 20, 400, 50)};
}
// Two sticks crossing, A along x under B along y (cross, normal +z).
inline Fixture stick_cross() {
  return {"stick_cross", mm_box(0, 180, 0, 400, 220, 20), mm_box(180, 0, 20, 220, 400, 40)};
}
// A rail ending on the side of another of the same height (T side by side, normal +y).
inline Fixture rail_tee() {
  return {"rail_tee", mm_box(180, 0, 0, 220, 200, 50), mm_box(0, 200, 0, 400, 240, 50)};
}

// A leg under a seat's corner, flush on two sides (a T by classification: the seat runs past
// on two sides).
inline Fixture leg_under_seat_corner() {
  return {"leg_under_seat_corner", mm_box(0, 0, 0, 40, 40, 430), mm_box(0, 0, 430, 400, 400, 450)};
}
// Two sticks overlapping end over end (a stacked L).
inline Fixture stacked_corner() {
  return {"stacked_corner", mm_box(0, 0, 0, 400, 40, 20), mm_box(0, 0, 20, 40, 400, 40)};
}
// A stick whose end lies over another that runs past on both sides (a lapped T).
inline Fixture stacked_tee() {
  return {"stacked_tee", mm_box(0, 180, 0, 400, 220, 20), mm_box(180, 180, 20, 220, 400, 40)};
}

// The four fixtures with hand-derived expectations.
inline std::vector<Fixture> main_fixtures() { return {leg_under_seat(), rail_corner(), stick_cross(), rail_tee()}; }
// Those and three more, for the invariants.
inline std::vector<Fixture> all_fixtures() {
  auto v = main_fixtures();
  for (auto f : {leg_under_seat_corner(), stacked_corner(), stacked_tee()}) v.push_back(f);
  return v;
}

inline JointContext context_of(const Fixture& f) {
  auto c = make_joint_context(f.a, f.b);
  EXPECT_TRUE(c.has_value()) << f.name;
  return *c;
}

inline bool inside(const Box& inner, const Box& outer) {
  for (int ax = 0; ax < 3; ++ax)
    if (inner.min[ax] < outer.min[ax] || inner.max[ax] > outer.max[ax]) return false;
  return true;
}

// The two parts after the cutters, on the grid of every box coordinate: each cell is empty,
// A, B, or (an error) both.
class CellModel {
 public:
  CellModel(const JointContext& ctx, const std::vector<Cutter>& cutters) {
    std::vector<Box> all{ctx.a, ctx.b};
    for (const Cutter& c : cutters) all.push_back(c.box);
    const Box bound = ctx.a.united(ctx.b);
    for (int ax = 0; ax < 3; ++ax) {
      std::set<Length> s{bound.min[ax] - 1, bound.max[ax] + 1};
      for (const Box& b : all) { s.insert(b.min[ax]); s.insert(b.max[ax]); }
      coords_[ax].assign(s.begin(), s.end());
      n_[ax] = int(coords_[ax].size()) - 1;
    }
    cells_.assign(std::size_t(n_[0]) * n_[1] * n_[2], 0);
    for (int i = 0; i < n_[0]; ++i)
      for (int j = 0; j < n_[1]; ++j)
        for (int k = 0; k < n_[2]; ++k) {
          const Vec3i c{coords_[0][i], coords_[1][j], coords_[2][k]};
          int v = 0;
          if (owns(ctx.a, JointPart::A, cutters, c)) v |= 1;
          if (owns(ctx.b, JointPart::B, cutters, c)) v |= 2;
          cells_[idx(i, j, k)] = v;
        }
  }
  // True when some cell belongs to both parts.
  bool overlaps() const { return std::count(cells_.begin(), cells_.end(), 3) > 0; }
  // True when the cells of `part` (1: A, 2: B) form one face-connected piece.
  bool connected(int part) const {
    std::vector<char> seen(cells_.size(), 0);
    std::vector<std::array<int, 3>> stack;
    std::size_t total = 0, reached = 0;
    for (int i = 0; i < n_[0]; ++i)
      for (int j = 0; j < n_[1]; ++j)
        for (int k = 0; k < n_[2]; ++k)
          if (cells_[idx(i, j, k)] == part) {
            ++total;
            if (stack.empty() && reached == 0) {
              stack.push_back({i, j, k});
              seen[idx(i, j, k)] = 1;
              reached = 1;
            }
          }
    while (!stack.empty()) {
      const auto c = stack.back();
      stack.pop_back();
      for (Direction d : kAllDirections) {
        const Vec3i u = unit(d);
        const int p[3] = {c[0] + int(u.x), c[1] + int(u.y), c[2] + int(u.z)};
        if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= n_[0] || p[1] >= n_[1] || p[2] >= n_[2]) continue;
        const std::size_t q = idx(p[0], p[1], p[2]);
        if (seen[q] || cells_[q] != part) continue;
        seen[q] = 1;
        ++reached;
        stack.push_back({p[0], p[1], p[2]});
      }
    }
    return reached == total;
  }
  // The directions in which A can start to move without pressing into B (tight fit assumed).
  std::vector<Direction> free_of_a() const {
    std::vector<Direction> out;
    for (Direction d : kAllDirections) {
      bool blocked = false;
      const Vec3i u = unit(d);
      for (int i = 0; i < n_[0] && !blocked; ++i)
        for (int j = 0; j < n_[1] && !blocked; ++j)
          for (int k = 0; k < n_[2] && !blocked; ++k) {
            if (cells_[idx(i, j, k)] != 1) continue;
            const int ni = i + int(u.x), nj = j + int(u.y), nk = k + int(u.z);
            if (ni < 0 || nj < 0 || nk < 0 || ni >= n_[0] || nj >= n_[1] || nk >= n_[2]) continue;
            if (cells_[idx(ni, nj, nk)] & 2) blocked = true;
          }
      if (!blocked) out.push_back(d);
    }
    return out;
  }

 private:
  static bool contains(const Box& b, const Vec3i& p) {
    return p.x >= b.min.x && p.x < b.max.x && p.y >= b.min.y && p.y < b.max.y && p.z >= b.min.z && p.z < b.max.z;
  }
  static bool owns(const Box& box, JointPart part, const std::vector<Cutter>& cutters, const Vec3i& p) {
    bool in = contains(box, p);
    for (const Cutter& c : cutters)
      if (c.part == part && c.op == CutterOp::Remove && contains(c.box, p)) in = false;
    for (const Cutter& c : cutters)
      if (c.part == part && c.op == CutterOp::Add && contains(c.box, p)) in = true;
    return in;
  }
  std::size_t idx(int i, int j, int k) const { return (std::size_t(i) * n_[1] + j) * n_[2] + k; }
  std::vector<Length> coords_[3];
  int n_[3]{};
  std::vector<int> cells_;
};

// The invariants every joint type must satisfy at ctx, with `clearance` (units) as configured.
inline void check_invariants(const JointType& type, const JointContext& ctx, Length clearance,
                             bool tight, const std::string& what) {
  const auto dirs = type.free_directions(ctx);
  EXPECT_TRUE(std::is_sorted(dirs.begin(), dirs.end())) << what;
  EXPECT_EQ(std::adjacent_find(dirs.begin(), dirs.end()), dirs.end()) << what;
  const Box bound = ctx.a.united(ctx.b);
  for (Direction f : dirs) {
    EXPECT_NE(f, ctx.contact.normal) << what;
    const std::string w = what + " free " + std::string(to_string(f));
    const auto cutters = type.cutters(ctx, f);
    EXPECT_FALSE(cutters.empty()) << w;
    for (const Cutter& c : cutters) {
      EXPECT_TRUE(c.box.is_proper()) << w << " " << to_string(c.box);
      EXPECT_TRUE(inside(c.box, bound)) << w << " " << to_string(c.box);
      const Box& own = box_of(ctx, c.part);
      const Box& other = box_of(ctx, c.part == JointPart::A ? JointPart::B : JointPart::A);
      if (c.op == CutterOp::Remove) {
        EXPECT_TRUE(inside(c.box, own)) << w;
      } else {
        // Added material sits in the partner, and the partner gives up exactly its pocket.
        EXPECT_TRUE(inside(c.box, other)) << w;
        const Box pocket = pocket_for(c.box, other, clearance);
        const bool matched = std::any_of(cutters.begin(), cutters.end(), [&](const Cutter& r) {
          return r.op == CutterOp::Remove && r.part != c.part && r.box == pocket;
        });
        EXPECT_TRUE(matched) << w << " add " << to_string(c.box);
        if (clearance == 0) {
          EXPECT_EQ(pocket.volume(), c.box.volume()) << w;
        }
      }
    }
    if (tight) {
      const CellModel model(ctx, cutters);
      EXPECT_FALSE(model.overlaps()) << w;
      EXPECT_TRUE(model.connected(1)) << w << ": A falls apart";
      EXPECT_TRUE(model.connected(2)) << w << ": B falls apart";
      EXPECT_EQ(model.free_of_a(), std::vector<Direction>{f}) << w;
    }
  }
}

}  // namespace rif::joints_test
