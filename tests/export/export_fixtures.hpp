#pragma once
// Plans for the exporter tests: "bench" places one part twice (its legs "P1" and "P1#2"),
// "table" once; and the main job's plan with its solids. Each exporter is run into a scratch
// folder the way the pipeline runs it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plugins/joints/mortise_tenon/mortise_tenon.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/pipeline/stage.hpp"
#include "solids/solids_fixtures.hpp"
#include "support/experiments.hpp"
#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif::export_test {

struct PlanWithSolids {
  JointPlan plan;
  PartSolids solids;
  std::string name;
};

// "bench": two legs P1 (40 x 40 x 300 mm) under the ends of a board P2 (400 x 40 x 20);
// "table": one leg under the board's middle.
inline const PlanWithSolids& bench_and_table() {
  static const PlanWithSolids out = [] {
    solids_test::Builder k;
    const std::size_t leg = k.part(40, 40, 300);
    const std::size_t board = k.part(400, 40, 20);
    const std::size_t bench = k.design("bench");
    k.cage(bench, "leg_left", test::box(0, 0, 0, 40, 40, 300), leg);
    k.cage(bench, "leg_right", test::box(360, 0, 0, 400, 40, 300), leg);
    k.cage(bench, "board", test::box(0, 0, 300, 400, 40, 320), board);
    const std::size_t table = k.design("table");
    k.cage(table, "leg", test::box(180, 0, 0, 220, 40, 300), leg);
    k.cage(table, "board", test::box(0, 0, 300, 400, 40, 320), board);
    static const plugins::joints::MortiseTenon type(plugins::joints::MortiseTenon::Options{});
    const std::vector<JointCatalogEntry> catalog = {{"joints.mortise_tenon", &type}};
    PlanWithSolids p;
    p.name = "bench_and_table";
    p.plan = solids_test::plan_for(k.done(), catalog);
    p.solids = build_part_solids(p.plan, catalog);
    return p;
  }();
  return out;
}

// The main job (configs/step_ladder_chair.yaml) up to its solids.
inline const PlanWithSolids& main_job() {
  static const PlanWithSolids out = [] {
    pipeline::RunOptions options;
    options.output_dir = test::scratch_dir("export-main-job");
    const pipeline::ExperimentRun run = pipeline::run_experiment(
        test::source_path("configs/step_ladder_chair.yaml"), {}, test::shared_registry(), options, "meshes");
    return PlanWithSolids{run.context->get<JointPlan>(), run.context->get<PartSolids>(), "step_ladder_chair"};
  }();
  return out;
}

// Runs `stage` on `p` (with its solids unless told not to) into a fresh folder; returns it.
inline std::string run_stage(pipeline::Stage& stage, const PlanWithSolids& p, const std::string& tag,
                             bool with_solids = true, std::vector<std::string>* infos = nullptr) {
  const std::string dir = test::scratch_dir(tag);
  config::ExperimentConfig config;
  config.name = p.name;
  pipeline::RunOptions run;
  run.output_dir = dir;
  run.registry = &test::shared_registry();
  if (infos) run.on_info = [infos](std::string_view m) { infos->push_back(std::string(m)); };
  pipeline::Context ctx(config, run);
  ctx.put_value(p.plan);
  if (with_solids) ctx.put_value(p.solids);
  stage.run(ctx);
  return dir;
}

}  // namespace rif::export_test
