// build_part_solids on real co-decompositions (the paper's step ladder + chair and office boxes,
// from the cage files of tests/data/decomposition) with the full joint catalog and the first
// direction choice of every subgraph: every part mesh is closed, manifold and as large as its
// exact box solid, builds repeat exactly (also in parallel), every added box finds a pocket in
// each partner it meets, and no two placed parts overlap.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "plugins/joints/bridle/bridle.hpp"
#include "plugins/joints/dovetail/dovetail.hpp"
#include "plugins/joints/halved/halved.hpp"
#include "plugins/joints/mortise_tenon/mortise_tenon.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/geometry/solid_mesh.hpp"
#include "rif/model/build_solids.hpp"
#include "solids_fixtures.hpp"
#include "support/paths.hpp"

namespace rif::solids_test {
namespace {

Decomposition decomposed(const std::vector<std::string>& designs) {
  CageSet set;
  for (const std::string& name : designs) {
    config::Diagnostics diags;
    set.designs.push_back(plugins::cage_fitters::read_cage_file(
        test::source_path("tests/data/decomposition/" + name + ".yaml"), name, {}, diags));
    EXPECT_TRUE(diags.empty()) << diags.format();
  }
  plugins::decomposers::BipartiteDecomposer::Options options;
  options.runs = 4;
  options.keep = 1;
  return plugins::decomposers::decompose(set, options, 1, 1);
}

void check_real(const std::vector<std::string>& designs) {
  const plugins::joints::MortiseTenon mt(plugins::joints::MortiseTenon::Options{});
  const plugins::joints::Halved halved(plugins::joints::Halved::Options{});
  const plugins::joints::Dovetail dovetail(plugins::joints::Dovetail::Options{});
  const plugins::joints::Bridle bridle(plugins::joints::Bridle::Options{});
  const std::vector<JointCatalogEntry> catalog = {{"joints.mortise_tenon", &mt},
                                                  {"joints.halved", &halved},
                                                  {"joints.dovetail", &dovetail},
                                                  {"joints.bridle", &bridle}};
  const JointPlan plan = plan_for(decomposed(designs), catalog);
  SolidOptions options;
  options.threads = 2;
  const PartSolids s = build_part_solids(plan, catalog, options);
  ASSERT_EQ(s.parts.size(), plan.decomposition.parts.size());
  std::size_t cutters = 0;
  for (const PartSolid& p : s.parts) {
    SCOPED_TRACE(p.name);
    cutters += p.cutters.size();
    EXPECT_TRUE(is_closed_manifold(p.mesh));
    const double exact = double(p.solid.volume());
    EXPECT_NEAR(mesh_volume(p.mesh), exact, 1e-9 * exact);
    EXPECT_GT(mesh_volume(p.mesh), 0);
  }
  EXPECT_GT(cutters, plan.half_joints.size());  // at least an add or a pocket per half joint
  // Parallel and serial builds agree, and builds repeat exactly.
  const PartSolids serial = build_part_solids(plan, catalog, {});
  const PartSolids again = build_part_solids(plan, catalog, {});
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    EXPECT_EQ(serial.parts[i].solid.boxes, s.parts[i].solid.boxes);
    EXPECT_TRUE(serial.parts[i].mesh == again.parts[i].mesh) << "serial repeat " << i;
    EXPECT_TRUE(serial.parts[i].mesh == s.parts[i].mesh) << "parallel " << i;
  }
  EXPECT_EQ(serial.warnings, s.warnings);
  // Each design: the collision count is what the pairwise overlaps of placed solids say, and
  // at every connection each box added to either half joint (from any design) lies, within the
  // partner's cage, in a pocket: it meets none of the partner's material.
  const Decomposition& d = plan.decomposition;
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    std::vector<BoxSolid> placed;
    for (const DecomposedCage& c : dd.cages) placed.push_back(transformed(s.parts[c.part.value].solid, c.pose));
    std::size_t overlapping = 0;
    for (std::size_t a = 0; a < dd.cages.size(); ++a)
      for (std::size_t b = a + 1; b < dd.cages.size(); ++b) overlapping += overlap_volume(placed[a], placed[b]) > 0;
    EXPECT_EQ(s.undesirable.designs[di].collisions, overlapping) << dd.design;
    // Added material is cut back out of parts it has no joint with and out of other parts'
    // added material, so no two placed parts overlap.
    EXPECT_EQ(overlapping, 0u) << dd.design;
    for (const PlannedJoint& j : plan.designs[di].joints) {
      const std::size_t side[2] = {j.cage_a.value, j.cage_b.value};
      const HalfJointId half[2] = {j.half_a, j.half_b};
      for (int x = 0; x < 2; ++x) {
        const DecomposedCage& own = dd.cages[side[x]];
        const DecomposedCage& partner = dd.cages[side[1 - x]];
        for (const PartCutter& k : s.parts[own.part.value].cutters) {
          if (k.op != CutterOp::Add || k.half_joint != half[x]) continue;
          const Box inside = pocket_for(own.pose.apply(k.box), partner.box, 0);
          if (!inside.is_proper()) continue;
          EXPECT_EQ(overlap_volume(make_box_solid(inside, {}, {}), placed[side[1 - x]]), 0)
              << dd.design << ": " << own.label << " into " << partner.label;
        }
      }
    }
  }
}

TEST(RealPlans, StepLadderChair) { check_real({"step_ladder", "chair"}); }

TEST(RealPlans, OfficeBoxes) { check_real({"office_box_1", "office_box_2", "office_box_3"}); }

}  // namespace
}  // namespace rif::solids_test
