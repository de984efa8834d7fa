#include "type_search.hpp"

#include <algorithm>

namespace rif::plugins::interlocking {

namespace {

class Search {
 public:
  Search(const JointGraphModel& model, const PlanChecker& checker, const std::vector<std::size_t>& designs,
         const std::vector<DesignDemand>& demands, std::size_t max_plans, std::size_t budget)
      : model_(model), checker_(checker), designs_(designs), demands_(demands), max_plans_(max_plans),
        budget_(budget), codes_(model.half_joints.size(), kUnassigned) {
    const std::vector<std::size_t> sub_of = subgraph_of_half_joints(model);
    std::vector<bool> taken(model.subgraphs.size(), false);
    fresh_.resize(designs.size());
    for (std::size_t k = 0; k < designs.size(); ++k)
      for (const DesignConnection& c : model.connections[designs[k]])
        for (const HalfJointId h : {c.half_a, c.half_b}) {
          const std::size_t sg = sub_of[h.value];
          if (taken[sg]) continue;
          taken[sg] = true;
          fresh_[k].push_back(sg);
        }
    // Half joints no design joins: any solution is as good as another.
    for (std::size_t sg = 0; sg < model.subgraphs.size(); ++sg)
      if (!taken[sg] && !model.subgraphs[sg].solutions.empty()) assign_solution(model.subgraphs[sg], 0, codes_);
    result_.failures.assign(model.connections.size(), std::vector<std::size_t>(6, 0));
  }

  TypeSearchResult run() {
    stopped_ = false;
    descend(0);
    result_.exhausted = !stopped_;
    return std::move(result_);
  }

 private:
  // Returns false when the search must stop (budget spent or enough plans).
  bool descend(std::size_t k) {
    if (k == designs_.size()) {
      FoundPlan plan{codes_, std::vector<std::vector<CageId>>(model_.connections.size())};
      for (std::size_t di = 0; di < model_.connections.size(); ++di) plan.keys[di] = checker_.check_design(di, codes_).keys;
      result_.plans.push_back(std::move(plan));
      if (result_.plans.size() >= max_plans_) {
        stopped_ = true;
        return false;
      }
      return true;
    }
    const std::vector<std::size_t>& subs = fresh_[k];
    for (const std::size_t sg : subs)
      if (model_.subgraphs[sg].solutions.empty()) return true;  // no compatible choice at all
    std::vector<std::size_t> digit(subs.size(), 0);
    for (;;) {
      for (std::size_t i = 0; i < subs.size(); ++i) assign_solution(model_.subgraphs[subs[i]], digit[i], codes_);
      if (++result_.nodes > budget_) {
        stopped_ = true;
        return false;
      }
      const std::size_t di = designs_[k];
      DesignCheck check = checker_.check_design(di, codes_);
      bool ok = check.verdict == PlanVerdict::Valid;
      if (!ok) {
        ++result_.failures[di][static_cast<std::size_t>(check.verdict)];
      } else if (demands_[k].keys) {
        std::sort(check.keys.begin(), check.keys.end());
        ok = check.keys == *demands_[k].keys;
        if (!ok) ++result_.failures[di][5];
      }
      if (ok && !descend(k + 1)) return false;
      // Next choice (odometer over the fresh subgraphs' solutions).
      std::size_t i = 0;
      while (i < subs.size() && ++digit[i] == model_.subgraphs[subs[i]].solutions.size()) digit[i++] = 0;
      if (i == subs.size()) break;
    }
    for (const std::size_t sg : subs) clear_solution(model_.subgraphs[sg], codes_);
    return true;
  }

  const JointGraphModel& model_;
  const PlanChecker& checker_;
  const std::vector<std::size_t>& designs_;
  const std::vector<DesignDemand>& demands_;
  std::size_t max_plans_;
  std::size_t budget_;
  std::vector<DirectionCode> codes_;
  std::vector<std::vector<std::size_t>> fresh_;
  TypeSearchResult result_;
  bool stopped_ = false;
};

}  // namespace

TypeSearchResult search_type_choices(const JointGraphModel& model, const PlanChecker& checker,
                                     const std::vector<std::size_t>& designs, const std::vector<DesignDemand>& demands,
                                     std::size_t max_plans, std::size_t node_budget) {
  return Search(model, checker, designs, demands, max_plans, node_budget).run();
}

}  // namespace rif::plugins::interlocking
