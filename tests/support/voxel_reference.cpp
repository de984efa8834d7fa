#include "support/voxel_reference.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace rif::test {

bool brute_force_can_move(const VoxelAssembly& v, unsigned mask, Direction d) {
  const Vec3i u = unit(d);
  for (std::size_t p = 0; p < v.part_count(); ++p) {
    if (!(mask >> p & 1U)) continue;
    for (const Vec3i& c : v.cells()[p]) {
      const int q = v.at(static_cast<int>(c.x + u.x), static_cast<int>(c.y + u.y), static_cast<int>(c.z + u.z));
      if (q >= 0 && !(mask >> q & 1U)) return false;
    }
  }
  return true;
}

bool brute_force_interlocking(const VoxelAssembly& v, unsigned keys) {
  const std::size_t n = v.part_count();
  const unsigned all = (1U << n) - 1;
  for (unsigned s = 1; s < all; ++s) {
    for (Direction d : kAllDirections) {
      if (!brute_force_can_move(v, s, d)) continue;
      const bool side_is_keys = (s & ~keys) == 0 || ((all & ~s) & ~keys) == 0;
      if (!side_is_keys) return false;
    }
  }
  return true;
}

BruteForceVerdict brute_force_verdict(const VoxelAssembly& v) {
  BruteForceVerdict out;
  const std::size_t n = v.part_count();
  if (n >= 2) {
    for (std::size_t k = 0; k < n; ++k) {
      for (Direction d : kAllDirections) {
        if (brute_force_can_move(v, 1U << k, d)) out.keys |= 1U << k;
      }
    }
  }
  out.interlocking = brute_force_interlocking(v, out.keys);
  return out;
}

std::string check_voxel_plan(const VoxelAssembly& v, const std::vector<DisassemblyMove>& moves) {
  const std::size_t n = v.part_count();
  std::vector<Vec3i> offset(n);
  // Parts still together share a cluster id; a removal splits a cluster in two.
  std::vector<int> cluster(n, 0);
  int next_cluster = 1;
  const auto occupied_by_others = [&](const std::set<std::size_t>& group, int cl) {
    std::set<Vec3i> cells;
    for (std::size_t p = 0; p < n; ++p) {
      if (cluster[p] != cl || group.count(p)) continue;
      for (const Vec3i& c : v.cells()[p]) cells.insert(c + offset[p]);
    }
    return cells;
  };
  for (std::size_t mi = 0; mi < moves.size(); ++mi) {
    const DisassemblyMove& m = moves[mi];
    const std::string where = "move " + std::to_string(mi + 1) + ": ";
    if (m.parts.empty()) return where + "no parts";
    const int cl = cluster[m.parts[0]];
    std::set<std::size_t> group(m.parts.begin(), m.parts.end());
    for (std::size_t p : group) {
      if (cluster[p] != cl) return where + "parts of the group are no longer together";
    }
    const std::set<Vec3i> others = occupied_by_others(group, cl);
    if (others.empty()) return where + "the group is already alone";
    const Vec3i u = unit(m.direction);
    if (m.distance) {
      for (int step = 1; step <= *m.distance; ++step) {
        for (std::size_t p : group) {
          for (const Vec3i& c : v.cells()[p]) {
            if (others.count(c + offset[p] + u * step)) return where + "collides at step " + std::to_string(step);
          }
        }
      }
      for (std::size_t p : group) offset[p] += u * *m.distance;
    } else {
      // Clear path to infinity: no foreign cell anywhere ahead on the group's lines.
      for (std::size_t p : group) {
        for (const Vec3i& c : v.cells()[p]) {
          const Vec3i at = c + offset[p];
          for (const Vec3i& o : others) {
            bool same_line = true;
            for (int a = 0; a < 3; ++a) {
              if (a != axis(m.direction) && o[a] != at[a]) same_line = false;
            }
            if (same_line && (o[axis(m.direction)] - at[axis(m.direction)]) * sign(m.direction) > 0) {
              return where + "removal path is blocked";
            }
          }
        }
      }
      for (std::size_t p : group) cluster[p] = next_cluster;
      ++next_cluster;
    }
  }
  std::map<int, int> sizes;
  for (int c : cluster) ++sizes[c];
  for (const auto& [c, size] : sizes) {
    if (size > 1) return "after the plan, " + std::to_string(size) + " parts are still together";
  }
  return "";
}

}  // namespace rif::test
