#include "rif/model/substructures.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <set>

#include "rif/graph/parts_graph.hpp"

namespace rif {

std::vector<Substructure> find_substructures(const Decomposition& d, const JointGraphModel& model,
                                             std::size_t max_length) {
  const std::vector<std::size_t> subgraph_of = subgraph_of_half_joints(model);

  using Signature = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
  std::map<Signature, std::size_t> by_signature;
  std::vector<Substructure> out;
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    std::vector<Box> boxes;
    for (const DecomposedCage& c : dd.cages) boxes.push_back(c.box);
    // Connections of this design by cage pair.
    std::map<std::pair<std::uint32_t, std::uint32_t>, const DesignConnection*> conn;
    if (di < model.connections.size())
      for (const DesignConnection& c : model.connections[di]) conn[{c.cage_a.value, c.cage_b.value}] = &c;
    const PartsGraph graph = PartsGraph::from_boxes(boxes);
    for (const std::vector<CageId>& cycle : graph.cycles(max_length)) {
      Signature sig;
      bool resolved = true;
      for (std::size_t i = 0; i < cycle.size() && resolved; ++i) {
        for (std::size_t j = i + 1; j < cycle.size(); ++j) {
          const std::uint32_t a = std::min(cycle[i].value, cycle[j].value);
          const std::uint32_t b = std::max(cycle[i].value, cycle[j].value);
          const auto it = conn.find({a, b});
          if (it == conn.end()) {
            // Consecutive cages of a cycle always touch; a missing connection there means the
            // joint locations do not cover the contact, and the cycle cannot be planned.
            const bool consecutive = j == i + 1 || (i == 0 && j + 1 == cycle.size());
            if (consecutive) resolved = false;
            continue;
          }
          const std::uint32_t ha = it->second->half_a.value, hb = it->second->half_b.value;
          sig.emplace_back(std::min(ha, hb), std::max(ha, hb));
        }
      }
      if (!resolved) continue;
      std::sort(sig.begin(), sig.end());
      const DesignId design(static_cast<DesignId::value_type>(di));
      auto [it, fresh] = by_signature.try_emplace(sig, out.size());
      if (fresh) {
        Substructure s;
        for (const CageId c : cycle) s.parts.push_back(dd.cages[c.value].part);
        for (const auto& [a, b] : sig) s.connections.emplace_back(HalfJointId(a), HalfJointId(b));
        std::set<std::size_t> subs;
        for (const auto& [a, b] : sig) {
          subs.insert(subgraph_of[a]);
          subs.insert(subgraph_of[b]);
        }
        s.subgraphs.assign(subs.begin(), subs.end());
        out.push_back(std::move(s));
      }
      Substructure& s = out[it->second];
      if (s.instances.empty() || s.instances.back().design != design) s.instances.push_back({design, cycle});
    }
  }
  // Common to more designs first; then 3-cycles before 4-cycles (fewer joints to agree on);
  // then the first occurrence, so that the order never depends on map layout.
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const Substructure& a = out[x];
    const Substructure& b = out[y];
    if (a.instances.size() != b.instances.size()) return a.instances.size() > b.instances.size();
    if (a.parts.size() != b.parts.size()) return a.parts.size() < b.parts.size();
    return x < y;
  });
  std::vector<Substructure> sorted;
  sorted.reserve(out.size());
  for (const std::size_t i : order) sorted.push_back(std::move(out[i]));
  return sorted;
}

CoConstructionForest build_co_construction_tree(const Decomposition& d, const std::vector<Substructure>& subs) {
  std::vector<std::vector<bool>> covered(d.designs.size());
  for (std::size_t di = 0; di < d.designs.size(); ++di) covered[di].assign(d.designs[di].cages.size(), false);

  struct Picked {
    std::size_t substructure;
    int parent;
  };
  std::vector<Picked> picked;
  for (std::size_t s = 0; s < subs.size(); ++s) {
    bool adds = false;
    for (const SubstructureInstance& in : subs[s].instances)
      for (const CageId c : in.cages)
        if (!covered[in.design.value][c.value]) adds = true;
    if (!adds) continue;
    // The parent: the earliest picked node sharing cages with this one in the most designs.
    int parent = -1;
    std::size_t best = 0;
    for (std::size_t p = 0; p < picked.size(); ++p) {
      std::size_t shared = 0;
      for (const SubstructureInstance& in : subs[s].instances) {
        for (const SubstructureInstance& pin : subs[picked[p].substructure].instances) {
          if (pin.design != in.design) continue;
          const bool meets = std::any_of(in.cages.begin(), in.cages.end(), [&](CageId c) {
            return std::find(pin.cages.begin(), pin.cages.end(), c) != pin.cages.end();
          });
          if (meets) ++shared;
        }
      }
      if (shared > best) {
        best = shared;
        parent = static_cast<int>(p);
      }
    }
    picked.push_back({s, parent});
    for (const SubstructureInstance& in : subs[s].instances)
      for (const CageId c : in.cages) covered[in.design.value][c.value] = true;
  }

  // Breadth-first order over the forest, roots in pick order.
  std::vector<std::vector<std::size_t>> children(picked.size());
  std::deque<std::size_t> queue;
  for (std::size_t p = 0; p < picked.size(); ++p) {
    if (picked[p].parent < 0) queue.push_back(p);
    else children[static_cast<std::size_t>(picked[p].parent)].push_back(p);
  }
  CoConstructionForest forest;
  std::vector<int> position(picked.size(), -1);
  std::vector<std::size_t> depth(picked.size(), 0);
  while (!queue.empty()) {
    const std::size_t p = queue.front();
    queue.pop_front();
    position[p] = static_cast<int>(forest.nodes.size());
    const int parent = picked[p].parent < 0 ? -1 : position[static_cast<std::size_t>(picked[p].parent)];
    if (picked[p].parent >= 0) depth[p] = depth[static_cast<std::size_t>(picked[p].parent)] + 1;
    forest.nodes.push_back({picked[p].substructure, parent, depth[p]});
    for (const std::size_t c : children[p]) queue.push_back(c);
  }
  forest.uncovered.resize(d.designs.size());
  for (std::size_t di = 0; di < d.designs.size(); ++di)
    for (std::size_t c = 0; c < covered[di].size(); ++c)
      if (!covered[di][c]) forest.uncovered[di].push_back(CageId(static_cast<CageId::value_type>(c)));
  return forest;
}

}  // namespace rif
