#include "rif/analysis/plan_search.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>

namespace rif {

std::vector<std::size_t> decisive_subgraph_order(const JointGraphModel& model) {
  const std::size_t g = model.subgraphs.size();
  const std::vector<std::size_t> subgraph_of = subgraph_of_half_joints(model);
  // Each (design, cage) needs a set of subgraphs before its rows are final.
  std::vector<std::set<std::size_t>> needs;
  for (std::size_t di = 0; di < model.connections.size(); ++di) {
    std::map<std::uint32_t, std::size_t> slot;
    for (const DesignConnection& c : model.connections[di]) {
      for (const CageId cage : {c.cage_a, c.cage_b}) {
        auto [it, fresh] = slot.try_emplace(cage.value, needs.size());
        if (fresh) needs.emplace_back();
        needs[it->second].insert(subgraph_of[c.half_a.value]);
        needs[it->second].insert(subgraph_of[c.half_b.value]);
      }
    }
  }
  std::vector<bool> taken(g, false);
  std::vector<std::size_t> order;
  std::vector<std::size_t> missing(needs.size());
  for (std::size_t i = 0; i < needs.size(); ++i) missing[i] = needs[i].size();
  for (std::size_t step = 0; step < g; ++step) {
    // Score: cages completed by taking s (weight 4) plus cages brought closer (weight 1), so
    // that with no cage to complete the search still moves towards one.
    std::size_t best = g, best_score = 0;
    for (std::size_t s = 0; s < g; ++s) {
      if (taken[s]) continue;
      std::size_t score = 0;
      for (std::size_t i = 0; i < needs.size(); ++i) {
        if (!needs[i].count(s)) continue;
        score += missing[i] == 1 ? 4 : 1;
      }
      if (best == g || score > best_score) {
        best = s;
        best_score = score;
      }
    }
    taken[best] = true;
    order.push_back(best);
    for (std::size_t i = 0; i < needs.size(); ++i)
      if (needs[i].count(best)) --missing[i];
  }
  return order;
}

std::vector<std::vector<std::size_t>> designs_of_subgraphs(const JointGraphModel& model) {
  const std::vector<std::size_t> subgraph_of = subgraph_of_half_joints(model);
  std::vector<std::vector<std::size_t>> out(model.subgraphs.size());
  // Designs in increasing order, so a design is already listed when it is the last one added.
  for (std::size_t di = 0; di < model.connections.size(); ++di)
    for (const DesignConnection& c : model.connections[di])
      for (const HalfJointId h : {c.half_a, c.half_b}) {
        std::vector<std::size_t>& list = out[subgraph_of[h.value]];
        if (list.empty() || list.back() != di) list.push_back(di);
      }
  return out;
}

namespace {

using Word = std::uint64_t;

// Conflict-directed backjumping (Prosser 1993) over the subgraph order. When may_complete
// rejects design k it names the connections its failure rests on, and the assignments to blame
// are those of the subgraphs holding them: the conflict set of that failure. (The leaf check
// names none, so a complete plan that fails blames every subgraph touching its design.) When every solution of the subgraph at depth d has failed, the union of their
// conflict sets (less d) is d's own; if a child's set does not hold d, the child's failure does
// not depend on d's choice, and every other solution of d would fail the same way below, so the
// search jumps straight back to the deepest depth in the set. Only subtrees with no valid plan
// are skipped: the search finds the same first plan as plain backtracking, in fewer nodes.
struct Search {
  const JointGraphModel& model;
  const PlanChecker& checker;
  const PlanSearchOptions& options;
  std::vector<std::size_t> order;
  // Per subgraph, the judged designs it touches: the only ones to re-check after assigning it
  // (the state before passed every design).
  std::vector<std::vector<std::size_t>> touched;
  std::vector<DirectionCode> codes;
  std::chrono::steady_clock::time_point start;
  std::size_t nodes = 0;
  std::size_t reported = 0;  // nodes told to options.on_nodes
  bool out_of_budget = false;
  // Bit sets over depths, `words` words each: per design, the depths whose subgraph touches it
  // (a failure of that design can be blamed on them only); per depth, the conflict set left by
  // its search when it failed.
  std::size_t words = 1;
  std::vector<Word> blame{};
  std::vector<Word> conflicts{};
  // Per design, per connection: the depth whose subgraph holds it (kFixed: set by `initial`),
  // to blame a may_complete failure on the choices its explanation names.
  static constexpr std::size_t kFixed = static_cast<std::size_t>(-1);
  std::vector<std::vector<std::size_t>> connection_depth{};
  std::vector<std::uint32_t> why{};

  void prepare_conflicts() {
    words = std::max<std::size_t>(1, (order.size() + 63) / 64);
    blame.assign(checker.design_count() * words, 0);
    for (std::size_t depth = 0; depth < order.size(); ++depth)
      for (const std::size_t di : touched[order[depth]]) blame[di * words + depth / 64] |= Word{1} << (depth % 64);
    conflicts.assign((order.size() + 1) * words, 0);
    std::vector<std::size_t> depth_of(model.subgraphs.size(), kFixed);
    for (std::size_t depth = 0; depth < order.size(); ++depth) depth_of[order[depth]] = depth;
    const std::vector<std::size_t> subgraph_of = subgraph_of_half_joints(model);
    connection_depth.assign(checker.design_count(), {});
    for (std::size_t di = 0; di < model.connections.size() && di < connection_depth.size(); ++di)
      for (const DesignConnection& c : model.connections[di])
        connection_depth[di].push_back(depth_of[subgraph_of[c.half_a.value]]);
  }
  Word* conflict(std::size_t depth) { return conflicts.data() + depth * words; }
  // set |= the depths below `depth` that touch design `di`.
  void blame_design(Word* set, std::size_t di, std::size_t depth) const {
    const Word* b = blame.data() + di * words;
    for (std::size_t w = 0; w < words; ++w) {
      const std::size_t first = w * 64;
      const Word below = depth >= first + 64 ? ~Word{0} : depth <= first ? 0 : (Word{1} << (depth - first)) - 1;
      set[w] |= b[w] & below;
    }
  }
  // set = every depth below `depth` (a failure nothing narrower explains).
  void blame_all(Word* set, std::size_t depth) const {
    for (std::size_t w = 0; w < words; ++w) {
      const std::size_t first = w * 64;
      set[w] = depth >= first + 64 ? ~Word{0} : depth <= first ? 0 : (Word{1} << (depth - first)) - 1;
    }
  }

  bool over_budget() {
    if (options.max_nodes && nodes >= options.max_nodes) return true;
    if (options.stop && (nodes & 63) == 0 && options.stop()) return true;
    if (options.on_nodes && nodes - reported >= 1024) {
      options.on_nodes(nodes - reported);
      reported = nodes;
    }
    // The clock is read every 1024 nodes: cheap, and a node takes microseconds.
    if (options.seconds > 0 && (nodes & 1023) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.seconds)
      return true;
    return false;
  }

  bool feasible() const {
    if (!options.designs.empty()) {
      for (const std::size_t di : options.designs)
        if (!checker.may_complete(di, codes)) return false;
      return true;
    }
    for (std::size_t di = 0; di < checker.design_count(); ++di)
      if (!checker.may_complete(di, codes)) return false;
    return true;
  }

  // Whether the assignment at `depth` leaves a judged design impossible; if so, `set` gets the
  // depths below it that the failure rests on: those of the connections may_complete names
  // (the subgraph of a connection holds both its half joints).
  bool fails_after(std::size_t depth, Word* set) {
    for (const std::size_t di : touched[order[depth]]) {
      if (checker.may_complete(di, codes, why)) continue;
      for (const std::uint32_t ci : why) {
        const std::size_t at = connection_depth[di][ci];
        if (at != kFixed && at < depth) set[at / 64] |= Word{1} << (at % 64);
      }
      return true;
    }
    return false;
  }

  // Judges the complete plan; when it fails, `set` gets the failure's conflict set.
  bool valid(Word* set) const {
    const std::size_t depth = order.size();
    if (options.designs.empty()) {
      if (checker.check(codes) != PlanVerdict::Valid) {
        for (std::size_t di = 0; di < checker.design_count(); ++di)
          if (checker.check_design(di, codes).verdict != PlanVerdict::Valid) {
            blame_design(set, di, depth);
            return false;
          }
      }
      // The acceptance test may look at every joint.
      if (options.accept && !options.accept(codes)) {
        blame_all(set, depth);
        return false;
      }
      return true;
    }
    for (const std::size_t di : options.designs)
      if (checker.check_design(di, codes).verdict != PlanVerdict::Valid) {
        blame_design(set, di, depth);
        return false;
      }
    return true;
  }

  // True when a plan is found below `depth`; otherwise conflict(depth) holds the depths its
  // failure depends on (meaningless when out of budget).
  bool dfs(std::size_t depth) {
    Word* mine = conflict(depth);
    std::fill(mine, mine + words, Word{0});
    if (depth == order.size()) return valid(mine);
    const JointSubgraph& sub = model.subgraphs[order[depth]];
    const Word bit = Word{1} << (depth % 64);
    for (std::size_t s = 0; s < sub.solutions.size(); ++s) {
      if (over_budget()) {
        out_of_budget = true;
        return false;
      }
      ++nodes;
      assign_solution(sub, s, codes);
      if (fails_after(depth, mine)) continue;
      if (dfs(depth + 1)) return true;
      if (out_of_budget) return false;
      Word* below = conflict(depth + 1);
      if (!(below[depth / 64] & bit)) {
        // The subtree failed whatever this depth holds: so would every other solution here.
        std::copy(below, below + words, mine);
        clear_solution(sub, codes);
        return false;
      }
      below[depth / 64] &= ~bit;
      for (std::size_t w = 0; w < words; ++w) mine[w] |= below[w];
    }
    clear_solution(sub, codes);
    return false;
  }
};

}  // namespace

PlanSearchResult exhaustive_plan_search(const JointGraphModel& model, const PlanChecker& checker,
                                        const PlanSearchOptions& options, std::span<const DirectionCode> initial) {
  Search s{model, checker, options, {}, designs_of_subgraphs(model),
           std::vector<DirectionCode>(model.half_joints.size(), kUnassigned), std::chrono::steady_clock::now()};
  if (!options.designs.empty()) {
    for (std::vector<std::size_t>& list : s.touched)
      std::erase_if(list, [&](std::size_t di) {
        return std::find(options.designs.begin(), options.designs.end(), di) == options.designs.end();
      });
  }
  if (!initial.empty()) {
    if (initial.size() != model.half_joints.size())
      throw std::invalid_argument("exhaustive_plan_search: the initial plan has the wrong size");
    std::copy(initial.begin(), initial.end(), s.codes.begin());
  }
  for (const std::size_t sg : decisive_subgraph_order(model)) {
    const JointSubgraph& sub = model.subgraphs[sg];
    std::size_t fixed = 0;
    for (const HalfJointId h : sub.half_joints) fixed += s.codes[h.value] != kUnassigned;
    if (fixed == 0) s.order.push_back(sg);
    else if (fixed != sub.half_joints.size())
      throw std::invalid_argument("exhaustive_plan_search: the initial plan fixes part of a subgraph");
  }
  s.prepare_conflicts();
  PlanSearchResult r;
  const bool found = s.feasible() && s.dfs(0);
  r.nodes = s.nodes;
  if (options.on_nodes && s.nodes > s.reported) options.on_nodes(s.nodes - s.reported);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.start).count();
  if (found) {
    r.status = PlanSearchStatus::Found;
    r.codes = s.codes;
  } else {
    r.status = s.out_of_budget ? PlanSearchStatus::Budget : PlanSearchStatus::Exhausted;
  }
  return r;
}

}  // namespace rif
