#include "co_construction.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <span>

#include "rif/analysis/plan_search.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/substructures.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::interlocking {

using Clock = std::chrono::steady_clock;
using pipeline::PlanningProblem;

namespace {
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

// The geometric acceptance test of complete plans (Options::geometry_check) with its tally over
// the whole planning. Each search takes its `accept` from here; a search in which the test
// rejects `limit` plans is cut short (counted as out of budget, not as a proof), since every
// test builds all the part solids.
struct GeometryGate {
  // Off: searches take plans by the joint model alone.
  bool enabled = false;
  std::size_t limit = 500;
  std::size_t tested = 0;
  std::size_t rejected = 0;
  double seconds = 0.0;
  std::string last_problem;
  // The last plan that passed as it was (no disassembly replanned on its solids).
  std::vector<DirectionCode> held;
  std::size_t rejected_in_search = 0;
  bool capped = false;
  // Learning from the solids (Options::learn_from_solids): a rejected plan's solids name the
  // blockings they lose (rif::LostBlocking); each becomes a correction of the joint model, an
  // extra free direction of that joint when its cage a takes that world direction (keyed by
  // design, the two cages' boxes and the direction, so that it carries over to other poses and
  // decompositions of the same cages). A search that learns something stops, and the next one
  // runs on the corrected model, which no longer counts on that blocking.
  bool learn = true;
  std::map<std::array<std::int64_t, 14>, std::uint8_t> corrections;
  std::size_t version = 0;       // bumped by every new correction
  bool learned_in_search = false;
  // The run's progress counters (may be null): complete plans judged, nodes of every search.
  pipeline::Progress* judged = nullptr;
  pipeline::Progress* nodes = nullptr;

  void start_search() {
    rejected_in_search = 0;
    capped = false;
    learned_in_search = false;
  }
  static std::array<std::int64_t, 14> key_of(const PlanningProblem& p, std::size_t design, const DesignConnection& c,
                                             int wa) {
    const Box& a = p.decomposition.designs[design].cages[c.cage_a.value].box;
    const Box& b = p.decomposition.designs[design].cages[c.cage_b.value].box;
    return {static_cast<std::int64_t>(design), a.min[0], a.min[1], a.min[2], a.max[0], a.max[1], a.max[2],
            b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2], wa};
  }
  // Counts searched nodes (PlanSearchOptions::on_nodes).
  std::function<void(std::size_t)> node_counter() const {
    if (!nodes) return {};
    return [counter = nodes](std::size_t n) { counter->advance(n); };
  }
  // Whether the search should end now (it learned a correction, or the cap was reached).
  std::function<bool()> stop_for() {
    return [this] { return capped || learned_in_search; };
  }
  // `p` with the corrections that apply to its connections in its checker (p itself when none
  // does). A problem searched this way proves nothing about the uncorrected model.
  std::shared_ptr<const PlanningProblem> corrected(const std::shared_ptr<const PlanningProblem>& p) const {
    if (corrections.empty()) return p;
    std::vector<std::vector<std::array<std::uint8_t, 6>>> extra(p->model.connections.size());
    bool any = false;
    for (std::size_t di = 0; di < p->model.connections.size(); ++di) {
      extra[di].assign(p->model.connections[di].size(), {});
      for (std::size_t ci = 0; ci < p->model.connections[di].size(); ++ci)
        for (int wa = 0; wa < 6; ++wa) {
          const auto it = corrections.find(key_of(*p, di, p->model.connections[di][ci], wa));
          if (it == corrections.end()) continue;
          extra[di][ci][static_cast<std::size_t>(wa)] = it->second;
          any = true;
        }
    }
    if (!any || extra == p->checker->options().extra_free) return p;
    auto out = std::make_shared<PlanningProblem>(*p);
    PlanCheckOptions o = p->checker->options();
    o.extra_free = std::move(extra);
    out->checker = std::make_shared<PlanChecker>(out->decomposition, out->model, o);
    out->uncorrected = p->uncorrected ? p->uncorrected : p->checker;
    return out;
  }
  // A plan of a corrected model must pass the uncorrected checker too, with the same keys
  // (result.json claims the uncorrected model's), before its solids are built.
  static bool plain_agrees(const PlanningProblem& p, std::span<const DirectionCode> codes) {
    if (!p.uncorrected) return true;
    for (std::size_t di = 0; di < p.checker->design_count(); ++di) {
      const DesignCheck plain = p.uncorrected->check_design(di, codes);
      if (plain.verdict != PlanVerdict::Valid || plain.keys != p.checker->check_design(di, codes).keys) return false;
    }
    return true;
  }
  // The acceptance for searches on `p`; empty when the problem has no geometric test.
  std::function<bool(std::span<const DirectionCode>)> accept_for(const PlanningProblem& p) {
    if (!enabled || !p.geometry) return {};
    return [this, &p](std::span<const DirectionCode> codes) {
      if (capped) return false;
      if (!plain_agrees(p, codes)) return false;
      const Clock::time_point t = Clock::now();
      const PlanGeometryVerdict v = p.geometry_problem(codes);
      seconds += since(t);
      ++tested;
      if (judged) judged->advance();
      if (!v.problem) {
        if (v.replanned.empty()) held.assign(codes.begin(), codes.end());
        return true;
      }
      ++rejected;
      last_problem = *v.problem;
      if (++rejected_in_search >= limit) capped = true;
      if (learn) {
        for (const LostBlocking& l : v.lost) {
          // The plan's joints are the model's connections, in order.
          const DirectionCode wa = p.checker->joint_direction(l.design, l.joint, codes);
          if (wa < 0) continue;
          std::uint8_t& mask = corrections[key_of(p, l.design, p.model.connections[l.design][l.joint], wa)];
          const std::uint8_t bit = static_cast<std::uint8_t>(1U << index(l.direction));
          if (mask & bit) continue;
          mask |= bit;
          ++version;
          learned_in_search = true;
        }
      }
      return false;
    };
  }
  // A search that the cap or a correction cut short proved nothing.
  void settle(PlanSearchStatus& status) const {
    if ((capped || learned_in_search) && status == PlanSearchStatus::Exhausted) status = PlanSearchStatus::Budget;
  }
};

namespace {

// One run of the tree-guided search on one problem.
struct Attempt {
  PlanSearchStatus status = PlanSearchStatus::Budget;
  std::vector<DirectionCode> codes;
  std::size_t candidates = 0;
  std::size_t backtracks = 0;
  // Nodes at which no choice formed an LIG in all their designs.
  std::size_t without_lig = 0;
  // Found (or exhausted) by the decisive-order search after the tree order's budget.
  bool by_fallback = false;
  // Cages of those nodes, with how often: where to break an association.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> trouble;
};

// The co-construction search: breadth-first over the tree's nodes, each node's still-free
// subgraphs enumerated together; choices that make the node an LIG in every design that has it
// come first, those with backward dependency before the others. Unless `strict_lig`, the other
// feasible choices follow, so the search stays complete: when it ends without a plan, none
// exists (a proof). Every choice must pass PlanChecker::may_complete, which is what keeps the
// search small.
class TreePlanner {
 public:
  TreePlanner(const PlanningProblem& p, const PlanChecker& checker, const CoConstruction::Options& o,
              Clock::time_point deadline)
      : p_(p), o_(o), deadline_(deadline), checker_(checker) {
    subs_ = find_substructures(p.decomposition, p.model, o.max_cycle);
    forest_ = build_co_construction_tree(p.decomposition, subs_);
    codes_.assign(p.model.half_joints.size(), kUnassigned);
    assigned_.assign(p.model.subgraphs.size(), false);
    key_of_.assign(forest_.nodes.size(), {});
    const std::vector<std::size_t> decisive = decisive_subgraph_order(p.model);
    rank_.assign(p.model.subgraphs.size(), 0);
    for (std::size_t r = 0; r < decisive.size(); ++r) rank_[decisive[r]] = r;
    designs_of_ = designs_of_subgraphs(p.model);
  }

  // The last test of every complete plan (GeometryGate); empty: none.
  void set_accept(std::function<bool(std::span<const DirectionCode>)> accept, std::function<bool()> stop = {},
                  std::function<void(std::size_t)> on_nodes = {}) {
    accept_ = std::move(accept);
    stop_ = std::move(stop);
    on_nodes_ = std::move(on_nodes);
  }

  const std::vector<Substructure>& substructures() const { return subs_; }
  const CoConstructionForest& forest() const { return forest_; }

  Attempt run() {
    Attempt a;
    attempt_ = &a;
    budget_hit_ = false;
    // Every state the search builds on passed every design, except perhaps the start: when the
    // start fails a design, every design is re-checked at every candidate.
    std::vector<std::size_t> all(checker_.design_count());
    for (std::size_t di = 0; di < all.size(); ++di) all[di] = di;
    start_feasible_ = feasible(all);
    const bool ok = plan_node(0);
    a.status = ok ? PlanSearchStatus::Found : (budget_hit_ ? PlanSearchStatus::Budget : PlanSearchStatus::Exhausted);
    if (ok) a.codes = codes_;
    attempt_ = nullptr;
    return a;
  }

  // The LIGs each design's plan forms, for the plan's output: every tree node whose instance
  // interlocks with one local key under `codes`.
  std::vector<std::vector<LigGroup>> describe(std::span<const DirectionCode> codes) const {
    std::vector<std::vector<LigGroup>> out(p_.decomposition.designs.size());
    std::map<std::pair<std::size_t, std::uint32_t>, int> where;  // (node, design) -> group
    for (std::size_t i = 0; i < forest_.nodes.size(); ++i) {
      const Substructure& s = subs_[forest_.nodes[i].substructure];
      for (const SubstructureInstance& in : s.instances) {
        const std::optional<CageId> key = local_key(in.design.value, in.cages, codes);
        if (!key) continue;
        LigGroup lig;
        lig.node = i;
        lig.cages = in.cages;
        lig.key = *key;
        const int parent = forest_.nodes[i].parent;
        if (parent >= 0) {
          const auto it = where.find({static_cast<std::size_t>(parent), in.design.value});
          if (it != where.end()) {
            lig.parent = it->second;
            const LigGroup& pg = out[in.design.value][static_cast<std::size_t>(it->second)];
            lig.immobilizes_parent = immobilizes(in.design.value, pg.cages, pg.key, in.cages, codes);
          }
        }
        where[{i, in.design.value}] = static_cast<int>(out[in.design.value].size());
        out[in.design.value].push_back(std::move(lig));
      }
    }
    return out;
  }

  std::vector<TreeNode> tree() const {
    std::vector<TreeNode> out;
    for (const CoConstructionNode& n : forest_.nodes) {
      TreeNode t;
      t.parts = subs_[n.substructure].parts;
      for (const SubstructureInstance& in : subs_[n.substructure].instances) t.designs.push_back(in.design);
      t.parent = n.parent;
      out.push_back(std::move(t));
    }
    return out;
  }

 private:
  bool out_of_time() {
    if (Clock::now() > deadline_ || (o_.tree_candidates && attempt_ && attempt_->candidates > o_.tree_candidates) ||
        (stop_ && stop_()))
      budget_hit_ = true;
    return budget_hit_;
  }

  // The local key of `cages` under `codes` when they form a local interlocking group (all
  // their connections assigned, interlocking with exactly one key); nullopt otherwise.
  std::optional<CageId> local_key(std::uint32_t design, const std::vector<CageId>& cages,
                                  std::span<const DirectionCode> codes) const {
    const GroupCheck g = checker_.check_group(design, cages, codes);
    if (!g.complete || !g.interlocking || std::popcount(g.keys) != 1) return std::nullopt;
    return cages[static_cast<std::size_t>(std::countr_zero(g.keys))];
  }

  // Whether the child's joints immobilize the parent's local key: in the union of the two
  // groups, the key can no longer move alone.
  bool immobilizes(std::uint32_t design, const std::vector<CageId>& parent_cages, CageId parent_key,
                   const std::vector<CageId>& child_cages, std::span<const DirectionCode> codes) const {
    std::vector<CageId> both = parent_cages;
    for (const CageId c : child_cages)
      if (std::find(both.begin(), both.end(), c) == both.end()) both.push_back(c);
    if (both.size() > 64) return false;
    const GroupCheck g = checker_.check_group(design, both, codes);
    if (!g.complete) return false;
    const std::size_t at = static_cast<std::size_t>(std::find(both.begin(), both.end(), parent_key) - both.begin());
    return ((g.keys >> at) & 1U) == 0;
  }

  void assign(std::size_t sg, std::size_t solution) {
    assign_solution(p_.model.subgraphs[sg], solution, codes_);
    assigned_[sg] = true;
  }
  void unassign(std::size_t sg) {
    clear_solution(p_.model.subgraphs[sg], codes_);
    assigned_[sg] = false;
  }

  bool feasible(std::span<const std::size_t> designs) const {
    for (const std::size_t di : designs)
      if (!checker_.may_complete(di, codes_)) return false;
    return true;
  }

  // The designs to re-check after assigning `subgraphs` on a state that passed every design:
  // those the subgraphs touch (the others' verdicts cannot change), increasing.
  std::vector<std::size_t> touched_by(std::span<const std::size_t> subgraphs) const {
    std::vector<bool> hit(checker_.design_count(), !start_feasible_);
    for (const std::size_t sg : subgraphs)
      for (const std::size_t di : designs_of_[sg]) hit[di] = true;
    std::vector<std::size_t> out;
    for (std::size_t di = 0; di < hit.size(); ++di)
      if (hit[di]) out.push_back(di);
    return out;
  }

  // A feasible choice at one node and how good it is for the paper's constraints.
  struct Choice {
    std::vector<std::size_t> solutions;
    bool lig = false;            // an LIG in every design that has the node
    std::size_t ligs = 0;        // designs where it is an LIG
    std::size_t dependent = 0;   // designs where it immobilizes the parent's local key
  };

  // LIG status of node i under the current codes; `keys` gets the local key per instance
  // (invalid where it is no LIG).
  void evaluate(std::size_t i, Choice& c, std::vector<CageId>& keys) const {
    const CoConstructionNode& node = forest_.nodes[i];
    const Substructure& s = subs_[node.substructure];
    keys.assign(s.instances.size(), CageId());
    c.ligs = 0;
    c.dependent = 0;
    for (std::size_t u = 0; u < s.instances.size(); ++u) {
      const SubstructureInstance& in = s.instances[u];
      const std::optional<CageId> key = local_key(in.design.value, in.cages, codes_);
      if (!key) continue;
      ++c.ligs;
      keys[u] = *key;
    }
    c.lig = c.ligs == s.instances.size();
    if (!c.lig || node.parent < 0 || o_.dependency == "off") return;
    const std::size_t parent = static_cast<std::size_t>(node.parent);
    const Substructure& ps = subs_[forest_.nodes[parent].substructure];
    for (std::size_t u = 0; u < s.instances.size(); ++u) {
      for (std::size_t v = 0; v < ps.instances.size(); ++v) {
        if (ps.instances[v].design != s.instances[u].design || !key_of_[parent].size() || !key_of_[parent][v].valid())
          continue;
        if (immobilizes(s.instances[u].design.value, ps.instances[v].cages, key_of_[parent][v], s.instances[u].cages,
                        codes_))
          ++c.dependent;
      }
    }
  }

  bool plan_node(std::size_t i) {
    if (i == forest_.nodes.size()) return complete_rest();
    if (out_of_time()) return false;
    const Substructure& s = subs_[forest_.nodes[i].substructure];
    // The node's free subgraphs, decisive ones first; those beyond the choice cap are left to
    // later nodes or to the completion (deferred, never dropped, so the search stays complete).
    std::vector<std::size_t> free;
    for (const std::size_t sg : s.subgraphs)
      if (!assigned_[sg]) free.push_back(sg);
    std::sort(free.begin(), free.end(), [&](std::size_t a, std::size_t b) { return rank_[a] < rank_[b]; });
    std::size_t product = 1, keep = 0;
    for (; keep < free.size(); ++keep) {
      const std::size_t m = p_.model.subgraphs[free[keep]].solutions.size();
      if (m == 0) return false;  // no direction at all: nothing below can work
      if (keep > 0 && product * m > o_.node_choices) break;
      product *= m;
    }
    free.resize(keep);

    std::vector<Choice> choices;
    std::vector<std::size_t> at(free.size(), 0);
    std::vector<CageId> keys;
    const std::vector<std::size_t> recheck = touched_by(free);
    for (std::size_t n = 0;; ++n) {
      ++attempt_->candidates;
      if (on_nodes_) on_nodes_(1);
      for (std::size_t f = 0; f < free.size(); ++f) assign(free[f], at[f]);
      if (feasible(recheck)) {
        Choice c;
        c.solutions = at;
        evaluate(i, c, keys);
        const bool keep_it = c.lig ? (o_.dependency != "require" || c.dependent > 0 || forest_.nodes[i].parent < 0)
                                   : !o_.strict_lig;
        if (keep_it) choices.push_back(std::move(c));
      }
      for (const std::size_t sg : free) unassign(sg);
      std::size_t f = 0;
      while (f < free.size() && ++at[f] == p_.model.subgraphs[free[f]].solutions.size()) at[f++] = 0;
      if (f == free.size()) break;
      if (n % 256 == 255 && out_of_time()) return false;
    }
    // LIG in every design first, with backward dependency before without; then choices that
    // make LIGs in fewer designs.
    std::stable_sort(choices.begin(), choices.end(), [](const Choice& a, const Choice& b) {
      if (a.lig != b.lig) return a.lig;
      if (a.dependent != b.dependent) return a.dependent > b.dependent;
      return a.ligs > b.ligs;
    });
    if (choices.empty() || !choices.front().lig) {
      ++attempt_->without_lig;
      for (const SubstructureInstance& in : s.instances)
        for (const CageId c : in.cages) ++attempt_->trouble[{in.design.value, c.value}];
    }
    if (choices.empty() && o_.strict_lig) {
      // The paper's rule with nothing that forms an LIG: pass the node over.
      key_of_[i].clear();
      return plan_node(i + 1);
    }
    for (const Choice& c : choices) {
      for (std::size_t f = 0; f < free.size(); ++f) assign(free[f], c.solutions[f]);
      Choice again;
      evaluate(i, again, key_of_[i]);
      if (plan_node(i + 1)) return true;
      key_of_[i].clear();
      for (const std::size_t sg : free) unassign(sg);
      ++attempt_->backtracks;
      if (out_of_time()) return false;
    }
    return false;
  }

  bool complete_rest() {
    PlanSearchOptions so;
    so.seconds = std::max(0.0001, std::chrono::duration<double>(deadline_ - Clock::now()).count());
    so.accept = accept_;
    so.stop = stop_;
    so.on_nodes = on_nodes_;
    const PlanSearchResult r = exhaustive_plan_search(p_.model, checker_, so, codes_);
    attempt_->candidates += r.nodes;
    if (r.status == PlanSearchStatus::Budget) budget_hit_ = true;
    if (r.status != PlanSearchStatus::Found) return false;
    codes_ = r.codes;
    return true;
  }

  const PlanningProblem& p_;
  const CoConstruction::Options& o_;
  Clock::time_point deadline_;
  const PlanChecker& checker_;
  std::vector<Substructure> subs_;
  CoConstructionForest forest_;
  std::vector<DirectionCode> codes_;
  std::vector<bool> assigned_;
  std::vector<std::size_t> rank_;            // subgraph -> position in the decisive order
  std::vector<std::vector<std::size_t>> designs_of_;  // subgraph -> the designs it touches
  bool start_feasible_ = true;               // the start of run() passed every design
  std::vector<std::vector<CageId>> key_of_;  // per node: its local key per instance, when formed
  Attempt* attempt_ = nullptr;
  bool budget_hit_ = false;
  std::function<bool(std::span<const DirectionCode>)> accept_;
  std::function<bool()> stop_;
  std::function<void(std::size_t)> on_nodes_;
};

// The tree order, then, past its candidate budget and while time remains, the decisive order
// exhaustively (at most `fallback_nodes` nodes; 0: no limit), which keeps the search complete:
// an Exhausted result from either is a proof.
// Complete plans pass `gate`'s geometric test for `problem` too.
Attempt tree_then_decisive(TreePlanner& planner, const PlanningProblem& problem, const PlanChecker& checker,
                           Clock::time_point deadline, std::size_t fallback_nodes, GeometryGate& gate) {
  gate.start_search();
  planner.set_accept(gate.accept_for(problem), gate.stop_for(), gate.node_counter());
  Attempt a = planner.run();
  if (a.status != PlanSearchStatus::Budget || Clock::now() >= deadline) {
    gate.settle(a.status);
    return a;
  }
  PlanSearchOptions so;
  so.seconds = std::max(0.001, std::chrono::duration<double>(deadline - Clock::now()).count());
  so.max_nodes = fallback_nodes;
  so.accept = gate.accept_for(problem);
  so.stop = gate.stop_for();
  so.on_nodes = gate.node_counter();
  const PlanSearchResult r = exhaustive_plan_search(problem.model, checker, so);
  a.candidates += r.nodes;
  a.status = r.status;
  a.codes = r.codes;
  a.by_fallback = true;
  gate.settle(a.status);
  return a;
}

// The pose of cage `c` (filled by a part of extent `size`) turned by a symmetry S of the part's
// box, the cage staying where it is.
Transform turned_pose(const DecomposedCage& c, const Vec3i& size, const Rotation& s) {
  const Rotation r = c.pose.rotation * s;
  const Box rotated = r.apply(Box{{0, 0, 0}, size});
  return Transform{r, c.box.min - rotated.min};
}

// The decomposition with one part instance turned by a symmetry S of its box (its cage stays
// where it is), and that part's half joints recomputed: breaking the orientation association.
Decomposition flip_instance(const Decomposition& d, std::uint32_t design, std::uint32_t cage, const Rotation& s) {
  Decomposition out = d;
  DecomposedCage& c = out.designs[design].cages[cage];
  c.pose = turned_pose(c, out.parts[c.part.value].size, s);
  out.parts[c.part.value].joints = joint_locations_of(out, c.part);
  return out;
}

// The search-space figures the same flip would give, without copying the decomposition or
// building the flipped model: `work` (equal to the scorer's decomposition) is turned in place,
// scored, and turned back.
PoseChangeScore score_flip(const PoseChangeScorer& scorer, Decomposition& work, std::uint32_t design,
                           std::uint32_t cage, const Rotation& s) {
  DecomposedCage& c = work.designs[design].cages[cage];
  const Transform kept = c.pose;
  c.pose = turned_pose(c, work.parts[c.part.value].size, s);
  const PoseChangeScore score = scorer.score(work, c.part);
  c.pose = kept;
  return score;
}

// One candidate association break and its figures.
struct ScoredFlip {
  std::uint32_t design = 0, cage = 0;
  Rotation symmetry;
  PoseChangeScore score;
};

// The symmetries of a part's box other than the identity (the model lists the identity first):
// the turns that keep the part in its cage, i.e. the ways to break its association.
std::vector<Rotation> flips_of(const PlanningProblem& p, PartId part) {
  const std::vector<Rotation>& all = p.model.parts[part.value].symmetries;
  return all.empty() ? std::vector<Rotation>{} : std::vector<Rotation>(all.begin() + 1, all.end());
}

// The figures of every candidate break (design, cage, symmetry), in the order given, on the
// half-joint model alone (one copy of the decomposition, which score_flip turns in place and
// back). Scoring them on two threads was tried: the copies and the thread start cost more than
// the 10-30 candidates of a break take.
std::vector<ScoredFlip> score_flips(const PoseChangeScorer& scorer, const Decomposition& d,
                                    std::vector<ScoredFlip> candidates) {
  Decomposition work = d;
  for (ScoredFlip& f : candidates) f.score = score_flip(scorer, work, f.design, f.cage, f.symmetry);
  return candidates;
}

}  // namespace

CoConstruction::CoConstruction(Options options)
    : InterlockingStage("interlocking.co_construction", options.max_keys, options.joints, options.geometry_check), options_(std::move(options)) {}

const config::Schema<CoConstruction::Options>& CoConstruction::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("interlocking.co_construction options");
    pipeline::add_common_fields(s);
    s.field("learn_from_solids", &Options::learn_from_solids,
            "take the blockings a rejected plan's part solids lose out of the joint model and search again");
    s.field("geometry_rejections", &Options::geometry_rejections,
            "most plans the geometric check may reject in one search before it counts as out of budget")
        .ge(1);
    s.field("max_cycle", &Options::max_cycle, "longest cycle taken as a substructure (3 or 4)").ge(3).le(4);
    s.field("dependency", &Options::dependency, "backward dependency along tree edges: prefer, require or off")
        .one_of({"prefer", "require", "off"});
    s.field("node_choices", &Options::node_choices, "most choices enumerated at one tree node").ge(1);
    s.field("strict_lig", &Options::strict_lig,
            "the paper's rule: only choices that make a node an LIG (faster when it works, no proofs)");
    s.field("tree_candidates", &Options::tree_candidates,
            "candidates the tree order may look at before switching to the decisive order (0: no limit)");
    s.field("key_tree_candidates", &Options::key_tree_candidates,
            "the same budget for the fewer-keys searches (0: no limit)");
    s.field("fallback_nodes", &Options::fallback_nodes,
            "search nodes of the decisive order before breaking an association instead (0: no limit)");
    s.field("time_budget", &Options::time_budget, "wall-clock budget of the whole planning, seconds").gt(0);
    s.field("break_association", &Options::break_association, "break orientation associations when stuck");
    s.field("max_association_breaks", &Options::max_association_breaks,
            "most association breaks tried per decomposition");
    s.field("try_alternatives", &Options::try_alternatives,
            "try the co-decomposition's other results when the best cannot be planned");
    s.field("extra_parts", &Options::extra_parts,
            "when no result can be planned, insert the connectors the co-decomposition proposes and plan again");
    s.field("minimize_keys", &Options::minimize_keys, "search for plans with fewer keys after the first");
    s.field("tidy", &Options::tidy,
            "prefer plans with fewer undesirable features (unused half joints, tenons on outer and floor faces)");
    s.field("tidy_candidates", &Options::tidy_candidates, "most alternative solutions the tidy pass tries").ge(0);
    s.field("key_search_nodes", &Options::key_search_nodes,
            "search nodes of each fewer-keys search (a count, so the result does not depend on speed)")
        .ge(1);
    s.field("key_search_seconds", &Options::key_search_seconds,
            "safety cap of each fewer-keys search, seconds (a run that hits it depends on speed)")
        .ge(0);
    return s;
  }();
  return schema;
}

namespace {

std::size_t infeasible_count(const JointGraphModel& m) { return m.search.infeasible_subgraphs; }

// Subgraphs with no direction at all (Eq. 3 contradicts itself around a loop of connections
// under the associated poses) make every plan impossible. Breaking the association of one
// instance on such a loop splits its half joints and opens the loop; the instance and symmetry
// that leave the fewest such subgraphs (then the fewest half joints) are taken, greedily.
std::shared_ptr<const PlanningProblem> repair_infeasible(const CoConstruction& stage,
                                                         std::shared_ptr<const PlanningProblem> p, std::size_t rank,
                                                         std::size_t max_breaks, std::size_t& breaks) {
  while (infeasible_count(p->model) > 0 && breaks < max_breaks) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> candidates;
    for (const JointSubgraph& sub : p->model.subgraphs) {
      if (!sub.solutions.empty()) continue;
      for (const auto& list : p->model.connections)
        for (const DesignConnection& c : list) {
          const bool in = std::find(sub.half_joints.begin(), sub.half_joints.end(), c.half_a) != sub.half_joints.end();
          if (!in) continue;
          candidates.insert({c.design.value, c.cage_a.value});
          candidates.insert({c.design.value, c.cage_b.value});
        }
    }
    // Scored on the half-joint model alone; only the winner becomes a problem.
    const auto fewer = [](const PoseChangeScore& x, const PoseChangeScore& y) {
      if (x.infeasible_subgraphs != y.infeasible_subgraphs) return x.infeasible_subgraphs < y.infeasible_subgraphs;
      return x.half_joints < y.half_joints;
    };
    std::vector<ScoredFlip> flips;
    for (const auto& [design, cage] : candidates)
      for (const Rotation& sym : flips_of(*p, p->decomposition.designs[design].cages[cage].part))
        flips.push_back({design, cage, sym, {}});
    std::optional<ScoredFlip> best;
    for (const ScoredFlip& f : score_flips(PoseChangeScorer(p->model), p->decomposition, std::move(flips)))
      if (!best || fewer(f.score, best->score)) best = f;
    if (!best || best->score.infeasible_subgraphs >= infeasible_count(p->model)) break;
    p = stage.make_problem(flip_instance(p->decomposition, best->design, best->cage, best->symmetry), rank);
    ++breaks;
  }
  return p;
}

// The association break to try next after an exhausted search: every instance of the cages
// the search had trouble with (all cages when it had none) turned by every symmetry of its
// part's box, scored by the half-joint model it gives: fewest contradictory subgraphs, then the
// largest search space m^g (the freedom a break buys), then fewest half joints.
std::shared_ptr<const PlanningProblem> best_association_break(
    const CoConstruction& stage, const std::shared_ptr<const PlanningProblem>& p, std::size_t rank,
    const std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t>& trouble) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> where;
  for (const auto& [w, count] : trouble) where.insert(w);
  if (where.empty())
    for (std::size_t di = 0; di < p->decomposition.designs.size(); ++di)
      for (std::size_t c = 0; c < p->decomposition.designs[di].cages.size(); ++c)
        where.insert({static_cast<std::uint32_t>(di), static_cast<std::uint32_t>(c)});
  // Candidates are scored on their half-joint model alone; only the winner becomes a problem.
  auto better = [](const PoseChangeScore& x, const PoseChangeScore& y) {
    if (x.infeasible_subgraphs != y.infeasible_subgraphs) return x.infeasible_subgraphs < y.infeasible_subgraphs;
    if (x.log10_space != y.log10_space) return x.log10_space > y.log10_space + 1e-9;
    return x.half_joints < y.half_joints;
  };
  const PoseChangeScorer scorer(p->model);
  // Turning the only instance of a part relabels its half joints and changes nothing else:
  // only parts used more than once have an association to break.
  std::vector<std::size_t> instances(p->decomposition.parts.size(), 0);
  for (const DecomposedDesign& dd : p->decomposition.designs)
    for (const DecomposedCage& c : dd.cages) ++instances[c.part.value];
  std::vector<ScoredFlip> flips;
  for (const auto& [design, cage] : where) {
    const PartId part = p->decomposition.designs[design].cages[cage].part;
    if (instances[part.value] < 2) continue;
    for (const Rotation& sym : flips_of(*p, part)) flips.push_back({design, cage, sym, {}});
  }
  std::optional<ScoredFlip> best;
  for (const ScoredFlip& f : score_flips(scorer, p->decomposition, std::move(flips)))
    if (!best || better(f.score, best->score)) best = f;
  // A break that buys nothing is not worth making.
  if (!best || !better(best->score, scorer.unchanged())) return nullptr;
  return stage.make_problem(flip_instance(p->decomposition, best->design, best->cage, best->symmetry), rank);
}

}  // namespace

pipeline::PlanOutcome CoConstruction::plan(std::shared_ptr<const PlanningProblem> problem, pipeline::Context& ctx) const {
  GeometryGate gate;
  gate.limit = options_.geometry_rejections;
  gate.learn = options_.learn_from_solids;
  pipeline::Progress nodes = ctx.progress("search nodes");
  pipeline::Progress judged = ctx.progress("plans judged");
  gate.nodes = &nodes;
  gate.judged = &judged;
  // Plans by the joint model alone first (cheap), then one geometric test of the plan found.
  // Most plans pass it; only when it fails is everything planned again with each complete plan
  // tested, which costs a solids build per plan.
  pipeline::PlanOutcome out = plan_pass(problem, ctx, gate);
  if (!out.codes.empty() && out.problem->geometry) {
    gate.enabled = true;
    gate.start_search();
    if (!gate.accept_for(*out.problem)(out.codes)) {
      ctx.info("co_construction: the plan's part solids fail the geometric check (" + gate.last_problem +
               "); planning again, testing every complete plan");
      pipeline::PlanOutcome again = plan_pass(problem, ctx, gate, out.problem, out.stats.association_breaks);
      again.stats.candidates += out.stats.candidates;
      again.stats.backtracks += out.stats.backtracks;
      again.stats.seconds += out.stats.seconds;
      out = std::move(again);
    }
  }
  out.solids_hold = !out.codes.empty() && out.codes == gate.held;
  out.stats.figures.push_back({"geometry_tests", static_cast<double>(gate.tested)});
  out.stats.figures.push_back({"geometry_rejections", static_cast<double>(gate.rejected)});
  out.stats.figures.push_back({"geometry_seconds", gate.seconds});
  if (!gate.corrections.empty()) {
    std::size_t bits = 0;
    for (const auto& [key, mask] : gate.corrections) bits += static_cast<std::size_t>(std::popcount(mask));
    out.stats.figures.push_back({"solid_corrections", static_cast<double>(bits)});
    ctx.info("co_construction: " + std::to_string(bits) +
             " blockings the part solids do not give were taken out of the joint model");
  }
  if (gate.tested > 0)
    ctx.info("co_construction: geometric check: " + std::to_string(gate.rejected) + " of " +
             std::to_string(gate.tested) + " complete plans rejected, " + std::to_string(gate.seconds) + " s");
  return out;
}

pipeline::PlanOutcome CoConstruction::plan_pass(std::shared_ptr<const PlanningProblem> problem, pipeline::Context& ctx,
                                                GeometryGate& gate, std::shared_ptr<const PlanningProblem> resume,
                                                std::size_t resume_breaks) const {
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.time_budget));
  pipeline::PlanOutcome out;
  out.stats.strategy = "interlocking.co_construction";

  // The decompositions to try, in order: the best one, then the alternatives (feedback to the
  // co-decomposition instead of giving up).
  std::vector<const Decomposition*> decompositions{&problem->decomposition};
  const Decomposition& original = ctx.get<Decomposition>();
  if (options_.try_alternatives)
    for (const Decomposition& alt : original.alternatives) decompositions.push_back(&alt);
  // Last, the best one with the connectors it proposes for edges in no 3- or 4-cycle put in:
  // asking the co-decomposition for extra parts rather than giving up.
  std::size_t extra_added = 0;
  const Decomposition with_extra =
      options_.extra_parts ? with_extra_parts(problem->decomposition, &extra_added) : Decomposition{};
  if (extra_added > 0) decompositions.push_back(&with_extra);
  // Its rank (none: past every rank), by which a problem resumed from an earlier pass, which
  // made its own copy, is known too.
  const std::size_t extra_rank = extra_added > 0 ? decompositions.size() - 1 : decompositions.size();

  // Takes the plan attempt `a` found on `solved` as the outcome, with the search's figures.
  const auto adopt = [&](Attempt& a, const TreePlanner& planner, const std::shared_ptr<const PlanningProblem>& solved,
                         std::size_t rank, std::size_t breaks) {
    out.codes = std::move(a.codes);
    out.problem = solved;
    out.tree = planner.tree();
    out.stats.association_breaks = breaks;
    out.stats.figures = {{"substructures", static_cast<double>(planner.substructures().size())},
                         {"tree_nodes", static_cast<double>(planner.forest().nodes.size())},
                         {"candidates", static_cast<double>(a.candidates)},
                         {"backtracks", static_cast<double>(a.backtracks)},
                         {"nodes_without_lig", static_cast<double>(a.without_lig)},
                         {"decomposition_rank", static_cast<double>(rank)},
                         {"association_breaks", static_cast<double>(breaks)}};
    if (a.by_fallback) out.stats.figures.push_back({"found_by_fallback", 1.0});
  };
  std::string failures;
  bool any_budget = false;
  std::size_t correction_rounds = 0;  // searches started again on a model corrected by the solids
  // The first attempt that ended on a search budget rather than a proof, for the last resort
  // below (with its rank and association breaks).
  std::shared_ptr<const PlanningProblem> first_unfinished;
  std::size_t first_unfinished_rank = 0, first_unfinished_breaks = 0;
  // With `resume`, the problem an earlier pass solved is searched first, as that pass reached it
  // (rank, association breaks): a plan whose solids fail usually fails by a joint or two, not
  // by its poses. Then every decomposition from the best, as usual.
  for (std::size_t step = resume ? 0 : 1; step <= decompositions.size() && Clock::now() < deadline; ++step) {
    const bool resuming = step == 0;
    const std::size_t rank = resuming ? resume->decomposition_rank : step - 1;
    std::shared_ptr<const PlanningProblem> current;
    std::size_t breaks = 0;
    if (resuming) {
      current = resume;
      breaks = resume_breaks;
    } else {
      current = rank == 0 ? problem : make_problem(*decompositions[rank], rank);
      if (options_.break_association)
        current = repair_infeasible(*this, current, rank, options_.max_association_breaks, breaks);
    }
    std::string last;
    std::size_t applied = static_cast<std::size_t>(-1);  // the gate's correction version in `current`
    for (;;) {
      if (applied != gate.version) {
        current = gate.corrected(current);
        applied = gate.version;
      }
      TreePlanner planner(*current, *current->checker, options_, deadline);
      Attempt a = tree_then_decisive(planner, *current, *current->checker, deadline, options_.fallback_nodes, gate);
      out.stats.candidates += a.candidates;
      out.stats.backtracks += a.backtracks;
      // The solids taught the joint model something: the same poses again, on the corrected
      // model (not an association break; each round adds a correction, so the rounds end).
      if (a.status != PlanSearchStatus::Found && gate.learned_in_search && Clock::now() < deadline) {
        ++correction_rounds;
        continue;
      }
      if (a.status == PlanSearchStatus::Found) {
        adopt(a, planner, current, rank, breaks);
        if (rank == extra_rank) {
          out.stats.figures.push_back({"extra_parts_inserted", static_cast<double>(extra_added)});
          ctx.info("co_construction: no plan without extra parts; planned with the " + std::to_string(extra_added) +
                   " connectors the co-decomposition proposes inserted (" +
                   std::to_string(with_extra.parts.size()) + " common parts)");
        }
        out.stats.figures.push_back({"seconds_to_first_plan", since(start)});
        ctx.info("co_construction: " + std::to_string(planner.substructures().size()) + " substructures, " +
                 std::to_string(planner.forest().nodes.size()) + " tree nodes, " + std::to_string(a.candidates) +
                 " candidates, " + std::to_string(a.backtracks) + " backtracks" +
                 (a.by_fallback ? " (found by the decisive order past the tree's budget)" : "") + ", decomposition " +
                 std::to_string(rank) + ", " + std::to_string(breaks) + " association breaks, first plan after " +
                 std::to_string(since(start)) + " s");
        break;
      }
      if (a.status == PlanSearchStatus::Budget) {
        // Not proven impossible, only slow: a break of the association may still open an
        // easier space, so go on as after an exhausted search while time remains.
        any_budget = true;
        last = "not found within the search budgets";
        if (!first_unfinished) {
          first_unfinished = current;
          first_unfinished_rank = rank;
          first_unfinished_breaks = breaks;
        }
        if (Clock::now() >= deadline) break;
      } else if (current->uncorrected) {
        last = "no plan on the joint model as corrected by the part solids (not a proof for the uncorrected model)";
      } else {
        last = options_.strict_lig ? "no plan (strict LIGs: not a proof)"
                                   : "proven impossible with these poses";
      }
      if (!options_.break_association || breaks >= options_.max_association_breaks) break;
      // Exhausted on these poses: break the association that frees the search most.
      auto next = best_association_break(*this, current, rank, a.trouble);
      if (!next) break;
      current = next;
      applied = static_cast<std::size_t>(-1);
      ++breaks;
    }
    if (!out.codes.empty()) break;
    failures += std::string(failures.empty() ? "" : "; ") + (resuming ? "resumed " : "") +
                (rank == extra_rank ? "the best with its " + std::to_string(extra_added) +
                                                           " proposed connectors inserted"
                                                     : std::string("decomposition ") + std::to_string(rank)) +
                ": " + last +
                " (" + std::to_string(breaks) + " association breaks)";
  }

  // Last resort: every way out of the budgets (association breaks, the other decompositions,
  // extra parts) is spent and time remains. The first unfinished search goes on without its
  // node budget, to a plan or a proof, within the time budget: the node budgets only choose
  // between trying other poses and searching on, and a search that could finish must not give
  // up in a fraction of the time allowed (four dissimilar designs sharing almost no part need
  // ~700,000 nodes, 0.3 s, where the budget is 20,000).
  if (out.codes.empty() && first_unfinished && options_.fallback_nodes != 0 && Clock::now() < deadline) {
    first_unfinished = gate.corrected(first_unfinished);
    TreePlanner planner(*first_unfinished, *first_unfinished->checker, options_, deadline);
    Attempt a = tree_then_decisive(planner, *first_unfinished, *first_unfinished->checker, deadline, 0, gate);
    out.stats.candidates += a.candidates;
    out.stats.backtracks += a.backtracks;
    const std::string which = "decomposition " + std::to_string(first_unfinished_rank) + " with " +
                              std::to_string(first_unfinished_breaks) + " association breaks";
    if (a.status == PlanSearchStatus::Found) {
      adopt(a, planner, first_unfinished, first_unfinished_rank, first_unfinished_breaks);
      out.stats.figures.push_back({"found_past_node_budget", 1.0});
      out.stats.figures.push_back({"seconds_to_first_plan", since(start)});
      ctx.info("co_construction: no plan within the node budgets; the search on " + which +
               " went on without them and found one after " + std::to_string(a.candidates) + " candidates, " +
               std::to_string(since(start)) + " s");
    } else {
      failures += "; then " + which + " searched on without the node budgets: " +
                  (a.status == PlanSearchStatus::Exhausted ? std::string("proven impossible with these poses")
                                                           : std::string("time budget spent"));
    }
  }

  if (correction_rounds > 0) out.stats.figures.push_back({"solid_correction_rounds", static_cast<double>(correction_rounds)});
  const auto geometry_note = [&] {
    return std::to_string(gate.rejected) + " of " + std::to_string(gate.tested) +
           " complete plans rejected by the geometric check of their part solids" +
           (gate.last_problem.empty() ? std::string() : " (last: " + gate.last_problem + ")");
  };
  if (out.codes.empty()) {
    out.failure = failures.empty() ? "time budget spent before any search" : failures;
    if (gate.rejected > 0) out.failure += "; " + geometry_note();
    // Say which designs block the plan on their own (on the best decomposition, its poses).
    std::string alone;
    for (std::size_t di = 0; di < problem->decomposition.designs.size(); ++di) {
      PlanSearchOptions so;
      so.max_nodes = options_.key_search_nodes;
      so.seconds = options_.key_search_seconds;
      so.designs = {di};
      so.on_nodes = gate.node_counter();
      const PlanSearchResult r = exhaustive_plan_search(problem->model, *problem->checker, so);
      if (r.status == PlanSearchStatus::Exhausted)
        alone += (alone.empty() ? "" : ", ") + problem->decomposition.designs[di].design;
    }
    if (!alone.empty())
      out.failure += "; on its own, with the best decomposition's poses, no plan exists for: " + alone +
                     " (proven; see the experiment's constraints and max_keys)";
    if (!any_budget && !options_.strict_lig)
      out.failure += "; every decomposition tried is proven impossible with at most " +
                     std::to_string(problem->max_keys) + " keys per design under the association breaks tried";
    out.stats.seconds = since(start);
    return out;
  }

  // Fewer keys: search each lower bound on the largest key count until one is impossible.
  const PlanningProblem& solved = *out.problem;
  auto largest_keys = [&](std::span<const DirectionCode> codes) {
    std::size_t most = 0;
    for (std::size_t di = 0; di < solved.checker->design_count(); ++di)
      most = std::max(most, solved.checker->check_design(di, codes).keys.size());
    return most;
  };
  std::size_t most = largest_keys(out.codes);
  out.stats.key_bound_note = "largest key count " + std::to_string(most) + " (first plan)";
  if (options_.minimize_keys) {
    while (most > 1) {
      PlanCheckOptions co = solved.checker->options();
      co.max_keys = most - 1;
      const PlanChecker tighter(solved.decomposition, solved.model, co);
      const Clock::time_point key_deadline =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.key_search_seconds));
      CoConstruction::Options complete = options_;
      complete.strict_lig = false;
      complete.tree_candidates = options_.key_tree_candidates;
      TreePlanner planner(solved, tighter, complete, key_deadline);
      const Attempt r = tree_then_decisive(planner, solved, tighter, key_deadline, options_.key_search_nodes, gate);
      out.stats.candidates += r.candidates;
      if (r.status == PlanSearchStatus::Found) {
        out.codes = r.codes;
        most = largest_keys(out.codes);
        out.stats.key_bound_note = "largest key count " + std::to_string(most) + " (fewer-keys search)";
        continue;
      }
      if (r.status == PlanSearchStatus::Exhausted && solved.uncorrected) {
        out.stats.key_bound_note += "; no plan with at most " + std::to_string(most - 1) +
                                    " keys per design on the joint model as corrected by the part solids (" +
                                    std::to_string(r.candidates) + " candidates): not a proof for the uncorrected model";
      } else if (r.status == PlanSearchStatus::Exhausted) {
        out.stats.fewer_keys_impossible = true;
        out.stats.key_bound_note += "; proven minimal: no plan with at most " + std::to_string(most - 1) +
                                    " keys per design on this decomposition and these poses (search exhausted after " +
                                    std::to_string(r.candidates) + " candidates)";
      } else {
        out.stats.key_bound_note += "; no plan with at most " + std::to_string(most - 1) +
                                    " keys per design found within the search budget (" +
                                    std::to_string(r.candidates) + " candidates): not proven either way";
      }
      break;
    }
    if (most == 1) {
      out.stats.fewer_keys_impossible = true;
      out.stats.key_bound_note += "; one key per design is the least possible";
    }
  }
  // Tidiness as a preference (paper section 7 discarded such results by hand): one pass over
  // the subgraphs, taking another of a subgraph's solutions when the plan stays valid with no
  // more keys per design and the undesirable estimate (unused half joints and tenons on outer
  // and floor faces) goes down.
  if (options_.tidy) {
    UndesirableEstimator estimator(solved.decomposition, solved.model, solved.catalog, out.codes);
    const auto penalty_of = [&](std::span<const DirectionCode> codes) { return estimator.penalty(codes); };
    double best = penalty_of(out.codes);
    const double before = best;
    std::size_t changes = 0, tried = 0;
    std::vector<DirectionCode> codes = out.codes;
    gate.start_search();
    const auto accept = gate.accept_for(solved);
    for (const JointSubgraph& sub : solved.model.subgraphs) {
      if (sub.solutions.size() < 2 || tried >= options_.tidy_candidates) continue;
      const std::vector<DirectionCode> keep = codes;
      for (std::size_t sol = 0; sol < sub.solutions.size(); ++sol) {
        if (tried >= options_.tidy_candidates) break;
        assign_solution(sub, sol, codes);
        if (codes == keep) continue;
        ++tried;
        if (solved.checker->check(codes) != PlanVerdict::Valid || largest_keys(codes) > most) {
          codes = keep;
          continue;
        }
        const double p = penalty_of(codes);
        // Only an improvement is worth a geometric test (it builds every part's solid).
        if (p < best - 1e-9 && accept && !accept(codes)) {
          codes = keep;
          continue;
        }
        if (p < best - 1e-9) {
          best = p;
          out.codes = codes;
          ++changes;
          break;
        }
        codes = keep;
      }
      codes = out.codes;
    }
    out.stats.figures.push_back({"undesirable_before_tidy", before});
    out.stats.figures.push_back({"undesirable_after_tidy", best});
    ctx.info("co_construction: tidy pass: undesirable estimate " + std::to_string(before) + " -> " +
             std::to_string(best) + " (" + std::to_string(changes) + " subgraphs changed, " + std::to_string(tried) +
             " candidates)");
  }
  // The LIGs as the uncorrected model sees them: result.json's keys and verdicts are its.
  TreePlanner describer(solved, solved.plain_checker(), options_, deadline);
  out.ligs = describer.describe(out.codes);
  out.stats.seconds = since(start);
  ctx.info("co_construction: " + out.stats.key_bound_note);
  return out;
}

}  // namespace rif::plugins::interlocking

namespace rif::plugins {

void register_interlocking_co_construction(Registry& registry) {
  registry.add_plugin<interlocking::CoConstruction>(
      PluginKind::Interlocking, "co_construction",
      "the paper's co-construction: LIGs on substructures common to several designs, backward and multi-key "
      "interlocking, with backtracking, association breaks, feedback to the co-decomposition and a fewer-keys search");
}

}  // namespace rif::plugins
