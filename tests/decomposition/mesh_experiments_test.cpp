// The shipped mesh experiments (configs/*.yaml: cage_fitters.plane_grid on configs/designs/*.obj,
// then decomposers.bipartite) through the real pipeline: a regression guard on the number of
// common parts each reaches (the guided splits of the decomposer recover the boards the mesh
// union fused), the invariants (those of rif::check_decomposition, and every alignment of the
// input kept where the experiment's decomposer keeps alignments), and the same result on one or
// two threads. Prints the numbers.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/semantics.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

struct MeshExperiment {
  std::string name;
  // The most common parts allowed: what the decomposer reaches today (Table 1 in brackets).
  std::size_t most_parts;
  // Table 1's #C.
  std::size_t paper;
};

std::vector<MeshExperiment> mesh_experiments() {
  return {
      {"step_ladder_chair", 9, 9},        {"bookshelves", 8, 8},
      {"bed_cot_desk", 11, 11},           {"ladder_stool_hand_truck", 11, 11},
      {"bookshelf_table_chairs", 16, 16}, {"office_boxes", 11, 11},
      {"shoe_rack_laundry_box", 10, 10},
  };
}

struct Outcome {
  std::size_t parts = 0;
  double objective = 0.0;
  std::vector<std::string> problems;
  // Whether the experiment's decomposer keeps alignments (its keep_alignments option).
  bool keeps_alignments = false;
  std::size_t alignments_kept = 0;
  std::size_t alignments_total = 0;
  std::vector<std::string> lost_alignments;
  std::string parts_used;
};

Outcome run_experiment(const std::string& name, int threads) {
  Registry registry;
  plugins::register_all(registry);
  pipeline::Prepared prepared = pipeline::prepare(test::source_path("configs/" + name + ".yaml"), {}, registry);
  pipeline::RunOptions options;
  options.output_dir = test::scratch_dir("mesh-" + name + "-" + std::to_string(threads));
  options.registry = &registry;
  options.threads = threads;
  Outcome out;
  for (std::size_t i = 0; i < prepared.pipeline.size(); ++i) {
    const auto* stage = dynamic_cast<const plugins::decomposers::BipartiteDecomposer*>(&prepared.pipeline.stage(i));
    if (stage) out.keeps_alignments = stage->options().keep_alignments;
  }
  pipeline::Context ctx(prepared.config, options);
  prepared.pipeline.run(ctx);
  const Decomposition& d = ctx.get<Decomposition>();
  const CageSet& cages = ctx.get<CageSet>();
  out.parts = d.stats.common_parts;
  out.objective = d.stats.objective;
  out.problems = check_decomposition(d, cages, 0.2);
  out.lost_alignments = lost_alignments(d, cages, compute_semantics(cages));
  for (const DecomposedDesign& dd : d.designs) {
    out.alignments_kept += dd.alignments_kept;
    out.alignments_total += dd.alignments_total;
    out.parts_used += (out.parts_used.empty() ? "" : ", ") + dd.design + " " + std::to_string(dd.parts_used());
  }
  return out;
}

TEST(MeshExperiments, CommonPartsDoNotRegress) {
  for (const MeshExperiment& e : mesh_experiments()) {
    const Outcome two = run_experiment(e.name, 2);
    std::printf("[mesh experiment] %-24s #C %zu (guard %zu, Table 1 %zu), alignments kept %zu of %zu%s; %s\n",
                e.name.c_str(), two.parts, e.most_parts, e.paper, two.alignments_kept, two.alignments_total,
                two.keeps_alignments ? "" : " (not enforced)", two.parts_used.c_str());
    EXPECT_LE(two.parts, e.most_parts) << e.name;
    EXPECT_LE(two.parts, e.paper) << e.name;
    for (const std::string& p : two.problems) ADD_FAILURE() << e.name << ": " << p;
    if (two.keeps_alignments) {
      EXPECT_EQ(two.alignments_kept, two.alignments_total) << e.name;
      for (const std::string& p : two.lost_alignments) ADD_FAILURE() << e.name << ": " << p;
    }
    const Outcome one = run_experiment(e.name, 1);
    EXPECT_EQ(one.parts, two.parts) << e.name;
    EXPECT_EQ(one.objective, two.objective) << e.name;
  }
}

}  // namespace
}  // namespace rif
