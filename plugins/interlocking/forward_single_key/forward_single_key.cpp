#include "forward_single_key.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <set>

#include "rif/model/substructures.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::interlocking {

namespace {

using Clock = std::chrono::steady_clock;

// Forward construction on one design: `built` grows cycle by cycle; after each step the
// union must interlock with `key` as its only key.
class Forward {
 public:
  Forward(const pipeline::PlanningProblem& p, const PlanChecker& one_key, std::size_t design,
          std::vector<DirectionCode>& codes, Clock::time_point deadline)
      : p_(p), checker_(one_key), design_(design), codes_(codes), deadline_(deadline) {
    for (const Substructure& s : find_substructures(p.decomposition, p.model, 4))
      for (const SubstructureInstance& in : s.instances)
        if (in.design.value == design) cycles_.push_back({in.cages, s.subgraphs});
    sub_of_.assign(p.model.half_joints.size(), 0);
    for (std::size_t sg = 0; sg < p.model.subgraphs.size(); ++sg)
      for (const HalfJointId h : p.model.subgraphs[sg].half_joints) sub_of_[h.value] = sg;
  }

  bool run() {
    const std::size_t n = p_.decomposition.designs[design_].cages.size();
    if (n <= 1) return complete();
    // Every cycle as the first LIG, every cage of it as the global key.
    for (std::size_t c = 0; c < cycles_.size(); ++c) {
      for (const CageId key : cycles_[c].cages) {
        if (Clock::now() > deadline_) return false;
        std::vector<CageId> built;
        if (extend(built, c, key)) return true;
      }
    }
    return false;
  }

 private:
  struct Cycle {
    std::vector<CageId> cages;
    std::vector<std::size_t> subgraphs;
  };

  bool assigned(std::size_t sg) const {
    return codes_[p_.model.subgraphs[sg].half_joints.front().value] != kUnassigned;
  }
  void assign(std::size_t sg, std::size_t s) { assign_solution(p_.model.subgraphs[sg], s, codes_); }
  void unassign(std::size_t sg) { clear_solution(p_.model.subgraphs[sg], codes_); }

  // Adds cycle c to `built` with joints that keep `key` the union's only key, then goes on.
  bool extend(std::vector<CageId>& built, std::size_t c, CageId key) {
    std::vector<CageId> next = built;
    for (const CageId x : cycles_[c].cages)
      if (std::find(next.begin(), next.end(), x) == next.end()) next.push_back(x);
    if (next.size() > 64) return false;
    std::vector<std::size_t> free;
    for (const std::size_t sg : cycles_[c].subgraphs)
      if (!assigned(sg)) free.push_back(sg);
    for (const std::size_t sg : free)
      if (p_.model.subgraphs[sg].solutions.empty()) return false;
    std::vector<std::size_t> at(free.size(), 0);
    const std::size_t key_at = static_cast<std::size_t>(std::find(next.begin(), next.end(), key) - next.begin());
    for (std::size_t tries = 0;; ++tries) {
      for (std::size_t f = 0; f < free.size(); ++f) assign(free[f], at[f]);
      const GroupCheck g = checker_.check_group(design_, next, codes_);
      if (g.complete && g.interlocking && g.keys == (std::uint64_t{1} << key_at) &&
          checker_.may_complete(design_, codes_) && grow(next, key))
        return true;
      for (const std::size_t sg : free) unassign(sg);
      std::size_t f = 0;
      while (f < free.size() && ++at[f] == p_.model.subgraphs[free[f]].solutions.size()) at[f++] = 0;
      if (f == free.size()) return false;
      if (tries % 64 == 63 && Clock::now() > deadline_) return false;
    }
  }

  // The next cycle: one that meets the built part and adds a cage to it.
  bool grow(std::vector<CageId>& built, CageId key) {
    const std::size_t n = p_.decomposition.designs[design_].cages.size();
    if (built.size() == n) return complete();
    for (std::size_t c = 0; c < cycles_.size(); ++c) {
      bool meets = false, adds = false;
      for (const CageId x : cycles_[c].cages) {
        const bool in = std::find(built.begin(), built.end(), x) != built.end();
        meets = meets || in;
        adds = adds || !in;
      }
      if (!meets || !adds) continue;
      if (extend(built, c, key)) return true;
      if (Clock::now() > deadline_) return false;
    }
    return false;  // cages no cycle reaches: the forward model cannot lock them
  }

  // Everything covered: the design's connections outside every cycle get directions too
  // (depth-first), and the design must pass with its one key.
  bool complete() {
    std::vector<std::size_t> open;
    for (const DesignConnection& c : p_.model.connections[design_]) {
      const std::size_t sg = sub_of_[c.half_a.value];
      if (!assigned(sg) && std::find(open.begin(), open.end(), sg) == open.end()) open.push_back(sg);
    }
    return complete_from(open, 0);
  }
  bool complete_from(const std::vector<std::size_t>& open, std::size_t i) {
    if (i == open.size()) return checker_.check_design(design_, codes_).verdict == PlanVerdict::Valid;
    for (std::size_t s = 0; s < p_.model.subgraphs[open[i]].solutions.size(); ++s) {
      assign(open[i], s);
      if (checker_.may_complete(design_, codes_) && complete_from(open, i + 1)) return true;
      if (Clock::now() > deadline_) break;
    }
    unassign(open[i]);
    return false;
  }

  const pipeline::PlanningProblem& p_;
  const PlanChecker& checker_;
  std::size_t design_;
  std::vector<DirectionCode>& codes_;
  Clock::time_point deadline_;
  std::vector<Cycle> cycles_;
  std::vector<std::size_t> sub_of_;
};

}  // namespace

ForwardSingleKey::ForwardSingleKey(Options options)
    : InterlockingStage("interlocking.forward_single_key", options.max_keys, options.joints, options.geometry_check),
      options_(std::move(options)) {}

const config::Schema<ForwardSingleKey::Options>& ForwardSingleKey::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("interlocking.forward_single_key options");
    pipeline::add_common_fields(s);
    s.field("time_budget", &Options::time_budget, "wall-clock budget, seconds, shared by all designs").gt(0);
    return s;
  }();
  return schema;
}

pipeline::PlanOutcome ForwardSingleKey::plan(std::shared_ptr<const pipeline::PlanningProblem> problem,
                                             pipeline::Context& ctx) const {
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.time_budget));
  pipeline::PlanOutcome out;
  out.stats.strategy = "interlocking.forward_single_key";
  PlanCheckOptions one = problem->checker->options();
  one.max_keys = 1;
  const PlanChecker one_key(problem->decomposition, problem->model, one);
  std::vector<DirectionCode> codes(problem->model.half_joints.size(), kUnassigned);
  for (std::size_t di = 0; di < problem->decomposition.designs.size(); ++di) {
    Forward f(*problem, one_key, di, codes, deadline);
    if (!f.run()) {
      out.failure = "forward single-key construction failed on design " + problem->decomposition.designs[di].design +
                    (Clock::now() > deadline ? " (time budget spent)" : " (no cycle order locks it with one key)") +
                    " after planning " + std::to_string(di) + " earlier design(s)";
      out.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      return out;
    }
    ctx.info("forward_single_key: " + problem->decomposition.designs[di].design + " planned with one key");
  }
  out.codes = std::move(codes);
  out.problem = problem;
  out.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace rif::plugins::interlocking

namespace rif::plugins {

void register_interlocking_forward_single_key(Registry& registry) {
  registry.add_plugin<interlocking::ForwardSingleKey>(
      PluginKind::Interlocking, "forward_single_key",
      "forward LIG construction with one global key (Fu et al. 2015), design by design, for comparison");
}

}  // namespace rif::plugins
