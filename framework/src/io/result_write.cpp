#include "rif/io/result_write.hpp"

#include <cmath>

#include "rif/io/files.hpp"
#include "rif/io/units.hpp"

namespace rif::io {

namespace {

using json = nlohmann::ordered_json;

// Micrometres to mm, exactly representable for whole micrometres in a double.
double mm(Length v) { return static_cast<double>(v) / static_cast<double>(kUnitsPerMm); }
json mm3(const Vec3i& v) { return json::array({mm(v.x), mm(v.y), mm(v.z)}); }
json box_mm(const Box& b) { return json::array({mm3(b.min), mm3(b.max)}); }
json rotation(const Rotation& r) {
  json m = json::array();
  for (int row = 0; row < 3; ++row) m.push_back(json::array({r.at(row, 0), r.at(row, 1), r.at(row, 2)}));
  return m;
}
std::string dir(Direction d) { return std::string(to_string(d)); }
std::string short_type(const std::string& t) { return t.rfind("joints.", 0) == 0 ? t.substr(7) : t; }

}  // namespace

json result_json(const JointPlan& plan, const ResultInfo& info) {
  const Decomposition& d = plan.decomposition;
  json out;
  out["format"] = "rif-result/1";
  out["units"] = "mm";
  out["config"] = info.config;
  out["seed"] = info.seed;

  json parts = json::array();
  for (const DecompositionPart& p : d.parts) {
    json jp;
    jp["id"] = p.name;
    jp["size"] = mm3(p.size);
    if (p.id.value < info.part_meshes.size() && !info.part_meshes[p.id.value].empty())
      jp["mesh"] = info.part_meshes[p.id.value];
    json designs = json::array();
    for (const DesignId k : p.designs) designs.push_back(d.designs[k.value].design);
    jp["designs"] = designs;
    jp["extra"] = p.extra;
    json hj = json::array();
    for (const PlannedHalfJoint& h : plan.half_joints) {
      if (h.part != p.id) continue;
      json jh;
      jh["id"] = h.label;
      jh["type"] = short_type(h.type);
      jh["role"] = std::string(to_string(h.role));
      jh["face"] = dir(h.face);
      jh["free_direction"] = dir(h.free_direction);
      jh["region"] = box_mm(h.location);
      json used = json::array();
      for (const DesignId k : h.designs) used.push_back(d.designs[k.value].design);
      jh["designs"] = used;
      hj.push_back(std::move(jh));
    }
    jp["half_joints"] = hj;
    parts.push_back(std::move(jp));
  }
  out["parts"] = parts;

  json designs = json::array();
  for (std::size_t di = 0; di < plan.designs.size(); ++di) {
    const DesignPlan& dp = plan.designs[di];
    const DecomposedDesign& dd = d.designs[di];
    json jd;
    jd["name"] = dp.design;
    if (dd.certificate) jd["certificate"] = true;  // planned to certify a tiling; no part is made for it
    // Placement i is cage i; its name is the assembly's ("P3", or "P3#2" for a second one).
    std::vector<int> instances(d.parts.size(), 0);
    std::vector<bool> repeated(dd.cages.size(), false);
    for (const DecomposedCage& c : dd.cages) ++instances[c.part.value];
    json placements = json::array();
    for (std::size_t c = 0; c < dd.cages.size(); ++c) {
      const DecomposedCage& cage = dd.cages[c];
      json pl;
      pl["part"] = d.parts[cage.part.value].name;
      pl["name"] = dp.assembly.parts[c].name;
      pl["cage"] = cage.label;
      pl["rotation"] = rotation(cage.pose.rotation);
      pl["translation"] = mm3(cage.pose.translation);
      placements.push_back(std::move(pl));
      repeated[c] = instances[cage.part.value] > 1;
    }
    jd["placements"] = placements;
    json joints = json::array();
    for (const PlannedJoint& j : dp.joints) {
      json jj;
      jj["a"] = plan.half_joints[j.half_a.value].label;
      jj["b"] = plan.half_joints[j.half_b.value].label;
      if (repeated[j.cage_a.value]) jj["a_placement"] = j.cage_a.value;
      if (repeated[j.cage_b.value]) jj["b_placement"] = j.cage_b.value;
      jj["free_direction"] = dir(j.free_of_a);
      jj["type"] = short_type(plan.half_joints[j.half_a.value].type);
      joints.push_back(std::move(jj));
    }
    jd["joints"] = joints;
    json keys = json::array();
    for (const CageId k : dp.keys) keys.push_back(dp.assembly.parts[k.value].name);
    jd["keys"] = keys;
    jd["interlocking"] = dp.interlocking;
    json moves = json::array();
    for (const DisassemblyMove& m : dp.disassembly.moves) {
      json names = json::array();
      for (const std::size_t p : m.parts) names.push_back(dp.assembly.parts[p].name);
      moves.push_back(json{{"parts", names}, {"direction", dir(m.direction)}});
    }
    jd["disassembly"] = moves;
    jd["disassembly_status"] = std::string(to_string(dp.disassembly.status));
    json ligs = json::array();
    for (const LigGroup& g : dp.ligs) {
      json members = json::array();
      for (const CageId c : g.cages) members.push_back(dp.assembly.parts[c.value].name);
      json jg;
      jg["node"] = g.node;
      jg["parts"] = members;
      jg["key"] = dp.assembly.parts[g.key.value].name;
      jg["parent"] = g.parent;
      jg["immobilizes_parent"] = g.immobilizes_parent;
      ligs.push_back(std::move(jg));
    }
    jd["ligs"] = ligs;
    jd["stats"] = json{{"parts", dd.cages.size()}, {"joints", dp.joints.size()}, {"keys", dp.keys.size()}};
    designs.push_back(std::move(jd));
  }
  out["designs"] = designs;

  json tree = json::array();
  for (const TreeNode& n : plan.tree) {
    json parts_of = json::array(), designs_of = json::array();
    for (const PartId p : n.parts) parts_of.push_back(d.parts[p.value].name);
    for (const DesignId k : n.designs) designs_of.push_back(d.designs[k.value].design);
    tree.push_back(json{{"parts", parts_of}, {"designs", designs_of}, {"parent", n.parent}});
  }
  out["co_construction_tree"] = tree;

  json stats;
  stats["common_parts"] = d.parts.size();
  stats["half_joints"] = plan.half_joints.size();
  json seconds = json::object();
  for (const auto& t : info.timings) seconds[t.id] = t.seconds;
  stats["seconds"] = seconds;
  const PlanSearchStats& ps = plan.stats;
  json planning;
  planning["strategy"] = ps.strategy;
  planning["seconds"] = ps.seconds;
  planning["candidates"] = ps.candidates;
  planning["backtracks"] = ps.backtracks;
  planning["decomposition_rank"] = ps.decomposition_rank;
  planning["association_breaks"] = ps.association_breaks;
  planning["max_keys"] = ps.max_keys;
  planning["total_keys"] = ps.total_keys;
  planning["fewer_keys_impossible"] = ps.fewer_keys_impossible;
  planning["key_bound"] = ps.key_bound_note;
  json figures = json::object();
  for (const auto& [name, value] : ps.figures) figures[name] = value;
  planning["figures"] = figures;
  stats["planning"] = planning;
  out["stats"] = stats;
  return out;
}

void write_result_json(const std::string& path, const JointPlan& plan, const ResultInfo& info) {
  write_file_atomically(path, result_json(plan, info).dump(2) + "\n");
}

}  // namespace rif::io
