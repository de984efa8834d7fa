// interlocking.co_construction on cases with known answers and on every shipped experiment, and
// the conformance harness that runs every registered interlocking.* plugin on the same fixtures:
// a plugin either publishes a plan the general analyzer accepts or says there is no solution
// (exit 1); it never publishes a plan the analyzer rejects.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include <algorithm>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/analysis/plan_check.hpp"
#include "rif/config/constraints.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/plan_geometry.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/pipeline/stage.hpp"
#include "support/experiments.hpp"
#include "support/files.hpp"

namespace rif {
namespace {

// An experiment file over YAML cage designs, written into a scratch folder.
std::string write_experiment(const std::string& name, const std::vector<std::pair<std::string, std::string>>& designs,
                             const std::string& plan_stage) {
  const std::string dir = test::scratch_dir("interlocking-" + name);
  std::string cfg = "name: " + name + "\nseed: 1\nunits: mm\ndesigns:\n";
  for (const auto& [design, cages] : designs) {
    test::write_file(dir, design + ".yaml", "units: mm\ncages:\n" + cages);
    cfg += "  - { name: " + design + ", cages: " + design + ".yaml }\n";
  }
  cfg += "pipeline:\n  - { id: cages, type: cage_fitters.yaml }\n  - { id: decomp, type: decomposers.bipartite }\n";
  cfg += "  - { id: plan, type: " + plan_stage + " }\n";
  return test::write_file(dir, name + "-experiment.yaml", cfg);
}

// A 3-cycle: a base, a post on it and a block touching both (the smallest LIG candidate).
const char* kTriangle =
    "  - { name: base,  box: [[0, 0, 0], [300, 100, 20]] }\n"
    "  - { name: post,  box: [[0, 0, 20], [20, 100, 300]] }\n"
    "  - { name: block, box: [[20, 0, 20], [120, 100, 120]] }\n";
// The same, moved: a rigid transform of the first design, so every part is shared.
const char* kTriangleMoved =
    "  - { name: base,  box: [[1000, 0, 0], [1300, 100, 20]] }\n"
    "  - { name: post,  box: [[1000, 0, 20], [1020, 100, 300]] }\n"
    "  - { name: block, box: [[1020, 0, 20], [1120, 100, 120]] }\n";
// Two boards, one on the other: each can always move alone, so two keys are the least.
const char* kPair =
    "  - { name: bottom, box: [[0, 0, 0], [300, 100, 20]] }\n"
    "  - { name: top,    box: [[0, 0, 20], [300, 100, 40]] }\n";

pipeline::ExperimentRun run(const std::string& config, const std::vector<std::string>& overrides = {}) {
  pipeline::RunOptions options;
  options.output_dir = test::scratch_dir("interlocking-run");
  return pipeline::run_experiment(config, overrides, test::shared_registry(), options, "plan");
}

TEST(CoConstruction, TwoCopiesOfATriangleShareEverythingAndNeedOneKey) {
  const auto r = run(write_experiment("triangles", {{"one", kTriangle}, {"two", kTriangleMoved}},
                                      "interlocking.co_construction"));
  const JointPlan& plan = r.context->get<JointPlan>();
  EXPECT_EQ(plan.decomposition.parts.size(), 3u);
  ASSERT_EQ(plan.designs.size(), 2u);
  for (const DesignPlan& d : plan.designs) {
    EXPECT_EQ(d.keys.size(), 1u) << d.design;
    EXPECT_TRUE(d.interlocking) << d.design;
    EXPECT_EQ(d.disassembly.status, DisassemblyStatus::Disassembled) << d.design;
    // The whole design is one LIG: the tree's node forms it with the design's key.
    ASSERT_EQ(d.ligs.size(), 1u) << d.design;
    EXPECT_EQ(d.ligs[0].key, d.keys[0]);
  }
  EXPECT_TRUE(plan.stats.fewer_keys_impossible);
  EXPECT_TRUE(judge_joint_plan(plan, 3).empty());
}

TEST(CoConstruction, TwoBoardsCannotHaveOneKeyAndThatIsProven) {
  const std::string cfg = write_experiment("pair", {{"pair", kPair}}, "interlocking.co_construction");
  try {
    run(cfg, {"pipeline.plan.options.max_keys=1", "pipeline.plan.options.extra_parts=false"});
    FAIL() << "a two-part assembly planned with one key";
  } catch (const pipeline::NoSolutionError& e) {
    EXPECT_NE(std::string(e.what()).find("proven"), std::string::npos) << e.what();
  }
  const auto ok = run(cfg, {"pipeline.plan.options.max_keys=2"});
  const JointPlan& plan = ok.context->get<JointPlan>();
  EXPECT_EQ(plan.designs[0].keys.size(), 2u);
  EXPECT_EQ(plan.decomposition.parts.size(), 2u);  // two keys need no extra part
}

TEST(CoConstruction, AsksForAnExtraPartWhenNoPlanExistsWithoutIt) {
  // The edge between the two boards is in no cycle; the co-decomposition proposes a connector
  // touching both, which makes a 3-cycle: one LIG, one key (as for the triangle above).
  const std::string cfg = write_experiment("pair-extra", {{"pair", kPair}}, "interlocking.co_construction");
  const auto r = run(cfg, {"pipeline.plan.options.max_keys=1"});
  const JointPlan& plan = r.context->get<JointPlan>();
  ASSERT_EQ(plan.decomposition.parts.size(), 3u);
  EXPECT_TRUE(plan.decomposition.parts[2].extra);
  ASSERT_EQ(plan.designs.size(), 1u);
  EXPECT_EQ(plan.designs[0].assembly.parts.size(), 3u);
  EXPECT_EQ(plan.designs[0].keys.size(), 1u);
  EXPECT_TRUE(plan.designs[0].interlocking);
  EXPECT_TRUE(judge_joint_plan(plan, 1).empty());
  EXPECT_EQ(plan.stats.figure("extra_parts_inserted"), 1.0);
  // The connector is a proper cage of the design: it touches both boards and overlaps neither.
  const DecomposedDesign& dd = plan.decomposition.designs[0];
  ASSERT_EQ(dd.cages.size(), 3u);
  EXPECT_TRUE(dd.cages[2].extra);
  EXPECT_EQ(dd.parts_graph.edge_count(), 3u);
  EXPECT_TRUE(dd.weak_edges.empty());
}

TEST(CoConstruction, SearchesOnPastItsNodeBudgetsRatherThanGiveUpWithTimeLeft) {
  // Node budgets of one, and nothing else to try (no association breaks, no other
  // decomposition, no extra parts): every search ends on its budget, not a proof. The planner
  // must still search on, within its time budget, and find the plan office_boxes has.
  pipeline::RunOptions options;
  options.output_dir = test::scratch_dir("co-construction-past-budget");
  const pipeline::ExperimentRun r = pipeline::run_experiment(
      test::source_path("configs/office_boxes.yaml"),
      {"pipeline.plan.options.fallback_nodes=1", "pipeline.plan.options.tree_candidates=1",
       "pipeline.plan.options.break_association=false", "pipeline.plan.options.try_alternatives=false",
       "pipeline.plan.options.extra_parts=false", "pipeline.plan.options.minimize_keys=false"},
      test::shared_registry(), options, "plan");
  const JointPlan& plan = r.context->get<JointPlan>();
  EXPECT_TRUE(judge_joint_plan(plan, 3).empty());
  EXPECT_EQ(plan.stats.figure("found_past_node_budget"), 1.0);
  EXPECT_EQ(plan.stats.association_breaks, 0u);
  EXPECT_EQ(plan.stats.decomposition_rank, 0u);
}

TEST(CoConstruction, LearnsFromThePartSolidsWhatTheJointModelMisses) {
  // step_ladder_chair's first plans fail on their solids. Taking the blockings their solids
  // lose out of the joint model must cost fewer geometric tests than testing plan after plan,
  // and still give a plan whose solids hold.
  const std::string cfg = test::source_path("configs/step_ladder_chair.yaml");
  const auto learned = run(cfg, {"pipeline.plan.options.minimize_keys=false"});
  const auto plain = run(cfg, {"pipeline.plan.options.minimize_keys=false", "pipeline.plan.options.learn_from_solids=false"});
  const JointPlan& a = learned.context->get<JointPlan>();
  const JointPlan& b = plain.context->get<JointPlan>();
  for (const JointPlan* plan : {&a, &b}) {
    EXPECT_TRUE(judge_joint_plan(*plan, 3).empty());
    EXPECT_FALSE(plan_geometry_problem(*plan, test::default_catalog().entries).has_value());
  }
  ASSERT_TRUE(a.stats.figure("solid_corrections").has_value());
  EXPECT_GT(*a.stats.figure("solid_corrections"), 0.0);
  EXPECT_FALSE(b.stats.figure("solid_corrections").has_value());
  EXPECT_LT(*a.stats.figure("geometry_rejections"), *b.stats.figure("geometry_rejections"));

  // A design set (not shipped) whose every plan of the uncorrected model fails on its solids
  // (an unused dovetail socket of bookshelf_2 opens the mortise that holds bookshelf_3's
  // upright): 3,253 rejections in 60 s before; it plans once the model has learned that.
  const std::string dir = test::scratch_dir("co-construction-learn");
  std::string yaml = "name: learn\nseed: 3\nunits: mm\ndesigns:\n";
  for (const char* d : {"bookshelf_2", "bookshelf_3", "chair", "laundry_box"})
    yaml += std::string("  - { name: ") + d + ", mesh: " + test::source_path(std::string("configs/designs/") + d + ".obj") +
            " }\n";
  yaml += "pipeline:\n  - { id: cages, type: cage_fitters.plane_grid }\n  - { id: decomp, type: decomposers.bipartite }\n"
          "  - { id: plan, type: interlocking.co_construction }\n  - { id: meshes, type: exporters.meshes }\n";
  const auto set = run(test::write_file(dir, "learn.yaml", yaml));
  const JointPlan& plan = set.context->get<JointPlan>();
  EXPECT_TRUE(judge_joint_plan(plan, 3).empty());
  EXPECT_FALSE(plan_geometry_problem(plan, test::default_catalog().entries).has_value());
  EXPECT_GT(plan.stats.figure("solid_corrections").value_or(0.0), 0.0);
  EXPECT_LT(plan.stats.figure("geometry_rejections").value_or(1e9), 50.0);
}

TEST(CoConstruction, EveryPaperExperimentInterlocksWithAtMostThreeKeys) {
  for (const std::string& name : test::paper_experiments()) {
    pipeline::RunOptions options;
    options.output_dir = test::scratch_dir("co-construction-" + name);
    const pipeline::ExperimentRun r = pipeline::run_experiment(test::source_path("configs/" + name + ".yaml"),
                                                               {"pipeline.plan.options.key_search_nodes=100000"},
                                                               test::shared_registry(), options, "plan");
    const JointPlan& plan = r.context->get<JointPlan>();
    // One free direction per half joint, shared by every design that uses it.
    ASSERT_EQ(plan.directions.size(), plan.model.half_joints.size()) << name;
    // The analyzer, from the half joints' directions: Eq. 3 at every joint, the catalog's
    // geometry, 1 to 3 keys, interlocking, straight-line disassembly.
    for (const std::string& p : judge_joint_plan(plan, 3)) ADD_FAILURE() << name << ": " << p;
    // And its part solids hold as planned (the test `rif verify` makes of the written output).
    const auto geometry = plan_geometry_problem(plan, test::default_catalog().entries);
    EXPECT_FALSE(geometry.has_value()) << name << ": " << geometry.value_or("");
    // Functional stability, from the config's rules: no joint leaves a part free along a
    // forbidden direction, and (keys_stay_put) no key can move alone along -z.
    config::Diagnostics diags;
    const config::FunctionalStability fs = config::load_functional_stability(r.config, diags);
    ASSERT_TRUE(diags.empty()) << name;
    std::size_t rules_hit = 0;
    for (std::size_t di = 0; di < plan.designs.size(); ++di) {
      const DesignPlan& d = plan.designs[di];
      const DecomposedDesign& dd = plan.decomposition.designs[di];
      for (const PlannedJoint& j : d.joints) {
        const auto fa = config::forbidden_directions(fs, d.design, dd.cages[j.cage_a.value].box, false);
        const auto fb = config::forbidden_directions(fs, d.design, dd.cages[j.cage_b.value].box, false);
        rules_hit += !fa.empty() + !fb.empty();
        EXPECT_EQ(std::count(fa.begin(), fa.end(), j.free_of_a), 0) << name << " " << d.design;
        EXPECT_EQ(std::count(fb.begin(), fb.end(), opposite(j.free_of_a)), 0) << name << " " << d.design;
      }
      if (fs.keys_stay_put) {
        const InterlockingReport report = analyze_interlocking(blocking_graphs(d.assembly));
        for (const PartSet& group : report.movable[index(Direction::NegZ)])
          EXPECT_GT(group.count(), 1u) << name << " " << d.design << ": a key can fall out along -z";
      }
    }
    if (name == "ladder_stool_hand_truck") {
      EXPECT_GT(rules_hit, 0u) << "the rules of the config reach no part";
    }
    // The tidy pass is a preference: it never makes the undesirable estimate worse, and the plan
    // it leaves is the one whose estimate is reported.
    const double before = plan.stats.figure("undesirable_before_tidy").value_or(-1);
    const double after = plan.stats.figure("undesirable_after_tidy").value_or(-1);
    ASSERT_GE(before, 0.0) << name;
    EXPECT_LE(after, before) << name;
    EXPECT_NEAR(score_undesirable(plan).penalty(), after, 1e-6) << name;
    std::string line;
    for (const DesignPlan& d : plan.designs) {
      EXPECT_GE(d.keys.size(), 1u) << name << " " << d.design;
      EXPECT_LE(d.keys.size(), 3u) << name << " " << d.design;
      line += " " + d.design + ":" + std::to_string(d.keys.size());
    }
    double seconds = 0;
    for (const auto& t : r.timings)
      if (t.id == "plan") seconds = t.seconds;
    std::printf("[co_construction] %-24s keys%s  %.3f s  %s\n", name.c_str(), line.c_str(), seconds,
                plan.stats.key_bound_note.c_str());
  }
}

TEST(CoConstruction, SameSeedSamePlanWhateverTheThreads) {
  const std::string cfg = test::source_path("configs/shoe_rack_laundry_box.yaml");
  std::vector<std::vector<Direction>> plans;
  for (int threads : {1, 2}) {
    pipeline::RunOptions options;
    options.output_dir = test::scratch_dir("co-construction-threads");
    options.threads = threads;
    const auto r = pipeline::run_experiment(cfg, {"pipeline.plan.options.minimize_keys=false"}, test::shared_registry(),
                                            options, "plan");
    plans.push_back(r.context->get<JointPlan>().directions);
  }
  EXPECT_EQ(plans[0], plans[1]);
}

TEST(CoConstruction, BadOptionsAreLocatedErrors) {
  const std::string cfg = test::source_path("configs/step_ladder_chair.yaml");
  const auto message = [&](const std::string& set) {
    try {
      pipeline::prepare(cfg, {set}, test::shared_registry());
    } catch (const config::ConfigError& e) {
      std::string all;
      for (const auto& d : e.diagnostics()) all += d.format() + "\n";
      return all;
    }
    return std::string("no error");
  };
  EXPECT_NE(message("pipeline.plan.options.joints=[joints.mortise_tenon,joints.foo]")
                .find("step_ladder_chair.yaml:12:5: pipeline[2] (interlocking.co_construction): options.joints[1]: "
                      "unknown plugin 'joints.foo'"),
            std::string::npos);
  EXPECT_NE(message("pipeline.plan.options.joints=[joints.halved,joints.halved]").find("listed twice"), std::string::npos);
  EXPECT_NE(message("pipeline.plan.options.joints=[cage_fitters.voxel]").find("is not a joints.* plugin"),
            std::string::npos);
  EXPECT_NE(message("pipeline.plan.options.dependency=maybe").find("must be one of: prefer, require, off"),
            std::string::npos);
  EXPECT_NE(message("pipeline.plan.options.max_keys=0").find("max_keys"), std::string::npos);
}

TEST(InterlockingConformance, EveryStrategyPublishesOnlyPlansTheAnalyzerAccepts) {
  std::vector<std::string> strategies;
  for (const PluginInfo* info : test::shared_registry().list())
    if (info->kind == PluginKind::Interlocking) strategies.push_back(info->full_name());
  ASSERT_FALSE(strategies.empty());
  for (const std::string& s : strategies) {
    const std::vector<std::string> configs = {
        write_experiment("conf-triangles", {{"one", kTriangle}, {"two", kTriangleMoved}}, s),
        write_experiment("conf-pair", {{"pair", kPair}}, s),
    };
    std::size_t solved = 0;
    for (const std::string& cfg : configs) {
      try {
        const auto r = run(cfg);
        const JointPlan& plan = r.context->get<JointPlan>();
        EXPECT_EQ(plan.stats.strategy, s);
        for (const std::string& p : judge_joint_plan(plan, 3)) ADD_FAILURE() << s << " " << cfg << ": " << p;
        ++solved;
      } catch (const pipeline::NoSolutionError& e) {
        // Allowed (a strategy may fail), but it must say why.
        EXPECT_GT(std::string(e.what()).size(), s.size() + 10) << s;
      }
    }
    std::printf("[conformance] %-36s solved %zu of %zu fixtures\n", s.c_str(), solved, configs.size());
    if (s == "interlocking.co_construction") {
      EXPECT_EQ(solved, configs.size());
    }
  }
}

}  // namespace
}  // namespace rif
