// PlanChecker, the fast judge every interlocking strategy calls, against the general analyzer
// (blocking graphs from the assembly, find_keys, is_interlocking, the straight-line planner) on
// random complete plans of every shipped experiment; and may_complete's soundness: it never
// rules out a partial plan that has a valid completion.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include <array>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/blocking_graph.hpp"
#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/analysis/plan_check.hpp"
#include "rif/model/joint_plan.hpp"
#include "support/experiments.hpp"
#include <cstdio>

namespace rif {
namespace {

// The assembly of design `di` under `codes`: cages as parts, connections as joints.
Assembly assembly_of(const Decomposition& d, const JointGraphModel& m, std::size_t di,
                     const std::vector<DirectionCode>& codes) {
  Assembly a;
  for (const DecomposedCage& c : d.designs[di].cages) a.parts.push_back({c.label, c.box});
  for (const DesignConnection& c : m.connections[di]) {
    const Direction local = kAllDirections[static_cast<std::size_t>(codes[c.half_a.value])];
    a.joints.push_back({c.cage_a.value, c.cage_b.value, d.designs[di].cages[c.cage_a.value].pose.rotation.apply(local)});
  }
  return a;
}

// Checker options with at most `n` keys and no stability rule.
PlanCheckOptions keys_at_most(std::size_t n) {
  PlanCheckOptions o;
  o.max_keys = n;
  return o;
}

// A random complete plan: one solution per subgraph, drawn uniformly. False (and `codes`
// partly written) when a subgraph has no solution, so there is no complete plan to draw.
bool random_plan(const JointGraphModel& m, std::mt19937_64& rng, std::vector<DirectionCode>& codes) {
  for (const JointSubgraph& sub : m.subgraphs) {
    if (sub.solutions.empty()) return false;
    assign_solution(sub, rng() % sub.solutions.size(), codes);
  }
  return true;
}

TEST(PlanChecker, AgreesWithTheGeneralAnalyzerOnRandomPlans) {
  std::size_t compared = 0, valid = 0, assemblable = 0, interlocking = 0;
  for (const std::string& name : test::paper_experiments()) {
    const test::PlannedExperiment e = test::experiment_problem(name);
    const PlanChecker checker(e.decomposition, e.model, keys_at_most(64));
    std::mt19937_64 rng(7);
    std::vector<DirectionCode> codes(e.model.half_joints.size(), kUnassigned);
    for (int trial = 0; trial < 300; ++trial) {
      if (!random_plan(e.model, rng, codes)) break;  // a contradictory subgraph: no complete plan to compare
      for (std::size_t di = 0; di < e.decomposition.designs.size(); ++di) {
        const DesignCheck fast = checker.check_design(di, codes);
        const Assembly a = assembly_of(e.decomposition, e.model, di, codes);
        const DisassemblyPlan plan = plan_disassembly(a);
        const InterlockingReport report = analyze_interlocking(blocking_graphs(a));
        ++compared;
        const bool general_assemblable = plan.status == DisassemblyStatus::Disassembled;
        ASSERT_NE(fast.verdict, PlanVerdict::NonCompatible) << name;
        ASSERT_EQ(fast.verdict != PlanVerdict::NonAssemblable, general_assemblable)
            << name << " design " << di << " trial " << trial;
        if (!general_assemblable) continue;
        ++assemblable;
        std::vector<CageId> keys;
        for (const std::size_t k : report.keys.members()) keys.push_back(CageId(static_cast<CageId::value_type>(k)));
        ASSERT_EQ(fast.keys, keys) << name << " design " << di;
        const bool general_ok = report.interlocking && !keys.empty();
        ASSERT_EQ(fast.verdict == PlanVerdict::Valid, general_ok) << name << " design " << di;
        interlocking += general_ok;
        valid += fast.verdict == PlanVerdict::Valid;
      }
    }
  }
  std::printf("[plan check] %zu design plans compared, %zu assemblable, %zu interlocking\n", compared, assemblable,
              interlocking);
  EXPECT_GT(compared, 1000u);
  // The comparison must see both outcomes of each check to mean anything.
  EXPECT_GT(assemblable, 0u);
  EXPECT_LT(assemblable, compared);
  EXPECT_GT(interlocking, 0u);
  EXPECT_EQ(valid, interlocking);
}

TEST(PlanChecker, MayCompleteNeverRulesOutAValidPlan) {
  // Take valid complete plans (found by random sampling), then erase random subgraphs: every
  // such partial plan has a valid completion (the original), so may_complete must say maybe.
  std::size_t partials = 0;
  for (const std::string& name : test::paper_experiments()) {
    const test::PlannedExperiment e = test::experiment_problem(name);
    const PlanChecker checker(e.decomposition, e.model, keys_at_most(3));
    std::mt19937_64 rng(11);
    std::vector<DirectionCode> codes(e.model.half_joints.size(), kUnassigned);
    std::size_t found = 0;
    for (int trial = 0; trial < 200000 && found < 20; ++trial) {
      if (!random_plan(e.model, rng, codes)) break;
      if (checker.check(codes) != PlanVerdict::Valid) continue;
      ++found;
      for (int k = 0; k < 20; ++k) {
        std::vector<DirectionCode> partial = codes;
        for (const JointSubgraph& sub : e.model.subgraphs)
          if (rng() % 2)
            for (const HalfJointId h : sub.half_joints) partial[h.value] = kUnassigned;
        for (std::size_t di = 0; di < checker.design_count(); ++di)
          ASSERT_TRUE(checker.may_complete(di, partial)) << name << " design " << di;
        ++partials;
      }
    }
  }
  std::printf("[plan check] %zu partial plans of valid plans, none ruled out\n", partials);
  EXPECT_GT(partials, 0u);
}

TEST(PlanChecker, MayCompleteExplanationsHoldWhateverElseIsChosen) {
  // A "no" from may_complete names the connections it rests on. Keep the subgraphs holding
  // them and redraw every other subgraph (another solution, or unassigned): the verdict must
  // stay "no". A wrong explanation would let conflict-directed backjumping skip valid plans.
  std::size_t failures = 0, narrower = 0, variants = 0;
  for (const std::string& name : test::paper_experiments()) {
    const test::PlannedExperiment e = test::experiment_problem(name);
    const std::vector<std::size_t> subgraph_of = subgraph_of_half_joints(e.model);
    for (const bool stay_put : {false, true}) {
      for (const std::size_t keys : {1u, 2u, 3u}) {
        PlanCheckOptions o = keys_at_most(keys);
        o.keys_stay_put = stay_put;
        const PlanChecker checker(e.decomposition, e.model, o);
        std::mt19937_64 rng(23 + keys);
        std::vector<std::uint32_t> why;
        for (int trial = 0; trial < 150; ++trial) {
          std::vector<DirectionCode> codes(e.model.half_joints.size(), kUnassigned);
          std::vector<bool> assigned(e.model.subgraphs.size(), false);
          for (std::size_t sg = 0; sg < e.model.subgraphs.size(); ++sg) {
            const JointSubgraph& sub = e.model.subgraphs[sg];
            if (sub.solutions.empty() || rng() % 3 == 0) continue;
            assign_solution(sub, rng() % sub.solutions.size(), codes);
            assigned[sg] = true;
          }
          for (std::size_t di = 0; di < checker.design_count(); ++di) {
            if (checker.may_complete(di, codes, why)) {
              ASSERT_TRUE(why.empty());
              ASSERT_TRUE(checker.may_complete(di, codes));
              continue;
            }
            ASSERT_FALSE(checker.may_complete(di, codes)) << "the two forms must agree";
            ++failures;
            std::vector<bool> kept(e.model.subgraphs.size(), false);
            for (const std::uint32_t ci : why) {
              ASSERT_LT(ci, e.model.connections[di].size());
              kept[subgraph_of[e.model.connections[di][ci].half_a.value]] = true;
            }
            std::size_t kept_count = 0, assigned_count = 0;
            for (std::size_t sg = 0; sg < kept.size(); ++sg) {
              kept_count += kept[sg];
              assigned_count += assigned[sg];
            }
            narrower += kept_count < assigned_count;
            for (int v = 0; v < 10; ++v) {
              std::vector<DirectionCode> other = codes;
              for (std::size_t sg = 0; sg < e.model.subgraphs.size(); ++sg) {
                const JointSubgraph& sub = e.model.subgraphs[sg];
                if (kept[sg]) continue;
                if (sub.solutions.empty() || rng() % 3 == 0) clear_solution(sub, other);
                else assign_solution(sub, rng() % sub.solutions.size(), other);
              }
              ++variants;
              ASSERT_FALSE(checker.may_complete(di, other))
                  << name << " design " << di << " keys " << keys << " stay_put " << stay_put << " trial " << trial;
            }
          }
        }
      }
    }
  }
  std::printf("[plan check] %zu explained failures (%zu narrower than the whole plan), %zu redrawn variants all fail\n",
              failures, narrower, variants);
  EXPECT_GT(failures, 1000u);
  // The explanations must actually leave something out, or backjumping gains nothing.
  EXPECT_GT(narrower, failures / 4);
}

// Random corrections of the joint model (PlanCheckOptions::extra_free): about one connection in
// four gets one or two extra free directions for some of its directions.
std::vector<std::vector<std::array<std::uint8_t, 6>>> random_corrections(const JointGraphModel& m, std::mt19937_64& rng) {
  std::vector<std::vector<std::array<std::uint8_t, 6>>> extra(m.connections.size());
  for (std::size_t di = 0; di < m.connections.size(); ++di) {
    extra[di].assign(m.connections[di].size(), {});
    for (auto& per_direction : extra[di])
      for (std::uint8_t& mask : per_direction)
        if (rng() % 4 == 0) mask = static_cast<std::uint8_t>((1U << (rng() % 6)) | (rng() % 2 ? 1U << (rng() % 6) : 0U));
  }
  return extra;
}

TEST(PlanChecker, CorrectionsFreeJointsAsTheGeneralAnalyzerSees) {
  // With extra free directions, the keys and the interlocking verdict must be those of the
  // general analyzer on blocking graphs where each joint blocks all but its free directions.
  std::size_t compared = 0, changed = 0;
  for (const std::string& name : test::paper_experiments()) {
    const test::PlannedExperiment e = test::experiment_problem(name);
    std::mt19937_64 rng(31);
    PlanCheckOptions o = keys_at_most(64);
    o.extra_free = random_corrections(e.model, rng);
    const PlanChecker plain(e.decomposition, e.model, keys_at_most(64));
    const PlanChecker corrected(e.decomposition, e.model, o);
    std::vector<DirectionCode> codes(e.model.half_joints.size(), kUnassigned);
    for (int trial = 0; trial < 200; ++trial) {
      if (!random_plan(e.model, rng, codes)) break;
      for (std::size_t di = 0; di < e.decomposition.designs.size(); ++di) {
        const DesignCheck fast = corrected.check_design(di, codes);
        if (fast.verdict == PlanVerdict::NonAssemblable || fast.verdict == PlanVerdict::NonCompatible) continue;
        BlockingGraphs g(e.decomposition.designs[di].cages.size());
        for (std::size_t ci = 0; ci < e.model.connections[di].size(); ++ci) {
          const DesignConnection& c = e.model.connections[di][ci];
          const DirectionCode wa = corrected.joint_direction(di, ci, codes);
          ASSERT_GE(wa, 0);
          const std::uint8_t free = static_cast<std::uint8_t>((1U << wa) | o.extra_free[di][ci][static_cast<std::size_t>(wa)]);
          for (int d = 0; d < 6; ++d)
            if (!((free >> d) & 1U)) g.add_block(c.cage_a.value, c.cage_b.value, Direction(d));
        }
        const InterlockingReport report = analyze_interlocking(g);
        std::vector<CageId> keys;
        for (const std::size_t k : report.keys.members()) keys.push_back(CageId(static_cast<CageId::value_type>(k)));
        ASSERT_EQ(fast.keys, keys) << name << " design " << di << " trial " << trial;
        ASSERT_EQ(fast.verdict == PlanVerdict::Valid, report.interlocking && !keys.empty()) << name << " design " << di;
        changed += plain.check_design(di, codes).keys != fast.keys;
        ++compared;
      }
    }
  }
  std::printf("[plan check] %zu corrected design plans compared, %zu with other keys than uncorrected\n", compared,
              changed);
  EXPECT_GT(compared, 500u);
  EXPECT_GT(changed, compared / 10);  // the corrections must matter, or this checks nothing
}

TEST(PlanChecker, MayCompleteWithCorrectionsStaysSoundAndExplained) {
  // The bounds and explanations of may_complete hold on a corrected model too: partial plans of
  // valid plans are never ruled out, and a "no" survives redrawing what it does not name.
  std::size_t partials = 0, failures = 0;
  for (const std::string& name : test::paper_experiments()) {
    const test::PlannedExperiment e = test::experiment_problem(name);
    const std::vector<std::size_t> subgraph_of = subgraph_of_half_joints(e.model);
    std::mt19937_64 rng(41);
    PlanCheckOptions o = keys_at_most(3);
    o.extra_free = random_corrections(e.model, rng);
    const PlanChecker checker(e.decomposition, e.model, o);
    std::vector<DirectionCode> codes(e.model.half_joints.size(), kUnassigned);
    std::vector<std::uint32_t> why;
    for (int trial = 0; trial < 20000; ++trial) {
      if (!random_plan(e.model, rng, codes)) break;
      const bool valid = checker.check(codes) == PlanVerdict::Valid;
      std::vector<DirectionCode> partial = codes;
      std::vector<bool> kept_assigned(e.model.subgraphs.size(), true);
      for (std::size_t sg = 0; sg < e.model.subgraphs.size(); ++sg)
        if (rng() % 2) {
          clear_solution(e.model.subgraphs[sg], partial);
          kept_assigned[sg] = false;
        }
      for (std::size_t di = 0; di < checker.design_count(); ++di) {
        const bool maybe = checker.may_complete(di, partial, why);
        if (valid) {
          ASSERT_TRUE(maybe) << name << " design " << di;
          ++partials;
          continue;
        }
        if (maybe || trial % 10 != 0) continue;
        ++failures;
        std::vector<bool> kept(e.model.subgraphs.size(), false);
        for (const std::uint32_t ci : why) kept[subgraph_of[e.model.connections[di][ci].half_a.value]] = true;
        for (int v = 0; v < 5; ++v) {
          std::vector<DirectionCode> other = partial;
          for (std::size_t sg = 0; sg < e.model.subgraphs.size(); ++sg) {
            const JointSubgraph& sub = e.model.subgraphs[sg];
            if (kept[sg]) continue;
            if (rng() % 3 == 0) clear_solution(sub, other);
            else assign_solution(sub, rng() % sub.solutions.size(), other);
          }
          ASSERT_FALSE(checker.may_complete(di, other)) << name << " design " << di << " trial " << trial;
        }
      }
    }
  }
  std::printf("[plan check] corrected model: %zu partial plans of valid plans kept, %zu explained failures hold\n",
              partials, failures);
  EXPECT_GT(partials, 0u);
  EXPECT_GT(failures, 100u);
}

TEST(PlanChecker, MayCompleteRulesOutHopelessPartialPlans) {
  // On a design, a partial plan that already gives more than max_keys sure keys is hopeless.
  const test::PlannedExperiment e = test::experiment_problem("step_ladder_chair");
  const PlanChecker strict(e.decomposition, e.model, keys_at_most(1));
  std::mt19937_64 rng(3);
  std::size_t ruled_out = 0, tried = 0;
  std::vector<DirectionCode> codes(e.model.half_joints.size(), kUnassigned);
  for (int trial = 0; trial < 2000; ++trial) {
    ASSERT_TRUE(random_plan(e.model, rng, codes));
    for (std::size_t di = 0; di < strict.design_count(); ++di) {
      ++tried;
      const bool maybe = strict.may_complete(di, codes);
      // With everything assigned, may_complete is a necessary condition of validity...
      if (strict.check_design(di, codes).verdict == PlanVerdict::Valid) {
        ASSERT_TRUE(maybe);
      }
      ruled_out += !maybe;
    }
  }
  // ... and it does rule out most random complete plans (most have several keys).
  EXPECT_GT(ruled_out, tried / 2);
}

}  // namespace
}  // namespace rif
