// Tests of the joint-type interface and the four built-in joints.* plugins: hand-derived free
// directions on fixed configurations, geometric invariants of the cutters, option schemas, and
// a conformance run over every registered joint type.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <stdexcept>

#include "joint_support.hpp"
#include "plugins/joints/bridle/bridle.hpp"
#include "plugins/joints/dovetail/dovetail.hpp"
#include "plugins/joints/halved/halved.hpp"
#include "plugins/joints/mortise_tenon/mortise_tenon.hpp"
#include "rif/plugin/builtin.hpp"

namespace rif::joints_test {
namespace {

using D = Direction;
using Dirs = std::vector<Direction>;
using plugins::joints::Bridle;
using plugins::joints::Dovetail;
using plugins::joints::Halved;
using plugins::joints::MortiseTenon;

// ---- the context ----

TEST(JointContext, ClassifiesTheFixtures) {
  EXPECT_EQ(context_of(leg_under_seat()).configuration, JointConfiguration::EndToFace);
  EXPECT_EQ(context_of(rail_corner()).configuration, JointConfiguration::Corner);
  EXPECT_EQ(context_of(stick_cross()).configuration, JointConfiguration::Cross);
  EXPECT_EQ(context_of(rail_tee()).configuration, JointConfiguration::EndToFace);
  // Swapping the parts mirrors the T.
  EXPECT_EQ(make_joint_context(leg_under_seat().b, leg_under_seat().a)->configuration,
            JointConfiguration::FaceToEnd);
  EXPECT_EQ(make_joint_context(mm_box(0, 0, 0, 10, 10, 10), mm_box(0, 0, 10, 10, 10, 20))->configuration,
            JointConfiguration::Butt);
  // End over end, each past on one side: a stacked L.
  EXPECT_EQ(make_joint_context(mm_box(0, 0, 0, 100, 20, 20), mm_box(0, 0, 20, 20, 100, 40))->configuration,
            JointConfiguration::Corner);
  // Side by side, offset along the same axis.
  EXPECT_EQ(make_joint_context(mm_box(0, 0, 0, 100, 20, 20), mm_box(50, 0, 20, 150, 20, 40))->configuration,
            JointConfiguration::Offset);
  EXPECT_FALSE(make_joint_context(mm_box(0, 0, 0, 1, 1, 1), mm_box(1, 1, 0, 2, 2, 1)).has_value());
}

TEST(JointContext, RecordsWhoRunsPast) {
  const JointContext c = context_of(rail_corner());
  EXPECT_EQ(c.contact.normal, D::PosY);
  EXPECT_EQ(c.tangent_axes, (std::array<int, 2>{0, 2}));
  EXPECT_FALSE(c.a_past[0][0]);
  EXPECT_TRUE(c.a_past[0][1]);
  EXPECT_EQ(c.a_past_count(1), 0);
  EXPECT_TRUE(c.b_ends());
  EXPECT_FALSE(c.a_ends());
  EXPECT_EQ(c.plane(), 20 * kUnitsPerMm);
}

TEST(JointContext, Helpers) {
  EXPECT_EQ(mm_to_units(0.1), 100);
  const Box b = mm_box(0, 0, 0, 30, 10, 10);
  EXPECT_EQ(central(b, 0, 1.0 / 3.0), mm_box(10, 0, 0, 20, 10, 10));
  EXPECT_EQ(pocket_for(mm_box(10, 0, 0, 20, 5, 10), b, 1000), mm_box(9, 0, 0, 21, 6, 10));
  const JointContext c = context_of(leg_under_seat());
  EXPECT_EQ(extrude_into(c, JointPart::B, 5000), mm_box(180, 180, 430, 220, 220, 435));
  EXPECT_EQ(extrude_into(c, JointPart::A, 5000), mm_box(180, 180, 425, 220, 220, 430));
}

// ---- hand-derived free directions ----

struct Expected {
  Fixture fixture;
  Dirs mortise_tenon, halved, dovetail, bridle;
};

std::vector<Expected> expectations() {
  return {
      // Leg in the middle of the seat: only a mortise (the seat surrounds the contact, so no
      // groove can open and nothing wraps the seat).
      {leg_under_seat(), {D::NegZ}, {}, {}, {}},
      // Rail corner: B's end is a tenon into A; a dovetail from A's side into B's end opens on
      // every side of B's end; a corner lap would slide along the rail, a bridle would too.
      {rail_corner(), {D::NegY}, {}, {D::PosX, D::NegX, D::PosZ, D::NegZ}, {}},
      // Cross: no end for a tenon or a fork; a lap block of A in a pocket of B leaves along
      // -z; a dovetail along A's length opens out of B's sides.
      {stick_cross(), {}, {D::NegZ}, {D::PosX, D::NegX}, {}},
      // Rail into the side of another of the same height: the half lap opens up or down (Fig.
      // 10's two candidates), so does a dovetail; tenon and bridle pull straight out.
      {rail_tee(), {D::NegY}, {D::PosZ, D::NegZ}, {D::PosZ, D::NegZ}, {D::NegY}},
      // Leg under the seat's corner: the seat's two flush sides let a dovetail groove open.
      {leg_under_seat_corner(), {D::NegZ}, {}, {D::NegX, D::NegY}, {}},
      // End over end: no lap pocket can be walled in; grooves open where B is flush.
      {stacked_corner(), {}, {}, {D::PosX, D::NegX, D::NegY}, {}},
      // Lapped T: B's lap block goes into a pocket of A, which runs past on both sides.
      {stacked_tee(), {}, {D::NegZ}, {D::PosX, D::NegX, D::NegY}, {}},
  };
}

TEST(MortiseTenon, FreeDirections) {
  const MortiseTenon t{MortiseTenon::Options{}};
  for (const auto& e : expectations()) EXPECT_EQ(t.free_directions(context_of(e.fixture)), e.mortise_tenon) << e.fixture.name;
}
TEST(Halved, FreeDirections) {
  const Halved t{Halved::Options{}};
  for (const auto& e : expectations()) EXPECT_EQ(t.free_directions(context_of(e.fixture)), e.halved) << e.fixture.name;
}
TEST(Dovetail, FreeDirections) {
  const Dovetail t{Dovetail::Options{}};
  for (const auto& e : expectations()) EXPECT_EQ(t.free_directions(context_of(e.fixture)), e.dovetail) << e.fixture.name;
}
TEST(Bridle, FreeDirections) {
  const Bridle t{Bridle::Options{}};
  for (const auto& e : expectations()) EXPECT_EQ(t.free_directions(context_of(e.fixture)), e.bridle) << e.fixture.name;
}

TEST(MortiseTenon, MirroredTeeStillPullsApartAlongMinusNormal) {
  const MortiseTenon t{MortiseTenon::Options{}};
  const auto c = make_joint_context(leg_under_seat().b, leg_under_seat().a);
  EXPECT_EQ(t.free_directions(*c), Dirs{D::PosZ});
  const auto cut = t.cutters(*c, D::PosZ);
  ASSERT_EQ(cut.size(), 2u);
  EXPECT_EQ(cut[0].part, JointPart::B);  // the leg carries the tenon
  EXPECT_EQ(cut[0].role, JointRole::Tenon);
  EXPECT_EQ(cut[1].part, JointPart::A);
  EXPECT_EQ(cut[1].role, JointRole::Mortise);
}

TEST(MortiseTenon, TenonAndMortiseBalance) {
  MortiseTenon::Options o;  // p = 1/3, clearance 0.1 mm, depth 0.5
  const MortiseTenon t{o};
  const JointContext c = context_of(leg_under_seat());
  const auto cut = t.cutters(c, D::NegZ);
  ASSERT_EQ(cut.size(), 2u);
  const Box tenon = cut[0].box, mortise = cut[1].box;
  EXPECT_EQ(cut[0].op, CutterOp::Add);
  EXPECT_EQ(cut[1].op, CutterOp::Remove);
  // 40 mm * 1/3 = 13.333 mm, centred; 10 mm deep into the 20 mm seat.
  EXPECT_EQ(tenon, (Box{{193333, 193333, 430000}, {206666, 206666, 440000}}));
  const Length cl = 100;
  const Vec3i s = tenon.size();
  // The mortise is the tenon with the clearance on its four sides and its far end.
  EXPECT_EQ(mortise, (Box{tenon.min - Vec3i{cl, cl, 0}, tenon.max + Vec3i{cl, cl, cl}}));
  EXPECT_EQ(mortise.volume() - tenon.volume(),
            (s.x + 2 * cl) * (s.y + 2 * cl) * (s.z + cl) - s.x * s.y * s.z);
  o.clearance = 0;
  const auto tight = MortiseTenon{o}.cutters(c, D::NegZ);
  EXPECT_EQ(tight[0].box.volume(), tight[1].box.volume());
}

TEST(JointTypes, CuttersRefuseADirectionThatIsNotFree) {
  const MortiseTenon t{MortiseTenon::Options{}};
  EXPECT_THROW(t.cutters(context_of(leg_under_seat()), D::PosX), std::invalid_argument);
  EXPECT_THROW(t.cutters(context_of(leg_under_seat()), D::PosZ), std::invalid_argument);
  const Dovetail d{Dovetail::Options{}};
  EXPECT_THROW(d.cutters(context_of(stick_cross()), D::PosY), std::invalid_argument);
}

TEST(Dovetail, RefusesATailTooWideForTheJoint) {
  Dovetail::Options o;
  o.tenon_proportion = 0.95;
  // The head (neck + 2 * slope * depth) no longer fits between B's walls.
  EXPECT_TRUE(Dovetail{o}.free_directions(context_of(stick_cross())).empty());
}

// Every type, every fixture: invariants with default options, and the exact freedom of the
// assembled parts with a tight fit.
template <class T>
void check_type(const std::string& name) {
  typename T::Options o;
  const T loose{o};
  o.clearance = 0;
  const T tight{o};
  for (const Fixture& f : all_fixtures()) {
    const JointContext c = context_of(f);
    check_invariants(loose, c, 100, false, name + " " + f.name);
    check_invariants(tight, c, 0, true, name + " tight " + f.name);
    // The mirrored contact too.
    const JointContext m = *make_joint_context(f.b, f.a);
    check_invariants(tight, m, 0, true, name + " tight mirrored " + f.name);
  }
}

TEST(MortiseTenon, Invariants) { check_type<MortiseTenon>("mortise_tenon"); }
TEST(Halved, Invariants) { check_type<Halved>("halved"); }
TEST(Dovetail, Invariants) { check_type<Dovetail>("dovetail"); }
TEST(Bridle, Invariants) { check_type<Bridle>("bridle"); }

// ---- options ----

std::string load_errors(const std::string& plugin, const std::string& yaml) {
  Registry r;
  plugins::register_all(r);
  config::Diagnostics diags;
  auto p = r.get(plugin).create(YAML::Load(yaml), "", "", diags);
  EXPECT_EQ(p == nullptr, !diags.empty());
  return diags.format();
}

TEST(JointOptions, BadTenonProportionIsRefusedWithTheExactMessage) {
  EXPECT_EQ(load_errors("joints.mortise_tenon", "{tenon_proportion: 1.5}"), "options.tenon_proportion = 1.5, must be < 1");
  EXPECT_EQ(load_errors("joints.mortise_tenon", "{tenon_proportion: 0}"), "options.tenon_proportion = 0, must be > 0");
  EXPECT_EQ(load_errors("joints.dovetail", "{tenon_proportion: 1}"), "options.tenon_proportion = 1, must be < 1");
  EXPECT_EQ(load_errors("joints.bridle", "{tenon_proportion: -0.5}"), "options.tenon_proportion = -0.5, must be > 0");
}

TEST(JointOptions, OtherBounds) {
  EXPECT_EQ(load_errors("joints.mortise_tenon", "{clearance: -0.1}"), "options.clearance = -0.1, must be >= 0");
  EXPECT_EQ(load_errors("joints.dovetail", "{slope: 1}"), "options.slope = 1, must be < 1");
  EXPECT_EQ(load_errors("joints.halved", "{depth_fraction: 1}"), "options.depth_fraction = 1, must be < 1");
  EXPECT_EQ(load_errors("joints.mortise_tenon", "{depth_fraction: 1}"), "");
  EXPECT_EQ(load_errors("joints.dovetail", "{slope: 0.1667, tenon_proportion: 0.25, clearance: 0}"), "");
}

TEST(JointOptions, DefaultsAreDocumented) {
  Registry r;
  plugins::register_all(r);
  const auto& info = r.get("joints.dovetail");
  bool slope = false;
  for (const auto& doc : info.options)
    if (doc.name == "slope") {
      slope = true;
      EXPECT_EQ(doc.constraints, "> 0, < 1");
      EXPECT_FALSE(doc.doc.empty());
    }
  EXPECT_TRUE(slope);
}

// ---- conformance over the registry ----

TEST(JointConformance, EveryRegisteredJointTypeKeepsTheInvariants) {
  Registry r;
  plugins::register_all(r);
  const auto infos = r.list(PluginKind::Joint);
  std::vector<std::string> names;
  for (const PluginInfo* info : infos) names.push_back(info->full_name());
  for (const char* expected : {"joints.bridle", "joints.dovetail", "joints.halved", "joints.mortise_tenon"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const PluginInfo* info : infos) {
    config::Diagnostics diags;
    auto loose = info->create(YAML::Node(), "", "", diags);
    auto tight = info->create(YAML::Load("{clearance: 0}"), "", "", diags);
    ASSERT_TRUE(diags.empty()) << info->full_name() << ": " << diags.format();
    const auto* lj = dynamic_cast<const JointType*>(loose.get());
    const auto* tj = dynamic_cast<const JointType*>(tight.get());
    ASSERT_NE(lj, nullptr) << info->full_name() << " is not a rif::JointType";
    ASSERT_NE(tj, nullptr);
    std::size_t candidates = 0;
    for (const Fixture& f : all_fixtures()) {
      const JointContext c = context_of(f);
      check_invariants(*lj, c, 100, false, info->full_name() + " " + f.name);
      check_invariants(*tj, c, 0, true, info->full_name() + " tight " + f.name);
      candidates += lj->free_directions(c).size();
    }
    // Every type applies somewhere among the fixtures.
    EXPECT_GT(candidates, 0u) << info->full_name();
  }
}

}  // namespace
}  // namespace rif::joints_test
