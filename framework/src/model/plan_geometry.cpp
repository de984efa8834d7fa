#include "rif/model/plan_geometry.hpp"

#include <algorithm>
#include <cstddef>


namespace rif {

GeometricInput geometric_input(const JointPlan& plan, const PartSolids& solids) {
  GeometricInput in;
  for (const PartSolid& p : solids.parts) {
    PartMeshReport r;
    r.part = p.name;
    r.file = "(in memory)";
    r.solid.file = r.file;
    r.solid.boxes = p.solid.boxes;
    r.solid.box_volume = p.solid.volume();
    r.solid.signed_volume_x6 = 6 * r.solid.box_volume;
    // Exact boxes by construction: there is no mesh whose surface could disagree.
    r.solid.closed = true;
    r.solid.volume_matches = true;
    r.ok = true;
    in.parts.push_back(std::move(r));
  }
  const Decomposition& d = plan.decomposition;
  for (std::size_t di = 0; di < plan.designs.size(); ++di) {
    const DesignPlan& dp = plan.designs[di];
    const DecomposedDesign& dd = d.designs[di];
    GeometricDesign g;
    g.name = dp.design;
    for (std::size_t c = 0; c < dd.cages.size(); ++c)
      g.placements.push_back({dd.cages[c].part.value, dp.assembly.parts[c].name, dd.cages[c].pose});
    for (const CageId k : dp.keys) g.keys.push_back(k.value);
    g.interlocking = dp.interlocking;
    g.has_steps = true;
    for (const DisassemblyMove& m : dp.disassembly.moves) {
      GeometricStep s;
      s.parts = m.parts;
      s.direction = m.direction;
      if (m.distance) s.distance = *m.distance;
      g.steps.push_back(std::move(s));
    }
    in.designs.push_back(std::move(g));
  }
  return in;
}

namespace {

// The design fails the check by its disassembly alone: solids, keys and verdict agree.
bool fails_by_disassembly_only(const DesignGeometricReport& d) {
  return !d.ok && d.overlaps.empty() && d.keys_match && d.interlocking == d.interlocking_claimed &&
         (!d.interlocking_claimed || d.interlocking_with_claimed_keys);
}

std::string findings(const GeometricReport& report) {
  std::string why;
  for (const DesignGeometricReport& dr : report.designs) {
    if (dr.ok) continue;
    why += (why.empty() ? "" : "; ") + dr.name + ": " +
           (dr.messages.empty() ? std::string("fails the geometric check") : dr.messages.front());
  }
  return why.empty() ? std::string("the part solids fail the geometric check") : why;
}

}  // namespace

PlanGeometryVerdict settle_plan_geometry(JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                                         const SolidOptions& options) {
  SolidOptions boxes_only = options;
  boxes_only.meshes = false;
  // Collisions are found by the check itself (overlaps), no need to count them twice.
  boxes_only.check_collisions = false;
  GeometricCheckOptions go;
  go.clearance_mm = options.clearance;
  PlanGeometryVerdict verdict;
  for (int round = 0;; ++round) {
    const PartSolids solids = build_part_solids(plan, catalog, boxes_only);
    const GeometricReport report = check_geometry(geometric_input(plan, solids), go);
    if (report.ok) return verdict;
    bool changed = false;
    for (std::size_t di = 0; di < report.designs.size() && round < 3; ++di) {
      if (!fails_by_disassembly_only(report.designs[di])) continue;
      const DecomposedDesign& dd = plan.decomposition.designs[di];
      std::vector<std::vector<Box>> placed;
      for (const DecomposedCage& c : dd.cages) placed.push_back(transformed(solids.parts.at(c.part.value).solid, c.pose).boxes);
      DisassemblyPlan replanned = plan_disassembly(placed, go.tolerance);
      if (replanned.status != DisassemblyStatus::Disassembled) continue;
      DisassemblyPlan& current = plan.designs[di].disassembly;
      bool same = replanned.moves.size() == current.moves.size();
      for (std::size_t m = 0; same && m < current.moves.size(); ++m)
        same = replanned.moves[m].parts == current.moves[m].parts &&
               replanned.moves[m].direction == current.moves[m].direction;
      if (same) continue;
      current = std::move(replanned);
      if (std::find(verdict.replanned.begin(), verdict.replanned.end(), plan.designs[di].design) == verdict.replanned.end())
        verdict.replanned.push_back(plan.designs[di].design);
      changed = true;
    }
    if (!changed) {
      verdict.problem = findings(report);
      std::vector<bool> failing(report.designs.size());
      for (std::size_t di = 0; di < report.designs.size(); ++di) failing[di] = !report.designs[di].ok;
      verdict.lost = find_lost_blockings(plan, solids, failing);
      return verdict;
    }
  }
}

std::optional<std::string> plan_geometry_problem(const JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                                                 const SolidOptions& options) {
  JointPlan copy = plan;
  return settle_plan_geometry(copy, catalog, options).problem;
}

}  // namespace rif
