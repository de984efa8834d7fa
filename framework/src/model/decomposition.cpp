#include "rif/model/decomposition.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

namespace rif {

namespace {

// Volumes of furniture-sized boxes in cubic micrometres come close to the int64 range (2 m
// cubed is 8e18), so ratios of volumes are taken in double, where they need only be close.
double volume_of(const Vec3i& s) {
  if (s.x <= 0 || s.y <= 0 || s.z <= 0) return 0.0;
  return static_cast<double>(s.x) * static_cast<double>(s.y) * static_cast<double>(s.z);
}

Box intersect(const Box& a, const Box& b) {
  Box r;
  for (int ax = 0; ax < 3; ++ax) {
    r.min[ax] = std::max(a.min[ax], b.min[ax]);
    r.max[ax] = std::min(a.max[ax], b.max[ax]);
  }
  return r;
}

std::string design_ref(const DecomposedDesign& d) { return "design '" + d.design + "'"; }

std::string cage_ref(const DecomposedCage& c) { return "cage '" + c.label + "'"; }

}  // namespace

std::string_view to_string(UnmatchedReason reason) {
  switch (reason) {
    case UnmatchedReason::SizeTooDifferent:
      return "size_too_different";
    case UnmatchedReason::ResizeTooLarge:
      return "resize_too_large";
    case UnmatchedReason::BreaksSemantics:
      return "breaks_semantics";
    case UnmatchedReason::DifferentSubstructure:
      return "different_substructure";
    case UnmatchedReason::PartnersTaken:
      return "partners_taken";
    case UnmatchedReason::BreaksAlignment:
      return "breaks_alignment";
    case UnmatchedReason::NoOtherDesign:
      return "no_other_design";
  }
  return "unknown";
}

const DecomposedCage* DecomposedDesign::find(std::string_view label) const {
  for (const DecomposedCage& c : cages) {
    if (c.label == label) return &c;
  }
  return nullptr;
}

void DecomposedDesign::refresh_parts_graph() {
  std::vector<Box> boxes;
  boxes.reserve(cages.size());
  for (const DecomposedCage& c : cages) boxes.push_back(c.box);
  parts_graph = PartsGraph::from_boxes(boxes);
  for (const DecomposedCage& c : cages) parts_graph.set_part(c.id, c.part);
  weak_edges = parts_graph.edges_in_no_short_cycle();
}

const DecomposedDesign* Decomposition::find(std::string_view design) const {
  for (const DecomposedDesign& d : designs) {
    if (d.design == design) return &d;
  }
  return nullptr;
}

const DecompositionPart& Decomposition::part(PartId id) const {
  if (!id.valid() || id.value >= parts.size()) {
    throw std::out_of_range("decomposition: no part " + std::to_string(id.value));
  }
  return parts[id.value];
}

const DesignPairGraph* Decomposition::pair(DesignId a, DesignId b) const {
  if (b < a) std::swap(a, b);
  for (const DesignPairGraph& g : pairs) {
    if (g.left == a && g.right == b) return &g;
  }
  return nullptr;
}

double cage_similarity(const Vec3i& a, const Vec3i& b, std::array<int, 3>* perm) {
  static constexpr std::array<std::array<int, 3>, 6> kPerms = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  const double va = volume_of(a);
  const double vb = volume_of(b);
  double best = -1.0;
  for (const auto& p : kPerms) {
    double inter = 1.0;
    for (int ax = 0; ax < 3; ++ax) inter *= static_cast<double>(std::min(a[ax], b[p[ax]]));
    const double uni = va + vb - inter;
    const double s = uni > 0.0 ? inter / uni : 0.0;
    if (s > best) {
      best = s;
      if (perm) *perm = p;
    }
  }
  return best < 0.0 ? 0.0 : best;
}

double relative_change(const Box& box, const Box& reference) {
  const double vb = volume_of(box.size());
  const double vr = volume_of(reference.size());
  if (vb <= 0.0 || vr <= 0.0) return 1.0;
  const double inter = volume_of(intersect(box, reference).size());
  return 1.0 - inter / (vb + vr - inter);
}

std::vector<std::string> check_decomposition(const Decomposition& d, const CageSet& input, double alpha) {
  std::vector<std::string> problems;
  const auto problem = [&](std::string text) { problems.push_back(std::move(text)); };

  if (d.designs.size() != input.designs.size()) {
    problem("the decomposition has " + std::to_string(d.designs.size()) + " designs, the input " +
            std::to_string(input.designs.size()));
    return problems;
  }
  for (std::size_t p = 0; p < d.parts.size(); ++p) {
    if (d.parts[p].id.value != p) problem("part " + d.parts[p].name + " has id " + std::to_string(d.parts[p].id.value));
    const Vec3i s = d.parts[p].size;
    if (s.x <= 0 || s.y <= 0 || s.z <= 0) problem("part " + d.parts[p].name + " has an empty size");
  }

  // users[part] = designs using it, as found in the cages; compared with parts[].designs.
  std::vector<std::vector<DesignId>> users(d.parts.size());
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& design = d.designs[di];
    const DesignCages& in = input.designs[di];
    if (design.design != in.design) {
      problem("design " + std::to_string(di) + " is '" + design.design + "' but the input's is '" + in.design + "'");
      continue;
    }
    std::vector<char> part_seen(d.parts.size(), 0);
    for (std::size_t ci = 0; ci < design.cages.size(); ++ci) {
      const DecomposedCage& c = design.cages[ci];
      const std::string where = design_ref(design) + ": " + cage_ref(c);
      if (c.id.value != ci)
        problem(where + " has id " + std::to_string(c.id.value) + " at position " + std::to_string(ci));
      if (!c.box.is_proper()) problem(where + " has an improper box " + format_mm(c.box) + " mm");
      if (!c.part.valid() || c.part.value >= d.parts.size()) {
        problem(where + " is filled by no valid part");
        continue;
      }
      const DecompositionPart& part = d.parts[c.part.value];
      if (part_seen[c.part.value] && !part.tileable) problem(where + ": part " + part.name + " is used twice in the design");
      if (!part_seen[c.part.value]) users[c.part.value].push_back(DesignId(static_cast<DesignId::value_type>(di)));
      part_seen[c.part.value] = 1;
      const Box placed = c.pose.apply(Box{{0, 0, 0}, part.size});
      if (placed != c.box) {
        problem(where + ": part " + part.name + " of size " + format_mm(part.size) + " mm placed by its pose is " +
                format_mm(placed) + " mm, not the cage " + format_mm(c.box) + " mm");
      }
      if (std::find(c.candidate_poses.begin(), c.candidate_poses.end(), c.pose.rotation) == c.candidate_poses.end()) {
        problem(where + ": its pose is not among its candidate poses");
      }
      for (const Rotation& r : c.candidate_poses) {
        const Vec3i e = r.apply(Box{{0, 0, 0}, part.size}).size();
        if (e != c.box.size()) problem(where + ": a candidate pose does not map part " + part.name + " onto the cage");
      }
      if (!c.extra) {
        if (!c.origin.valid() || c.origin.value >= in.cages.size()) {
          problem(where + " comes from no input cage");
        }
        const double change = relative_change(c.box, c.reference);
        // The stored figure may be rounded in a file; the bound is judged on the boxes.
        if (change > alpha + 1e-9) {
          problem(where + " is resized by " + std::to_string(change * 100.0) +
                  "% (more than alpha = " + std::to_string(alpha * 100.0) + "%)");
        }
      }
    }
    for (std::size_t a = 0; a < design.cages.size(); ++a) {
      for (std::size_t b = a + 1; b < design.cages.size(); ++b) {
        if (design.cages[a].box.overlaps_interior(design.cages[b].box)) {
          problem(design_ref(design) + ": " + cage_ref(design.cages[b]) + " overlaps " + cage_ref(design.cages[a]));
        }
      }
    }
    // Contacts are kept at the level of the input cages: a cut cage keeps a contact when one of
    // its pieces still touches a piece of the other cage.
    for (const CageContact& contact : in.contacts) {
      bool kept = false;
      for (const DecomposedCage& ca : design.cages) {
        if (ca.extra || ca.origin != contact.a) continue;
        for (const DecomposedCage& cb : design.cages) {
          if (cb.extra || cb.origin != contact.b) continue;
          if (face_contact(ca.box, cb.box)) {
            kept = true;
            break;
          }
        }
        if (kept) break;
      }
      if (!kept) {
        problem(design_ref(design) + ": the contact between input cages '" + in.cage(contact.a).label + "' and '" +
                in.cage(contact.b).label + "' is lost");
      }
    }
  }
  for (std::size_t p = 0; p < d.parts.size(); ++p) {
    if (users[p] != d.parts[p].designs)
      problem("part " + d.parts[p].name + " lists other designs than the cages it fills");
    if (users[p].empty()) problem("part " + d.parts[p].name + " fills no cage");
  }

  for (const DesignPairGraph& g : d.pairs) {
    if (!g.left.valid() || !g.right.valid() || g.left.value >= d.designs.size() || g.right.value >= d.designs.size() ||
        !(g.left < g.right)) {
      problem("a pair graph joins invalid designs");
      continue;
    }
    const DecomposedDesign& l = d.designs[g.left.value];
    const DecomposedDesign& r = d.designs[g.right.value];
    const std::string where = "pair graph " + l.design + " - " + r.design;
    if (g.left_nodes.size() != l.cages.size() || g.right_nodes.size() != r.cages.size()) {
      problem(where + ": node lists do not match the cages");
      continue;
    }
    for (std::size_t a = 0; a < l.cages.size(); ++a) {
      for (std::size_t b = 0; b < r.cages.size(); ++b) {
        const bool same = l.cages[a].part == r.cages[b].part;
        const bool extra = l.cages[a].extra || r.cages[b].extra;
        if (extra) continue;
        const bool edge = g.graph.has_edge(g.left_nodes[a], g.right_nodes[b]);
        if (same && !edge)
          problem(where + ": no edge between " + cage_ref(l.cages[a]) + " and " + cage_ref(r.cages[b]));
        if (!same && edge)
          problem(where + ": an edge joins " + cage_ref(l.cages[a]) + " and " + cage_ref(r.cages[b]) +
                  " of different parts");
        if (edge) {
          const auto e = g.graph.edge(g.left_nodes[a], g.right_nodes[b]);
          const Vec3i ls = l.cages[a].box.size();
          const Vec3i mapped = e->rotation.apply(ls);
          const Vec3i abs_mapped{std::abs(mapped.x), std::abs(mapped.y), std::abs(mapped.z)};
          if (abs_mapped != r.cages[b].box.size())
            problem(where + ": the edge rotation of " + cage_ref(l.cages[a]) + " is wrong");
        }
      }
    }
  }
  return problems;
}

std::vector<JointLocation> joint_locations_of(const Decomposition& d, PartId part, double merge_iou) {
  struct Connection {
    Direction face;
    JointLocation::Use use;
  };
  // The part's contacts in (design, cage, neighbour) order, the order the greedy merge below
  // depends on.
  std::vector<Connection> connections;
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& design = d.designs[di];
    for (const DecomposedCage& c : design.cages) {
      if (c.part != part) continue;
      const Transform to_local = c.pose.inverse();
      for (const DecomposedCage& q : design.cages) {
        if (q.id == c.id) continue;
        const auto contact = face_contact(c.box, q.box);
        if (!contact) continue;
        connections.push_back(Connection{
            to_local.apply(contact->normal),
            {DesignId(static_cast<DesignId::value_type>(di)), c.id, q.id, q.part, to_local.apply(contact->rectangle)}});
      }
    }
  }
  std::vector<JointLocation> locations;
  // Greedy in a fixed order (design, cage, neighbour): each connection joins the first
  // location on its face that has no connection of its design yet and whose patch it overlaps
  // enough. Union-find would be order-free but could chain two connections of one design
  // together through a third, which one half joint cannot serve.
  for (const Connection& conn : connections) {
    const int flat = axis(conn.face);
    JointLocation* target = nullptr;
    for (JointLocation& loc : locations) {
      if (loc.face != conn.face) continue;
      const bool design_taken = std::any_of(loc.uses.begin(), loc.uses.end(),
                                            [&](const JointLocation::Use& u) { return u.design == conn.use.design; });
      if (design_taken) continue;
      if (patch_iou(loc.region, conn.use.region, flat) >= merge_iou) {
        target = &loc;
        break;
      }
    }
    if (target) {
      target->region = target->region.united(conn.use.region);
      target->uses.push_back(conn.use);
    } else {
      locations.push_back(JointLocation{conn.face, conn.use.region, {conn.use}});
    }
  }
  std::sort(locations.begin(), locations.end(), [](const JointLocation& a, const JointLocation& b) {
    if (a.face != b.face) return index(a.face) < index(b.face);
    return a.region < b.region;
  });
  return locations;
}

std::vector<std::vector<JointLocation>> joint_locations(const Decomposition& d, double merge_iou) {
  std::vector<std::vector<JointLocation>> out;
  out.reserve(d.parts.size());
  for (std::size_t p = 0; p < d.parts.size(); ++p)
    out.push_back(joint_locations_of(d, PartId(static_cast<PartId::value_type>(p)), merge_iou));
  return out;
}

Decomposition with_extra_parts(const Decomposition& d, std::size_t* added) {
  Decomposition out = d;
  out.alternatives.clear();
  out.pairs.clear();
  std::size_t inserted = 0;
  const std::size_t first_new = out.parts.size();
  for (std::size_t di = 0; di < out.designs.size(); ++di) {
    DecomposedDesign& dd = out.designs[di];
    const DesignId design(static_cast<DesignId::value_type>(di));
    bool changed = false;
    for (ExtraPartProposal& pr : dd.extra_parts) {
      if (pr.inserted || !pr.box.is_proper()) continue;
      const Vec3i extent = pr.box.size();
      // A new part of this size that this design does not use yet, else a new one.
      std::optional<PartId> part;
      for (std::size_t p = first_new; p < out.parts.size() && !part; ++p) {
        const DecompositionPart& candidate = out.parts[p];
        const bool used_here = std::find(candidate.designs.begin(), candidate.designs.end(), design) != candidate.designs.end();
        if (!used_here && cage_similarity(candidate.size, extent) >= 1.0 - 1e-12) part = candidate.id;
      }
      if (!part) {
        DecompositionPart np;
        np.id = PartId(static_cast<PartId::value_type>(out.parts.size()));
        np.name = "P" + std::to_string(out.parts.size() + 1);
        np.size = extent;
        np.extra = true;
        out.parts.push_back(np);
        part = np.id;
      } else {
        ++out.stats.correspondences;  // one more design shares this connector
      }
      DecompositionPart& dp = out.parts[part->value];
      dp.designs.push_back(design);
      std::sort(dp.designs.begin(), dp.designs.end());
      DecomposedCage c;
      c.id = CageId(static_cast<CageId::value_type>(dd.cages.size()));
      c.label = "extra." + dd.cages.at(pr.a.value).label + "." + dd.cages.at(pr.b.value).label;
      c.box = pr.box;
      c.reference = pr.box;
      c.part = dp.id;
      const Box local{{0, 0, 0}, dp.size};
      for (const Rotation& r : Rotation::all())
        if (r.apply(local).size() == extent) c.candidate_poses.push_back(r);
      const Box turned = c.candidate_poses.front().apply(local);
      c.pose = Transform{c.candidate_poses.front(), pr.box.min - turned.min};
      c.extra = true;
      pr.inserted = true;
      pr.cage = c.id;
      dd.cages.push_back(std::move(c));
      changed = true;
      ++inserted;
    }
    if (changed) dd.refresh_parts_graph();
  }
  if (inserted > 0) {
    const auto locations = joint_locations(out);
    for (std::size_t p = 0; p < out.parts.size(); ++p) out.parts[p].joints = locations[p];
    out.stats.common_parts = out.parts.size();
  }
  if (added != nullptr) *added = inserted;
  return out;
}

std::vector<std::string> lost_alignments(const Decomposition& d, const CageSet& input, const SemanticsSet& semantics) {
  std::vector<std::string> problems;
  const std::size_t n = std::min({d.designs.size(), input.designs.size(), semantics.designs.size()});
  for (std::size_t di = 0; di < n; ++di) {
    const DecomposedDesign& design = d.designs[di];
    const DesignCages& in = input.designs[di];
    // The face of input cage `c` on the side of `normal`: of the input box, or the extreme of
    // its pieces now (nullopt when it has none).
    const auto face_of = [&](CageId c, Direction normal, bool now) -> std::optional<Length> {
      const int ax = axis(normal);
      const bool high = sign(normal) > 0;
      if (!now) return high ? in.cage(c).box.max[ax] : in.cage(c).box.min[ax];
      std::optional<Length> at;
      for (const DecomposedCage& piece : design.cages) {
        if (piece.extra || piece.origin != c) continue;
        const Length f = high ? piece.box.max[ax] : piece.box.min[ax];
        at = at ? (high ? std::max(*at, f) : std::min(*at, f)) : f;
      }
      return at;
    };
    const auto judge = [&](const FacePlane& plane, const std::vector<CageId>& cages, const std::string& what) {
      std::optional<Length> before;
      std::optional<Length> after;
      bool was_flat = true;
      bool is_flat = true;
      std::string names;
      for (CageId c : cages) {
        const std::optional<Length> b = face_of(c, plane.normal, false);
        const std::optional<Length> a = face_of(c, plane.normal, true);
        if (before && b != before) was_flat = false;
        if (after && a != after) is_flat = false;
        before = before ? before : b;
        after = after ? after : a;
        names += (names.empty() ? "'" : ", '") + in.cage(c).label + "'";
      }
      if (was_flat && !is_flat) {
        problems.push_back(design_ref(design) + ": the " + what + " of " + names + " (" + plane.describe() +
                           ") is lost");
      }
    };
    const DesignSemantics& sem = semantics.designs[di];
    for (const Alignment& a : sem.alignments) judge(a.plane, a.cages, "alignment");
    for (const FlushContact& f : sem.flush_contacts) {
      for (const FacePlane& plane : f.planes) judge(plane, {f.a, f.b}, "flush plane");
    }
  }
  return problems;
}

std::size_t copies_needed(const Decomposition& d, PartId part) {
  std::size_t most = 0;
  for (const DecomposedDesign& design : d.designs) {
    if (design.certificate) continue;
    const auto n = static_cast<std::size_t>(std::count_if(design.cages.begin(), design.cages.end(),
                                                          [&](const DecomposedCage& c) { return c.part == part; }));
    most = std::max(most, n);
  }
  return most;
}

}  // namespace rif
