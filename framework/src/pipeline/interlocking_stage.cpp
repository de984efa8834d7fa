#include "rif/pipeline/interlocking_stage.hpp"

#include <chrono>
#include <sstream>

#include "rif/model/plan_geometry.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::pipeline {

std::vector<std::vector<std::uint8_t>> forbidden_masks(const Decomposition& d, const config::FunctionalStability& fs) {
  std::vector<std::vector<std::uint8_t>> out(d.designs.size());
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    for (const DecomposedCage& c : d.designs[di].cages) {
      std::uint8_t mask = 0;
      for (Direction dir : config::forbidden_directions(fs, d.designs[di].design, c.box, false))
        mask |= static_cast<std::uint8_t>(1U << index(dir));
      out[di].push_back(mask);
    }
  }
  return out;
}

PlanGeometryVerdict PlanningProblem::geometry_problem(std::span<const DirectionCode> codes) const {
  if (!geometry) return {};
  JointPlan plan = make_joint_plan(decomposition, model, codes, catalog);
  return settle_plan_geometry(plan, catalog, *geometry);
}

namespace {

// The solids the plan will get: those of the pipeline's exporters.meshes stage, whose options
// were checked by its schema when the pipeline was built (so only their presence is tested
// here); its defaults, which are SolidOptions', when it gives none or is not in the pipeline.
SolidOptions exported_solid_options(const config::ExperimentConfig& config) {
  SolidOptions so;
  for (const config::StageSpec& spec : config.pipeline) {
    if (spec.type != "exporters.meshes" || !spec.options || !spec.options.IsMap()) continue;
    if (const YAML::Node c = spec.options["clearance"]) so.clearance = c.as<double>();
    if (const YAML::Node s = spec.options["swap_ground_tenons"]) so.swap_ground_tenons = s.as<bool>();
    break;
  }
  return so;
}

}  // namespace

InterlockingStage::InterlockingStage(std::string full_name, std::size_t max_keys, std::vector<std::string> joints,
                                     bool geometry_check)
    : full_name_(std::move(full_name)),
      max_keys_(max_keys),
      joint_names_(std::move(joints)),
      geometry_check_(geometry_check) {}

std::vector<std::string> InterlockingStage::needs() const { return {Decomposition::kArtifact}; }
std::vector<std::string> InterlockingStage::provides() const { return {JointPlan::kArtifact}; }

void InterlockingStage::validate(const ValidationContext& check) const {
  if (joint_names_.empty())
    check.diags.error(check.spec.options_mark, check.path, "options.joints is empty; name at least one joints.* plugin");
  for (std::size_t i = 0; i < joint_names_.size(); ++i) {
    const std::string& name = joint_names_[i];
    const PluginInfo* info = check.registry.find(name);
    const std::string where = "options.joints[" + std::to_string(i) + "]";
    if (!info) {
      check.diags.error(check.spec.options_mark, check.path, where + ": " + check.registry.unknown_message(name));
    } else if (info->kind != PluginKind::Joint) {
      check.diags.error(check.spec.options_mark, check.path, where + ": " + name + " is not a joints.* plugin");
    }
    for (std::size_t j = 0; j < i; ++j)
      if (joint_names_[j] == name)
        check.diags.error(check.spec.options_mark, check.path, where + ": " + name + " is listed twice");
  }
}

std::shared_ptr<const PlanningProblem> InterlockingStage::make_problem(const Decomposition& d, std::size_t rank) const {
  auto p = std::make_shared<PlanningProblem>();
  p->decomposition = d;
  p->decomposition.alternatives.clear();  // a problem is one decomposition; the stage keeps the list
  // The bipartite correspondence graphs are the co-decomposition's working state, not part of
  // the result planned on; strategies copy problems often (association breaks), so they go.
  p->decomposition.pairs.clear();
  p->model = build_joint_graph(p->decomposition, catalog_.entries);
  p->catalog = catalog_.entries;
  p->stability = stability_;
  p->max_keys = max_keys_;
  p->decomposition_rank = rank;
  if (geometry_check_) p->geometry = solid_options_;
  PlanCheckOptions o;
  o.max_keys = max_keys_;
  o.forbidden = forbidden_masks(p->decomposition, stability_);
  o.keys_stay_put = stability_.keys_stay_put;
  p->checker = std::make_shared<const PlanChecker>(p->decomposition, p->model, std::move(o));
  return p;
}

void InterlockingStage::run(Context& ctx) {
  const auto start = std::chrono::steady_clock::now();
  // The catalog: each joints.* plugin with its default options.
  catalog_ = make_joint_catalog(ctx.registry(), joint_names_, full_name_, ctx.config().file);
  {
    config::Diagnostics diags;
    stability_ = config::load_functional_stability(ctx.config(), diags);
    diags.throw_if_any();
  }
  solid_options_ = exported_solid_options(ctx.config());

  const Decomposition& d = ctx.get<Decomposition>();
  PlanOutcome outcome = plan(make_problem(d, 0), ctx);
  if (outcome.codes.empty() || !outcome.problem)
    throw NoSolutionError(full_name_ + ": no plan found: " + (outcome.failure.empty() ? "search gave up" : outcome.failure));

  const PlanningProblem& p = *outcome.problem;
  JointPlan plan = make_joint_plan(p.decomposition, p.model, outcome.codes, p.catalog);
  plan.tree = std::move(outcome.tree);
  for (std::size_t di = 0; di < outcome.ligs.size() && di < plan.designs.size(); ++di)
    plan.designs[di].ligs = std::move(outcome.ligs[di]);
  const std::size_t max_keys = plan.stats.max_keys, total_keys = plan.stats.total_keys;
  plan.stats = std::move(outcome.stats);
  plan.stats.strategy = full_name_;
  plan.stats.decomposition_rank = p.decomposition_rank;
  plan.stats.max_keys = max_keys;
  plan.stats.total_keys = total_keys;
  plan.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The analyzer has the last word: a plan it rejects is a bug of the strategy, never output.
  const std::vector<std::string> problems = judge_joint_plan(plan, max_keys_);
  if (!problems.empty()) {
    std::ostringstream msg;
    msg << full_name_ << ": the analyzer rejects the plan:";
    for (const std::string& s : problems) msg << "\n  " << s;
    throw std::logic_error(msg.str());
  }
  // So do the part solids: a plan whose solids would fail `rif verify` is not a plan.
  if (geometry_check_ && !outcome.solids_hold) {
    const auto settle_start = std::chrono::steady_clock::now();
    const PlanGeometryVerdict v = settle_plan_geometry(plan, p.catalog, solid_options_);
    // Part of the stage's time, but geometry rather than joint planning: counted with the
    // strategy's own geometric tests so that the planning time can be told apart.
    const double settle_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - settle_start).count();
    plan.stats.add_to_figure("geometry_seconds", settle_seconds);
    plan.stats.add_to_figure("geometry_tests", 1);
    if (v.problem)
      throw NoSolutionError(full_name_ + ": the plan found is valid for the joint model, but its part solids fail the "
                                         "geometric check: " + *v.problem);
    for (const std::string& design : v.replanned)
      ctx.info(full_name_ + ": " + design +
               ": disassembly planned on the part solids (a step of the joint model's sequence runs into joint "
               "material)");
  }
  for (const DesignPlan& dp : plan.designs) {
    std::string keys;
    for (const CageId k : dp.keys) keys += (keys.empty() ? "" : ", ") + dp.assembly.parts[k.value].name;
    ctx.info(dp.design + ": " + std::to_string(dp.joints.size()) + " joints, keys " + keys);
  }
  ctx.put_value(std::move(plan));
}

}  // namespace rif::pipeline
