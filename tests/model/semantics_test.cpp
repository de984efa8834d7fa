// Geometric semantics (rif/model/semantics.hpp) on fixtures whose answers are known by hand: a
// table, an asymmetric L, a pinwheel, the demo chair, a bookshelf, and the tolerances.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/semantics.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

constexpr Length mm = kUnitsPerMm;

Cage cage(const char* label, Vec3i min, Vec3i max) { return Cage{CageId{}, label, Box{min * mm, max * mm}}; }

std::vector<CageId> ids(std::initializer_list<CageId::value_type> values) {
  std::vector<CageId> out;
  for (auto v : values) out.push_back(CageId(v));
  return out;
}

std::vector<std::string> labels(const DesignCages& d, const std::vector<CageId>& cages) {
  std::vector<std::string> out;
  for (CageId c : cages) out.push_back(d.cage(c).label);
  return out;
}

const Alignment* find_alignment(const DesignSemantics& s, Direction normal, Length coordinate) {
  for (const Alignment& a : s.alignments) {
    if (a.plane == FacePlane{normal, coordinate}) return &a;
  }
  return nullptr;
}

// A 1200 x 800 mm table, 750 mm high: a 30 mm top (cage 0) on four 50 mm corner legs (1..4:
// front left, front right, back left, back right). `back_right_shift_mm` moves the last leg in
// y, to break the symmetry by a little.
DesignCages table(double back_right_shift_mm = 0) {
  const Length shift = std::llround(back_right_shift_mm * mm);
  std::vector<Cage> cages = {cage("top", {0, 0, 720}, {1200, 800, 750}), cage("leg_fl", {0, 0, 0}, {50, 50, 720}),
                             cage("leg_fr", {1150, 0, 0}, {1200, 50, 720}), cage("leg_bl", {0, 750, 0}, {50, 800, 720}),
                             cage("leg_br", {1150, 750, 0}, {1200, 800, 720})};
  cages[4].box.min.y += shift;
  cages[4].box.max.y += shift;
  return make_design_cages("table", cages);
}

TEST(Semantics, TableHasTwoMirrorsAndOneGroupOfLegs) {
  const DesignCages d = table();
  ASSERT_TRUE(validate_cages(d).empty());
  const DesignSemantics s = compute_semantics(d);
  EXPECT_EQ(s.design, "table");
  EXPECT_EQ(s.contacts, d.contacts);
  ASSERT_EQ(s.contacts.size(), 4u);

  // Mirrors x = W/2 and y = D/2; no z mirror (the top is only on one end); the half-turn is
  // their product and so not listed.
  ASSERT_EQ(s.symmetries.size(), 2u);
  EXPECT_EQ(s.symmetries[0].kind, SymmetryKind::Mirror);
  EXPECT_EQ(s.symmetries[0].axis, 0);
  EXPECT_EQ(s.symmetries[0].twice_centre.x, 1200 * mm);
  EXPECT_EQ(s.symmetries[0].image, ids({0, 2, 1, 4, 3}));
  EXPECT_EQ(s.symmetries[0].describe(), "mirror x = 600 mm");
  EXPECT_EQ(s.symmetries[1].kind, SymmetryKind::Mirror);
  EXPECT_EQ(s.symmetries[1].axis, 1);
  EXPECT_EQ(s.symmetries[1].twice_centre.y, 800 * mm);
  EXPECT_EQ(s.symmetries[1].image, ids({0, 3, 4, 1, 2}));
  EXPECT_EQ(s.symmetries[1].describe(), "mirror y = 400 mm");
  EXPECT_TRUE(s.symmetries[0].fixes(CageId(0)));
  EXPECT_FALSE(s.symmetries[0].fixes(CageId(1)));
  EXPECT_EQ(s.symmetries[0].apply(d.cage(CageId(1)).box), d.cage(CageId(2)).box);

  // The four legs form one group made by both mirrors; the top is alone, so in no group.
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].cages, ids({1, 2, 3, 4}));
  EXPECT_EQ(s.groups[0].symmetries, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(s.group_of(CageId(0)), nullptr);
  EXPECT_EQ(s.group_of(CageId(3)), &s.groups[0]);

  // The legs' feet are on one plane, so are their tops (under the top, which faces down there).
  const Alignment* feet = find_alignment(s, Direction::NegZ, 0);
  ASSERT_NE(feet, nullptr);
  EXPECT_EQ(feet->cages, ids({1, 2, 3, 4}));
  const Alignment* heads = find_alignment(s, Direction::PosZ, 720 * mm);
  ASSERT_NE(heads, nullptr);
  EXPECT_EQ(heads->cages, ids({1, 2, 3, 4}));
  // The left end: the top and the two left legs (which do not touch each other).
  const Alignment* left = find_alignment(s, Direction::NegX, 0);
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->cages, ids({0, 1, 3}));
  // Per side: the outer plane (top + two legs) and the legs' inner faces; plus feet and heads.
  EXPECT_EQ(s.alignments.size(), 10u);
  EXPECT_EQ(find_alignment(s, Direction::NegZ, 720 * mm), nullptr);  // the top alone

  // Every leg is flush with the top on the two outer faces of its corner.
  ASSERT_EQ(s.flush_contacts.size(), 4u);
  EXPECT_EQ(s.flush_contacts[0].a, CageId(0));
  EXPECT_EQ(s.flush_contacts[0].b, CageId(1));
  EXPECT_EQ(s.flush_contacts[0].planes,
            (std::vector<FacePlane>{{Direction::NegX, 0}, {Direction::NegY, 0}}));
  EXPECT_EQ(s.flush_contacts[3].planes,
            (std::vector<FacePlane>{{Direction::PosX, 1200 * mm}, {Direction::PosY, 800 * mm}}));
}

TEST(Semantics, AsymmetricLHasNoSymmetry) {
  // A floor board with a post on one end, the post only half as deep: no plane or turn maps it.
  const DesignCages d = make_design_cages(
      "l", {cage("foot", {0, 0, 0}, {100, 20, 20}), cage("post", {0, 0, 20}, {20, 10, 80})});
  const DesignSemantics s = compute_semantics(d);
  EXPECT_TRUE(s.symmetries.empty());
  EXPECT_TRUE(s.groups.empty());
  EXPECT_EQ(s.contacts.size(), 1u);
  // The two touch, so their shared planes are flush, not alignments.
  EXPECT_TRUE(s.alignments.empty());
  ASSERT_EQ(s.flush_contacts.size(), 1u);
  EXPECT_EQ(s.flush_contacts[0].planes, (std::vector<FacePlane>{{Direction::NegX, 0}, {Direction::NegY, 0}}));
}

TEST(Semantics, FlatLIsOnlyMirroredThroughItsMidHeight) {
  // An L lying flat, all boards 20 mm high: the one symmetry is the mirror z = 10 mm, which moves
  // no cage, so there is no group; without z mirrors there is no symmetry.
  const DesignCages d = make_design_cages(
      "flat", {cage("long", {0, 0, 0}, {100, 20, 20}), cage("short", {0, 20, 0}, {20, 60, 20})});
  const DesignSemantics s = compute_semantics(d);
  ASSERT_EQ(s.symmetries.size(), 1u);
  EXPECT_EQ(s.symmetries[0].describe(), "mirror z = 10 mm");
  EXPECT_TRUE(s.groups.empty());
  SemanticsOptions no_z;
  no_z.z_mirror = false;
  EXPECT_TRUE(compute_semantics(d, no_z).symmetries.empty());
}

TEST(Semantics, PinwheelHasOnlyTheHalfTurn) {
  // Four boards around a square hole, each turned a quarter from the last: no mirror, but the
  // half-turn about the centre swaps opposite boards.
  const DesignCages d = make_design_cages("pinwheel", {cage("a", {0, 0, 0}, {30, 10, 10}), cage("b", {30, 0, 0}, {40, 30, 10}),
                                                       cage("c", {10, 30, 0}, {40, 40, 10}), cage("d", {0, 10, 0}, {10, 40, 10})});
  ASSERT_TRUE(validate_cages(d).empty());
  SemanticsOptions no_z;
  no_z.z_mirror = false;
  const DesignSemantics s = compute_semantics(d, no_z);
  ASSERT_EQ(s.symmetries.size(), 1u);
  EXPECT_EQ(s.symmetries[0].kind, SymmetryKind::HalfTurn);
  EXPECT_EQ(s.symmetries[0].axis, 2);
  EXPECT_EQ(s.symmetries[0].image, ids({2, 3, 0, 1}));
  EXPECT_EQ(s.symmetries[0].describe(), "half-turn about x = 20, y = 20 mm");
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_EQ(s.groups[0].cages, ids({0, 2}));
  EXPECT_EQ(s.groups[1].cages, ids({1, 3}));
  EXPECT_EQ(s.groups[0].symmetries, (std::vector<std::size_t>{0}));
  SemanticsOptions no_turn = no_z;
  no_turn.half_turn = false;
  EXPECT_TRUE(compute_semantics(d, no_turn).symmetries.empty());
  // With z mirrors allowed, the flat pinwheel is also mirrored through z = 5 mm (moving nothing).
  const DesignSemantics all = compute_semantics(d);
  ASSERT_EQ(all.symmetries.size(), 2u);
  EXPECT_EQ(all.symmetries[0].describe(), "mirror z = 5 mm");
  EXPECT_EQ(all.symmetries[1].kind, SymmetryKind::HalfTurn);
  EXPECT_EQ(all.groups[0].symmetries, (std::vector<std::size_t>{1}));
}

TEST(Semantics, DemoChairIsMirroredLeftToRight) {
  config::Diagnostics diags;
  const DesignCages d =
      plugins::cage_fitters::read_cage_file(test::source_path("configs/cages/chair.yaml"), "chair", {}, diags);
  ASSERT_TRUE(diags.empty()) << diags.format();
  const DesignSemantics s = compute_semantics(d);

  // By hand: the boards are all centred on x = 200 mm except the side panels, which swap; the
  // back (at the rear only) rules out y mirrors and the half-turn, the seat up high z mirrors.
  ASSERT_EQ(s.symmetries.size(), 1u);
  EXPECT_EQ(s.symmetries[0].describe(), "mirror x = 200 mm");
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(labels(d, s.groups[0].cages), (std::vector<std::string>{"side_left", "side_right"}));
  for (const char* fixed : {"seat", "back_lower", "back_upper", "apron_front", "apron_back", "stretcher"}) {
    EXPECT_TRUE(s.symmetries[0].fixes(d.find(fixed)->id)) << fixed;
  }

  // Twelve contacts: seat on both sides, both aprons under the seat, each apron and the
  // stretcher between the sides, the lower back on the seat and the upper back on the lower.
  EXPECT_EQ(s.contacts.size(), 12u);

  // Alignments by hand: the outer left and right planes (side, seat, both back halves), the
  // aprons' and stretcher's ends on the sides' inner faces (both ends), the front (sides, seat,
  // front apron), the back's front face with the back apron, the rear plane, the floor (sides,
  // stretcher), the sides' tops with the aprons' tops, and the aprons' bottoms.
  const auto at = [&](Direction n, Length c) -> std::vector<std::string> {
    const Alignment* a = find_alignment(s, n, c * mm);
    return a ? labels(d, a->cages) : std::vector<std::string>{};
  };
  using L = std::vector<std::string>;
  EXPECT_EQ(at(Direction::NegX, 0), (L{"side_left", "seat", "back_lower", "back_upper"}));
  EXPECT_EQ(at(Direction::PosX, 400), (L{"side_right", "seat", "back_lower", "back_upper"}));
  EXPECT_EQ(at(Direction::NegX, 20), (L{"apron_front", "apron_back", "stretcher"}));
  EXPECT_EQ(at(Direction::PosX, 380), (L{"apron_front", "apron_back", "stretcher"}));
  EXPECT_EQ(at(Direction::NegY, 0), (L{"side_left", "side_right", "seat", "apron_front"}));
  EXPECT_EQ(at(Direction::NegY, 380), (L{"back_lower", "back_upper", "apron_back"}));
  EXPECT_EQ(at(Direction::PosY, 400), (L{"side_left", "side_right", "seat", "back_lower", "back_upper", "apron_back"}));
  EXPECT_EQ(at(Direction::NegZ, 0), (L{"side_left", "side_right", "stretcher"}));
  EXPECT_EQ(at(Direction::PosZ, 430), (L{"side_left", "side_right", "apron_front", "apron_back"}));
  EXPECT_EQ(at(Direction::NegZ, 330), (L{"apron_front", "apron_back"}));
  EXPECT_EQ(s.alignments.size(), 10u);
  for (std::size_t i = 1; i < s.alignments.size(); ++i) EXPECT_LT(s.alignments[i - 1].plane, s.alignments[i].plane);

  // The seat is flush with each side on the side's outer face, the front and the back.
  const FlushContact& first = s.flush_contacts.at(0);
  EXPECT_EQ(labels(d, {first.a, first.b}), (L{"side_left", "seat"}));
  EXPECT_EQ(first.planes, (std::vector<FacePlane>{{Direction::NegX, 0}, {Direction::NegY, 0}, {Direction::PosY, 400 * mm}}));

  // Same cages, same semantics: nothing depends on hashing or addresses.
  EXPECT_EQ(compute_semantics(d), s);
}

// Two side panels with three shelves between them, set back 20 mm from the sides' fronts.
DesignCages bookshelf(double middle_front_mm = 20) {
  std::vector<Cage> cages = {cage("side_l", {0, 0, 0}, {20, 300, 1000}), cage("side_r", {780, 0, 0}, {800, 300, 1000}),
                             cage("shelf_0", {20, 20, 0}, {780, 300, 20}), cage("shelf_1", {20, 20, 490}, {780, 300, 510}),
                             cage("shelf_2", {20, 20, 980}, {780, 300, 1000})};
  cages[3].box.min.y = std::llround(middle_front_mm * mm);
  return make_design_cages("bookshelf", cages);
}

TEST(Semantics, ShelfFrontsAlign) {
  const DesignCages d = bookshelf();
  ASSERT_TRUE(validate_cages(d).empty());
  const DesignSemantics s = compute_semantics(d);
  const Alignment* fronts = find_alignment(s, Direction::NegY, 20 * mm);
  ASSERT_NE(fronts, nullptr);
  EXPECT_EQ(labels(d, fronts->cages), (std::vector<std::string>{"shelf_0", "shelf_1", "shelf_2"}));
  // The sides' fronts are a plane of their own (the shelves are set back).
  const Alignment* sides = find_alignment(s, Direction::NegY, 0);
  ASSERT_NE(sides, nullptr);
  EXPECT_EQ(labels(d, sides->cages), (std::vector<std::string>{"side_l", "side_r"}));
  // The back is one plane for everything.
  EXPECT_EQ(find_alignment(s, Direction::PosY, 300 * mm)->cages.size(), 5u);
  // Left-right mirror and (the carcass being symmetric top to bottom) the z mirror.
  ASSERT_EQ(s.symmetries.size(), 2u);
  EXPECT_EQ(s.symmetries[0].describe(), "mirror x = 400 mm");
  EXPECT_EQ(s.symmetries[1].describe(), "mirror z = 500 mm");
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_EQ(labels(d, s.groups[0].cages), (std::vector<std::string>{"side_l", "side_r"}));
  EXPECT_EQ(labels(d, s.groups[1].cages), (std::vector<std::string>{"shelf_0", "shelf_2"}));
  EXPECT_EQ(s.groups[0].symmetries, (std::vector<std::size_t>{0}));
  EXPECT_EQ(s.groups[1].symmetries, (std::vector<std::size_t>{1}));
}

TEST(Semantics, AlignmentToleranceMergesNearPlanes) {
  // The middle shelf's front 0.2 mm behind the others: exactly, the fronts of shelves 0 and 2
  // align without it; within 0.2 mm all three do, on the plane of the first front.
  const DesignCages d = bookshelf(20.2);
  const DesignSemantics exact = compute_semantics(d);
  EXPECT_EQ(labels(d, find_alignment(exact, Direction::NegY, 20 * mm)->cages),
            (std::vector<std::string>{"shelf_0", "shelf_2"}));
  EXPECT_EQ(find_alignment(exact, Direction::NegY, 20'200), nullptr);  // alone on its plane
  SemanticsOptions near;
  near.alignment_tolerance = 200;
  const DesignSemantics merged = compute_semantics(d, near);
  EXPECT_EQ(labels(d, find_alignment(merged, Direction::NegY, 20 * mm)->cages),
            (std::vector<std::string>{"shelf_0", "shelf_1", "shelf_2"}));
  near.alignment_tolerance = 199;
  const DesignSemantics apart = compute_semantics(d, near);
  ASSERT_NE(find_alignment(apart, Direction::NegY, 20 * mm), nullptr);
  EXPECT_EQ(find_alignment(apart, Direction::NegY, 20 * mm)->cages.size(), 2u);
}

TEST(Semantics, SymmetryToleranceMatchesNearBoxes) {
  // One leg 0.3 mm off its place: exactly, the table has no symmetry left (the half-turn is
  // tried too, and fails); within 0.3 mm it has both mirrors and the group of legs again.
  const DesignCages d = table(-0.3);
  ASSERT_TRUE(validate_cages(d).empty());
  const DesignSemantics exact = compute_semantics(d);
  EXPECT_TRUE(exact.symmetries.empty());
  EXPECT_TRUE(exact.groups.empty());
  SemanticsOptions near;
  near.tolerance = 300;
  const DesignSemantics loose = compute_semantics(d, near);
  ASSERT_EQ(loose.symmetries.size(), 2u);
  EXPECT_EQ(loose.symmetries[0].image, ids({0, 2, 1, 4, 3}));
  EXPECT_EQ(loose.symmetries[1].image, ids({0, 3, 4, 1, 2}));
  ASSERT_EQ(loose.groups.size(), 1u);
  EXPECT_EQ(loose.groups[0].cages, ids({1, 2, 3, 4}));
  near.tolerance = 299;
  EXPECT_TRUE(compute_semantics(d, near).symmetries.empty());
}

TEST(Semantics, TolerantImagesStillFormAPermutation) {
  // Three boards 1 um thick side by side: with a tolerance of 2 um each mirrored board is near
  // all three, and the matching must still give each board exactly one partner.
  const DesignCages d = make_design_cages("thin", {{CageId{}, "a", {{0, 0, 0}, {1, 10, 10}}},
                                                   {CageId{}, "b", {{1, 0, 0}, {2, 10, 10}}},
                                                   {CageId{}, "c", {{2, 0, 0}, {3, 10, 10}}}});
  SemanticsOptions options;
  options.tolerance = 2;
  options.z_mirror = false;
  options.half_turn = false;
  const DesignSemantics s = compute_semantics(d, options);
  ASSERT_EQ(s.symmetries.size(), 2u);  // mirror x = 1.5 um and mirror y = 5 um
  // The plane sits half-way between micrometres and is still exact.
  EXPECT_EQ(s.symmetries[0].describe(), "mirror x = 0.0015 mm");
  // Nearest candidates are tried first, so the exact partners are taken.
  EXPECT_EQ(s.symmetries[0].image, ids({2, 1, 0}));
  std::vector<CageId> sorted = s.symmetries[1].image;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, ids({0, 1, 2}));
  options.tolerance = 0;
  EXPECT_EQ(compute_semantics(d, options).symmetries[0].image, ids({2, 1, 0}));
}

TEST(Semantics, SetKeepsDesignOrderAndFindsByName) {
  CageSet cages;
  cages.designs = {table(), bookshelf()};
  const SemanticsSet set = compute_semantics(cages);
  EXPECT_STREQ(SemanticsSet::kArtifact, "semantics");
  ASSERT_EQ(set.designs.size(), 2u);
  EXPECT_EQ(set.designs[0].design, "table");
  EXPECT_EQ(set.designs[1].design, "bookshelf");
  EXPECT_EQ(set.find("bookshelf"), &set.designs[1]);
  EXPECT_EQ(set.find("nope"), nullptr);
  EXPECT_TRUE(compute_semantics(DesignCages{}).symmetries.empty());
}

TEST(Semantics, HalfMillimetreFormatting) {
  EXPECT_EQ(format_half_mm(400'000), "200");
  EXPECT_EQ(format_half_mm(1), "0.0005");
  EXPECT_EQ(format_half_mm(-3), "-0.0015");
  EXPECT_EQ(format_half_mm(2'025), "1.0125");
  EXPECT_EQ(format_half_mm(25), "0.0125");
  EXPECT_EQ((FacePlane{Direction::PosZ, 450 * mm}).describe(), "+z at 450 mm");
  EXPECT_EQ(to_string(SymmetryKind::HalfTurn), "half_turn");
}

}  // namespace
}  // namespace rif
