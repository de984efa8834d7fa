#include "rif/analysis/plan_search.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <stdexcept>

namespace rif {

std::vector<std::size_t> decisive_subgraph_order(const JointGraphModel& model) {
  const std::size_t g = model.subgraphs.size();
  std::vector<std::size_t> subgraph_of(model.half_joints.size(), 0);
  for (std::size_t s = 0; s < g; ++s)
    for (const HalfJointId h : model.subgraphs[s].half_joints) subgraph_of[h.value] = s;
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
  std::vector<std::size_t> subgraph_of(model.half_joints.size(), 0);
  for (std::size_t s = 0; s < model.subgraphs.size(); ++s)
    for (const HalfJointId h : model.subgraphs[s].half_joints) subgraph_of[h.value] = s;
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
  bool out_of_budget = false;

  bool over_budget() {
    if (options.max_nodes && nodes >= options.max_nodes) return true;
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

  bool feasible_after(std::size_t subgraph) const {
    for (const std::size_t di : touched[subgraph])
      if (!checker.may_complete(di, codes)) return false;
    return true;
  }

  bool valid() const {
    if (options.designs.empty())
      return checker.check(codes) == PlanVerdict::Valid && (!options.accept || options.accept(codes));
    for (const std::size_t di : options.designs)
      if (checker.check_design(di, codes).verdict != PlanVerdict::Valid) return false;
    return true;
  }

  bool dfs(std::size_t depth) {
    if (depth == order.size()) return valid();
    const JointSubgraph& sub = model.subgraphs[order[depth]];
    for (std::size_t s = 0; s < sub.solutions.size(); ++s) {
      if (over_budget()) {
        out_of_budget = true;
        return false;
      }
      ++nodes;
      assign_solution(sub, s, codes);
      if (feasible_after(order[depth]) && dfs(depth + 1)) return true;
      if (out_of_budget) return false;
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
  PlanSearchResult r;
  const bool found = s.feasible() && s.dfs(0);
  r.nodes = s.nodes;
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
