// build_part_solids on hand-made plans: for every joint type the part meshes are closed
// manifolds with the exact volume of their box solids; mated parts never overlap, conserve
// material at clearance 0 and leave gaps of exactly the clearance otherwise; the mortise/tenon
// swap keeps a leg flat on the ground; and the undesirable-result counts.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugins/joints/bridle/bridle.hpp"
#include "plugins/joints/dovetail/dovetail.hpp"
#include "plugins/joints/halved/halved.hpp"
#include "plugins/joints/mortise_tenon/mortise_tenon.hpp"
#include "rif/geometry/solid_mesh.hpp"
#include "rif/model/build_solids.hpp"
#include "solids_fixtures.hpp"

namespace rif::solids_test {
namespace {

using plugins::joints::Bridle;
using plugins::joints::Dovetail;
using plugins::joints::Halved;
using plugins::joints::MortiseTenon;

Box grown(const Box& b, Length by) { return Box{b.min - Vec3i{by, by, by}, b.max + Vec3i{by, by, by}}; }

BoxSolid solid_of(const Box& b) { return make_box_solid(b, {}, {}); }

// The mesh's volume is the solid's: exactly when every corner is an integer, else (where
// corefinement put a vertex where a face diagonal crosses another face's edge: an exact
// rational point, rounded to double) to 1e-12.
void expect_volume(const TriangleMesh& mesh, Int128 exact, const std::string& what) {
  if (const auto v = exact_mesh_volume(mesh)) {
    EXPECT_EQ(*v, exact) << what;
  } else {
    EXPECT_NEAR(mesh_volume(mesh), double(exact), 1e-12 * double(exact)) << what;
  }
}

struct TypeCase {
  std::string label;
  std::string type_name;
  std::shared_ptr<JointType> type;
  Box a, b;
  Direction free_of_a;
};

std::vector<TypeCase> type_cases() {
  return {
      {"mortise_tenon/leg_under_seat", "joints.mortise_tenon", std::make_shared<MortiseTenon>(MortiseTenon::Options{}),
       box(180, 180, 0, 220, 220, 430), box(0, 0, 430, 400, 400, 450), Direction::NegZ},
      {"halved/rail_tee (stepped laps)", "joints.halved", std::make_shared<Halved>(Halved::Options{}),
       box(180, 0, 0, 220, 200, 50), box(0, 200, 0, 400, 240, 50), Direction::PosZ},
      {"halved/stick_cross (lap block)", "joints.halved", std::make_shared<Halved>(Halved::Options{}),
       box(0, 180, 0, 400, 220, 20), box(180, 0, 20, 220, 400, 40), Direction::NegZ},
      {"dovetail/rail_corner", "joints.dovetail", std::make_shared<Dovetail>(Dovetail::Options{}),
       box(0, 0, 0, 400, 20, 50), box(0, 20, 0, 20, 400, 50), Direction::PosZ},
      {"bridle/rail_tee", "joints.bridle", std::make_shared<Bridle>(Bridle::Options{}), box(180, 0, 0, 220, 200, 50),
       box(0, 200, 0, 400, 240, 50), Direction::NegY},
  };
}

struct Built {
  JointPlan plan;
  PartSolids solids;
};

Built build_case(const TypeCase& c, double clearance) {
  const std::vector<JointCatalogEntry> catalog = {{c.type_name, c.type.get()}};
  Built out{plan_for(pair_of(c.a, c.b), catalog, c.free_of_a), {}};
  SolidOptions o;
  o.clearance = clearance;
  out.solids = build_part_solids(out.plan, catalog, o);
  return out;
}

TEST(PartSolids, EveryJointTypeGivesClosedMeshesOfTheExactVolume) {
  for (const TypeCase& c : type_cases()) {
    for (const double clearance : {0.0, 0.2}) {
      SCOPED_TRACE(c.label + ", clearance " + std::to_string(clearance));
      const Built r = build_case(c, clearance);
      ASSERT_EQ(r.plan.designs.size(), 1u);
      ASSERT_EQ(r.plan.designs[0].joints.size(), 1u);
      ASSERT_EQ(r.plan.designs[0].joints[0].free_of_a, c.free_of_a);
      EXPECT_TRUE(r.solids.warnings.empty()) << r.solids.warnings.front();
      ASSERT_EQ(r.solids.parts.size(), 2u);
      EXPECT_EQ(r.solids.clearance, mm(clearance));
      bool any_add = false, any_remove = false;
      for (const PartSolid& p : r.solids.parts) {
        EXPECT_TRUE(is_closed_manifold(p.mesh)) << p.name;
        // Every corner on the micrometre grid (corefinement's diagonal crossings were moved
        // onto grid neighbours), so the volume is exact.
        const auto v = exact_mesh_volume(p.mesh);
        ASSERT_TRUE(v.has_value()) << p.name << ": a vertex is off the grid";
        EXPECT_EQ(*v, p.solid.volume()) << p.name;
        EXPECT_FALSE(p.cutters.empty()) << p.name;
        for (const PartCutter& k : p.cutters) {
          (k.op == CutterOp::Add ? any_add : any_remove) = true;
          // Added boxes stand outside the part's own box, pockets lie inside it.
          const Box own{{0, 0, 0}, p.size};
          if (k.op == CutterOp::Add) {
            EXPECT_FALSE(k.box.overlaps_interior(own)) << p.name;
          } else {
            EXPECT_EQ(pocket_for(k.box, own, 0), k.box) << p.name;
          }
        }
      }
      EXPECT_TRUE(any_add);
      EXPECT_TRUE(any_remove);
    }
  }
}

TEST(PartSolids, MatedPartsTouchWithoutOverlapAtClearanceZero) {
  for (const TypeCase& c : type_cases()) {
    SCOPED_TRACE(c.label);
    const Built r = build_case(c, 0.0);
    const DecomposedDesign& dd = r.plan.decomposition.designs[0];
    const BoxSolid a = transformed(r.solids.parts[0].solid, dd.cages[0].pose);
    const BoxSolid b = transformed(r.solids.parts[1].solid, dd.cages[1].pose);
    EXPECT_EQ(overlap_volume(a, b), 0);
    // Material only moves from one box into the other: the two solids tile the two cages.
    EXPECT_EQ(a.volume() + b.volume(), solid_of(c.a).volume() + solid_of(c.b).volume());
    EXPECT_EQ(overlap_volume(a, solid_of(c.a)) + overlap_volume(a, solid_of(c.b)), a.volume());
    EXPECT_EQ(overlap_volume(b, solid_of(c.a)) + overlap_volume(b, solid_of(c.b)), b.volume());
    // And something did move across the contact.
    EXPECT_GT(overlap_volume(a, solid_of(c.b)) + overlap_volume(b, solid_of(c.a)), 0);
  }
}

TEST(PartSolids, GapsEqualTheClearance) {
  const Length c = mm(0.2);
  for (const TypeCase& tc : type_cases()) {
    SCOPED_TRACE(tc.label);
    const Built r = build_case(tc, 0.2);
    const DecomposedDesign& dd = r.plan.decomposition.designs[0];
    const BoxSolid placed[2] = {transformed(r.solids.parts[0].solid, dd.cages[0].pose),
                                transformed(r.solids.parts[1].solid, dd.cages[1].pose)};
    EXPECT_EQ(overlap_volume(placed[0], placed[1]), 0);
    for (int side = 0; side < 2; ++side) {
      for (const PartCutter& k : r.solids.parts[side].cutters) {
        if (k.op != CutterOp::Add) continue;
        const Box world = dd.cages[side].pose.apply(k.box);
        const BoxSolid& partner = placed[1 - side];
        const Box& host = dd.cages[1 - side].box;
        // Within the partner's box, the added box grown by the clearance is still free of the
        // partner's material; one micrometre more reaches a wall.
        EXPECT_EQ(overlap_volume(solid_of(pocket_for(world, host, c)), partner), 0) << to_string(world);
        EXPECT_GT(overlap_volume(solid_of(pocket_for(world, host, c + 1)), partner), 0) << to_string(world);
        EXPECT_GT(overlap_volume(solid_of(grown(world, c + 1)), partner), 0) << to_string(world);
      }
    }
  }
}

TEST(PartSolids, MortiseAndTenonVolumesByHand) {
  // Leg 40 x 40 x 430 mm under a 400 x 400 x 20 seat. The tenon is the central third of the
  // 40 mm contact (floor(40000 / 3) = 13333 um, starting (40000 - 13333) / 2 = 13333 um in) and
  // half the seat's thickness deep (10 mm). The seat's mortise is the tenon grown by the
  // clearance on the four sides and at the bottom, not on the contact plane.
  const std::vector<TypeCase> cases = type_cases();
  const TypeCase& tc = cases[0];
  for (const double clearance : {0.0, 0.2}) {
    const Length c = mm(clearance);
    const Built r = build_case(tc, clearance);
    const Length t = 13333, depth = 10000;
    EXPECT_EQ(r.solids.parts[0].solid.volume(), Int128(40000) * 40000 * 430000 + Int128(t) * t * depth);
    EXPECT_EQ(r.solids.parts[1].solid.volume(),
              Int128(400000) * 400000 * 20000 - Int128(t + 2 * c) * (t + 2 * c) * (depth + c));
    // The tenon sits on the leg's top, part frame.
    bool found = false;
    for (const PartCutter& k : r.solids.parts[0].cutters)
      if (k.op == CutterOp::Add) {
        EXPECT_EQ(k.box, (Box{{13333, 13333, 430000}, {26666, 26666, 440000}}));
        EXPECT_EQ(k.role, JointRole::Tenon);
        found = true;
      }
    EXPECT_TRUE(found);
    for (const PartCutter& k : r.solids.parts[1].cutters) {
      EXPECT_EQ(k.op, CutterOp::Remove);
      EXPECT_EQ(k.role, JointRole::Mortise);
      EXPECT_EQ(k.box, (Box{{193333 - c, 193333 - c, 0}, {206666 + c, 206666 + c, 10000 + c}}));
    }
  }
}

TEST(PartSolids, RefusesBadInput) {
  const std::vector<TypeCase> cases = type_cases();
  const TypeCase& tc = cases[0];
  const std::vector<JointCatalogEntry> catalog = {{tc.type_name, tc.type.get()}};
  const JointPlan plan = plan_for(pair_of(tc.a, tc.b), catalog);
  SolidOptions bad;
  bad.clearance = -0.1;
  EXPECT_THROW(build_part_solids(plan, catalog, bad), std::invalid_argument);
  EXPECT_THROW(build_part_solids(plan, {}, {}), std::invalid_argument);  // type not in the catalog
  // A model built without types plans the placeholder "joint": no geometry, one warning.
  JointGraphModel model = build_joint_graph(plan.decomposition);
  std::vector<DirectionCode> codes(model.half_joints.size());
  codes[0] = static_cast<DirectionCode>(index(Direction::NegZ));
  codes[1] = static_cast<DirectionCode>(index(Direction::PosZ));
  const JointPlan untyped = make_joint_plan(plan.decomposition, model, codes, {});
  const PartSolids s = build_part_solids(untyped, {}, {});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("no joint type"), std::string::npos) << s.warnings[0];
  for (const PartSolid& p : s.parts) {
    EXPECT_TRUE(p.cutters.empty());
    EXPECT_EQ(p.mesh, box_mesh(Box{{0, 0, 0}, p.size}));
  }
}

// ---- exchanging the roles (JointType::swapped_cutters) ----

std::vector<JointPart> add_sides(const std::vector<Cutter>& cs) {
  std::vector<JointPart> out;
  for (const Cutter& c : cs)
    if (c.op == CutterOp::Add && std::find(out.begin(), out.end(), c.part) == out.end()) out.push_back(c.part);
  return out;
}

TEST(SwappedCutters, EachTypeEitherMovesTheAddedMaterialOrSaysItCannot) {
  std::map<std::string, std::size_t> swaps;  // per case
  for (const TypeCase& c : type_cases()) {
    SCOPED_TRACE(c.label);
    const JointContext ctx = *make_joint_context(c.a, c.b);
    for (const Direction f : c.type->free_directions(ctx)) {
      const std::vector<Cutter> plain = c.type->cutters(ctx, f);
      const auto alt = c.type->swapped_cutters(ctx, f);
      if (!alt) continue;
      ++swaps[c.label];
      const auto before = add_sides(plain), after = add_sides(*alt);
      ASSERT_EQ(before.size(), 1u) << to_string(f);
      ASSERT_EQ(after.size(), 1u) << to_string(f);
      EXPECT_NE(before[0], after[0]);
      // The added material now stands inside the part that had it, and every remove is on
      // that part.
      const Box& host = after[0] == JointPart::A ? c.b : c.a;
      for (const Cutter& k : *alt) {
        if (k.op == CutterOp::Add) {
          EXPECT_EQ(pocket_for(k.box, host, 0), k.box) << to_string(k.box);
        } else {
          EXPECT_NE(k.part, after[0]);
        }
      }
      // Still the same joint: the swapped cutters are the type's own for the exchanged sides.
      if (c.type_name != "joints.mortise_tenon") {
        std::vector<Cutter> mirrored = c.type->cutters(*make_joint_context(c.b, c.a), opposite(f));
        for (Cutter& k : mirrored) k.part = k.part == JointPart::A ? JointPart::B : JointPart::A;
        EXPECT_EQ(mirrored, *alt);
      }
    }
  }
  // A tenon can grow from either part; a lap block can go into either of two crossing sticks;
  // a dovetail's groove can be cut into the other part where that part's end is open; two half
  // laps, or a fork around a tongue, have nothing to exchange.
  EXPECT_EQ(swaps["mortise_tenon/leg_under_seat"], 1u);
  EXPECT_EQ(swaps["halved/stick_cross (lap block)"], 1u);
  EXPECT_GE(swaps["dovetail/rail_corner"], 1u);
  EXPECT_EQ(swaps["halved/rail_tee (stepped laps)"], 0u);
  EXPECT_EQ(swaps["bridle/rail_tee"], 0u);
  const Dovetail dovetail(Dovetail::Options{});
  const JointContext corner = *make_joint_context(box(0, 0, 0, 400, 20, 50), box(0, 20, 0, 20, 400, 50));
  EXPECT_THROW(dovetail.swapped_cutters(corner, Direction::NegY), std::invalid_argument);
}

// ---- the ground rule (paper section 7) ----

// MortiseTenon without its swap: the JointType default (no swap possible).
class UnswappableMortise : public MortiseTenon {
 public:
  UnswappableMortise() : MortiseTenon(Options{}) {}
  std::optional<std::vector<Cutter>> swapped_cutters(const JointContext& ctx, Direction f) const override {
    return JointType::swapped_cutters(ctx, f);
  }
};

const PartCutter* lowest_add(const PartSolid& p) {
  const PartCutter* best = nullptr;
  for (const PartCutter& k : p.cutters)
    if (k.op == CutterOp::Add && (best == nullptr || k.box.min.z < best->box.min.z)) best = &k;
  return best;
}

TEST(GroundRule, TheLegsTenonIsSwappedOffTheFloor) {
  const MortiseTenon type(MortiseTenon::Options{});
  const std::vector<JointCatalogEntry> catalog = {{"joints.mortise_tenon", &type}};
  const JointPlan plan = plan_for(leg_on_the_ground(), catalog);
  ASSERT_EQ(plan.decomposition.parts.size(), 3u);

  // Unswapped, the leg's bottom end carries the tenon of "tall" into the plate; in "table" it
  // stands on the floor.
  SolidOptions keep;
  keep.swap_ground_tenons = false;
  const PartSolids before = build_part_solids(plan, catalog, keep);
  EXPECT_EQ(before.swaps, 0u);
  const PartCutter* down = lowest_add(before.parts[0]);
  ASSERT_NE(down, nullptr);
  EXPECT_EQ(down->box.max.z, 0);
  EXPECT_EQ(down->box.min.z, -mm(10));  // half the plate's 20 mm
  EXPECT_EQ(before.parts[0].solid.bounds().min.z, -mm(10));
  ASSERT_EQ(before.undesirable.designs.size(), 2u);
  EXPECT_EQ(before.undesirable.designs[0].ground_tenons, 1u);
  EXPECT_EQ(before.undesirable.designs[1].ground_tenons, 0u);
  bool warned = false;
  for (const std::string& w : before.warnings)
    if (w.find("design 'table'") != std::string::npos && w.find("floor") != std::string::npos &&
        w.find("swap_ground_tenons is off") != std::string::npos)
      warned = true;
  EXPECT_TRUE(warned);

  // Swapped: the plate gets the tenon, the leg a mortise in its end, and stands flat.
  const PartSolids after = build_part_solids(plan, catalog, {});
  EXPECT_EQ(after.swaps, 1u);
  const PartSolid& leg = after.parts[0];
  EXPECT_EQ(leg.solid.bounds().min.z, 0);
  bool mortise_in_end = false;
  for (const PartCutter& k : leg.cutters) {
    if (k.op == CutterOp::Add) {
      EXPECT_GE(k.box.min.z, mm(300));  // only the top tenon is left
    }
    if (k.op == CutterOp::Remove && k.box.min.z == 0) {
      mortise_in_end = true;
      EXPECT_EQ(k.role, JointRole::Mortise);
      const Length c = mm(0.2);
      EXPECT_EQ(k.box, (Box{{13333 - c, 13333 - c, 0}, {26666 + c, 26666 + c, mm(10) + c}}));
    }
  }
  EXPECT_TRUE(mortise_in_end);
  const PartSolid& plate = after.parts[2];
  const PartCutter* up = lowest_add(plate);
  ASSERT_NE(up, nullptr);
  // The roles after the swap: the leg's bottom is a mortise now and the plate's top a tenon,
  // while the plan keeps the planner's roles.
  EXPECT_EQ(plan.half_joints[down->half_joint.value].role, JointRole::Tenon);
  EXPECT_EQ(solid_role(before, PartId(0), down->half_joint), JointRole::Tenon);
  EXPECT_EQ(solid_role(after, PartId(0), down->half_joint), JointRole::Mortise);
  EXPECT_EQ(solid_role(after, PartId(2), up->half_joint), JointRole::Tenon);
  EXPECT_EQ(solid_role(after, PartId(7), up->half_joint), JointRole::Other);
  EXPECT_EQ(up->role, JointRole::Tenon);
  EXPECT_EQ(up->box, (Box{{mm(80) + 13333, mm(80) + 13333, mm(20)}, {mm(80) + 26666, mm(80) + 26666, mm(30)}}));
  // The leg: 40 x 40 x 300 + the top tenon (half of the top's 20 mm) - the mortise.
  const Length c = mm(0.2);
  EXPECT_EQ(leg.solid.volume(), Int128(40000) * 40000 * 300000 + Int128(13333) * 13333 * 10000 -
                                    Int128(13333 + 2 * c) * (13333 + 2 * c) * (10000 + c));
  EXPECT_TRUE(is_closed_manifold(leg.mesh));
  expect_volume(leg.mesh, leg.solid.volume(), "leg");
  for (const DesignUndesirable& u : after.undesirable.designs) {
    EXPECT_EQ(u.ground_tenons, 0u) << u.design;
    EXPECT_EQ(u.collisions, 0u) << u.design;
  }
  EXPECT_TRUE(after.warnings.empty()) << after.warnings.front();
  // In both designs the placed parts still fit together.
  for (const DecomposedDesign& dd : plan.decomposition.designs)
    for (std::size_t i = 0; i < dd.cages.size(); ++i)
      for (std::size_t j = i + 1; j < dd.cages.size(); ++j)
        EXPECT_EQ(overlap_volume(transformed(after.parts[dd.cages[i].part.value].solid, dd.cages[i].pose),
                                 transformed(after.parts[dd.cages[j].part.value].solid, dd.cages[j].pose)),
                  0);
}

TEST(GroundRule, ATypeThatCannotSwapLeavesAWarning) {
  const UnswappableMortise type;
  const std::vector<JointCatalogEntry> catalog = {{"joints.mortise_tenon", &type}};
  const JointPlan plan = plan_for(leg_on_the_ground(), catalog);
  const PartSolids s = build_part_solids(plan, catalog, {});
  EXPECT_EQ(s.swaps, 0u);
  EXPECT_EQ(s.undesirable.designs[0].ground_tenons, 1u);
  EXPECT_EQ(s.undesirable.total_ground_tenons(), 1u);
  ASSERT_FALSE(s.warnings.empty());
  bool warned = false;
  for (const std::string& w : s.warnings)
    if (w.find("cannot swap its roles") != std::string::npos && w.find("J1.") != std::string::npos) warned = true;
  EXPECT_TRUE(warned) << s.warnings.front();
}

TEST(Undesirable, CountsUnusedHalfJointsOnOuterFaces) {
  const MortiseTenon type(MortiseTenon::Options{});
  const std::vector<JointCatalogEntry> catalog = {{"joints.mortise_tenon", &type}};
  const JointPlan plan = plan_for(leg_on_the_ground(), catalog);
  // "table" leaves the leg's bottom (40 x 40 mm, on the floor) unused; "tall" uses everything.
  const UndesirableReport quick = score_undesirable(plan);
  ASSERT_EQ(quick.designs.size(), 2u);
  EXPECT_EQ(quick.designs[0].design, "table");
  EXPECT_EQ(quick.designs[0].unused_outer, 1u);
  EXPECT_EQ(quick.designs[0].unused_on_floor, 1u);
  EXPECT_DOUBLE_EQ(quick.designs[0].unused_outer_area_mm2, 1600.0);
  EXPECT_EQ(quick.designs[1].unused_outer, 0u);
  // The plan's role for the leg's bottom is the tenon it has before any swap.
  EXPECT_EQ(quick.designs[0].ground_tenons, 1u);
  EXPECT_EQ(quick.designs[0].collisions, 0u);

  const UndesirableReport exact = score_undesirable(plan, catalog);
  EXPECT_EQ(exact.designs[0].unused_outer, 1u);
  EXPECT_EQ(exact.designs[0].ground_tenons, 0u);
  SolidOptions keep;
  keep.swap_ground_tenons = false;
  const UndesirableReport unswapped = score_undesirable(plan, catalog, keep);
  EXPECT_EQ(unswapped.designs[0].ground_tenons, 1u);
  EXPECT_LT(exact.penalty(), unswapped.penalty());
  EXPECT_DOUBLE_EQ(exact.penalty(), 1.0 + 1600.0 / 1.0e4);
  EXPECT_DOUBLE_EQ(unswapped.penalty(), 10.0 + 1.0 + 1600.0 / 1.0e4);
}

}  // namespace
}  // namespace rif::solids_test
