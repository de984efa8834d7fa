#include "rif/analysis/disassembly.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "rif/analysis/interlocking.hpp"

namespace rif {

std::string_view to_string(DisassemblyStatus status) {
  switch (status) {
    case DisassemblyStatus::Disassembled: return "disassembled";
    case DisassemblyStatus::Deadlocked: return "deadlocked";
    case DisassemblyStatus::NotFound: return "not_found";
  }
  return "not_found";
}

// =============================================================================================
// Furniture: straight-line removal to infinity.

namespace {

// R(d): a -> b when a, leaving to infinity along d, meets b (b lies in a's swept path) or a joint
// keeps a from sliding along d relative to b. Both rules are symmetric under (a, d) <-> (b, -d),
// so BlockingGraphs' transpose invariant holds for these graphs too.
BlockingGraphs removal_graphs(const Assembly& assembly) {
  const std::size_t n = assembly.parts.size();
  BlockingGraphs g(n);
  std::vector<Box> boxes;
  boxes.reserve(n);
  for (const AssemblyPart& p : assembly.parts) boxes.push_back(p.box);
  // Only boxes whose projections along an axis overlap can be in each other's way along it.
  for (int ax = 0; ax < 3; ++ax) {
    const Direction d = make_direction(ax, 1);
    for (const auto& [a, b] : overlapping_projections(boxes, ax)) {
      if (in_swept_path(boxes[a], d, boxes[b])) g.add_block(a, b, d);
      if (in_swept_path(boxes[a], opposite(d), boxes[b])) g.add_block(a, b, opposite(d));
    }
  }
  for (const AssemblyJoint& j : assembly.joints) g.add_joint(j.a, j.b, j.free_direction_of_a);
  return g;
}

// Whether a's row of G(d) meets `set`, without materialising the row.
bool row_meets(const BlockingGraphs& g, Direction d, std::size_t a, const PartSet& set) {
  const PartSet::Word* row = g.row(d, a);
  const PartSet::Word* w = set.words();
  for (std::size_t i = 0; i < g.words_per_row(); ++i) {
    if (row[i] & w[i]) return true;
  }
  return false;
}

// Parts reachable from `start` in G(d) without leaving `within`, into `visited` (resized by the
// caller to the part count). Word operations on reused buffers: this runs once per part and
// direction at every step that needs a group, so it must not allocate.
void closure_within(const BlockingGraphs& g, Direction d, std::size_t start, const PartSet& within,
                    PartSet& visited, std::vector<std::size_t>& stack) {
  const std::size_t wc = g.words_per_row();
  PartSet::Word* v = visited.words();
  std::fill(v, v + wc, PartSet::Word{0});
  visited.insert(start);
  stack.assign(1, start);
  const PartSet::Word* in = within.words();
  while (!stack.empty()) {
    const std::size_t u = stack.back();
    stack.pop_back();
    const PartSet::Word* row = g.row(d, u);
    for (std::size_t w = 0; w < wc; ++w) {
      PartSet::Word fresh = row[w] & in[w] & ~v[w];
      v[w] |= fresh;
      while (fresh != 0) {
        stack.push_back(w * 64 + static_cast<std::size_t>(std::countr_zero(fresh)));
        fresh &= fresh - 1;
      }
    }
  }
}

}  // namespace

std::vector<RemovalStep> removal_steps(const DisassemblyPlan& plan, std::size_t part_count) {
  std::vector<RemovalStep> steps;
  std::vector<int> cluster(part_count, 0);
  int clusters = 1;
  for (const DisassemblyMove& m : plan.moves) {
    if (m.parts.empty() || m.distance) continue;
    if (std::any_of(m.parts.begin(), m.parts.end(), [&](std::size_t i) { return i >= part_count; })) continue;
    RemovalStep step;
    step.move = &m;
    step.moving.assign(part_count, 0);
    for (const std::size_t i : m.parts) step.moving[i] = 1;
    const int from = cluster[m.parts[0]];
    for (std::size_t i = 0; i < part_count; ++i)
      if (!step.moving[i] && cluster[i] == from) step.staying.push_back(i);
    for (const std::size_t i : m.parts) cluster[i] = clusters;
    ++clusters;
    steps.push_back(std::move(step));
  }
  return steps;
}

namespace {

// The greedy removal of the file comment over removal graphs R(d) (a -> b: b is in the way of a
// leaving along d), whatever they were made from.
// The strongly connected components of G(d) restricted to `within` that no edge leaves (sink
// components), each as its members in increasing order. Tarjan's algorithm without recursion,
// on the bit rows.
std::vector<std::vector<std::size_t>> sink_components(const BlockingGraphs& g, Direction d, const PartSet& within,
                                                      std::size_t n) {
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> order(n, kNone), low(n, 0), component(n, kNone);
  std::vector<std::size_t> stack, path;
  std::vector<std::vector<std::size_t>> components;
  std::vector<bool> on_stack(n, false);
  // Per part on the search path, the next word and bits of its row still to visit.
  struct Frame {
    std::size_t part, word;
    PartSet::Word bits;
  };
  std::vector<Frame> frames;
  std::size_t counter = 0;
  const PartSet::Word* in = within.words();
  const auto open = [&](std::size_t v) {
    order[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = true;
    frames.push_back({v, 0, g.row(d, v)[0] & in[0]});
  };
  for (std::size_t root = within.first(); root < n; root = within.next(root)) {
    if (order[root] != kNone) continue;
    open(root);
    while (!frames.empty()) {
      Frame& f = frames.back();
      while (!f.bits && ++f.word < g.words_per_row()) f.bits = g.row(d, f.part)[f.word] & in[f.word];
      if (f.bits) {
        const std::size_t w = f.word * 64 + static_cast<std::size_t>(std::countr_zero(f.bits));
        f.bits &= f.bits - 1;
        if (order[w] == kNone) {
          open(w);
        } else if (on_stack[w]) {
          low[f.part] = std::min(low[f.part], order[w]);
        }
        continue;
      }
      const std::size_t v = f.part;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().part] = std::min(low[frames.back().part], low[v]);
      if (low[v] != order[v]) continue;
      std::vector<std::size_t> members;
      std::size_t x;
      do {
        x = stack.back();
        stack.pop_back();
        on_stack[x] = false;
        component[x] = components.size();
        members.push_back(x);
      } while (x != v);
      std::sort(members.begin(), members.end());
      components.push_back(std::move(members));
    }
  }
  // A component is a sink when no edge leaves it (within the set).
  std::vector<std::vector<std::size_t>> sinks;
  for (std::size_t c = 0; c < components.size(); ++c) {
    bool leaves = false;
    for (const std::size_t v : components[c]) {
      const PartSet::Word* row = g.row(d, v);
      for (std::size_t w = 0; w < g.words_per_row() && !leaves; ++w)
        for (PartSet::Word bits = row[w] & in[w]; bits && !leaves; bits &= bits - 1)
          leaves = component[w * 64 + static_cast<std::size_t>(std::countr_zero(bits))] != c;
      if (leaves) break;
    }
    if (!leaves) sinks.push_back(std::move(components[c]));
  }
  return sinks;
}

// Per part b, the parts a with b in some row of a (what b stands in the way of), each once.
std::vector<std::vector<std::uint32_t>> blocked_by(const BlockingGraphs& g, std::size_t n) {
  std::vector<std::vector<std::uint32_t>> out(n);
  std::vector<std::size_t> last(n, n);  // the a last listed for each b, to list each a once
  for (std::size_t a = 0; a < n; ++a) {
    for (Direction d : kAllDirections) {
      const PartSet::Word* row = g.row(d, a);
      for (std::size_t w = 0; w < g.words_per_row(); ++w) {
        for (PartSet::Word bits = row[w]; bits; bits &= bits - 1) {
          const std::size_t b = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
          if (last[b] == a) continue;
          last[b] = a;
          out[b].push_back(static_cast<std::uint32_t>(a));
        }
      }
    }
  }
  return out;
}

// The parts of a set worth testing for a move alone: every part at first, then only those a
// removal may have freed (the removed parts stood in their way); a part tested and found held
// stays out until then. Taken in rank order, so the part chosen is the first in that order of
// the parts that can leave alone, as a scan of the whole set in that order would choose it.
class Candidates {
 public:
  // `rank[i]`: part i's place in the order parts are preferred in (0 first).
  explicit Candidates(const std::vector<std::size_t>& rank) : rank_(rank), queued_(rank.size(), false) {}
  void add(std::size_t i) {
    if (queued_[i]) return;
    queued_[i] = true;
    heap_.push({rank_[i], i});
  }
  void add_all(const PartSet& set) {
    for (std::size_t i = set.first(); i < set.universe(); i = set.next(i)) add(i);
  }
  bool empty() const { return heap_.empty(); }
  std::size_t pop() {
    const std::size_t i = heap_.top().second;
    heap_.pop();
    queued_[i] = false;
    return i;
  }
  void clear() {
    while (!heap_.empty()) pop();
  }

 private:
  const std::vector<std::size_t>& rank_;
  std::vector<bool> queued_;
  std::priority_queue<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, std::size_t>>,
                      std::greater<>>
      heap_;
};

// Parts in index order: the lowest-index part that can leave goes first.
std::vector<std::size_t> index_rank(std::size_t n) {
  std::vector<std::size_t> rank(n);
  for (std::size_t i = 0; i < n; ++i) rank[i] = i;
  return rank;
}

DisassemblyPlan plan_removal(const BlockingGraphs& g, std::size_t n, const std::vector<std::size_t>& rank) {
  DisassemblyPlan plan;
  PartSet remaining = PartSet::full(n);
  plan.states = 1;
  const std::vector<std::vector<std::uint32_t>> freed_by = blocked_by(g, n);
  Candidates candidates(rank);
  candidates.add_all(remaining);
  const auto taken_out = [&](std::size_t p) {
    for (const std::uint32_t a : freed_by[p])
      if (remaining.contains(a)) candidates.add(a);
  };
  // A group that slides out whole must then come apart too, so each one taken out is put aside
  // and taken apart after the rest (the moves that separate it come after the move that took
  // it out). Removing a group never adds an obstacle, so whatever is removable now stays
  // removable after other removals: greedily taking out the smallest removable group cannot
  // lose a solution, and neither can taking the sets apart in any order.
  std::vector<PartSet> pending;
  for (;;) {
    if (remaining.count() <= 1) {
      if (pending.empty()) break;
      remaining = pending.back();
      pending.pop_back();
      candidates.clear();
      candidates.add_all(remaining);
      continue;
    }
    // A single part with nothing of the rest in its way is the common case; finding one costs a
    // row test, while group closures below cost a search per part and direction.
    std::optional<std::pair<std::size_t, Direction>> single;
    while (!single && !candidates.empty()) {
      const std::size_t i = candidates.pop();
      if (!remaining.contains(i)) continue;
      for (Direction d : kAllDirections) {
        if (!row_meets(g, d, i, remaining)) {
          single.emplace(i, d);
          break;
        }
      }
    }
    if (single) {
      plan.moves.push_back({{single->first}, single->second, std::nullopt});
      remaining.erase(single->first);
      taken_out(single->first);
      ++plan.states;
      continue;
    }
    // The smallest group that can move: a sink component of some G(d) on the rest (the least
    // closed set holding a part is all it reaches, least for a part of a sink component), the
    // one with the lowest part, then the first direction, among equals: the group a search from
    // every part along every direction would find first.
    std::optional<std::pair<PartSet, Direction>> best;
    std::size_t best_low = n;
    for (Direction d : kAllDirections) {
      for (std::vector<std::size_t>& members : sink_components(g, d, remaining, n)) {
        if (members.size() == remaining.count()) continue;
        const std::size_t low = members.front();
        if (best && (members.size() > best->first.count() ||
                     (members.size() == best->first.count() && low >= best_low)))
          continue;
        PartSet group(n);
        for (const std::size_t m : members) group.insert(m);
        best.emplace(std::move(group), d);
        best_low = low;
      }
    }
    if (!best) {
      plan.status = DisassemblyStatus::Deadlocked;
      plan.stuck_parts = remaining.members();
      return plan;
    }
    plan.moves.push_back({best->first.members(), best->second, std::nullopt});
    remaining -= best->first;
    for (const std::size_t p : best->first.members()) taken_out(p);
    pending.push_back(best->first);
    ++plan.states;
  }
  plan.status = DisassemblyStatus::Disassembled;
  return plan;
}

}  // namespace

DisassemblyPlan plan_disassembly(const Assembly& assembly) {
  return plan_removal(removal_graphs(assembly), assembly.parts.size(), index_rank(assembly.parts.size()));
}

DisassemblyPlan plan_disassembly(const std::vector<std::vector<Box>>& solids, Length tolerance) {
  const std::size_t n = solids.size();
  // Far enough on every axis: every coordinate lies within (-far, far), so a box grown by
  // 2 * far along a direction reaches past everything.
  Length far = 1;
  std::vector<Box> bounds(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (const Box& b : solids[i]) {
      bounds[i] = bounds[i].is_proper() ? bounds[i].united(b) : b;
      for (int ax = 0; ax < 3; ++ax) far = std::max({far, std::abs(b.min[ax]) + 1, std::abs(b.max[ax]) + 1});
    }
  }
  // R(d) from the sweeps. b in a's way along d exactly when a is in b's way along -d, so one
  // test per pair and axis direction fills both (the transpose BlockingGraphs keeps).
  BlockingGraphs g(n);
  const auto in_way = [&](std::size_t a, Direction d, std::size_t b) {
    if (!bounds[a].is_proper() || !bounds[b].is_proper() || !bounds[a].extended(d, 2 * far).overlaps_by_more_than(bounds[b], tolerance))
      return false;
    for (const Box& x : solids[a]) {
      const Box s = x.extended(d, 2 * far);
      for (const Box& y : solids[b])
        if (s.overlaps_by_more_than(y, tolerance)) return true;
    }
    return false;
  };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (Direction d : {Direction::PosX, Direction::PosY, Direction::PosZ}) {
        if (in_way(a, d, b)) g.add_block(a, b, d);
        if (in_way(a, opposite(d), b)) g.add_block(a, b, opposite(d));
      }
  return plan_removal(g, n, index_rank(n));
}

// =============================================================================================
// Voxel puzzles: breadth-first search over relative configurations.

namespace {

constexpr int kFree = std::numeric_limits<int>::max();

// A finite gap: local part `behind` can move `cells` cells along the direction before touching
// local part `ahead`.
struct Gap {
  std::uint32_t behind;
  std::uint32_t ahead;
  int cells;
};

// What one configuration allows, per direction d, as bitset rows of G(d): `touching` has i -> j
// when i cannot move one cell along d without entering j (gap 0); `ahead` has i -> j whenever j
// lies anywhere ahead of i (any finite gap). Minimal groups that can move one cell are closures
// in `touching`; minimal groups that can leave to infinity are closures in `ahead` (a union of
// groups can be free to leave even when each of them, alone, runs into the other).
struct Mobility {
  std::array<std::vector<Gap>, 6> gaps;
  std::array<BlockingGraphs, 6> touching;
  std::array<BlockingGraphs, 6> ahead;
};

struct VoxelPlanner {
  const VoxelAssembly& assembly;
  VoxelPlanOptions options;
  std::size_t states = 0;
  // Configurations (parts + relative offsets) already proven impossible to take apart.
  std::unordered_set<std::string> deadlocked_memo;

  struct Result {
    DisassemblyStatus status;
    std::vector<DisassemblyMove> moves;
  };

  // Only the nearest pairs on each line matter: a group's travel along d is bounded by its cell
  // directly behind each foreign cell, so sorting cells along each axis finds every constraint.
  void mobility(const std::vector<std::size_t>& parts, const std::vector<Vec3i>& offsets, Mobility& out) const {
    const std::size_t m = parts.size();
    struct Cell { Length u, v, w; std::uint32_t part; };
    std::vector<Cell> cells;
    for (int ax = 0; ax < 3; ++ax) {
      const int u = (ax + 1) % 3;
      const int v = (ax + 2) % 3;
      cells.clear();
      for (std::size_t i = 0; i < m; ++i) {
        for (const Vec3i& c : assembly.cells()[parts[i]]) {
          const Vec3i p = c + offsets[i];
          cells.push_back({p[u], p[v], p[ax], static_cast<std::uint32_t>(i)});
        }
      }
      std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
        return std::tie(a.u, a.v, a.w) < std::tie(b.u, b.v, b.w);
      });
      const Direction pos = make_direction(ax, +1);
      const Direction neg = make_direction(ax, -1);
      auto& fwd = out.gaps[index(pos)];
      auto& bwd = out.gaps[index(neg)];
      fwd.clear();
      bwd.clear();
      for (std::size_t k = 1; k < cells.size(); ++k) {
        const Cell& behind = cells[k - 1];
        const Cell& ahead = cells[k];
        if (behind.u != ahead.u || behind.v != ahead.v || behind.part == ahead.part) continue;
        const int g = static_cast<int>(ahead.w - behind.w - 1);
        fwd.push_back({behind.part, ahead.part, g});
        bwd.push_back({ahead.part, behind.part, g});
      }
      for (Direction d : {pos, neg}) {
        auto& list = out.gaps[index(d)];
        std::sort(list.begin(), list.end(), [](const Gap& a, const Gap& b) {
          return std::tie(a.behind, a.ahead, a.cells) < std::tie(b.behind, b.ahead, b.cells);
        });
        // Keep the smallest gap per ordered pair.
        list.erase(std::unique(list.begin(), list.end(), [](const Gap& a, const Gap& b) {
                     return a.behind == b.behind && a.ahead == b.ahead;
                   }), list.end());
        out.touching[index(d)] = BlockingGraphs(m);
        out.ahead[index(d)] = BlockingGraphs(m);
        for (const Gap& g : list) {
          if (g.cells == 0) out.touching[index(d)].add_block(g.behind, g.ahead, d);
          out.ahead[index(d)].add_block(g.behind, g.ahead, d);
        }
      }
    }
  }

  // Keys are the parts and their offsets relative to the first part: moving a group along d and
  // moving the rest along -d give the same key.
  static std::string key_of(const std::vector<std::size_t>& parts, const std::vector<Vec3i>& offsets) {
    std::string key;
    key.resize(parts.size() * 16);
    const Vec3i base = offsets[0];
    char* out = key.data();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Vec3i r = offsets[i] - base;
      const std::int32_t vals[4] = {static_cast<std::int32_t>(parts[i]), static_cast<std::int32_t>(r.x),
                                    static_cast<std::int32_t>(r.y), static_cast<std::int32_t>(r.z)};
      std::memcpy(out, vals, sizeof vals);
      out += sizeof vals;
    }
    return key;
  }

  static std::vector<Vec3i> offsets_of(const std::string& key) {
    std::vector<Vec3i> offsets(key.size() / 16);
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      std::int32_t vals[4];
      std::memcpy(vals, key.data() + i * 16, sizeof vals);
      offsets[i] = {vals[1], vals[2], vals[3]};
    }
    return offsets;
  }

  static DisassemblyMove make_move(const std::vector<std::size_t>& parts, const PartSet& group, Direction d,
                                   std::optional<int> distance) {
    // Moving a group along d is the same as moving the rest along -d: name the smaller side.
    std::vector<std::size_t> inside, outside;
    for (std::size_t i = 0; i < parts.size(); ++i) (group.contains(i) ? inside : outside).push_back(parts[i]);
    if (outside.size() < inside.size()) return {outside, opposite(d), distance};
    return {inside, d, distance};
  }

  Result solve(const std::vector<std::size_t>& parts, const std::vector<Vec3i>& start) {
    const std::size_t m = parts.size();
    if (m <= 1) return {DisassemblyStatus::Disassembled, {}};
    std::string start_key = key_of(parts, start);
    if (deadlocked_memo.count(start_key)) return {DisassemblyStatus::Deadlocked, {}};

    struct Node {
      std::size_t parent;
      DisassemblyMove move;  // the move that led here from parent
    };
    // Keys live in a deque (stable addresses) and the index maps views of them to node numbers,
    // so each configuration is stored once.
    std::deque<std::string> keys;
    std::vector<Node> nodes;
    std::unordered_map<std::string_view, std::size_t> seen;
    keys.push_back(start_key);
    nodes.push_back({0, {}});
    seen.emplace(keys.back(), 0);
    Mobility mob;
    std::vector<PartSet> groups_tried;

    for (std::size_t cur = 0; cur < nodes.size(); ++cur) {
      if (++states > options.max_states) return {DisassemblyStatus::NotFound, {}};
      const std::vector<Vec3i> offsets = offsets_of(keys[cur]);
      mobility(parts, offsets, mob);
      // Separations first: a group that can leave to infinity splits the problem in two.
      for (Direction d : kAllDirections) {
        groups_tried.clear();
        for (std::size_t seed = 0; seed < m; ++seed) {
          PartSet group = reachable(mob.ahead[index(d)], d, seed);
          if (group.count() == m) continue;
          if (std::find(groups_tried.begin(), groups_tried.end(), group) != groups_tried.end()) continue;
          groups_tried.push_back(group);
          Result r = separate(parts, offsets, group, d);
          if (r.status == DisassemblyStatus::NotFound) return r;
          if (r.status == DisassemblyStatus::Disassembled) {
            std::vector<DisassemblyMove> path;
            for (std::size_t at = cur; at != 0; at = nodes[at].parent) path.push_back(nodes[at].move);
            std::reverse(path.begin(), path.end());
            path.insert(path.end(), r.moves.begin(), r.moves.end());
            return {DisassemblyStatus::Disassembled, std::move(path)};
          }
        }
      }
      // Then partial moves: the smallest group that must come along when `seed` moves a cell,
      // by every distance it can travel.
      for (Direction d : kAllDirections) {
        groups_tried.clear();
        for (std::size_t seed = 0; seed < m; ++seed) {
          PartSet group = reachable(mob.touching[index(d)], d, seed);
          if (group.count() == m) continue;
          if (std::find(groups_tried.begin(), groups_tried.end(), group) != groups_tried.end()) continue;
          groups_tried.push_back(group);
          int travel = kFree;
          for (const Gap& g : mob.gaps[index(d)]) {
            if (group.contains(g.behind) && !group.contains(g.ahead)) travel = std::min(travel, g.cells);
          }
          if (travel == kFree) continue;  // leaves to infinity: covered by the separations above
          for (int dist = 1; dist <= travel; ++dist) {
            std::vector<Vec3i> next = offsets;
            for (std::size_t i = group.first(); i < m; i = group.next(i)) next[i] += unit(d) * dist;
            std::string key = key_of(parts, next);
            if (seen.count(key)) continue;
            keys.push_back(std::move(key));
            seen.emplace(keys.back(), nodes.size());
            nodes.push_back({cur, make_move(parts, group, d, dist)});
          }
        }
      }
    }
    deadlocked_memo.insert(std::move(start_key));
    return {DisassemblyStatus::Deadlocked, {}};
  }

  // The group leaves to infinity along d: plan both halves on their own.
  Result separate(const std::vector<std::size_t>& parts, const std::vector<Vec3i>& offsets, const PartSet& group,
                  Direction d) {
    std::vector<std::size_t> group_parts, rest_parts;
    std::vector<Vec3i> group_offsets, rest_offsets;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      (group.contains(i) ? group_parts : rest_parts).push_back(parts[i]);
      (group.contains(i) ? group_offsets : rest_offsets).push_back(offsets[i]);
    }
    Result rest = solve(rest_parts, rest_offsets);
    if (rest.status != DisassemblyStatus::Disassembled) return rest;
    Result inner = solve(group_parts, group_offsets);
    if (inner.status != DisassemblyStatus::Disassembled) return inner;
    std::vector<DisassemblyMove> moves{make_move(parts, group, d, std::nullopt)};
    moves.insert(moves.end(), rest.moves.begin(), rest.moves.end());
    moves.insert(moves.end(), inner.moves.begin(), inner.moves.end());
    return {DisassemblyStatus::Disassembled, std::move(moves)};
  }
};

}  // namespace

DisassemblyPlan plan_disassembly(const VoxelAssembly& assembly, const VoxelPlanOptions& options) {
  VoxelPlanner planner{assembly, options, 0, {}};
  std::vector<std::size_t> parts(assembly.part_count());
  for (std::size_t i = 0; i < parts.size(); ++i) parts[i] = i;
  const auto result = planner.solve(parts, std::vector<Vec3i>(parts.size()));
  DisassemblyPlan plan;
  plan.status = result.status;
  plan.states = std::min(planner.states, options.max_states);
  plan.moves = result.moves;
  if (plan.status != DisassemblyStatus::Disassembled) plan.stuck_parts = parts;
  return plan;
}

}  // namespace rif
