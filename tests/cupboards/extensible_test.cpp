// Extensibility shown, not assumed: one set of tileable parts, planned once with its certificate
// windows, builds every rectangular grid of unit cells from 1 x 1 to 10 x 10 (and layouts with
// wider cells), and the general analyzer finds each of them interlocking with exactly its top
// shelves as keys, and taken apart by straight-line moves.

#include <gtest/gtest.h>

#include <algorithm>

#include "plugins/interlocking/tiled/type_search.hpp"
#include "rif/analysis/plan_check.hpp"
#include "rif/model/cupboard.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/pipeline/joint_catalog.hpp"
#include "support/fixtures.hpp"

namespace rif {
namespace {

using test::mm;

struct Planned {
  TiledCupboards set;
  JointPlan plan;
};

// Plans the certificate windows of `layouts`' set as interlocking.tiled does (each with its top
// shelves as its keys), and the layouts too when `plan_layouts` (else a choice that passes the
// windows must hold for them as it is), and makes the plan of the first complete choice found.
Planned plan_set(const std::vector<CupboardLayout>& layouts, bool plan_layouts) {
  const std::vector<ConnectionRule> rules{side_by_side_rule(), stacked_rule()};
  const CupboardUnit unit{mm(400), mm(400), mm(300), mm(18), true};
  Planned out{make_cupboards(unit, layouts, rules, certificate_windows(rules)), {}};
  const Registry registry = test::builtin_registry();
  const pipeline::JointCatalog catalog = pipeline::make_joint_catalog(
      registry, {"joints.mortise_tenon", "joints.halved", "joints.dovetail", "joints.dowel"}, "test");
  const Decomposition& d = out.set.decomposition;
  JointGraphModel model = build_joint_graph(d, catalog.entries);
  PlanCheckOptions options;
  options.max_keys = 64;
  options.keys_stay_put = true;
  const PlanChecker checker(d, model, options);
  std::vector<std::size_t> order;
  std::vector<plugins::interlocking::DesignDemand> demands;
  for (std::size_t w = 0; w < out.set.windows.designs.size(); ++w) {
    order.push_back(out.set.windows.designs[w].value);
    std::vector<CageId> keys = out.set.windows.expected_keys[w];
    std::sort(keys.begin(), keys.end());
    demands.push_back({keys});
  }
  if (plan_layouts)
    for (std::size_t di = 0; di < layouts.size(); ++di) {
      order.push_back(di);
      demands.push_back({});
    }
  const auto found = plugins::interlocking::search_type_choices(model, checker, order, demands, 1, 1'000'000);
  EXPECT_FALSE(found.plans.empty()) << "the certificate windows have no plan";
  if (found.plans.empty()) return out;
  out.plan = make_joint_plan(d, std::move(model), found.plans.front().codes, catalog.entries);
  return out;
}

std::vector<CageId> top_shelves(const DecomposedDesign& d) {
  std::vector<CageId> out;
  for (const DecomposedCage& c : d.cages)
    if (c.label.find(".top") != std::string::npos) out.push_back(c.id);
  return out;
}

TEST(ExtensibleCupboards, EveryGridFromOneByOneToTenByTenInterlocksWithOneKeyPerColumn) {
  std::vector<CupboardLayout> grids;
  for (int w = 1; w <= 10; ++w)
    for (int h = 1; h <= 10; ++h) grids.push_back(grid_layout("grid_" + std::to_string(w) + "x" + std::to_string(h), w, h));
  const Planned p = plan_set(grids, false);
  ASSERT_EQ(p.plan.designs.size(), grids.size() + 4);
  EXPECT_EQ(p.set.decomposition.parts.size(), 3U);
  for (std::size_t di = 0; di < grids.size(); ++di) {
    const DesignPlan& dp = p.plan.designs[di];
    SCOPED_TRACE(dp.design);
    EXPECT_TRUE(dp.interlocking);
    std::vector<CageId> keys = dp.keys;
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(keys, top_shelves(p.set.decomposition.designs[di]));
    EXPECT_EQ(keys.size(), static_cast<std::size_t>(grids[di].cells.back().column + 1));
    EXPECT_EQ(dp.disassembly.status, DisassemblyStatus::Disassembled);
  }
}

TEST(ExtensibleCupboards, WiderCellsAndStepsInterlockToo) {
  std::vector<std::pair<std::pair<int, int>, std::string>> problems;
  std::vector<CupboardLayout> layouts;
  for (const std::vector<std::string>& rows :
       {std::vector<std::string>{"AAA", "BCC", "DEF"}, {"AB", "CC", "DE"}, {"A..", "BC.", "DEF"}, {"AAAA", "BCDE"},
        {"AAA", "BCC", "DEF", "GGH", "IJK", "LMM", "NOP"}}) {
    const auto l = parse_layout("l" + std::to_string(layouts.size()), rows, problems);
    ASSERT_TRUE(l && check_layout(*l, {side_by_side_rule(), stacked_rule()}).empty());
    layouts.push_back(*l);
  }
  const Planned p = plan_set(layouts, true);
  ASSERT_EQ(p.plan.designs.size(), layouts.size() + 4);
  for (std::size_t di = 0; di < layouts.size(); ++di) {
    const DesignPlan& dp = p.plan.designs[di];
    SCOPED_TRACE(dp.design);
    EXPECT_TRUE(dp.interlocking);
    // A wide top cell may be locked by its back rather than its top shelf, but never by more
    // keys than it has top boards.
    EXPECT_GE(dp.keys.size(), 1U);
    EXPECT_LE(dp.keys.size(), top_shelves(p.set.decomposition.designs[di]).size());
    EXPECT_EQ(dp.disassembly.status, DisassemblyStatus::Disassembled);
  }
  // The ARMOIRE: 65 parts of 7 unique ones, one key.
  EXPECT_EQ(p.set.decomposition.designs[4].cages.size(), 65U);
  EXPECT_EQ(p.plan.designs[4].keys.size(), 1U);
  EXPECT_EQ(p.set.decomposition.parts.size(), 9U);  // with the other layouts' 2-wide shelf, 2-wide back
}

}  // namespace
}  // namespace rif
