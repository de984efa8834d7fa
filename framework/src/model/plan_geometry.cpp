#include "rif/model/plan_geometry.hpp"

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

std::optional<std::string> plan_geometry_problem(const JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                                                 const SolidOptions& options) {
  SolidOptions boxes_only = options;
  boxes_only.meshes = false;
  // Collisions are found by the check itself (overlaps), no need to count them twice.
  boxes_only.check_collisions = false;
  const PartSolids solids = build_part_solids(plan, catalog, boxes_only);
  GeometricCheckOptions go;
  go.clearance_mm = options.clearance;
  const GeometricReport report = check_geometry(geometric_input(plan, solids), go);
  if (report.ok) return std::nullopt;
  std::string why;
  for (const DesignGeometricReport& dr : report.designs) {
    if (dr.ok) continue;
    why += (why.empty() ? "" : "; ") + dr.name + ": " +
           (dr.messages.empty() ? std::string("fails the geometric check") : dr.messages.front());
  }
  return why.empty() ? std::string("the part solids fail the geometric check") : why;
}

}  // namespace rif
