#include "rif/model/build_solids.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "rif/geometry/solid_mesh.hpp"
#include "rif/model/joint_type.hpp"

namespace rif {

namespace {

// Where a face of a placed part lies relative to its design: inside (0), on the bounding box
// (1) or on the floor (2). Ordered by how much a tenon standing out of it matters.
enum Level : int { kInner = 0, kOuter = 1, kFloor = 2 };

int level_of(const Box& bbox, const DecomposedCage& c, Direction local_face) {
  const Direction w = c.pose.rotation.apply(local_face);
  const int ax = axis(w);
  const Length at = sign(w) > 0 ? c.box.max[ax] : c.box.min[ax];
  const Length bound = sign(w) > 0 ? bbox.max[ax] : bbox.min[ax];
  if (at != bound) return kInner;
  return w == Direction::NegZ ? kFloor : kOuter;
}

bool contains(const Box& outer, const Box& inner) {
  for (int ax = 0; ax < 3; ++ax)
    if (inner.min[ax] < outer.min[ax] || inner.max[ax] > outer.max[ax]) return false;
  return true;
}

// `a` less `b`, as up to six disjoint boxes.
std::vector<Box> subtract(const Box& a, const Box& b) {
  if (!a.overlaps_interior(b)) return {a};
  std::vector<Box> out;
  Box rest = a;
  for (int ax = 0; ax < 3; ++ax) {
    if (rest.min[ax] < b.min[ax]) {
      Box lo = rest;
      lo.max[ax] = b.min[ax];
      out.push_back(lo);
      rest.min[ax] = b.min[ax];
    }
    if (rest.max[ax] > b.max[ax]) {
      Box hi = rest;
      hi.min[ax] = b.max[ax];
      out.push_back(hi);
      rest.max[ax] = b.max[ax];
    }
  }
  return out;
}

double area_mm2(const Box& flat, Direction face) {
  const int n = axis(face);
  double a = 1;
  for (int ax = 0; ax < 3; ++ax)
    if (ax != n) a *= double(flat.max[ax] - flat.min[ax]) / double(kUnitsPerMm);
  return a;
}

std::string mm3(Int128 v) {
  const double mm = double(v) / (double(kUnitsPerMm) * double(kUnitsPerMm) * double(kUnitsPerMm));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", mm);
  return buf;
}

// What the plan says about where half joints are, once for every use below.
struct PlanFacts {
  // Per design: the bounding box of its cages.
  std::vector<Box> bbox;
  // [design][cage]: the half joints that cage uses in that design.
  std::vector<std::vector<std::vector<HalfJointId>>> used;
  // Per part: its half joints.
  std::vector<std::vector<HalfJointId>> halves_of;
  // Per half joint: the worst level of its face over the instances that do not use it.
  std::vector<int> exposure;
};

bool uses(const std::vector<HalfJointId>& list, HalfJointId h) { return std::find(list.begin(), list.end(), h) != list.end(); }

PlanFacts facts_of(const JointPlan& plan) {
  const Decomposition& d = plan.decomposition;
  PlanFacts f;
  f.halves_of.resize(d.parts.size());
  for (const PlannedHalfJoint& h : plan.half_joints)
    if (h.part.value < f.halves_of.size()) f.halves_of[h.part.value].push_back(h.id);
  f.exposure.assign(plan.half_joints.size(), kInner);
  f.bbox.resize(d.designs.size());
  f.used.resize(d.designs.size());
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    if (!dd.cages.empty()) {
      Box b = dd.cages.front().box;
      for (const DecomposedCage& c : dd.cages) b = b.united(c.box);
      f.bbox[di] = b;
    }
    f.used[di].resize(dd.cages.size());
    if (di < plan.designs.size()) {
      for (const PlannedJoint& j : plan.designs[di].joints) {
        f.used[di].at(j.cage_a.value).push_back(j.half_a);
        f.used[di].at(j.cage_b.value).push_back(j.half_b);
      }
    }
    for (std::size_t ci = 0; ci < dd.cages.size(); ++ci) {
      const DecomposedCage& c = dd.cages[ci];
      if (c.part.value >= f.halves_of.size()) continue;
      for (const HalfJointId h : f.halves_of[c.part.value]) {
        if (uses(f.used[di][ci], h)) continue;
        f.exposure[h.value] = std::max(f.exposure[h.value], level_of(f.bbox[di], c, plan.half_joints[h.value].face));
      }
    }
  }
  return f;
}

std::string instance_name(const JointPlan& plan, std::size_t di, std::size_t ci) {
  if (di < plan.designs.size() && ci < plan.designs[di].assembly.parts.size()) return plan.designs[di].assembly.parts[ci].name;
  const DecomposedCage& c = plan.decomposition.designs[di].cages[ci];
  return plan.decomposition.part(c.part).name;
}

// The report from the facts and which half joints carry added material; `reason` (may be
// null) explains per half joint why a tenon on an exposed face stayed, for the warnings.
UndesirableReport report_of(const JointPlan& plan, const PlanFacts& f, const std::vector<char>& has_add,
                            std::vector<std::string>* warnings, const std::map<std::uint32_t, std::string>* reason) {
  const Decomposition& d = plan.decomposition;
  UndesirableReport r;
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    DesignUndesirable u;
    u.design = dd.design;
    for (std::size_t ci = 0; ci < dd.cages.size(); ++ci) {
      const DecomposedCage& c = dd.cages[ci];
      if (c.part.value >= f.halves_of.size()) continue;
      for (const HalfJointId h : f.halves_of[c.part.value]) {
        if (uses(f.used[di][ci], h)) continue;
        const PlannedHalfJoint& ph = plan.half_joints[h.value];
        const int level = level_of(f.bbox[di], c, ph.face);
        if (level == kInner) continue;
        ++u.unused_outer;
        u.unused_outer_area_mm2 += area_mm2(ph.location, ph.face);
        if (level == kFloor) ++u.unused_on_floor;
        if (!has_add[h.value]) continue;
        if (level == kFloor) ++u.ground_tenons; else ++u.outer_tenons;
        if (warnings != nullptr) {
          std::string why;
          if (reason != nullptr) {
            const auto it = reason->find(h.value);
            if (it != reason->end()) why = " (" + it->second + ")";
          }
          const Direction w = c.pose.rotation.apply(ph.face);
          warnings->push_back("design '" + dd.design + "': " + instance_name(plan, di, ci) + "'s unused half joint " +
                              ph.label + " has added material standing out of " +
                              (level == kFloor ? std::string("its face on the floor")
                                               : "its face on the design's " + std::string(to_string(w)) + " side") +
                              why);
        }
      }
    }
    r.designs.push_back(std::move(u));
  }
  return r;
}

// One part's cutters, deduplicated: a merged half joint used alike in several designs gives
// the same boxes several times, and each repeat would cost a Boolean operation.
struct CutterSet {
  std::vector<PartCutter> list;
  void add(HalfJointId h, CutterOp op, const Box& box, JointRole role) {
    if (!box.is_proper()) return;
    // A part has tens of cutters: a scan is cheaper than a tree node per cutter.
    for (const PartCutter& c : list)
      if (c.box == box && c.op == op && c.half_joint == h) return;
    list.push_back(PartCutter{h, op, box, role});
  }
};

// A box of material added to a half joint (its part's frame) and the role its pocket takes.
struct AddedBox {
  Box local;
  JointRole pocket_role = JointRole::Other;
  JointRole role = JointRole::Other;
  bool operator==(const AddedBox&) const = default;
};

// Removes boxes that lie inside another of the list (of equal boxes, the first is kept).
void drop_covered(std::vector<Box>& boxes) {
  std::vector<Box> kept;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    bool covered = false;
    for (std::size_t j = 0; j < boxes.size() && !covered; ++j)
      if (j != i && contains(boxes[j], boxes[i]) && (boxes[j] != boxes[i] || j < i)) covered = true;
    if (!covered) kept.push_back(boxes[i]);
  }
  boxes = std::move(kept);
}

// The box holding every box of `list`; nullopt for an empty list.
std::optional<Box> bounds_of(const std::vector<AddedBox>& list) {
  if (list.empty()) return std::nullopt;
  Box all = list.front().local;
  for (const AddedBox& a : list) all = all.united(a.local);
  return all;
}

// Whether `a` and `b` (nullopt: nothing) share volume.
bool meet(const std::optional<Box>& a, const std::optional<Box>& b) { return a && b && a->overlaps_interior(*b); }

// Cuts `cut` (in the list's frame) out of every box of `list`, keeping each piece once. A list
// whose boxes are all proper and none of which meets `cut` is left as it is, without a pass:
// the lists never hold a box twice, so the pass would give it back unchanged. part_cutters
// makes this call many thousand times per plan, nearly always for a cut far from the list.
void cut_out(std::vector<AddedBox>& list, const Box& cut) {
  const bool untouched = std::all_of(list.begin(), list.end(), [&](const AddedBox& a) {
    return a.local.is_proper() && !a.local.overlaps_interior(cut);
  });
  if (untouched) return;
  std::vector<AddedBox> next;
  for (const AddedBox& a : list)
    for (const Box& piece : subtract(a.local, cut)) {
      const AddedBox b{piece, a.pocket_role, a.role};
      if (piece.is_proper() && std::find(next.begin(), next.end(), b) == next.end()) next.push_back(b);
    }
  list = std::move(next);
}

// One planned joint with its cutters, both ways where the type can exchange its roles.
struct JointCuts {
  std::size_t design = 0;
  const PlannedJoint* joint = nullptr;
  std::string type;
  std::vector<Cutter> plain;
  std::optional<std::vector<Cutter>> swapped;
  // The plain cutters add material to a half joint whose face is exposed somewhere.
  bool exposed = false;
};

// Per half joint, the intersection of the boxes of all the partners it meets in any design,
// in its part's frame (see part_cutters); none for a half joint no design uses, and an
// improper box where the partners share no volume.
std::vector<std::optional<Box>> add_room(const JointPlan& plan) {
  const Decomposition& d = plan.decomposition;
  std::vector<std::optional<Box>> room(plan.half_joints.size());
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    for (const PlannedJoint& j : plan.designs[di].joints) {
      const DecomposedCage* cage[2] = {&dd.cages.at(j.cage_a.value), &dd.cages.at(j.cage_b.value)};
      const HalfJointId half[2] = {j.half_a, j.half_b};
      for (int x = 0; x < 2; ++x) {
        const Box partner = cage[x]->pose.inverse().apply(cage[1 - x]->box);
        std::optional<Box>& r = room.at(half[x].value);
        r = r ? r->intersected(partner) : partner;
      }
    }
  }
  return room;
}

// Every part's cutters for one choice of swaps (see the header): added boxes as the types give
// them, remembered per half joint; the types' removes that receive an added box are left to
// the pockets made in the second pass, other removes (plain notches) are kept as given.
// Choices part_cutters leaves to the caller: whether a leaving tenon that would run into a
// staying part is cut back (else that part gets a channel), and which of the tenons that come
// close to another design's tenon in a shared partner are cut back (by the number in which
// part_cutters meets them; `cross_seen` gets how many there are).
struct CutChoice {
  bool clip_leaving = false;
  std::vector<char> cross;
  mutable std::size_t cross_seen = 0;
};

// Per cage of `dd`, the material added to its part's half joints, world frame, with the role
// its pocket takes.
std::vector<std::vector<std::pair<Box, JointRole>>> added_in_world(const DecomposedDesign& dd,
                                                                   const std::vector<std::vector<HalfJointId>>& halves_of,
                                                                   const std::vector<std::vector<AddedBox>>& added) {
  std::vector<std::vector<std::pair<Box, JointRole>>> world(dd.cages.size());
  for (std::size_t ci = 0; ci < dd.cages.size(); ++ci) {
    const DecomposedCage& c = dd.cages[ci];
    if (c.part.value >= halves_of.size()) continue;
    for (const HalfJointId h : halves_of[c.part.value])
      for (const AddedBox& a : added[h.value]) world[ci].push_back({c.pose.apply(a.local), a.pocket_role});
  }
  return world;
}

// Per cage of a design, the world boxes holding the material added to each half joint of its
// part (in halves_of order; nullopt: none) and to all of them.
struct HalfBounds {
  std::vector<std::vector<std::optional<Box>>> of_half;
  std::vector<std::optional<Box>> of_cage;
};

HalfBounds half_bounds(const DecomposedDesign& dd, const std::vector<std::vector<HalfJointId>>& halves_of,
                       const std::vector<std::vector<AddedBox>>& added) {
  HalfBounds out;
  out.of_half.resize(dd.cages.size());
  out.of_cage.resize(dd.cages.size());
  for (std::size_t ci = 0; ci < dd.cages.size(); ++ci) {
    const DecomposedCage& c = dd.cages[ci];
    if (c.part.value >= halves_of.size()) continue;
    for (const HalfJointId h : halves_of[c.part.value]) {
      std::optional<Box> world;
      if (const std::optional<Box> local = bounds_of(added[h.value])) world = c.pose.apply(*local);
      out.of_half[ci].push_back(world);
      if (world) out.of_cage[ci] = out.of_cage[ci] ? out.of_cage[ci]->united(*world) : *world;
    }
  }
  return out;
}

// The box holding every cage of `dd` and all the material added to them (`world`).
Box design_extent(const DecomposedDesign& dd, const std::vector<std::vector<std::pair<Box, JointRole>>>& world) {
  Box all = dd.cages.empty() ? Box{} : dd.cages.front().box;
  for (const DecomposedCage& c : dd.cages) all = all.united(c.box);
  for (const auto& list : world)
    for (const auto& [b, role] : list) all = all.united(b);
  return all;
}

// `b` swept along `dir` out past `all` (the design's extent).
Box swept_past(Box b, Direction dir, const Box& all) {
  const int ax = axis(dir);
  if (sign(dir) > 0) b.max[ax] = std::max(b.max[ax], all.max[ax] + 1);
  else b.min[ax] = std::min(b.min[ax], all.min[ax] - 1);
  return b;
}

// Two tenons side by side in one partner keep a wall this thick between them (pockets
// included): without it one pocket opens into the other, and where the other part is missing
// (another design) the first tenon slides out through it.
Length wall_between_tenons(Length clearance) { return 2 * clearance + kUnitsPerMm; }

// What the first passes of part_cutters make of one choice of swaps and of clip_leaving: the
// material added to each half joint, cut back within each design, and the plain notches kept
// as given. The later passes (cut-backs across designs, pockets, ways out) start from it, so
// build_part_solids can weigh the cut-backs across designs one by one on a single one.
struct ShapedMaterial {
  std::vector<CutterSet> cutters;
  std::vector<std::vector<AddedBox>> added;  // per half joint, own frame
  std::vector<std::vector<HalfJointId>> halves_of;
};

ShapedMaterial shape_material(const JointPlan& plan, const std::vector<JointCuts>& joints,
                              const std::vector<char>& swap, Length clearance, bool clip_leaving) {
  const Decomposition& d = plan.decomposition;
  ShapedMaterial shaped;
  std::vector<CutterSet>& cutters = shaped.cutters;
  cutters.resize(d.parts.size());
  std::vector<std::vector<AddedBox>>& added = shaped.added;
  added.resize(plan.half_joints.size());
  const auto idx = [](JointPart p) { return p == JointPart::A ? 0 : 1; };
  // Where a half joint's added material may go, in its part's frame: into the box of every
  // partner it meets in any design at once (the same tenon enters one partner here and another
  // there), or into the part's own box. Material outside that would stand out of a partner into
  // a third part's way, which the plan (made for boxes) does not know of.
  const std::vector<std::optional<Box>> room = add_room(plan);
  // Per part, its half joints: at a connection the partner receives the material added to any
  // of them that reaches into it (also a half joint this design does not use, whose tenon from
  // another design stands out of the same face).
  std::vector<std::vector<HalfJointId>>& halves_of = shaped.halves_of;
  halves_of.resize(d.parts.size());
  for (const PlannedHalfJoint& h : plan.half_joints)
    if (h.part.value < halves_of.size()) halves_of[h.part.value].push_back(h.id);
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const JointCuts& jc = joints[k];
    const std::vector<Cutter>& cuts = swap[k] ? *jc.swapped : jc.plain;
    const DecomposedDesign& dd = d.designs[jc.design];
    const DecomposedCage* cage[2] = {&dd.cages.at(jc.joint->cage_a.value), &dd.cages.at(jc.joint->cage_b.value)};
    const HalfJointId half[2] = {jc.joint->half_a, jc.joint->half_b};
    const Transform inverse[2] = {cage[0]->pose.inverse(), cage[1]->pose.inverse()};
    for (const Cutter& c : cuts) {
      const int x = idx(c.part);
      if (c.op == CutterOp::Add) {
        JointRole pocket_role = JointRole::Other;
        for (const Cutter& r : cuts)
          if (r.op == CutterOp::Remove && idx(r.part) != x && contains(r.box, c.box)) pocket_role = r.role;
        const Box local = inverse[x].apply(c.box);
        const Box own{{0, 0, 0}, d.part(cage[x]->part).size};
        std::vector<Box> pieces;
        if (const auto& r = room[half[x].value]) {
          const Box in_partners = local.intersected(*r);
          if (in_partners.is_proper()) pieces.push_back(in_partners);
          const Box in_own = local.intersected(own);
          if (in_own.is_proper() && !contains(in_partners, in_own)) pieces.push_back(in_own);
        } else {
          pieces.push_back(local);
        }
        for (const Box& piece : pieces) {
          const AddedBox a{piece, pocket_role, c.role};
          auto& list = added[half[x].value];
          if (std::find(list.begin(), list.end(), a) == list.end()) list.push_back(a);
        }
      } else {
        bool receives = false;
        for (const Cutter& a : cuts)
          if (a.op == CutterOp::Add && idx(a.part) != x && c.box.overlaps_interior(a.box)) receives = true;
        if (!receives) cutters[cage[x]->part.value].add(half[x], CutterOp::Remove, inverse[x].apply(c.box), c.role);
      }
    }
  }
  // No added material in a part it is not jointed to. In each design, a box added to a half
  // joint (for this design or another) that enters the box of a cage the part has no joint
  // with there is cut back to outside that cage: the plan does not know of it, and nothing
  // there would receive it. The part is one board in every design, so what is cut away in
  // one design is gone in all.
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    const std::size_t n = dd.cages.size();
    std::set<std::pair<std::size_t, std::size_t>> jointed;
    for (const PlannedJoint& j : plan.designs[di].joints) {
      jointed.insert({j.cage_a.value, j.cage_b.value});
      jointed.insert({j.cage_b.value, j.cage_a.value});
    }
    for (std::size_t ci = 0; ci < n; ++ci) {
      const DecomposedCage& c = dd.cages[ci];
      if (c.part.value >= halves_of.size()) continue;
      const Transform inv = c.pose.inverse();
      // The cages this one has no joint with, in its part's frame.
      std::vector<Box> others;
      for (std::size_t oi = 0; oi < n; ++oi)
        if (oi != ci && !jointed.count({ci, oi})) others.push_back(inv.apply(dd.cages[oi].box));
      for (const HalfJointId h : halves_of[c.part.value])
        for (const Box& other : others) cut_out(added[h.value], other);
    }
  }
  const Length gap = wall_between_tenons(clearance);
  // Nor in the added material of another part: two tenons entering one partner at the same
  // place (of two parts, or from half joints of two designs) would run into each other. In
  // each design the added material of a half joint that design does not use gives way to that
  // of one it uses; between two used (or two unused) ones, the later cage's gives way.
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    const std::size_t n = dd.cages.size();
    std::set<std::pair<std::size_t, std::uint32_t>> used;
    for (const PlannedJoint& j : plan.designs[di].joints) {
      used.insert({j.cage_a.value, j.half_a.value});
      used.insert({j.cage_b.value, j.half_b.value});
    }
    // Every (cage, half joint) with added material, used ones first, in cage order.
    std::vector<std::pair<std::size_t, HalfJointId>> order;
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t ci = 0; ci < n; ++ci) {
        const DecomposedCage& c = dd.cages[ci];
        if (c.part.value >= halves_of.size()) continue;
        for (const HalfJointId h : halves_of[c.part.value])
          if ((used.count({ci, h.value}) != 0) == (pass == 0) && !added[h.value].empty()) order.push_back({ci, h});
      }
    // Each entry's material in the world, and that grown by the wall: cuts only take material
    // away, so bounds taken before the loop hold all through it.
    std::vector<std::optional<Box>> bounds(order.size()), reach(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (const std::optional<Box> local = bounds_of(added[order[k].second.value])) {
        bounds[k] = dd.cages[order[k].first].pose.apply(*local);
        reach[k] = bounds[k]->grown(gap);
      }
    }
    for (std::size_t k = 1; k < order.size(); ++k) {
      const auto [ck, hk] = order[k];
      const Transform inv = dd.cages[ck].pose.inverse();
      for (std::size_t m = 0; m < k; ++m) {
        const auto [cm, hm] = order[m];
        if (dd.cages[cm].part == dd.cages[ck].part) continue;  // one board: never two of it at one place
        if (!meet(bounds[k], reach[m])) continue;
        std::vector<Box> others;
        for (const AddedBox& a : added[hm.value]) others.push_back(inv.apply(dd.cages[cm].pose.apply(a.local)).grown(gap));
        for (const Box& other : others) cut_out(added[hk.value], other);
      }
    }
  }
  // Nor in the way of another part's added material as a design comes apart: a channel can
  // be cut through a part, not through another tenon. At each step of a design's disassembly,
  // where a leaving part's added material, moved along the step, meets a staying part's, the
  // one of a half joint the design does not use gives way (cut back to outside the other's
  // path); between two used (or two unused) ones, the leaving one does.
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    const std::size_t n = dd.cages.size();
    std::set<std::pair<std::size_t, std::uint32_t>> used;
    for (const PlannedJoint& j : plan.designs[di].joints) {
      used.insert({j.cage_a.value, j.half_a.value});
      used.insert({j.cage_b.value, j.half_b.value});
    }
    const std::vector<std::vector<std::pair<Box, JointRole>>> world = added_in_world(dd, halves_of, added);
    const Box all = design_extent(dd, world);
    const auto sweep = [&](const Box& b, Direction dir) { return swept_past(b, dir, all); };
    // Cuts `path` (world) out of the added material of half joint `h` on cage `c`.
    const auto clip = [&](std::size_t c, HalfJointId h, const Box& path) {
      cut_out(added[h.value], dd.cages[c].pose.inverse().apply(path));
    };
    // The world boxes holding the material of each half joint of each cage's part, and of the
    // whole part: cuts only take material away, so bounds taken now hold all through the design.
    const HalfBounds bounds = half_bounds(dd, halves_of, added);
    for (const RemovalStep& step : removal_steps(plan.designs[di].disassembly, n)) {
      const DisassemblyMove& m = *step.move;
      for (const std::size_t g : m.parts) {
        if (dd.cages[g].part.value >= halves_of.size() || !bounds.of_cage[g]) continue;
        const Box leaving_sweep = sweep(*bounds.of_cage[g], m.direction);
        for (const std::size_t st : step.staying) {
          if (dd.cages[st].part.value >= halves_of.size()) continue;
          // Nothing below happens when the leaving part's material, swept, misses the staying
          // part's box and material.
          if (!leaving_sweep.overlaps_interior(dd.cages[st].box) && !meet(leaving_sweep, bounds.of_cage[st]))
            continue;
          // A leaving tenon that would run into a staying part it is not in: a channel there
          // would cut that part through (and may open the mortises that hold it), so the
          // tenon gives way instead.
          const Box& host = dd.cages[st].box;
          const std::vector<HalfJointId>& leaving_halves = halves_of[dd.cages[g].part.value];
          const std::vector<HalfJointId>& staying_halves = halves_of[dd.cages[st].part.value];
          for (std::size_t ig = 0; ig < leaving_halves.size() && clip_leaving; ++ig) {
            const HalfJointId hg = leaving_halves[ig];
            // Nothing to cut back when the material's whole sweep misses the host.
            const std::optional<Box>& bg = bounds.of_half[g][ig];
            if (!bg || !sweep(*bg, m.direction).overlaps_interior(host)) continue;
            const std::vector<AddedBox> ag = added[hg.value];
            for (const AddedBox& a : ag) {
              const Box wa = dd.cages[g].pose.apply(a.local);
              if (wa.overlaps_interior(host) || !sweep(wa, m.direction).overlaps_interior(host)) continue;
              clip(g, hg, sweep(host, opposite(m.direction)));
            }
          }
          for (std::size_t ig = 0; ig < leaving_halves.size(); ++ig) {
            const std::optional<Box>& bg = bounds.of_half[g][ig];
            if (!bg) continue;
            const Box swept_g = sweep(*bg, m.direction);
            for (std::size_t is = 0; is < staying_halves.size(); ++is) {
              // No two boxes meet when the sweep of all of hg's material misses all of hs's.
              if (!meet(swept_g, bounds.of_half[st][is])) continue;
              const HalfJointId hg = leaving_halves[ig], hs = staying_halves[is];
              const bool ug = used.count({g, hg.value}) != 0, us = used.count({st, hs.value}) != 0;
              const bool clip_staying = ug && !us;
              // Work on copies: clip changes the lists.
              const std::vector<AddedBox> ag = added[hg.value], as = added[hs.value];
              for (const AddedBox& a : ag)
                for (const AddedBox& b : as) {
                  const Box wa = dd.cages[g].pose.apply(a.local), wb = dd.cages[st].pose.apply(b.local);
                  if (!sweep(wa, m.direction).overlaps_interior(wb)) continue;
                  if (clip_staying) clip(st, hs, sweep(wa, m.direction));
                  else clip(g, hg, sweep(wb, opposite(m.direction)));
                }
            }
          }
        }
      }
    }
  }
  return shaped;
}

// The later passes of part_cutters on `shaped` (taken by value: they change it).
std::vector<CutterSet> finish_cutters(const JointPlan& plan, ShapedMaterial shaped, Length clearance,
                                      const CutChoice& choice) {
  choice.cross_seen = 0;
  const Decomposition& d = plan.decomposition;
  std::vector<CutterSet>& cutters = shaped.cutters;
  std::vector<std::vector<AddedBox>>& added = shaped.added;
  const std::vector<std::vector<HalfJointId>>& halves_of = shaped.halves_of;
  const Length gap = wall_between_tenons(clearance);
  // Across designs too: a partner is one board, so the pocket it gets for a tenon in one
  // design is there in every design, and must not open the mortise that holds another part's
  // tenon in another design. Per partner, in its frame, the tenons entering it anywhere keep
  // the same wall apart; the one met later (design order, then cage order) gives way.
  {
    struct Entry {
      std::size_t design, cage_x, cage_y;
      HalfJointId half;
      Box in_host;
    };
    std::vector<std::vector<Entry>> per_host(d.parts.size());
    for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
      const DecomposedDesign& dd = d.designs[di];
      std::set<std::pair<std::size_t, std::size_t>> seen;
      for (const PlannedJoint& j : plan.designs[di].joints) {
        const std::size_t cs[2] = {j.cage_a.value, j.cage_b.value};
        for (int x = 0; x < 2; ++x) {
          const std::size_t cx = cs[x], cy = cs[1 - x];
          if (!seen.insert({cx, cy}).second) continue;
          const DecomposedCage& X = dd.cages[cx];
          const DecomposedCage& Y = dd.cages[cy];
          if (X.part.value >= halves_of.size() || Y.part.value >= per_host.size()) continue;
          const Transform to_y = Y.pose.inverse();
          const Box own_y{{0, 0, 0}, d.part(Y.part).size};
          for (const HalfJointId h : halves_of[X.part.value])
            for (const AddedBox& a : added[h.value]) {
              const Box b = to_y.apply(X.pose.apply(a.local));
              if (b.overlaps_interior(own_y)) per_host[Y.part.value].push_back({di, cx, cy, h, b});
            }
        }
      }
    }
    for (std::vector<Entry>& list : per_host)
      for (std::size_t k = 1; k < list.size(); ++k)
        for (std::size_t m = 0; m < k; ++m) {
          const Entry& ek = list[k];
          const Entry& em = list[m];
          if (ek.design == em.design) continue;  // within a design: done above
          const DecomposedDesign& dk = d.designs[ek.design];
          if (d.designs[em.design].cages[em.cage_x].part == dk.cages[ek.cage_x].part) continue;
          const Box o = em.in_host.grown(gap);
          if (!o.overlaps_interior(ek.in_host)) continue;
          // Tenons that share room in the partner (of parts taking each other's place in two
          // designs) share one pocket: nothing to keep apart.
          if (em.in_host.overlaps_interior(ek.in_host)) continue;
          const std::size_t id = choice.cross_seen++;
          if (id >= choice.cross.size() || !choice.cross[id]) continue;
          // o in the frame of ek's part: host frame -> world of ek's design -> ek's part.
          cut_out(added[ek.half.value], dk.cages[ek.cage_x].pose.inverse().apply(dk.cages[ek.cage_y].pose.apply(o)));
        }
  }
  for (const PlannedHalfJoint& h : plan.half_joints)
    for (const AddedBox& a : added[h.id.value])
      if (h.part.value < cutters.size()) cutters[h.part.value].add(h.id, CutterOp::Add, a.local, a.role);
  // The pockets. In every design a half joint carries all the material added to it by any of
  // its connections (the part is the same board everywhere), so at each connection the partner
  // gets a pocket for each of those boxes, not only for the ones this connection made: a pocket
  // receives every tenon it meets. Each pocket runs on, along the way the part leaves the
  // partner here, to the partner's side: a box added for another design's contact may sit
  // deeper in this partner than its own joint's, and must still slide out.
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    for (const PlannedJoint& j : plan.designs[di].joints) {
      const DecomposedCage* cage[2] = {&dd.cages.at(j.cage_a.value), &dd.cages.at(j.cage_b.value)};
      const HalfJointId half[2] = {j.half_a, j.half_b};
      for (int x = 0; x < 2; ++x) {
        const int y = 1 - x;
        const Transform to_y = cage[y]->pose.inverse();
        const Direction leaving = x == 0 ? j.free_of_a : opposite(j.free_of_a);
        const Box& host = cage[y]->box;
        // The host in x's part frame: boxes that miss it are not in this partner at all.
        const Box host_local = cage[x]->pose.inverse().apply(host);
        std::vector<const AddedBox*> entering;
        for (const HalfJointId hx : halves_of[cage[x]->part.value])
          for (const AddedBox& a : added[hx.value])
            if (a.local.overlaps_interior(host_local)) entering.push_back(&a);
        for (const AddedBox* ap : entering) {
          const AddedBox& a = *ap;
          Box swept = cage[x]->pose.apply(a.local);
          if (!pocket_for(swept, host, 0).is_proper()) continue;  // not in this partner at all
          const int ax = axis(leaving);
          if (sign(leaving) > 0) {
            swept.max[ax] = std::max(swept.max[ax], host.max[ax]);
          } else {
            swept.min[ax] = std::min(swept.min[ax], host.min[ax]);
          }
          const Box pocket = pocket_for(swept, host, clearance);
          if (pocket.is_proper())
            cutters[cage[y]->part.value].add(half[y], CutterOp::Remove, to_y.apply(pocket), a.pocket_role);
        }
      }
    }
  }
  // The ways out. The plan checks each step of a design's disassembly on the boxes; joint
  // material added to a part reaches outside its box, so a step can meet some that the plan
  // does not see: a tenon of a part that stays lies in the path of a leaving part (standing in
  // the box of a partner that leaves, or out in the open: the tenon of a half joint this design
  // does not use, e.g. a desk's tail on a board that is a cot's platform here, in the way of
  // the cot's rail sliding off that board); and a tenon of a leaving part, pulled out of its
  // partner, may run on into a third part. Each gets a channel: the tenon swept along the move
  // (relative to the part it would meet), grown by the clearance, within that part's box. For
  // the joint's own partner this is the pocket above. Without the channels for tenons in the
  // open, such designs lock solid once their joints are cut.
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    const std::size_t n = dd.cages.size();
    const std::vector<std::vector<std::pair<Box, JointRole>>> world = added_in_world(dd, halves_of, added);
    const Box all = design_extent(dd, world);
    const auto sweep = [&](const Box& b, Direction dir) { return swept_past(b, dir, all); };
    const auto channel = [&](const Box& path, std::size_t into, JointRole role) {
      const Box& host = dd.cages[into].box;
      if (!path.overlaps_interior(host)) return;
      const Box pocket = pocket_for(path, host, clearance);
      if (!pocket.is_proper()) return;
      const HalfJointId any = halves_of[dd.cages[into].part.value].empty() ? HalfJointId{} : halves_of[dd.cages[into].part.value].front();
      cutters[dd.cages[into].part.value].add(any, CutterOp::Remove, dd.cages[into].pose.inverse().apply(pocket), role);
    };
    // Per cage, the box holding its material, to skip pairs that cannot meet.
    const std::vector<std::optional<Box>> held = half_bounds(dd, halves_of, added).of_cage;
    const auto reaches = [&](std::size_t from, Direction dir, std::size_t into) {
      return held[from] && sweep(*held[from], dir).overlaps_interior(dd.cages[into].box);
    };
    for (const RemovalStep& step : removal_steps(plan.designs[di].disassembly, n)) {
      const DisassemblyMove& m = *step.move;
      for (const std::size_t s : step.staying) {
        for (const std::size_t g : m.parts) {
          // A staying tenon, met by a leaving part: relative to it, the tenon moves the other way.
          if (reaches(s, opposite(m.direction), g))
            for (const auto& [b, role] : world[s]) channel(sweep(b, opposite(m.direction)), g, role);
          // A leaving tenon, running into a part that stays.
          if (reaches(g, m.direction, s))
            for (const auto& [b, role] : world[g]) channel(sweep(b, m.direction), s, role);
        }
      }
    }
  }
  return std::move(shaped.cutters);
}

// Every part's cutters for one choice of swaps and cut-backs (see the header).
std::vector<CutterSet> part_cutters(const JointPlan& plan, const std::vector<JointCuts>& joints,
                                    const std::vector<char>& swap, Length clearance, const CutChoice& choice) {
  return finish_cutters(plan, shape_material(plan, joints, swap, clearance, choice.clip_leaving), clearance, choice);
}

// The adds and removes of one part's cutters, without repeats and boxes inside others.
void split_cutters(const std::vector<PartCutter>& cutters, std::vector<Box>& adds, std::vector<Box>& removes) {
  for (const PartCutter& c : cutters) (c.op == CutterOp::Add ? adds : removes).push_back(c.box);
  // Two half joints at one place (two instances of the part in one design) give the same
  // boxes twice, and a clearance-free pocket may lie inside a larger one; neither changes the
  // solid, but each would cost the mesh a Boolean operation.
  drop_covered(adds);
  drop_covered(removes);
}

// The exact box solids of parts by their cutters, remembered: build_part_solids weighs many
// choices that change the cutters of a few parts only, and each solid is a grid to paint.
class SolidCache {
 public:
  explicit SolidCache(const Decomposition& d) : d_(d), seen_(d.parts.size()) {}

  std::vector<BoxSolid> solids(const std::vector<CutterSet>& cutters) {
    std::vector<BoxSolid> out(d_.parts.size());
    for (std::size_t i = 0; i < d_.parts.size(); ++i) {
      // A solid depends on its cutters' operations and boxes, in order, alone.
      const std::vector<PartCutter>& list = cutters[i].list;
      const auto same_cuts = [&](const Entry& e) {
        return std::equal(e.cuts.begin(), e.cuts.end(), list.begin(), list.end(),
                          [](const std::pair<CutterOp, Box>& c, const PartCutter& p) { return c.first == p.op && c.second == p.box; });
      };
      std::vector<Entry>& seen = seen_[i];
      const auto hit = std::find_if(seen.begin(), seen.end(), same_cuts);
      if (hit != seen.end()) {
        out[i] = hit->solid;
        continue;
      }
      Entry key;
      for (const PartCutter& c : list) key.cuts.emplace_back(c.op, c.box);
      std::vector<Box> adds, removes;
      split_cutters(list, adds, removes);
      key.solid = make_box_solid(Box{{0, 0, 0}, d_.parts[i].size}, adds, removes);
      out[i] = key.solid;
      // A handful per part covers the choices weighed around the current one.
      if (seen.size() >= kPerPart) seen.erase(seen.begin());
      seen.push_back(std::move(key));
    }
    return out;
  }

 private:
  static constexpr std::size_t kPerPart = 8;
  struct Entry {
    std::vector<std::pair<CutterOp, Box>> cuts;
    BoxSolid solid;
  };
  const Decomposition& d_;
  std::vector<std::vector<Entry>> seen_;
};

std::vector<char> carries_added(const JointPlan& plan, const std::vector<CutterSet>& cutters) {
  std::vector<char> has_add(plan.half_joints.size(), 0);
  for (const CutterSet& set : cutters)
    for (const PartCutter& c : set.list)
      if (c.op == CutterOp::Add && c.half_joint.value < has_add.size()) has_add[c.half_joint.value] = 1;
  return has_add;
}

// Counts, per design, the pairs of placed parts whose solids overlap, into `report`; with a
// sentence each into `warnings` when given.
void find_collisions(const JointPlan& plan, const std::vector<BoxSolid>& solids, UndesirableReport& report,
                     std::vector<std::string>* warnings) {
  const Decomposition& d = plan.decomposition;
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    std::vector<BoxSolid> placed;
    placed.reserve(dd.cages.size());
    for (const DecomposedCage& c : dd.cages) placed.push_back(transformed(solids.at(c.part.value), c.pose));
    for (std::size_t a = 0; a < placed.size(); ++a)
      for (std::size_t b = a + 1; b < placed.size(); ++b) {
        if (!interiors_meet(placed[a], placed[b])) continue;
        const Int128 v = overlap_volume(placed[a], placed[b]);
        ++report.designs[di].collisions;
        if (warnings != nullptr)
          warnings->push_back("design '" + dd.design + "': " + instance_name(plan, di, a) + " and " +
                              instance_name(plan, di, b) + " overlap by " + mm3(v) +
                              " mm³ (joint material of one runs into the other where it has no pocket)");
      }
  }
}

// How many of the blockings the plan relies on the solids lose: at every planned joint, the
// part should be held by its partner along every direction but its free one; a move of a
// little more than the play of a pocket that meets nothing is a blocking lost (a channel or a
// cut-back tenon opened the way).
// Counting stops at `enough` (the caller only needs to know that there are that many).
// `only` (null: every design; else a flag per design) and `list` (may be null: count only)
// serve find_lost_blockings.
std::size_t lost_blockings(const JointPlan& plan, const std::vector<BoxSolid>& solids, Length clearance,
                           std::size_t enough = std::numeric_limits<std::size_t>::max(),
                           const std::vector<bool>* only = nullptr, std::vector<LostBlocking>* list = nullptr) {
  const Decomposition& d = plan.decomposition;
  const Length delta = 2 * clearance + 2;  // micrometres: the play of a pocket, and a little
  std::size_t lost = 0;
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size() && lost < enough; ++di) {
    if (only && (di >= only->size() || !(*only)[di])) continue;
    const DecomposedDesign& dd = d.designs[di];
    // Each cage's solid placed once, with its bounds: this runs for every choice
    // build_part_solids weighs.
    std::vector<BoxSolid> placed;
    std::vector<Box> bounds;
    placed.reserve(dd.cages.size());
    bounds.reserve(dd.cages.size());
    for (const DecomposedCage& c : dd.cages) {
      placed.push_back(transformed(solids.at(c.part.value), c.pose));
      bounds.push_back(placed.back().bounds());
    }
    std::vector<std::pair<Box, Box>> near;
    std::vector<Box> b_close;
    for (const PlannedJoint& j : plan.designs[di].joints) {
      if (lost >= enough) break;
      // The pairs of boxes, one of each part, that come within delta of each other: a shift by
      // delta can only make those meet, so the five directions are tried on them alone.
      const BoxSolid& a = placed.at(j.cage_a.value);
      const BoxSolid& b = placed.at(j.cage_b.value);
      near.clear();
      // Only boxes within delta of the other solid's bounds can be in such a pair.
      const Box a_reach = bounds.at(j.cage_a.value).grown(delta);
      const Box b_reach = bounds.at(j.cage_b.value).grown(delta);
      b_close.clear();
      for (const Box& y : b.boxes)
        if (y.overlaps_interior(a_reach)) b_close.push_back(y);
      for (const Box& x : a.boxes) {
        if (!x.overlaps_interior(b_reach)) continue;
        const Box reach = x.grown(delta);
        for (const Box& y : b_close)
          if (reach.overlaps_interior(y)) near.emplace_back(x, y);
      }
      for (int dir = 0; dir < 6; ++dir) {
        const Direction w = Direction(dir);
        if (w == j.free_of_a) continue;
        const Vec3i shift = unit(w) * delta;
        const bool held = std::any_of(near.begin(), near.end(), [&](const std::pair<Box, Box>& xy) {
          return xy.first.translated(shift).overlaps_interior(xy.second);
        });
        if (!held) {
          ++lost;
          if (list) list->push_back({di, static_cast<std::size_t>(&j - plan.designs[di].joints.data()), w});
        }
      }
    }
  }
  return lost;
}

}  // namespace

PartSolids build_part_solids(const JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                             const SolidOptions& options) {
  if (!(options.clearance >= 0) || !std::isfinite(options.clearance))
    throw std::invalid_argument("build_part_solids: clearance must be a length >= 0 mm");
  const Decomposition& d = plan.decomposition;
  PartSolids out;
  out.clearance = mm_to_units(options.clearance);
  const PlanFacts facts = facts_of(plan);

  std::map<std::string, const JointType*, std::less<>> types;
  for (const JointCatalogEntry& e : catalog)
    if (e.type != nullptr) types.emplace(e.name, e.type);

  // Every joint's cutters, once; and the swapped ones where the plain ones put added material
  // on a half joint whose face is exposed (on the floor or the outside) in a design that does
  // not use it.
  std::vector<JointCuts> joints;
  std::set<std::uint32_t> untyped;
  for (std::size_t di = 0; di < d.designs.size() && di < plan.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    for (const PlannedJoint& j : plan.designs[di].joints) {
      const DecomposedCage& ca = dd.cages.at(j.cage_a.value);
      const DecomposedCage& cb = dd.cages.at(j.cage_b.value);
      const PlannedHalfJoint& ha = plan.half_joints.at(j.half_a.value);
      const PlannedHalfJoint& hb = plan.half_joints.at(j.half_b.value);
      const std::string where = "design '" + dd.design + "': " + ca.label + " - " + cb.label + " (" + ha.label +
                                " - " + hb.label + ")";
      if (ha.type == "joint") {
        if (untyped.insert(ha.id.value).second)
          out.warnings.push_back(where + ": no joint type was planned for " + ha.label + "; no joint geometry cut");
        continue;
      }
      const auto it = types.find(ha.type);
      if (it == types.end())
        throw std::invalid_argument("build_part_solids: joint type '" + ha.type + "' of " + ha.label +
                                    " is not in the catalog");
      const JointType& type = *it->second;
      const auto ctx = make_joint_context(ca.box, cb.box);
      if (!ctx) {
        out.warnings.push_back(where + ": the cages are not in face contact; no joint geometry cut");
        continue;
      }
      JointCuts jc;
      jc.design = di;
      jc.joint = &j;
      jc.type = ha.type;
      try {
        jc.plain = type.cutters(*ctx, j.free_of_a);
      } catch (const std::invalid_argument& e) {
        out.warnings.push_back(where + ": " + e.what() + "; no joint geometry cut");
        continue;
      }
      for (const Cutter& c : jc.plain)
        if (c.op == CutterOp::Add && facts.exposure[(c.part == JointPart::A ? j.half_a : j.half_b).value] > kInner)
          jc.exposed = true;
      // Also where the type can swap at all: a tenon cut back where it would stand in a part
      // it has no joint with (another design) may hold better as the partner's.
      if (options.swap_ground_tenons) {
        try {
          jc.swapped = type.swapped_cutters(*ctx, j.free_of_a);
        } catch (const std::invalid_argument&) {
          jc.swapped.reset();
        }
      }
      joints.push_back(std::move(jc));
    }
  }

  // Which joints to swap: greedily, each move kept when it lowers the plan's penalty (tenons on
  // the floor, on the outside, and parts running into each other), judged on the exact box
  // solids, which are cheap; so a swap that takes a tenon off the floor but drives the
  // partner's tenon into a neighbour is not made. A half joint is only rid of its tenons when
  // every joint that adds to it swaps, so the first moves swap those together; then single
  // joints are toggled.
  std::vector<char> swap(joints.size(), 0);
  // Where a leaving tenon would run into a part that stays, either that part gets a channel or
  // the tenon is cut back; the plan's whole choice is the one that keeps more of the blockings
  // its joints rely on (channels on a tie).
  CutChoice cut;
  SolidCache solid_cache(d);
  {
    const auto lost_with = [&](const CutChoice& c) {
      return lost_blockings(plan, solid_cache.solids(part_cutters(plan, joints, swap, out.clearance, c)), out.clearance);
    };
    std::size_t best = lost_with(cut);
    CutChoice clip = cut;
    clip.clip_leaving = true;
    const std::size_t lost_clip = lost_with(clip);
    if (lost_clip < best) {
      best = lost_clip;
      cut = clip;
    }
    // Then each cross-design cut-back, kept only when it gives back a blocking (none is made,
    // an empty `cross`, when no blocking is lost). They change the later passes alone, so the
    // earlier ones are made once for all of them.
    if (best > 0) {
      const ShapedMaterial shaped = shape_material(plan, joints, swap, out.clearance, cut.clip_leaving);
      const auto lost_with_cross = [&](const CutChoice& c) {
        return lost_blockings(plan, solid_cache.solids(finish_cutters(plan, shaped, out.clearance, c)), out.clearance);
      };
      finish_cutters(plan, shaped, out.clearance, cut);  // counts the cut-backs there are (cut.cross_seen)
      const std::size_t n = std::min<std::size_t>(cut.cross_seen, 400);
      cut.cross.assign(n, 0);
      for (std::size_t i = 0; i < n && best > 0; ++i) {
        cut.cross[i] = 1;
        const std::size_t l = lost_with_cross(cut);
        if (l < best) best = l; else cut.cross[i] = 0;
      }
    }
  }
  // The penalty of a choice of swaps when it is below `bound`, else nothing. Its terms are
  // never negative, so it is summed cheapest first and given up as soon as the part summed
  // reaches the bound (floating-point sums only grow with their terms): most moves weighed
  // are worse, and need neither solids nor blockings to tell.
  const auto penalty_below = [&](const std::vector<char>& choice, double bound) -> std::optional<double> {
    const std::vector<CutterSet> cutters = part_cutters(plan, joints, choice, out.clearance, cut);
    UndesirableReport r = report_of(plan, facts, carries_added(plan, cutters), nullptr, nullptr);
    if (r.penalty() >= bound) return std::nullopt;
    const std::vector<BoxSolid> solids = solid_cache.solids(cutters);
    if (options.check_collisions) find_collisions(plan, solids, r, nullptr);
    const double base = r.penalty();
    if (base >= bound) return std::nullopt;
    // A swap must not give away a blocking the plan relies on; one that gives one back counts.
    // The fewest lost blockings that reach the bound:
    std::size_t enough = std::numeric_limits<std::size_t>::max();
    if (std::isfinite(bound)) {
      enough = static_cast<std::size_t>(std::max(0.0, std::ceil(bound - base)));
      while (enough > 0 && base + double(enough - 1) >= bound) --enough;
      while (base + double(enough) < bound) ++enough;
    }
    const std::size_t lost = lost_blockings(plan, solids, out.clearance, enough);
    if (lost >= enough) return std::nullopt;
    return base + double(lost);
  };
  if (options.swap_ground_tenons) {
    std::vector<std::vector<std::size_t>> moves;
    for (const PlannedHalfJoint& h : plan.half_joints) {
      if (facts.exposure[h.id.value] == kInner) continue;
      std::vector<std::size_t> group;
      for (std::size_t k = 0; k < joints.size(); ++k) {
        if (!joints[k].swapped) continue;
        for (const Cutter& c : joints[k].plain)
          if (c.op == CutterOp::Add && (c.part == JointPart::A ? joints[k].joint->half_a : joints[k].joint->half_b) == h.id) {
            group.push_back(k);
            break;
          }
      }
      if (group.size() > 1 && std::find(moves.begin(), moves.end(), group) == moves.end()) moves.push_back(group);
    }
    for (std::size_t k = 0; k < joints.size(); ++k)
      if (joints[k].swapped) moves.push_back({k});
    double best = *penalty_below(swap, std::numeric_limits<double>::infinity());
    for (int round = 0; round < 3; ++round) {
      bool changed = false;
      for (const std::vector<std::size_t>& move : moves) {
        // A group swaps all its joints (nothing to do when they all are); a single one toggles.
        std::vector<char> next = swap;
        if (move.size() == 1) {
          next[move[0]] ^= 1;
        } else {
          for (const std::size_t k : move) next[k] = 1;
          if (next == swap) continue;
        }
        if (const std::optional<double> p = penalty_below(next, best - 1e-9)) {
          best = *p;
          swap = std::move(next);
          changed = true;
        }
      }
      if (!changed) break;
    }
  }
  for (const char s : swap) out.swaps += s ? 1u : 0u;

  // Why an exposed tenon stayed, for the warnings.
  std::map<std::uint32_t, std::string> reason;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const JointCuts& jc = joints[k];
    if (!jc.exposed || swap[k]) continue;
    const DecomposedDesign& dd = d.designs[jc.design];
    const std::string at = dd.cages[jc.joint->cage_a.value].label + " - " + dd.cages[jc.joint->cage_b.value].label;
    std::string why;
    if (!options.swap_ground_tenons) {
      why = "swap_ground_tenons is off";
    } else if (!jc.swapped) {
      why = jc.type + " cannot swap its roles at " + at;
    } else {
      why = "swapping at " + at + " would not help: it moves the problem onto the partner or into a neighbour";
    }
    for (const Cutter& c : jc.plain)
      if (c.op == CutterOp::Add) {
        const HalfJointId h = c.part == JointPart::A ? jc.joint->half_a : jc.joint->half_b;
        if (facts.exposure[h.value] > kInner) reason.emplace(h.value, why);
      }
  }

  // The solids, one part at a time (independent, so in parallel when asked).
  const std::vector<CutterSet> cutters = part_cutters(plan, joints, swap, out.clearance, cut);
  out.parts.resize(d.parts.size());
  std::vector<SolidMeshReport> mesh_reports(d.parts.size());
  const auto make = [&](std::size_t i) {
    const DecompositionPart& p = d.parts[i];
    PartSolid& s = out.parts[i];
    s.part = p.id;
    s.name = p.name;
    s.size = p.size;
    s.cutters = cutters[i].list;
    std::vector<Box> adds, removes;
    split_cutters(s.cutters, adds, removes);
    const Box base{{0, 0, 0}, p.size};
    s.solid = make_box_solid(base, adds, removes);
    if (options.meshes) s.mesh = box_with_cutters(base, adds, removes, &mesh_reports[i]);
    if (options.on_part_built) options.on_part_built();
  };
  if (options.threads > 1 && d.parts.size() > 1) {
    tbb::task_arena arena(options.threads);
    arena.execute([&] { tbb::parallel_for(std::size_t{0}, d.parts.size(), make); });
  } else {
    for (std::size_t i = 0; i < d.parts.size(); ++i) make(i);
  }
  if (options.meshes) {
    for (std::size_t i = 0; i < out.parts.size(); ++i) {
      if (mesh_reports[i].nef_fallback)
        out.warnings.push_back(out.parts[i].name + ": corefinement refused its cutters; the mesh was made with Nef "
                               "polyhedra");
      if (!is_closed_manifold(out.parts[i].mesh))
        out.warnings.push_back(out.parts[i].name + ": its mesh is not a closed manifold (pieces of it touch along an "
                               "edge or at a corner)");
    }
  }

  out.undesirable = report_of(plan, facts, carries_added(plan, cutters), &out.warnings, &reason);
  if (options.check_collisions) {
    std::vector<BoxSolid> solids;
    solids.reserve(out.parts.size());
    for (const PartSolid& p : out.parts) solids.push_back(p.solid);
    find_collisions(plan, solids, out.undesirable, &out.warnings);
  }
  return out;
}

UndesirableReport score_undesirable(const JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                                    const SolidOptions& options) {
  SolidOptions o = options;
  o.meshes = false;
  return build_part_solids(plan, catalog, o).undesirable;
}

std::vector<LostBlocking> find_lost_blockings(const JointPlan& plan, const PartSolids& solids,
                                              const std::vector<bool>& designs) {
  std::vector<BoxSolid> boxes;
  boxes.reserve(solids.parts.size());
  for (const PartSolid& p : solids.parts) boxes.push_back(p.solid);
  std::vector<LostBlocking> out;
  lost_blockings(plan, boxes, solids.clearance, std::numeric_limits<std::size_t>::max(), &designs, &out);
  return out;
}

struct UndesirableEstimator::Facts {
  PlanFacts facts;
};

UndesirableEstimator::UndesirableEstimator(const Decomposition& d, const JointGraphModel& model,
                                           const std::vector<JointCatalogEntry>& catalog,
                                           std::span<const DirectionCode> codes)
    : roles_(d, model, catalog), reference_(make_joint_plan(d, model, codes, catalog)),
      facts_(std::make_unique<Facts>(Facts{facts_of(reference_)})) {}

UndesirableEstimator::~UndesirableEstimator() = default;

double UndesirableEstimator::penalty(std::span<const DirectionCode> codes) {
  const std::vector<JointRole>& roles = roles_.of(codes);
  std::vector<char> has_add(roles.size(), 0);
  for (std::size_t h = 0; h < roles.size(); ++h)
    has_add[h] = adds_material(roles[h]);
  return report_of(reference_, facts_->facts, has_add, nullptr, nullptr).penalty();
}

UndesirableReport score_undesirable(const JointPlan& plan) {
  const PlanFacts facts = facts_of(plan);
  std::vector<char> has_add(plan.half_joints.size(), 0);
  for (const PlannedHalfJoint& h : plan.half_joints)
    has_add[h.id.value] = adds_material(h.role);
  return report_of(plan, facts, has_add, nullptr, nullptr);
}

}  // namespace rif
