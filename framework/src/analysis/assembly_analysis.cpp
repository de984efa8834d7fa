#include "rif/analysis/assembly_analysis.hpp"

#include <algorithm>
#include <numeric>
#include <set>
#include <unordered_set>

namespace rif {
namespace {

// Visits every pair (i < j) of parts whose x-extents overlap or touch, using the parts sorted by
// min.x: the pairs that can be in contact or overlap at all. Typical furniture has O(n) of them.
template <class Visit>
void for_each_x_neighbour_pair(const Assembly& assembly, Visit&& visit) {
  const auto& parts = assembly.parts;
  std::vector<std::size_t> order(parts.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return parts[a].box.min.x < parts[b].box.min.x || (parts[a].box.min.x == parts[b].box.min.x && a < b);
  });
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t i = order[oi];
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const std::size_t j = order[oj];
      if (parts[j].box.min.x > parts[i].box.max.x) break;
      visit(std::min(i, j), std::max(i, j));
    }
  }
}

}  // namespace

std::vector<PartContact> find_contacts(const Assembly& assembly) {
  std::vector<PartContact> out;
  for_each_x_neighbour_pair(assembly, [&](std::size_t a, std::size_t b) {
    if (auto c = face_contact(assembly.parts[a].box, assembly.parts[b].box)) out.push_back({a, b, *c});
  });
  std::sort(out.begin(), out.end(), [](const PartContact& x, const PartContact& y) {
    return std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });
  return out;
}

std::vector<std::string> validate(const Assembly& assembly) {
  std::vector<std::string> problems;
  const auto& parts = assembly.parts;
  const auto name = [&](std::size_t i) { return "'" + parts[i].name + "'"; };
  if (parts.empty()) problems.push_back("the assembly has no parts");
  std::set<std::string> names;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!names.insert(parts[i].name).second) problems.push_back("part name " + name(i) + " is used twice");
    if (!parts[i].box.is_proper()) {
      problems.push_back("part " + name(i) + " has an empty or inverted box " + to_string(parts[i].box));
    }
  }
  for_each_x_neighbour_pair(assembly, [&](std::size_t a, std::size_t b) {
    if (parts[a].box.is_proper() && parts[b].box.is_proper() && parts[a].box.overlaps_interior(parts[b].box)) {
      problems.push_back("parts " + name(a) + " and " + name(b) + " overlap");
    }
  });
  std::set<std::pair<std::size_t, std::size_t>> joined;
  for (const AssemblyJoint& j : assembly.joints) {
    if (j.a >= parts.size() || j.b >= parts.size()) {
      problems.push_back("a joint refers to a part that does not exist");
      continue;
    }
    if (j.a == j.b) {
      problems.push_back("joint of part " + name(j.a) + " with itself");
      continue;
    }
    if (!joined.insert({std::min(j.a, j.b), std::max(j.a, j.b)}).second) {
      problems.push_back("parts " + name(j.a) + " and " + name(j.b) + " are joined twice");
    }
    const auto contact = face_contact(parts[j.a].box, parts[j.b].box);
    if (!contact) {
      problems.push_back("joint between " + name(j.a) + " and " + name(j.b) + ", which do not touch on a face");
    } else if (contact->normal == j.free_direction_of_a) {
      problems.push_back("joint between " + name(j.a) + " and " + name(j.b) + ": free direction " +
                         std::string(to_string(j.free_direction_of_a)) + " of " + name(j.a) + " points into " +
                         name(j.b));
    }
  }
  for (std::size_t k : assembly.declared_keys) {
    if (k >= parts.size()) problems.push_back("a declared key refers to a part that does not exist");
  }
  return problems;
}

BlockingGraphs blocking_graphs(const Assembly& assembly) {
  BlockingGraphs g(assembly.parts.size());
  for (const PartContact& c : find_contacts(assembly)) g.add_block(c.a, c.b, c.contact.normal);
  for (const AssemblyJoint& j : assembly.joints) g.add_joint(j.a, j.b, j.free_direction_of_a);
  return g;
}

}  // namespace rif
