#include "rif/model/joint_plan.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/model/joint_type.hpp"

namespace rif {

std::optional<double> PlanSearchStats::figure(std::string_view name) const {
  for (const auto& [key, value] : figures)
    if (key == name) return value;
  return std::nullopt;
}

void PlanSearchStats::add_to_figure(std::string_view name, double amount) {
  for (auto& [key, value] : figures)
    if (key == name) {
      value += amount;
      return;
    }
  figures.emplace_back(std::string(name), amount);
}

std::string_view to_string(JointRole role) {
  switch (role) {
    case JointRole::Tenon: return "tenon";
    case JointRole::Mortise: return "mortise";
    case JointRole::Lap: return "lap";
    case JointRole::Tail: return "tail";
    case JointRole::Socket: return "socket";
    case JointRole::Other: return "other";
  }
  return "other";
}

namespace {

// The index of the subgraph solution that `codes` picks, or npos.
std::size_t solution_index(const JointSubgraph& sub, std::span<const DirectionCode> codes) {
  for (std::size_t s = 0; s < sub.solutions.size(); ++s) {
    bool same = true;
    for (std::size_t t = 0; t < sub.half_joints.size() && same; ++t)
      same = code_of(sub.solutions[s][t]) == codes[sub.half_joints[t].value];
    if (same) return s;
  }
  return static_cast<std::size_t>(-1);
}

}  // namespace

JointRoles::JointRoles(const Decomposition& d, const JointGraphModel& model,
                       const std::vector<JointCatalogEntry>& catalog)
    : d_(d), model_(model), catalog_(catalog) {
  std::size_t flat = 0;
  for (const auto& list : model.connections) {
    first_connection_.push_back(flat);
    flat += list.size();
  }
  context_.resize(flat);
  cache_.resize(flat * catalog.size() * 6);
  type_of_.assign(model.half_joints.size(), static_cast<std::size_t>(-1));
}

const JointRoles::Cached& JointRoles::cached(std::size_t flat, std::size_t design, const DesignConnection& c,
                                             std::size_t type, Direction wa) {
  Cached& e = cache_[(flat * catalog_.size() + type) * 6 + index(wa)];
  if (e.done) return e;
  e.done = true;
  if (!context_[flat]) {
    const DecomposedDesign& dd = d_.designs[design];
    context_[flat] = make_joint_context(dd.cages[c.cage_a.value].box, dd.cages[c.cage_b.value].box);
  }
  const std::optional<JointContext>& ctx = *context_[flat];
  if (!ctx) return e;
  const std::vector<Direction> free = catalog_[type].type->free_directions(*ctx);
  if (std::find(free.begin(), free.end(), wa) == free.end()) return e;
  for (const Cutter& cut : catalog_[type].type->cutters(*ctx, wa))
    if (cut.role != JointRole::Other) e.roles.emplace_back(cut.part, cut.role);
  return e;
}

const std::vector<JointRole>& JointRoles::of(std::span<const DirectionCode> codes) {
  // Types per subgraph: the catalog type the model says fits the chosen solution.
  for (const JointSubgraph& sub : model_.subgraphs) {
    const std::size_t s = solution_index(sub, codes);
    if (s == static_cast<std::size_t>(-1))
      throw std::invalid_argument("make_joint_plan: the directions of a subgraph are not one of its solutions (Eq. 3)");
    for (const HalfJointId h : sub.half_joints) type_of_[h.value] = sub.types.empty() ? type_of_[h.value] : sub.types[s];
  }
  roles_.assign(model_.half_joints.size(), JointRole::Other);
  has_role_.assign(model_.half_joints.size(), false);
  for (std::size_t di = 0; di < d_.designs.size() && di < model_.connections.size(); ++di) {
    const DecomposedDesign& dd = d_.designs[di];
    for (std::size_t ci = 0; ci < model_.connections[di].size(); ++ci) {
      const DesignConnection& c = model_.connections[di][ci];
      const std::size_t t = type_of_[c.half_a.value];
      if (t >= catalog_.size() || (has_role_[c.half_a.value] && has_role_[c.half_b.value])) continue;
      const Direction wa = dd.cages[c.cage_a.value].pose.rotation.apply(kAllDirections[static_cast<std::size_t>(codes[c.half_a.value])]);
      for (const auto& [part, role] : cached(first_connection_[di] + ci, di, c, t, wa).roles) {
        const HalfJointId h = part == JointPart::A ? c.half_a : c.half_b;
        if (has_role_[h.value]) continue;
        roles_[h.value] = role;
        has_role_[h.value] = true;
      }
    }
  }
  return roles_;
}

JointPlan make_joint_plan(Decomposition d, JointGraphModel model, std::span<const DirectionCode> codes,
                          const std::vector<JointCatalogEntry>& catalog) {
  if (codes.size() != model.half_joints.size())
    throw std::invalid_argument("make_joint_plan: " + std::to_string(codes.size()) + " directions for " +
                                std::to_string(model.half_joints.size()) + " half joints");
  for (std::size_t h = 0; h < codes.size(); ++h)
    if (codes[h] < 0 || codes[h] > 5)
      throw std::invalid_argument("make_joint_plan: half joint " + std::to_string(h) + " has no direction");
  JointPlan plan;
  plan.directions.reserve(codes.size());
  for (const DirectionCode c : codes) plan.directions.push_back(kAllDirections[static_cast<std::size_t>(c)]);

  JointRoles roles(d, model, catalog);
  const std::vector<JointRole>& role_of = roles.of(codes);
  const std::vector<std::size_t>& type_of = roles.types();

  std::vector<std::size_t> index_on_part(codes.size(), 0);
  for (const HalfJointInfo& info : model.half_joints) {
    PlannedHalfJoint p;
    p.id = info.id;
    p.part = info.part;
    p.label = "J" + std::to_string(info.part.value + 1) + "." + std::to_string(info.index + 1);
    p.face = info.face;
    p.location = info.location;
    p.free_direction = plan.directions[info.id.value];
    p.type = type_of[info.id.value] < catalog.size() ? catalog[type_of[info.id.value]].name : std::string("joint");
    p.designs = info.designs;
    p.role = role_of[info.id.value];
    plan.half_joints.push_back(std::move(p));
  }

  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    DesignPlan dp;
    dp.design = dd.design;
    std::map<std::uint32_t, int> instances;
    for (const DecomposedCage& c : dd.cages) {
      const std::string& base = d.part(c.part).name;
      const int seen = ++instances[c.part.value];
      dp.assembly.parts.push_back({seen == 1 ? base : base + "#" + std::to_string(seen), c.box});
    }
    dp.assembly.name = dd.design;
    for (const DesignConnection& c : model.connections[di]) {
      const Direction wa = dd.cages[c.cage_a.value].pose.rotation.apply(plan.directions[c.half_a.value]);
      const Direction wb = dd.cages[c.cage_b.value].pose.rotation.apply(plan.directions[c.half_b.value]);
      if (wb != opposite(wa))
        throw std::invalid_argument("make_joint_plan: " + dd.design + ": the directions at " +
                                    dd.cages[c.cage_a.value].label + " - " + dd.cages[c.cage_b.value].label +
                                    " break Eq. 3");
      dp.joints.push_back({c.cage_a, c.cage_b, c.half_a, c.half_b, wa});
      dp.assembly.joints.push_back({c.cage_a.value, c.cage_b.value, wa});
    }
    const BlockingGraphs g = blocking_graphs(dp.assembly);
    const InterlockingReport report = analyze_interlocking(g);
    for (const std::size_t k : report.keys.members()) {
      dp.keys.push_back(CageId(static_cast<CageId::value_type>(k)));
      dp.assembly.declared_keys.push_back(k);
    }
    dp.interlocking = report.interlocking && !dp.keys.empty();
    dp.disassembly = plan_disassembly(dp.assembly);
    plan.designs.push_back(std::move(dp));
  }
  std::size_t total = 0, most = 0;
  for (const DesignPlan& dp : plan.designs) {
    total += dp.keys.size();
    most = std::max(most, dp.keys.size());
  }
  plan.stats.total_keys = total;
  plan.stats.max_keys = most;
  plan.decomposition = std::move(d);
  plan.model = std::move(model);
  return plan;
}

std::vector<std::string> judge_joint_plan(const JointPlan& plan, std::size_t max_keys) {
  std::vector<std::string> problems;
  const Decomposition& d = plan.decomposition;
  if (plan.designs.size() != d.designs.size()) problems.push_back("the plan does not cover every design");
  for (std::size_t di = 0; di < plan.designs.size() && di < d.designs.size(); ++di) {
    const DesignPlan& dp = plan.designs[di];
    const DecomposedDesign& dd = d.designs[di];
    // Rebuilt from the half joints' directions, not from dp.joints, so that a plan whose stored
    // joints disagree with its own d_{i,j} is caught.
    Assembly a;
    a.name = dd.design;
    for (const DecomposedCage& c : dd.cages) a.parts.push_back({c.label, c.box});
    for (const DesignConnection& c : plan.model.connections[di]) {
      const Direction wa = dd.cages[c.cage_a.value].pose.rotation.apply(plan.directions.at(c.half_a.value));
      const Direction wb = dd.cages[c.cage_b.value].pose.rotation.apply(plan.directions.at(c.half_b.value));
      if (wb != opposite(wa)) {
        problems.push_back(dd.design + ": joint " + dd.cages[c.cage_a.value].label + " - " +
                           dd.cages[c.cage_b.value].label + " breaks Eq. 3");
        continue;
      }
      if (std::find(c.allowed.begin(), c.allowed.end(), wa) == c.allowed.end())
        problems.push_back(dd.design + ": joint " + dd.cages[c.cage_a.value].label + " - " +
                           dd.cages[c.cage_b.value].label + " slides along " + std::string(to_string(wa)) +
                           ", which no joint type allows there");
      a.joints.push_back({c.cage_a.value, c.cage_b.value, wa});
    }
    const BlockingGraphs g = blocking_graphs(a);
    const InterlockingReport report = analyze_interlocking(g);
    std::vector<CageId> keys;
    for (const std::size_t k : report.keys.members()) keys.push_back(CageId(static_cast<CageId::value_type>(k)));
    if (keys != dp.keys) problems.push_back(dd.design + ": the keys reported are not the analyzer's");
    if (keys.empty()) problems.push_back(dd.design + ": no key (locked solid)");
    if (keys.size() > max_keys)
      problems.push_back(dd.design + ": " + std::to_string(keys.size()) + " keys, more than " + std::to_string(max_keys));
    if (!report.interlocking) problems.push_back(dd.design + ": not interlocking with its keys");
    const DisassemblyPlan dis = plan_disassembly(a);
    if (dis.status != DisassemblyStatus::Disassembled)
      problems.push_back(dd.design + ": straight-line removal gets stuck (" + std::string(to_string(dis.status)) + ")");
  }
  return problems;
}

}  // namespace rif
