// The paper's baselines B1 and B2 (rif/analysis/random_trials.hpp, interlocking.random_b1/b2):
// on a hand-made decomposition small enough to enumerate every plan the baselines can draw, the
// sampled verdict fractions match the exact ones; on the shipped experiments B1 is (nearly)
// never compatible, B2 always is, the fast checker agrees with the general analyzer, the counts
// do not depend on the thread count, and the interlocking.random_b2 stage publishes a plan the
// analyzer accepts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/analysis/plan_check.hpp"
#include "rif/analysis/random_trials.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/model/model.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"
#include "support/files.hpp"
#include "support/decomposition_fixtures.hpp"
#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using test::add_cage;
using test::add_design;
using test::add_part;
using test::box;
using test::mm;
// ---------------------------------------------------------------------------------------------
// Hand-made decompositions.
// Two designs of four boards (mm):
//   "ring": a frame standing in the xz plane: bottom P1 [0,0,0]-[100,20,20], posts P2
//           [0,0,20]-[20,20,80] and P3 [80,0,20]-[100,20,80], top P4 [0,0,80]-[100,20,100].
//           P3 is a 60 x 20 x 20 board turned on end (a quarter turn about y), so its half joints
//           sit on its local x faces while their world normals are along z.
//   "tee":  the bottom P1 with the post P2 standing on its middle [40,0,20]-[60,20,80].
// The post's bottom patch is the same in both designs (one half joint, shared), the bottom's
// top patches differ: 9 half joints; subgraphs = the ring's 4 connections, the shared one
// reaching the tee's bottom patch too. Without a joint type a connection allows the 5
// directions but its normal, so each subgraph has m = 5 and B2 draws from 5^4 = 625 plans.
Decomposition frame_fixture() {
  Decomposition d;
  add_part(d, 100, 20, 20);
  add_part(d, 20, 20, 60);
  add_part(d, 60, 20, 20);
  add_part(d, 100, 20, 20);
  add_design(d, "ring");
  add_cage(d, "bottom", box(0, 0, 0, 100, 20, 20), 0);
  add_cage(d, "left", box(0, 0, 20, 20, 20, 80), 1);
  add_cage(d, "right", box(80, 0, 20, 100, 20, 80), 2, Rotation::about_axis(1, 1));
  add_cage(d, "top", box(0, 0, 80, 100, 20, 100), 3);
  add_design(d, "tee");
  add_cage(d, "bottom", box(0, 0, 0, 100, 20, 20), 0);
  add_cage(d, "post", box(40, 0, 20, 60, 20, 80), 1);
  test::fill_joint_locations(d);
  return d;
}

// ---------------------------------------------------------------------------------------------
// Shipped experiments, decomposed once per test binary.

const Registry& registry() { return plugins::builtin_registry(); }

struct Experiment {
  Decomposition decomposition;
  std::vector<std::unique_ptr<Plugin>> joint_plugins;
  std::vector<JointCatalogEntry> catalog;
  JointGraphModel model;
  std::unique_ptr<PlanChecker> checker;
};

// configs/<name>.yaml up to "decomp", modelled with the three-type catalog, at most 3 keys.
const Experiment& experiment(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Experiment>> cache;
  std::unique_ptr<Experiment>& slot = cache[name];
  if (slot) return *slot;
  auto e = std::make_unique<Experiment>();
  pipeline::RunOptions options;
  options.output_dir = test::scratch_dir("baselines-" + name);
  // Seed 1 pinned: the counts these tests rely on (a valid B2 plan within their trials) were
  // taken on the seed-1 decompositions, whatever seed a shipped config picks.
  const pipeline::ExperimentRun run = pipeline::run_experiment(test::source_path("configs/" + name + ".yaml"),
                                                               {"seed=1"}, registry(), options, "decomp");
  e->decomposition = run.context->get<Decomposition>();
  for (const char* type : {"joints.mortise_tenon", "joints.halved", "joints.dovetail"}) {
    config::Diagnostics diags;
    e->joint_plugins.push_back(registry().get(type).create(YAML::Node(), "", "", diags));
    diags.throw_if_any();
    const auto* joint = dynamic_cast<const JointType*>(e->joint_plugins.back().get());
    EXPECT_NE(joint, nullptr) << type;
    e->catalog.push_back({type, joint});
  }
  e->model = build_joint_graph(e->decomposition, e->catalog);
  PlanCheckOptions check;
  check.max_keys = 3;
  e->checker = std::make_unique<PlanChecker>(e->decomposition, e->model, check);
  slot = std::move(e);
  return *slot;
}

// ---------------------------------------------------------------------------------------------
// Helpers.

struct Tally {
  std::size_t counts[5]{};
  std::size_t total = 0;
  void add(PlanVerdict v) {
    ++counts[static_cast<std::size_t>(v)];
    ++total;
  }
  double fraction(PlanVerdict v) const {
    return total ? static_cast<double>(counts[static_cast<std::size_t>(v)]) / static_cast<double>(total) : 0.0;
  }
};

std::size_t count_of(const RandomTrialResult& r, PlanVerdict v) {
  switch (v) {
    case PlanVerdict::Valid: return r.valid;
    case PlanVerdict::NonCompatible: return r.non_compatible;
    case PlanVerdict::NonAssemblable: return r.non_assemblable;
    case PlanVerdict::NonInterlocking: return r.non_interlocking;
    case PlanVerdict::Unstable: return r.unstable;
  }
  return 0;
}

constexpr PlanVerdict kVerdicts[] = {PlanVerdict::Valid, PlanVerdict::NonCompatible, PlanVerdict::NonAssemblable,
                                     PlanVerdict::NonInterlocking, PlanVerdict::Unstable};

void expect_counts_add_up(const RandomTrialResult& r) {
  EXPECT_EQ(r.non_compatible + r.non_interlocking + r.non_assemblable + r.unstable + r.valid, r.trials);
}

// Every plan B2 can draw (one solution per subgraph, every combination), judged by `checker`.
Tally enumerate_b2(const JointGraphModel& m, const PlanChecker& checker) {
  Tally t;
  std::vector<std::size_t> pick(m.subgraphs.size(), 0);
  std::vector<DirectionCode> plan(m.half_joints.size(), kUnassigned);
  for (;;) {
    for (std::size_t s = 0; s < m.subgraphs.size(); ++s)
      for (std::size_t k = 0; k < m.subgraphs[s].half_joints.size(); ++k)
        plan[m.subgraphs[s].half_joints[k].value] = code_of(m.subgraphs[s].solutions[pick[s]][k]);
    t.add(checker.check(plan));
    std::size_t s = 0;
    while (s < pick.size() && ++pick[s] == m.subgraphs[s].solutions.size()) pick[s++] = 0;
    if (s == pick.size()) return t;
  }
}

// Every plan B1 can draw (one candidate per half joint, every combination).
Tally enumerate_b1(const std::vector<std::uint8_t>& candidates, const PlanChecker& checker) {
  std::vector<std::vector<DirectionCode>> choices(candidates.size());
  for (std::size_t h = 0; h < candidates.size(); ++h)
    for (int d = 0; d < 6; ++d)
      if ((candidates[h] >> d) & 1U) choices[h].push_back(static_cast<DirectionCode>(d));
  Tally t;
  std::vector<std::size_t> pick(candidates.size(), 0);
  std::vector<DirectionCode> plan(candidates.size());
  for (;;) {
    for (std::size_t h = 0; h < plan.size(); ++h) plan[h] = choices[h][pick[h]];
    t.add(checker.check(plan));
    std::size_t h = 0;
    while (h < pick.size() && ++pick[h] == choices[h].size()) pick[h++] = 0;
    if (h == pick.size()) return t;
  }
}

// The sampled fraction of every verdict is within 5 standard deviations of the exact one (a
// verdict that cannot happen must not be seen at all).
void expect_matches(const RandomTrialResult& r, const Tally& exact) {
  const double n = static_cast<double>(r.trials);
  for (const PlanVerdict v : kVerdicts) {
    const double p = exact.fraction(v);
    const double seen = static_cast<double>(count_of(r, v)) / n;
    if (p == 0.0) {
      EXPECT_EQ(count_of(r, v), 0u) << to_string(v);
      continue;
    }
    const double sd = std::sqrt(p * (1.0 - p) / n);
    EXPECT_NEAR(seen, p, 5.0 * sd + 1e-12) << to_string(v) << " (" << count_of(r, v) << " of " << r.trials << ")";
  }
}

// The general analyzer's verdict on a complete plan (per design: compatibility, straight-line
// disassembly, keys and interlocking), for comparison with the fast checker.
PlanVerdict analyzer_verdict(const Decomposition& d, const JointGraphModel& m, const std::vector<DirectionCode>& plan,
                             std::size_t max_keys) {
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    Assembly a;
    a.name = dd.design;
    for (const DecomposedCage& c : dd.cages) a.parts.push_back({c.label, c.box});
    for (const DesignConnection& c : m.connections[di]) {
      const Direction wa = dd.cages[c.cage_a.value].pose.rotation.apply(direction_from_index(plan[c.half_a.value]));
      const Direction wb = dd.cages[c.cage_b.value].pose.rotation.apply(direction_from_index(plan[c.half_b.value]));
      if (wb != opposite(wa) || std::find(c.allowed.begin(), c.allowed.end(), wa) == c.allowed.end())
        return PlanVerdict::NonCompatible;
      a.joints.push_back({c.cage_a.value, c.cage_b.value, wa});
    }
    if (plan_disassembly(a).status != DisassemblyStatus::Disassembled) return PlanVerdict::NonAssemblable;
    const InterlockingReport report = analyze_interlocking(blocking_graphs(a));
    const std::size_t keys = report.keys.members().size();
    if (keys == 0 || keys > max_keys || !report.interlocking) return PlanVerdict::NonInterlocking;
  }
  return PlanVerdict::Valid;
}

// ---------------------------------------------------------------------------------------------
// (a) The hand-made fixture: exact fractions by enumeration.

TEST(RandomTrials, FixtureHasTheHandCountedModel) {
  const Decomposition d = frame_fixture();
  const JointGraphModel m = build_joint_graph(d);
  for (const std::string& p : check_joint_graph(m, d)) ADD_FAILURE() << p;
  ASSERT_EQ(m.half_joints.size(), 9u);
  ASSERT_EQ(m.subgraphs.size(), 4u);
  for (const JointSubgraph& s : m.subgraphs) EXPECT_EQ(s.directions(), 5u);
}

TEST(RandomTrials, B1CandidatesAreThePartFrameDirectionsAwayFromThePartner) {
  // Without a joint type a half joint may take any direction but into its partner, which in the
  // part's own frame is its face's outward normal, whatever the pose (P3 is turned on end: its
  // faces are local x while the contacts are along world z).
  const Decomposition d = frame_fixture();
  const JointGraphModel m = build_joint_graph(d);
  const std::vector<std::uint8_t> c = b1_candidates(d, m);
  ASSERT_EQ(c.size(), m.half_joints.size());
  for (const HalfJointInfo& h : m.half_joints) {
    EXPECT_EQ(c[h.id.value], 0x3F & ~(1U << index(h.face)))
        << "half joint " << h.id.value << " face " << to_string(h.face);
    if (h.part == PartId(2)) {
      EXPECT_EQ(axis(h.face), 0) << "P3's half joints are on its local x faces";
    }
  }
}

TEST(RandomTrials, B2MatchesTheExactFractionsOfEveryCombination) {
  const Decomposition d = frame_fixture();
  const JointGraphModel m = build_joint_graph(d);
  for (const std::size_t max_keys : {std::size_t{1}, std::size_t{3}}) {
    PlanCheckOptions o;
    o.max_keys = max_keys;
    const PlanChecker checker(d, m, o);
    const Tally exact = enumerate_b2(m, checker);
    ASSERT_EQ(exact.total, 625u);
    const std::size_t valid = exact.counts[static_cast<std::size_t>(PlanVerdict::Valid)];
    std::printf("[fixture B2, max_keys %zu] exact of 625: valid %zu, non_assemblable %zu, non_interlocking %zu\n",
                max_keys, valid, exact.counts[2], exact.counts[3]);
    EXPECT_EQ(exact.counts[static_cast<std::size_t>(PlanVerdict::NonCompatible)], 0u);
    if (max_keys == 1) {
      // The tee's two boards can always each move alone: two keys, never valid with one.
      EXPECT_EQ(valid, 0u);
    } else {
      // The fixture must tell a right sampler from a wrong one: some plans valid, some not.
      EXPECT_GT(valid, 0u);
      EXPECT_LT(valid, 625u);
    }
    RandomTrialOptions t;
    t.trials = 300'000;
    t.seed = 7 + max_keys;
    t.threads = 2;
    const RandomTrialResult r = run_random_trials(d, m, checker, BaselineMode::B2, t);
    EXPECT_EQ(r.trials, t.trials);
    expect_counts_add_up(r);
    EXPECT_EQ(r.non_compatible, 0u);
    expect_matches(r, exact);
    if (valid == 0) {
      EXPECT_TRUE(r.first_valid.empty());
      EXPECT_EQ(r.first_valid_trial, RandomTrialResult::npos);
    } else {
      ASSERT_FALSE(r.first_valid.empty());
      EXPECT_EQ(checker.check(r.first_valid), PlanVerdict::Valid);
      EXPECT_LT(r.first_valid_trial, r.trials);
      // With p = valid / 625 the first valid plan turns up early.
      EXPECT_LT(r.first_valid_trial, 50u * 625u / valid);
    }
  }
}

TEST(RandomTrials, B1MatchesTheExactFractionsOfEveryCombination) {
  const Decomposition d = frame_fixture();
  const JointGraphModel m = build_joint_graph(d);
  const PlanChecker checker(d, m, {});
  const Tally exact = enumerate_b1(b1_candidates(d, m), checker);
  ASSERT_EQ(exact.total, 1953125u);  // 5^9
  // Each of the 4 subgraphs is compatible with probability 5 / 5^k for its k half joints.
  EXPECT_GT(exact.counts[static_cast<std::size_t>(PlanVerdict::NonCompatible)], exact.total * 99 / 100);
  EXPECT_GT(exact.counts[static_cast<std::size_t>(PlanVerdict::Valid)], 0u);
  RandomTrialOptions t;
  t.trials = 400'000;
  t.seed = 3;
  t.threads = 2;
  const RandomTrialResult r = run_random_trials(d, m, checker, BaselineMode::B1, t);
  expect_counts_add_up(r);
  expect_matches(r, exact);
}

// ---------------------------------------------------------------------------------------------
// (b), (c) The shipped experiments.

TEST(RandomTrials, B1IsAlmostNeverCompatibleOnStepLadderChair) {
  const Experiment& e = experiment("step_ladder_chair");
  ASSERT_GT(e.model.half_joints.size(), 10u);
  RandomTrialOptions t;
  t.trials = 200'000;
  t.threads = 2;
  const RandomTrialResult r = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B1, t);
  std::printf("[step_ladder_chair B1] %zu trials: non_compatible %zu, valid %zu, %.3g trials/s\n", r.trials,
              r.non_compatible, r.valid, r.trials_per_second);
  EXPECT_EQ(r.trials, t.trials);
  expect_counts_add_up(r);
  EXPECT_GE(r.non_compatible, t.trials - t.trials / 1000);
  // Every candidate B1 draws is allowed by the joint geometry on at least one connection.
  const std::vector<std::uint8_t> c = b1_candidates(e.decomposition, e.model);
  for (std::size_t h = 0; h < c.size(); ++h) EXPECT_NE(c[h], 0) << "half joint " << h;
}

// bed_cot_desk is not among them since its co-decomposition shares the bed's platform pieces
// (remainder splits): one of its joint subgraphs then has no compatible choice, which the planner
// resolves by association breaks and B2 cannot.
TEST(RandomTrials, B2IsAlwaysCompatibleWhereEverySubgraphHasASolution) {
  for (const char* name : {"step_ladder_chair", "office_boxes", "ladder_stool_hand_truck"}) {
    const Experiment& e = experiment(name);
    bool feasible = true;
    for (const JointSubgraph& s : e.model.subgraphs) feasible = feasible && s.directions() > 0;
    ASSERT_TRUE(feasible) << name << " has a subgraph without any compatible choice";
    RandomTrialOptions t;
    t.trials = 100'000;
    t.threads = 2;
    const RandomTrialResult r = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t);
    std::printf("[%s B2] %zu trials: non_interlocking %zu, non_assemblable %zu, valid %zu, %.3g trials/s\n", name,
                r.trials, r.non_interlocking, r.non_assemblable, r.valid, r.trials_per_second);
    EXPECT_EQ(r.trials, t.trials) << name;
    expect_counts_add_up(r);
    EXPECT_EQ(r.non_compatible, 0u) << name;
    if (!r.first_valid.empty()) {
      EXPECT_EQ(e.checker->check(r.first_valid), PlanVerdict::Valid) << name;
      EXPECT_EQ(analyzer_verdict(e.decomposition, e.model, r.first_valid, 3), PlanVerdict::Valid) << name;
    }
  }
}

// The fast checker against the general analyzer on random B2 plans of the real experiments
// (most get stuck or fail to interlock, which is where a shortcut in the checker would show);
// experiments whose every subgraph has a solution to draw from (not bed_cot_desk, see above).
TEST(RandomTrials, CheckerAgreesWithTheAnalyzerOnRandomPlans) {
  for (const char* name : {"step_ladder_chair", "office_boxes", "ladder_stool_hand_truck", "bookshelves"}) {
    const Experiment& e = experiment(name);
    std::mt19937_64 rng(11);
    std::vector<DirectionCode> plan(e.model.half_joints.size(), kUnassigned);
    Tally fast;
    for (int trial = 0; trial < 3000; ++trial) {
      for (const JointSubgraph& s : e.model.subgraphs) {
        ASSERT_FALSE(s.solutions.empty()) << name;
        const std::vector<Direction>& sol = s.solutions[rng() % s.solutions.size()];
        for (std::size_t k = 0; k < s.half_joints.size(); ++k) plan[s.half_joints[k].value] = code_of(sol[k]);
      }
      const PlanVerdict v = e.checker->check(plan);
      fast.add(v);
      ASSERT_EQ(v, analyzer_verdict(e.decomposition, e.model, plan, 3)) << name << " trial " << trial;
    }
    std::printf("[%s checker vs analyzer] 3000 plans agree: non_assemblable %zu, non_interlocking %zu, valid %zu\n",
                name, fast.counts[2], fast.counts[3], fast.counts[0]);
  }
}

// ---------------------------------------------------------------------------------------------
// (d) Determinism.

void expect_same(const RandomTrialResult& a, const RandomTrialResult& b, const std::string& what) {
  EXPECT_EQ(a.trials, b.trials) << what;
  EXPECT_EQ(a.non_compatible, b.non_compatible) << what;
  EXPECT_EQ(a.non_interlocking, b.non_interlocking) << what;
  EXPECT_EQ(a.non_assemblable, b.non_assemblable) << what;
  EXPECT_EQ(a.unstable, b.unstable) << what;
  EXPECT_EQ(a.valid, b.valid) << what;
  EXPECT_EQ(a.first_valid_trial, b.first_valid_trial) << what;
  EXPECT_EQ(a.first_valid, b.first_valid) << what;
}

TEST(RandomTrials, SameSeedSameCountsAndPlanOnAnyThreadCount) {
  const Experiment& e = experiment("ladder_stool_hand_truck");
  for (const bool stop : {false, true}) {
    RandomTrialOptions t;
    t.trials = 10 * kRandomTrialChunk + 123;  // a ragged last chunk
    t.seed = 5;
    t.stop_at_first_valid = stop;
    std::vector<RandomTrialResult> runs;
    for (const int threads : {1, 2, 3}) {
      t.threads = threads;
      runs.push_back(run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t));
      expect_counts_add_up(runs.back());
    }
    ASSERT_FALSE(runs[0].first_valid.empty()) << "the fixture needs a valid plan within the trials";
    expect_same(runs[0], runs[1], stop ? "stop, 1 vs 2 threads" : "1 vs 2 threads");
    expect_same(runs[0], runs[2], stop ? "stop, 1 vs 3 threads" : "1 vs 3 threads");
    if (stop) {
      EXPECT_TRUE(runs[0].stopped_at_valid);
      EXPECT_EQ(runs[0].valid, 1u);
      EXPECT_EQ(runs[0].trials, runs[0].first_valid_trial + 1);
    } else {
      EXPECT_EQ(runs[0].trials, t.trials);
    }
  }
  // B1 too (every trial non-compatible, but the draws must still be reproducible to count).
  RandomTrialOptions t;
  t.trials = 3 * kRandomTrialChunk;
  t.threads = 1;
  const RandomTrialResult one = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B1, t);
  t.threads = 2;
  expect_same(one, run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B1, t), "B1 1 vs 2 threads");
}

TEST(RandomTrials, StopAtFirstValidCountsThePrefixOfTheFullRun) {
  // STEP LADDER-CHAIR: valid B2 plans are rare (about 1e-5), so the first one lies many chunks
  // in, where the two threads race past it.
  const Experiment& e = experiment("step_ladder_chair");
  RandomTrialOptions t;
  t.trials = 400'000;
  t.seed = 1;
  t.threads = 2;
  const RandomTrialResult full = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t);
  ASSERT_FALSE(full.first_valid.empty()) << "no valid B2 plan in " << t.trials << " trials";
  std::printf("[step_ladder_chair B2] first valid plan at trial %zu of %zu (%zu valid)\n", full.first_valid_trial,
              full.trials, full.valid);
  t.stop_at_first_valid = true;
  for (const int threads : {1, 2}) {
    t.threads = threads;
    const RandomTrialResult first = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t);
    EXPECT_EQ(first.first_valid_trial, full.first_valid_trial);
    EXPECT_EQ(first.first_valid, full.first_valid);
    EXPECT_EQ(first.trials, full.first_valid_trial + 1);
    EXPECT_EQ(first.valid, 1u);
    EXPECT_EQ(first.stopped_at_valid, first.trials < t.trials);
    EXPECT_FALSE(first.budget_exhausted);
    // Running exactly the trials up to the first valid one gives the same counts.
    RandomTrialOptions prefix_options = t;
    prefix_options.stop_at_first_valid = false;
    prefix_options.trials = full.first_valid_trial + 1;
    const RandomTrialResult prefix =
        run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, prefix_options);
    expect_same(first, prefix, "stop at first valid vs the prefix, threads " + std::to_string(threads));
  }
}

TEST(RandomTrials, DifferentSeedsDrawDifferentTrials) {
  const Experiment& e = experiment("ladder_stool_hand_truck");
  RandomTrialOptions t;
  t.trials = 5 * kRandomTrialChunk;
  t.threads = 2;
  t.seed = 1;
  const RandomTrialResult a = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t);
  t.seed = 2;
  const RandomTrialResult b = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t);
  EXPECT_TRUE(a.non_interlocking != b.non_interlocking || a.first_valid_trial != b.first_valid_trial);
}

TEST(RandomTrials, ATimeBudgetKeepsAPrefixOfWholeChunks) {
  const Experiment& e = experiment("step_ladder_chair");
  RandomTrialOptions t;
  t.trials = 1'000'000'000;
  t.seed = 4;
  t.threads = 2;
  t.time_budget = 0.2;
  const RandomTrialResult r = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t);
  EXPECT_TRUE(r.budget_exhausted);
  EXPECT_LT(r.seconds, 5.0);
  EXPECT_LT(r.trials, t.trials);
  EXPECT_EQ(r.trials % kRandomTrialChunk, 0u);
  expect_counts_add_up(r);
  if (r.trials > 0) {
    // The same trials without a budget give the same counts.
    t.time_budget = 0;
    t.trials = r.trials;
    const RandomTrialResult again = run_random_trials(e.decomposition, e.model, *e.checker, BaselineMode::B2, t);
    EXPECT_FALSE(again.budget_exhausted);
    expect_same(r, again, "budget vs the same trials without one");
  }
}

TEST(RandomTrials, ZeroTrialsAndAMismatchedChecker) {
  const Decomposition d = frame_fixture();
  const JointGraphModel m = build_joint_graph(d);
  const PlanChecker checker(d, m, {});
  RandomTrialOptions t;
  t.trials = 0;
  const RandomTrialResult r = run_random_trials(d, m, checker, BaselineMode::B2, t);
  EXPECT_EQ(r.trials, 0u);
  EXPECT_TRUE(r.first_valid.empty());
  const Experiment& e = experiment("step_ladder_chair");
  EXPECT_THROW(run_random_trials(d, m, *e.checker, BaselineMode::B2, t), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// (e) The pipeline stages.

// configs/<name>.yaml with its pipeline cut after "decomp" and `stage` appended (the shipped
// configs may already plan with another strategy under the id "plan"); design meshes pointed at
// configs/designs/.
std::string config_with_stage(const std::string& name, const std::string& stage) {
  YAML::Node config = YAML::LoadFile(test::source_path("configs/" + name + ".yaml"));
  for (YAML::Node design : config["designs"])
    if (design["mesh"]) design["mesh"] = test::source_path("configs/" + design["mesh"].as<std::string>());
  YAML::Node pipeline(YAML::NodeType::Sequence);
  for (const YAML::Node& entry : config["pipeline"]) {
    pipeline.push_back(entry);
    if (entry["id"].as<std::string>() == "decomp") break;
  }
  EXPECT_EQ(pipeline[pipeline.size() - 1]["id"].as<std::string>(), "decomp") << name;
  pipeline.push_back(YAML::Load(stage));
  config["pipeline"] = pipeline;
  config["seed"] = 1;  // as in experiment(): the seed-1 decompositions
  YAML::Emitter out;
  out << config;
  return test::write_file(test::scratch_dir("baseline-config-" + name), name + ".yaml", out.c_str());
}

// Runs `stage` after "decomp" of configs/<name>.yaml up to it.
pipeline::ExperimentRun run_stage(const std::string& name, const std::string& stage, std::vector<std::string>* info) {
  const std::string config = config_with_stage(name, stage);
  pipeline::RunOptions options;
  options.output_dir = test::scratch_dir("baseline-stage-" + name);
  options.threads = 2;
  if (info) options.on_info = [info](std::string_view m) { info->emplace_back(m); };
  return pipeline::run_experiment(config, {}, registry(), options, "plan");
}

void expect_published_plan(const pipeline::ExperimentRun& run, const std::vector<std::string>& info) {
  const JointPlan& plan = run.context->get<JointPlan>();
  EXPECT_EQ(plan.stats.strategy, "interlocking.random_b2");
  EXPECT_TRUE(judge_joint_plan(plan, 3).empty());
  ASSERT_EQ(plan.designs.size(), plan.decomposition.designs.size());
  for (const DesignPlan& dp : plan.designs) {
    EXPECT_TRUE(dp.interlocking) << dp.design;
    EXPECT_GE(dp.keys.size(), 1u) << dp.design;
    EXPECT_LE(dp.keys.size(), 3u) << dp.design;
    EXPECT_EQ(dp.disassembly.status, DisassemblyStatus::Disassembled) << dp.design;
  }
  // The Table 2 columns, in order, adding up; stopped at the first valid plan.
  const std::vector<std::string> names = {"trials",   "non_compatible", "non_interlocking", "non_assemblable",
                                          "unstable", "valid",          "seconds"};
  ASSERT_GE(plan.stats.figures.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(plan.stats.figures[i].first, names[i]);
  std::map<std::string, double> fig;
  for (const auto& [k, v] : plan.stats.figures) fig[k] = v;
  EXPECT_EQ(fig["valid"], 1.0);
  EXPECT_EQ(fig["non_compatible"], 0.0);
  EXPECT_EQ(fig["trials"],
            fig["non_compatible"] + fig["non_interlocking"] + fig["non_assemblable"] + fig["unstable"] + fig["valid"]);
  EXPECT_EQ(plan.stats.candidates, static_cast<std::size_t>(fig["trials"]));
  bool logged = false;
  for (const std::string& m : info) logged = logged || m.rfind("B2: ", 0) == 0;
  EXPECT_TRUE(logged);
}

TEST(RandomTrialsStage, B2PublishesAPlanTheAnalyzerAccepts) {
  // LADDER-STOOL-HAND TRUCK: about one B2 trial in 2000 is valid with today's decomposition.
  std::vector<std::string> info;
  const pipeline::ExperimentRun run = run_stage(
      "ladder_stool_hand_truck", "{ id: plan, type: interlocking.random_b2, options: { time_budget: 120 } }", &info);
  expect_published_plan(run, info);
}

TEST(RandomTrialsStage, B2OnBookshelvesFindsAPlanExactlyWhenOneExists) {
  // The paper's easiest case. Whether B2 can succeed depends on the decomposition: when its
  // whole space of B2 plans is small it is enumerated, and the stage must publish a plan when
  // one of them is valid and fail with the counts (exit 1) when none is.
  const Experiment& e = experiment("bookshelves");
  double log10_space = 0.0;
  for (const JointSubgraph& s : e.model.subgraphs) log10_space += std::log10(std::max<std::size_t>(1, s.directions()));
  std::optional<bool> exists;
  if (log10_space <= 5.0) exists = enumerate_b2(e.model, *e.checker).counts[0] > 0;
  std::printf("[bookshelves] %zu subgraphs, log10 B2 space %.2f, valid plan %s\n", e.model.subgraphs.size(),
              log10_space, !exists ? "unknown" : (*exists ? "exists" : "does not exist"));
  std::vector<std::string> info;
  const std::string stage =
      "{ id: plan, type: interlocking.random_b2, options: { trials: 2000000, time_budget: 120 } }";
  if (exists.value_or(true)) {
    const pipeline::ExperimentRun run = run_stage("bookshelves", stage, &info);
    expect_published_plan(run, info);
  } else {
    try {
      run_stage("bookshelves", stage, &info);
      ADD_FAILURE() << "the stage published a plan where none is valid";
    } catch (const pipeline::NoSolutionError& err) {
      const std::string what = err.what();
      EXPECT_NE(what.find("2000000 trials"), std::string::npos) << what;
      EXPECT_NE(what.find("valid 0"), std::string::npos) << what;
    }
  }
}

TEST(RandomTrialsStage, B1FailsWithTheCounts) {
  try {
    run_stage("step_ladder_chair",
              "{ id: plan, type: interlocking.random_b1, options: { trials: 50000, time_budget: 30 } }", nullptr);
    ADD_FAILURE() << "B1 found a plan on step_ladder_chair";
  } catch (const pipeline::NoSolutionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("interlocking.random_b1"), std::string::npos) << what;
    EXPECT_NE(what.find("50000 trials"), std::string::npos) << what;
    EXPECT_NE(what.find("non_compatible 50000"), std::string::npos) << what;
  }
}

TEST(RandomTrialsStage, OptionsAreCheckedAndListed) {
  const PluginInfo& b2 = registry().get("interlocking.random_b2");
  const PluginInfo& b1 = registry().get("interlocking.random_b1");
  for (const PluginInfo* p : {&b1, &b2}) {
    EXPECT_EQ(p->kind, PluginKind::Interlocking);
    std::vector<std::string> names;
    for (const config::OptionDoc& o : p->options) names.push_back(o.name);
    EXPECT_EQ(names, (std::vector<std::string>{"max_keys", "joints", "geometry_check", "trials", "stop_at_first_valid", "time_budget"}));
    config::Diagnostics diags;
    EXPECT_EQ(p->create(YAML::Load("{ trials: 0 }"), "x.yaml", "pipeline[2]", diags), nullptr);
    EXPECT_EQ(diags.size(), 1u);
    config::Diagnostics more;
    EXPECT_EQ(p->create(YAML::Load("{ time_budget: -1, wrong: 1 }"), "x.yaml", "pipeline[2]", more), nullptr);
    EXPECT_EQ(more.size(), 2u);
    config::Diagnostics none;
    EXPECT_NE(p->create(YAML::Load("{ trials: 10, stop_at_first_valid: false, max_keys: 2 }"), "x.yaml", "p", none),
              nullptr);
    EXPECT_EQ(none.size(), 0u);
  }
}

}  // namespace
}  // namespace rif
