#include "rif/model/joint_graph.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "rif/graph/disjoint_sets.hpp"
#include "rif/model/joint_type.hpp"

namespace rif {
namespace {

// A half joint is found from the contact it serves: (design, cage, neighbour) is unique, since
// a location never holds two connections of one design's cage to the same neighbour.
using UseKey = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;

const DecomposedCage& cage_at(const Decomposition& d, DesignId design, CageId cage) {
  if (!design.valid() || design.value >= d.designs.size())
    throw std::invalid_argument("build_joint_graph: unknown design in a joint location");
  const DecomposedDesign& dd = d.designs[design.value];
  if (!cage.valid() || cage.value >= dd.cages.size())
    throw std::invalid_argument("build_joint_graph: unknown cage in design " + dd.design);
  return dd.cages[cage.value];
}

// Whether an assignment of a's and b's part-frame directions satisfies Eq. 3 and the joint
// geometry at `c`.
bool satisfies(const Decomposition& d, const DesignConnection& c, Direction da, Direction db) {
  const DecomposedDesign& dd = d.designs[c.design.value];
  const Direction wa = dd.cages[c.cage_a.value].pose.rotation.apply(da);
  const Direction wb = dd.cages[c.cage_b.value].pose.rotation.apply(db);
  if (wa != opposite(wb)) return false;
  return std::find(c.allowed.begin(), c.allowed.end(), wa) != c.allowed.end();
}

// One connection of a subgraph, its two half joints given as slots into the subgraph's members.
struct SlotConnection {
  const DesignConnection* connection = nullptr;
  std::uint32_t a = 0, b = 0;
};

// Every direction assignment of one subgraph of `count` half joints joined by `connections`
// that satisfies Eq. 3 and the joint geometry on all of them under d's poses and that one
// joint type (of `type_count`) allows throughout: their number, and, when `out` is given, the
// assignments in out->solutions (and out->types). Fixing the direction at slot 0 fixes the
// whole component through Eq. 3, so trying the six root directions enumerates every solution;
// the traversal order does not change the result, since every connection is checked from both
// ends.
std::size_t solve_subgraph(const Decomposition& d, std::size_t count, const std::vector<SlotConnection>& connections,
                           std::size_t type_count, JointSubgraph* out) {
  if (count == 0) return 0;
  // Per connection, its poses as direction tables (part frame -> world at each end, and Eq. 3
  // solved for the far end: T_far d_far = -T_near d_near), and its allowed world directions as
  // bit masks, overall and per type: the six roots then cost no rotation arithmetic.
  struct Tables {
    std::uint8_t world_a[6], to_b[6], to_a[6];
    std::uint8_t allowed = 0;
  };
  std::vector<Tables> tables(connections.size());
  std::vector<std::uint8_t> type_masks(connections.size() * type_count, 0);
  for (std::size_t e = 0; e < connections.size(); ++e) {
    const DesignConnection& k = *connections[e].connection;
    const DecomposedDesign& dd = d.designs[k.design.value];
    const Rotation& ra = dd.cages[k.cage_a.value].pose.rotation;
    const Rotation& rb = dd.cages[k.cage_b.value].pose.rotation;
    std::uint8_t world_b[6], from_world_a[6], from_world_b[6];
    Tables& t = tables[e];
    for (Direction dir : kAllDirections) {
      t.world_a[index(dir)] = static_cast<std::uint8_t>(index(ra.apply(dir)));
      world_b[index(dir)] = static_cast<std::uint8_t>(index(rb.apply(dir)));
      from_world_a[t.world_a[index(dir)]] = static_cast<std::uint8_t>(index(dir));
      from_world_b[world_b[index(dir)]] = static_cast<std::uint8_t>(index(dir));
    }
    for (int i = 0; i < 6; ++i) {
      t.to_b[i] = from_world_b[t.world_a[i] ^ 1];  // opposite directions differ in the lowest bit
      t.to_a[i] = from_world_a[world_b[i] ^ 1];
    }
    for (Direction dir : k.allowed) t.allowed |= static_cast<std::uint8_t>(1U << index(dir));
    for (std::size_t ty = 0; ty < type_count; ++ty)
      for (Direction dir : k.allowed_by_type[ty])
        type_masks[e * type_count + ty] |= static_cast<std::uint8_t>(1U << index(dir));
  }
  // Incident connections per slot, flat (a self-connection, the same half joint on two
  // instances, is listed once, from its a end).
  std::vector<std::uint32_t> first(count + 1, 0);
  for (const SlotConnection& c : connections) {
    ++first[c.a + 1];
    if (c.b != c.a) ++first[c.b + 1];
  }
  for (std::size_t t = 0; t < count; ++t) first[t + 1] += first[t];
  std::vector<std::pair<std::uint32_t, bool>> incident(first[count]);
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  for (std::uint32_t e = 0; e < connections.size(); ++e) {
    incident[fill[connections[e].a]++] = {e, true};
    if (connections[e].b != connections[e].a) incident[fill[connections[e].b]++] = {e, false};
  }
  constexpr std::int8_t kNone = -1;
  std::vector<std::int8_t> dir(count);
  std::vector<std::uint32_t> stack;
  std::size_t found = 0;
  for (int root = 0; root < 6; ++root) {
    std::fill(dir.begin(), dir.end(), kNone);
    dir[0] = static_cast<std::int8_t>(root);
    stack.assign(1, 0);
    bool ok = true;
    while (ok && !stack.empty()) {
      const std::uint32_t h = stack.back();
      stack.pop_back();
      const int dh = dir[h];
      for (std::uint32_t i = first[h]; i < first[h + 1]; ++i) {
        const auto [e, at_a] = incident[i];
        const std::uint32_t other = at_a ? connections[e].b : connections[e].a;
        const std::int8_t want = static_cast<std::int8_t>(at_a ? tables[e].to_b[dh] : tables[e].to_a[dh]);
        if (dir[other] == kNone) {
          dir[other] = want;
          stack.push_back(other);
        } else if (dir[other] != want) {
          ok = false;
          break;
        }
      }
    }
    if (!ok) continue;
    // Eq. 3 and the allowed directions on every connection.
    for (std::size_t e = 0; e < connections.size() && ok; ++e) {
      const Tables& t = tables[e];
      const int wa = t.world_a[dir[connections[e].a]];
      ok = t.to_b[dir[connections[e].a]] == dir[connections[e].b] && ((t.allowed >> wa) & 1U);
    }
    if (!ok) continue;
    // One type for the whole subgraph: a half joint mates with every partner it has, so all
    // of them must be cut as the same kind of joint.
    std::optional<std::size_t> type;
    for (std::size_t ty = 0; ty < type_count && !type; ++ty) {
      bool fits = true;
      for (std::size_t e = 0; e < connections.size() && fits; ++e)
        fits = (type_masks[e * type_count + ty] >> tables[e].world_a[dir[connections[e].a]]) & 1U;
      if (fits) type = ty;
    }
    if (type_count > 0 && !type) continue;
    ++found;
    if (!out) continue;
    std::vector<Direction> solution;
    solution.reserve(count);
    for (const std::int8_t x : dir) solution.push_back(direction_from_index(x));
    out->solutions.push_back(std::move(solution));
    if (type) out->types.push_back(*type);
  }
  return found;
}

double log10_of(std::size_t v) { return v == 0 ? 0.0 : std::log10(static_cast<double>(v)); }

// The part's box symmetries S (|S size| == size) and the association R_u S per instance.
void fill_poses(const Decomposition& d, PartPoses& p) {
  const DecompositionPart& part = d.parts[p.part.value];
  for (std::size_t u = 0; u < p.cages.size(); ++u) {
    const DecomposedCage& c = cage_at(d, p.designs[u], p.cages[u]);
    p.candidates.push_back(c.candidate_poses.size());
    p.log10_free_choices += log10_of(std::max<std::size_t>(c.candidate_poses.size(), 1));
  }
  // Symmetries come from the part's own extent, not from one instance's candidates, so that
  // an instance whose candidates disagree shows up as association_holds == false.
  for (const Rotation& s : Rotation::all()) {
    const Vec3i m = s.apply(part.size);
    if (Vec3i{std::abs(m.x), std::abs(m.y), std::abs(m.z)} == part.size) p.symmetries.push_back(s);
  }
  for (const Rotation& s : p.symmetries) {
    std::vector<Rotation> row;
    for (std::size_t u = 0; u < p.cages.size(); ++u) {
      const DecomposedCage& c = cage_at(d, p.designs[u], p.cages[u]);
      const Rotation r = c.pose.rotation * s;
      if (std::find(c.candidate_poses.begin(), c.candidate_poses.end(), r) == c.candidate_poses.end())
        p.association_holds = false;
      row.push_back(r);
    }
    p.associated.push_back(std::move(row));
  }
}

}  // namespace

JointGraphModel build_joint_graph(const Decomposition& d, const JointType* joint_type) {
  if (!joint_type) return build_joint_graph(d, std::vector<JointCatalogEntry>{});
  return build_joint_graph(d, std::vector<JointCatalogEntry>{{"joint", joint_type}});
}

JointGraphModel build_joint_graph(const Decomposition& d, const std::vector<JointCatalogEntry>& catalog) {
  JointGraphModel model;
  std::vector<const JointType*> joint_types;
  for (const JointCatalogEntry& e : catalog) {
    if (!e.type) throw std::invalid_argument("build_joint_graph: joint type '" + e.name + "' is null");
    model.joint_types.push_back(e.name);
    joint_types.push_back(e.type);
  }
  std::map<UseKey, HalfJointId> by_use;

  // Half joints: one per merged location, numbered part by part so that a part's half joints
  // are contiguous (J_{i,j} is id offset_i + j).
  for (const DecompositionPart& part : d.parts) {
    for (std::size_t j = 0; j < part.joints.size(); ++j) {
      const JointLocation& loc = part.joints[j];
      const HalfJointId id = model.graph.add_half_joint(part.id);
      HalfJointInfo info{id, part.id, j, loc.face, loc.region, {}};
      for (const JointLocation::Use& use : loc.uses) {
        const DecomposedCage& c = cage_at(d, use.design, use.cage);
        if (c.part != part.id)
          throw std::invalid_argument("build_joint_graph: a joint location of " + part.name +
                                      " names a cage filled by another part");
        cage_at(d, use.design, use.neighbour);
        info.designs.push_back(use.design);
        by_use[{use.design.value, use.cage.value, use.neighbour.value}] = id;
      }
      std::sort(info.designs.begin(), info.designs.end());
      info.designs.erase(std::unique(info.designs.begin(), info.designs.end()), info.designs.end());
      model.half_joints.push_back(std::move(info));
    }
  }

  // Connections: from each design's own contacts (not from the uses), so that a contact the
  // joint locations miss is reported instead of silently dropped.
  model.connections.resize(d.designs.size());
  model.plain.resize(d.designs.size());
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    const DesignId design(static_cast<DesignId::value_type>(di));
    std::vector<Box> boxes;
    boxes.reserve(dd.cages.size());
    for (const DecomposedCage& cage : dd.cages) boxes.push_back(cage.box);
    auto plain = dd.plain_contacts.begin();  // sorted, as the contacts are
    for (const IndexedContact& found : face_contacts(boxes)) {
      const std::size_t a = found.a, b = found.b;
      const auto contact = std::optional<BoxContact>(found.contact);
      {
        DesignConnection c;
        c.design = design;
        c.cage_a = dd.cages[a].id;
        c.cage_b = dd.cages[b].id;
        c.part_a = dd.cages[a].part;
        c.part_b = dd.cages[b].part;
        c.normal = contact->normal;
        while (plain != dd.plain_contacts.end() && std::pair(plain->first.value, plain->second.value) <
                                                       std::pair(c.cage_a.value, c.cage_b.value))
          ++plain;
        if (plain != dd.plain_contacts.end() && plain->first == c.cage_a && plain->second == c.cage_b) {
          model.plain[di].push_back(std::move(c));
          continue;
        }
        const auto ha = by_use.find({design.value, c.cage_a.value, c.cage_b.value});
        const auto hb = by_use.find({design.value, c.cage_b.value, c.cage_a.value});
        if (ha != by_use.end()) c.half_a = ha->second;
        if (hb != by_use.end()) c.half_b = hb->second;
        // One half joint meeting itself on another instance has one geometry for both sides.
        const bool self = c.half_a.valid() && c.half_a == c.half_b;
        if (!joint_types.empty()) {
          const auto ctx = make_joint_context(dd.cages[a].box, dd.cages[b].box);
          bool any[6] = {false, false, false, false, false, false};
          for (const JointType* t : joint_types) {
            c.allowed_by_type.push_back(ctx ? t->free_directions(*ctx) : std::vector<Direction>{});
            if (self) {
              std::vector<Direction>& list = c.allowed_by_type.back();
              list.erase(std::remove_if(list.begin(), list.end(),
                                        [&](Direction wa) {
                                          return !mates_with_itself(*t, *ctx, wa, dd.cages[a].pose, dd.cages[b].pose);
                                        }),
                         list.end());
            }
            for (Direction dir : c.allowed_by_type.back()) any[index(dir)] = true;
          }
          for (Direction dir : kAllDirections)
            if (any[index(dir)]) c.allowed.push_back(dir);
        } else {
          for (Direction dir : kAllDirections)
            if (dir != c.normal) c.allowed.push_back(dir);
        }
        if (!c.half_a.valid() || !c.half_b.valid()) {
          model.unresolved.push_back(std::move(c));
          continue;
        }
        // Instances are the cage ids: two cages of one part are two instances of it.
        model.graph.connect(c.half_a, c.half_b, design, InstanceId(c.cage_a.value), InstanceId(c.cage_b.value));
        model.connections[di].push_back(std::move(c));
      }
    }
  }

  // Subgraphs and their direction choices: each subgraph's connections, both ends as slots
  // into its member list (each connection once, with the subgraph of its a end).
  const std::vector<std::vector<HalfJointId>> members = model.graph.subgraphs();
  std::vector<std::uint32_t> subgraph_of(model.half_joints.size(), 0), slot_of(model.half_joints.size(), 0);
  for (std::size_t sg = 0; sg < members.size(); ++sg) {
    for (std::size_t t = 0; t < members[sg].size(); ++t) {
      subgraph_of[members[sg][t].value] = static_cast<std::uint32_t>(sg);
      slot_of[members[sg][t].value] = static_cast<std::uint32_t>(t);
    }
  }
  std::vector<std::vector<SlotConnection>> inside(members.size());
  for (const auto& list : model.connections)
    for (const DesignConnection& c : list)
      inside[subgraph_of[c.half_a.value]].push_back({&c, slot_of[c.half_a.value], slot_of[c.half_b.value]});
  for (std::size_t sg = 0; sg < members.size(); ++sg) {
    JointSubgraph sub;
    sub.half_joints = members[sg];
    solve_subgraph(d, sub.half_joints.size(), inside[sg], joint_types.size(), &sub);
    model.subgraphs.push_back(std::move(sub));
  }

  // Poses: the instances of each part, in design then cage order.
  for (const DecompositionPart& part : d.parts) {
    PartPoses p;
    p.part = part.id;
    for (std::size_t di = 0; di < d.designs.size(); ++di) {
      for (const DecomposedCage& c : d.designs[di].cages) {
        if (c.part != part.id) continue;
        p.designs.push_back(DesignId(static_cast<DesignId::value_type>(di)));
        p.cages.push_back(c.id);
      }
    }
    fill_poses(d, p);
    model.parts.push_back(std::move(p));
  }

  SearchSpace& s = model.search;
  s.g = model.subgraphs.size();
  s.n = model.parts.size();
  double sum_m = 0.0, sum_l = 0.0, log_m = 0.0, log_l = 0.0, log_free = 0.0;
  std::vector<int> l_int;
  for (const JointSubgraph& sub : model.subgraphs) {
    s.m.push_back(sub.directions());
    sum_m += static_cast<double>(sub.directions());
    if (sub.directions() == 0) ++s.infeasible_subgraphs;
    log_m += log10_of(sub.directions());
  }
  for (const PartPoses& p : model.parts) {
    s.l.push_back(p.pose_choices());
    l_int.push_back(static_cast<int>(p.pose_choices()));
    sum_l += static_cast<double>(p.pose_choices());
    log_l += log10_of(p.pose_choices());
    log_free += p.log10_free_choices;
  }
  s.mean_m = s.g ? sum_m / static_cast<double>(s.g) : 0.0;
  s.mean_l = s.n ? sum_l / static_cast<double>(s.n) : 0.0;
  s.log10_space = log_m + log_l;
  s.log10_paper = model.graph.log10_search_space(4, l_int);
  s.log10_unassociated = log_m + log_free;
  return model;
}

std::vector<std::size_t> subgraph_of_half_joints(const JointGraphModel& model) {
  std::vector<std::size_t> out(model.half_joints.size(), 0);
  for (std::size_t sg = 0; sg < model.subgraphs.size(); ++sg)
    for (const HalfJointId h : model.subgraphs[sg].half_joints) out[h.value] = sg;
  return out;
}

PoseChangeScorer::PoseChangeScorer(const JointGraphModel& model)
    : model_(model), subgraph_of_(model.half_joints.size(), 0), of_part_(model.parts.size()) {
  for (std::size_t sg = 0; sg < model.subgraphs.size(); ++sg)
    for (const HalfJointId h : model.subgraphs[sg].half_joints) subgraph_of_[h.value] = static_cast<std::uint32_t>(sg);
  const auto note = [&](const DesignConnection& c) {
    if (c.part_a.value < of_part_.size()) of_part_[c.part_a.value].push_back(&c);
    if (c.part_b != c.part_a && c.part_b.value < of_part_.size()) of_part_[c.part_b.value].push_back(&c);
  };
  for (const auto& list : model.connections)
    for (const DesignConnection& c : list) note(c);
  for (const DesignConnection& c : model.unresolved) note(c);
}

PoseChangeScore PoseChangeScorer::unchanged() const {
  return {model_.search.infeasible_subgraphs, model_.search.log10_space, model_.half_joints.size()};
}

PoseChangeScore PoseChangeScorer::score(const Decomposition& changed, PartId part, double merge_iou) const {
  const std::vector<JointLocation> locations = joint_locations_of(changed, part, merge_iou);
  const std::size_t old_count = model_.half_joints.size();
  // The part's new half joints are numbered after the old ones; its old ones drop out.
  const auto new_half = [&](const DesignConnection& c, bool at_a) -> std::optional<std::uint32_t> {
    if ((at_a ? c.part_a : c.part_b) != part) {
      const HalfJointId h = at_a ? c.half_a : c.half_b;
      return h.valid() ? std::optional<std::uint32_t>(h.value) : std::nullopt;
    }
    const CageId cage = at_a ? c.cage_a : c.cage_b, neighbour = at_a ? c.cage_b : c.cage_a;
    for (std::size_t j = 0; j < locations.size(); ++j)
      for (const JointLocation::Use& u : locations[j].uses)
        if (u.design == c.design && u.cage == cage && u.neighbour == neighbour)
          return static_cast<std::uint32_t>(old_count + j);
    return std::nullopt;
  };
  const auto on_part = [&](std::uint32_t h) { return h >= old_count || model_.half_joints[h].part == part; };

  // The changed region: the subgraphs of the part's old half joints and of every partner of its
  // new ones.
  std::vector<bool> affected(model_.subgraphs.size(), false);
  std::size_t old_part_joints = 0;
  for (const HalfJointInfo& h : model_.half_joints) {
    if (h.part != part) continue;
    ++old_part_joints;
    affected[subgraph_of_[h.id.value]] = true;
  }
  struct Link {
    const DesignConnection* connection;
    std::uint32_t a, b;  // half joints, new numbering
  };
  std::vector<Link> links;
  for (const DesignConnection* c : of_part_[part.value]) {
    const auto a = new_half(*c, true), b = new_half(*c, false);
    if (!a || !b) continue;
    links.push_back({c, *a, *b});
    for (const std::uint32_t h : {*a, *b})
      if (!on_part(h)) affected[subgraph_of_[h]] = true;
  }
  // The region's half joints as slots, and its connections: the part's, plus those of the
  // affected subgraphs between other parts.
  std::vector<std::int32_t> slot(old_count + locations.size(), -1);
  std::vector<std::uint32_t> region;
  for (std::size_t sg = 0; sg < model_.subgraphs.size(); ++sg) {
    if (!affected[sg]) continue;
    for (const HalfJointId h : model_.subgraphs[sg].half_joints) {
      if (on_part(h.value)) continue;
      slot[h.value] = static_cast<std::int32_t>(region.size());
      region.push_back(h.value);
    }
  }
  for (std::size_t j = 0; j < locations.size(); ++j) {
    slot[old_count + j] = static_cast<std::int32_t>(region.size());
    region.push_back(static_cast<std::uint32_t>(old_count + j));
  }
  for (const auto& list : model_.connections)
    for (const DesignConnection& c : list)
      if (c.part_a != part && c.part_b != part && affected[subgraph_of_[c.half_a.value]])
        links.push_back({&c, c.half_a.value, c.half_b.value});

  // Its components (union-find over slots), each solved as build_joint_graph would.
  DisjointSets sets(region.size());
  for (const Link& l : links) sets.join(static_cast<std::size_t>(slot[l.a]), static_cast<std::size_t>(slot[l.b]));
  std::vector<std::vector<std::uint32_t>> components;
  std::vector<std::int32_t> component_of(region.size(), -1);
  std::vector<std::uint32_t> slot_in(region.size(), 0);  // region slot -> slot in its component
  for (std::size_t i = 0; i < region.size(); ++i) {
    const std::size_t r = sets.root(i);
    if (component_of[r] < 0) {
      component_of[r] = static_cast<std::int32_t>(components.size());
      components.emplace_back();
    }
    std::vector<std::uint32_t>& members = components[static_cast<std::size_t>(component_of[r])];
    slot_in[i] = static_cast<std::uint32_t>(members.size());
    members.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::vector<SlotConnection>> inside(components.size());
  for (const Link& l : links) {
    const std::uint32_t sa = static_cast<std::uint32_t>(slot[l.a]), sb = static_cast<std::uint32_t>(slot[l.b]);
    inside[static_cast<std::size_t>(component_of[sets.root(sa)])].push_back({l.connection, slot_in[sa], slot_in[sb]});
  }

  PoseChangeScore out = unchanged();
  out.half_joints = old_count - old_part_joints + locations.size();
  for (std::size_t sg = 0; sg < model_.subgraphs.size(); ++sg) {
    if (!affected[sg]) continue;
    const std::size_t m = model_.subgraphs[sg].directions();
    if (m == 0) --out.infeasible_subgraphs;
    out.log10_space -= log10_of(m);
  }
  for (std::size_t k = 0; k < components.size(); ++k) {
    const std::size_t m = solve_subgraph(changed, components[k].size(), inside[k], model_.joint_types.size(), nullptr);
    if (m == 0) ++out.infeasible_subgraphs;
    out.log10_space += log10_of(m);
  }
  return out;
}

std::vector<std::string> check_joint_graph(const JointGraphModel& model, const Decomposition& d) {
  std::vector<std::string> problems;
  const auto problem = [&](std::string p) { problems.push_back(std::move(p)); };
  // Every contact of every design is a connection of that design, between its two instances.
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    const auto in_graph = model.graph.connections_in(DesignId(static_cast<DesignId::value_type>(di)));
    std::vector<Box> boxes;
    for (const DecomposedCage& cage : dd.cages) boxes.push_back(cage.box);
    const std::set<std::pair<CageId, CageId>> plain(dd.plain_contacts.begin(), dd.plain_contacts.end());
    for (const IndexedContact& contact : face_contacts(boxes)) {
      const std::size_t a = contact.a, b = contact.b;
      if (plain.count({CageId(static_cast<CageId::value_type>(a)), CageId(static_cast<CageId::value_type>(b))}))
        continue;
      {
        const auto found = std::find_if(in_graph.begin(), in_graph.end(), [&](const HalfJointConnection& c) {
          return (c.instance_a.value == a && c.instance_b.value == b) ||
                 (c.instance_a.value == b && c.instance_b.value == a);
        });
        if (found == in_graph.end()) {
          problem(dd.design + ": contact " + dd.cages[a].label + " - " + dd.cages[b].label + " has no connection");
          continue;
        }
        if (model.graph.part_of(found->a) != dd.cages[found->instance_a.value].part ||
            model.graph.part_of(found->b) != dd.cages[found->instance_b.value].part)
          problem(dd.design + ": connection " + dd.cages[a].label + " - " + dd.cages[b].label +
                  " uses a half joint of another part");
      }
    }
  }
  // Each half joint on exactly one part, and listed by that part only.
  std::vector<int> listed(model.graph.half_joint_count(), 0);
  for (std::size_t p = 0; p < d.parts.size(); ++p) {
    for (const HalfJointId h : model.graph.half_joints_of(PartId(static_cast<PartId::value_type>(p)))) {
      ++listed[h.value];
      if (model.graph.part_of(h).value != p) problem("half joint " + std::to_string(h.value) + " listed by a wrong part");
    }
  }
  for (std::size_t h = 0; h < listed.size(); ++h)
    if (listed[h] != 1) problem("half joint " + std::to_string(h) + " is on " + std::to_string(listed[h]) + " parts");
  // The subgraphs partition the half joints, and each solution satisfies Eq. 3.
  std::vector<int> covered(model.graph.half_joint_count(), 0);
  for (const JointSubgraph& sub : model.subgraphs)
    for (const HalfJointId h : sub.half_joints) ++covered[h.value];
  for (std::size_t h = 0; h < covered.size(); ++h)
    if (covered[h] != 1) problem("half joint " + std::to_string(h) + " is in " + std::to_string(covered[h]) + " subgraphs");
  for (const JointSubgraph& sub : model.subgraphs) {
    for (const auto& sol : sub.solutions) {
      std::map<std::uint32_t, Direction> dir;
      for (std::size_t t = 0; t < sub.half_joints.size(); ++t) dir[sub.half_joints[t].value] = sol[t];
      for (const auto& list : model.connections) {
        for (const DesignConnection& c : list) {
          if (!dir.count(c.half_a.value)) continue;
          if (!dir.count(c.half_b.value) || !satisfies(d, c, dir[c.half_a.value], dir[c.half_b.value]))
            problem("a solution breaks Eq. 3 at " + d.designs[c.design.value].design + " " +
                    d.designs[c.design.value].cages[c.cage_a.value].label + " - " +
                    d.designs[c.design.value].cages[c.cage_b.value].label);
        }
      }
    }
  }
  return problems;
}

}  // namespace rif
