// Guided splits (bipartite.hpp step 4, beyond the paper): a cage cut into pieces sized by two or
// more cages of another design that need not touch, each with its cross-section, their lengths
// adding up to its length (first resized to their sum when alpha allows); symmetry partners cut
// alike; a shrinking cage lets the neighbours standing on the strip it gives up slide beside it.
// Small hand-made fixtures whose answers are derived by hand.

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "support/fixtures.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "rif/model/decomposition.hpp"

namespace rif {
namespace {

using test::mm;
using test::box;
using test::design;

using Options = plugins::decomposers::BipartiteDecomposer::Options;

// Everything a decomposition decides, as text (not the timing).
std::string dump(const Decomposition& d) {
  std::ostringstream o;
  o.precision(17);
  o << d.stats.objective << " " << d.stats.run << " " << d.parts.size() << " " << d.stats.splits << "\n";
  for (const DecompositionPart& p : d.parts) o << p.name << " " << to_string(p.size) << " " << p.joints.size() << "\n";
  for (const DecomposedDesign& dd : d.designs) {
    for (const DecomposedCage& c : dd.cages) {
      o << dd.design << " " << c.label << " " << to_string(c.box) << " " << c.part.value << " "
        << to_string(c.pose.translation) << " " << c.resize << " " << to_string(c.moved) << "\n";
    }
    for (const CageSplit& s : dd.splits) o << "split " << s.cage << " " << s.axis << " " << s.at << "\n";
  }
  for (const UnmatchedCage& u : d.unmatched) o << u.message << "\n";
  for (const Decomposition& a : d.alternatives) o << "alt " << a.stats.run << " " << a.stats.objective << "\n";
  return o.str();
}

// Runs the decomposition on 1 and on 2 threads, checks both are identical and clean, prints #C.
Decomposition run(const std::string& name, const CageSet& set, const Options& options = {}) {
  Decomposition d = plugins::decomposers::decompose(set, options, 7, 1);
  const Decomposition two = plugins::decomposers::decompose(set, options, 7, 2);
  EXPECT_EQ(dump(d), dump(two)) << name;
  for (const std::string& p : check_decomposition(d, set, options.alpha)) ADD_FAILURE() << name << ": " << p;
  std::printf("[guided] %s: #C = %zu, splits = %zu, unmatched = %zu, max resize = %.6f\n", name.c_str(),
              d.stats.common_parts, d.stats.splits, d.unmatched.size(), d.stats.max_resize);
  return d;
}

const UnmatchedCage* unmatched(const Decomposition& d, const std::string& design, const std::string& label) {
  for (const UnmatchedCage& u : d.unmatched) {
    if (d.designs[u.design.value].design == design && u.label == label) return &u;
  }
  return nullptr;
}

// Two legs 800 mm high, 200 mm apart (not touching), standing on the floor.
DesignCages two_legs() {
  return design("legs", {{"leg_1", box(0, 0, 0, 40, 40, 800)}, {"leg_2", box(200, 0, 0, 240, 40, 800)}});
}

DesignCages rail(double length) { return design("rail", {{"rail", box(0, 0, 0, length, 40, 40)}}); }

// A part is one physical board: it fills at most one cage per design (parts_used() ==
// cages.size()), so two legs of one design are two parts even when they have one size; the
// fewest common parts of a pair of designs is the larger number of cages of the two.

// 1. A 1600 rail against two separate 800 legs: the rail is cut at 800 into two pieces, each
//    the part of one leg: two parts of 800 x 40 x 40, each used by both designs, nothing
//    unmatched (#C = 2, not 1: see above).
TEST(GuidedSplits, RailIsCutIntoTwoLegs) {
  CageSet set;
  set.designs = {rail(1600), two_legs()};
  const Decomposition d = run("rail_1600_vs_2x800", set);
  EXPECT_EQ(d.stats.common_parts, 2u);
  EXPECT_TRUE(d.unmatched.empty());
  EXPECT_EQ(d.stats.splits, 1u);
  EXPECT_EQ(d.stats.max_resize, 0.0);
  ASSERT_EQ(d.parts.size(), 2u);
  for (const DecompositionPart& p : d.parts) {
    EXPECT_EQ(p.designs.size(), 2u) << p.name;
    EXPECT_EQ(p.size, (Vec3i{mm(800), mm(40), mm(40)})) << p.name;
  }
  const DecomposedDesign& a = d.designs[0];
  ASSERT_EQ(a.cages.size(), 2u);
  ASSERT_EQ(a.splits.size(), 1u);
  EXPECT_EQ(a.splits[0].cage, "rail");
  EXPECT_EQ(a.splits[0].axis, 0);
  EXPECT_EQ(a.splits[0].at, mm(800));
  ASSERT_NE(a.find("rail.a"), nullptr);
  ASSERT_NE(a.find("rail.b"), nullptr);
  EXPECT_EQ(a.find("rail.a")->box, box(0, 0, 0, 800, 40, 40));
  EXPECT_EQ(a.find("rail.b")->box, box(800, 0, 0, 1600, 40, 40));
  EXPECT_NE(a.find("rail.a")->part, a.find("rail.b")->part);
  const DecomposedDesign& b = d.designs[1];
  EXPECT_NE(b.find("leg_1")->part, b.find("leg_2")->part);
  EXPECT_EQ(b.find("leg_1")->box, box(0, 0, 0, 40, 40, 800));
  EXPECT_EQ(b.find("leg_2")->box, box(200, 0, 0, 240, 40, 800));
}

// 2a. A 1560 rail: within sigma of 1600 (0.975), resized to 1600 (within alpha 0.2) and then
//     cut into two 800 pieces. The rail grows from one end (it keeps its other end), so the
//     piece at the kept end is its reference exactly (resize 0) and the other covers 760 of
//     its 800 (resize 1 - 760 / 800 = 0.05); #C = 2.
TEST(GuidedSplits, RailWithinAlphaIsResizedThenCut) {
  CageSet set;
  set.designs = {rail(1560), two_legs()};
  const Options options;
  const Decomposition d = run("rail_1560_vs_2x800", set, options);
  EXPECT_EQ(d.stats.common_parts, 2u);
  EXPECT_TRUE(d.unmatched.empty());
  EXPECT_EQ(d.stats.splits, 1u);
  EXPECT_NEAR(d.stats.max_resize, 0.05, 1e-12);
  EXPECT_LE(d.stats.max_resize, options.alpha);
  const double ra = d.designs[0].find("rail.a")->resize;
  const double rb = d.designs[0].find("rail.b")->resize;
  EXPECT_NEAR(ra + rb, 0.05, 1e-12);
  EXPECT_TRUE(ra == 0.0 || rb == 0.0) << ra << " " << rb;
  EXPECT_NEAR(d.stats.total_resize, 0.05, 1e-12);
  const DecomposedDesign& a = d.designs[0];
  ASSERT_EQ(a.cages.size(), 2u);
  for (const DecomposedCage& c : a.cages) EXPECT_EQ(c.box.size(), (Vec3i{mm(800), mm(40), mm(40)})) << c.label;
  // The two pieces cover 1600 mm where the rail covered 1560: together 40 mm longer, on the floor.
  const Box& pa = a.find("rail.a")->box;
  const Box& pb = a.find("rail.b")->box;
  EXPECT_EQ(pa.max.x, pb.min.x);
  EXPECT_EQ(pb.max.x - pa.min.x, mm(1600));
  EXPECT_TRUE((pa.min.x == 0 && pb.max.x == mm(1600)) || (pa.min.x == mm(-40) && pb.max.x == mm(1560)))
      << to_string(pa) << " " << to_string(pb);
  EXPECT_EQ(pa.min.z, 0);
  EXPECT_EQ(pb.min.z, 0);
  // Eq. 2's C3 for the rail: vol(pieces ∩ ref) / vol(pieces ∪ ref) = 1560 / 1600.
  EXPECT_NEAR(a.c3, 1560.0 / 1600.0, 1e-9);
  // The legs are not resized.
  for (const DecomposedCage& c : d.designs[1].cages) EXPECT_EQ(c.resize, 0.0) << c.label;
}

// 2b. A 1200 rail: 1200 / 1600 = 0.75 is below sigma and resizing would change it by 25% > alpha:
//     not cut; the rail (Eq. 1 against a leg: 800 / 1200) and the legs keep parts of their own,
//     each reported with a reason: #C = 3.
TEST(GuidedSplits, RailBeyondAlphaIsNotCutAndReported) {
  CageSet set;
  set.designs = {rail(1200), two_legs()};
  std::vector<std::string> warnings;
  const Options options;
  const Decomposition d = plugins::decomposers::decompose(set, options, 7, 2, &warnings);
  const Decomposition d1 = run("rail_1200_vs_2x800", set, options);
  EXPECT_EQ(dump(d), dump(d1));
  EXPECT_EQ(d.stats.splits, 0u);
  EXPECT_EQ(d.stats.common_parts, 3u);
  EXPECT_EQ(d.unmatched.size(), 3u);
  EXPECT_EQ(warnings.size(), 3u);
  EXPECT_EQ(d.stats.max_resize, 0.0);
  ASSERT_EQ(d.designs[0].cages.size(), 1u);
  EXPECT_EQ(d.designs[0].cages[0].box, box(0, 0, 0, 1200, 40, 40));
  const UnmatchedCage* u = unmatched(d, "rail", "rail");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->reason, UnmatchedReason::SizeTooDifferent) << u->message;
  EXPECT_EQ(u->closest_design, "legs");
  EXPECT_NEAR(u->closest_similarity, 800.0 / 1200.0, 1e-9);
  EXPECT_NE(u->message.find("no split fits"), std::string::npos) << u->message;
  for (const char* leg : {"leg_1", "leg_2"}) {
    const UnmatchedCage* l = unmatched(d, "legs", leg);
    ASSERT_NE(l, nullptr) << leg;
    EXPECT_EQ(l->reason, UnmatchedReason::SizeTooDifferent) << l->message;
    EXPECT_EQ(l->closest_cage, "rail");
  }
}

// 3. A mirror pair of rails (left / right, mirrored about y = 220) against four legs: both rails
//    are cut alike at x = 800 (two splits), each piece is the part of one leg: four parts of
//    800 x 40 x 40 used by both designs (#C = 4), the pieces stay mirror images.
TEST(GuidedSplits, MirroredRailsAreCutAlike) {
  CageSet set;
  set.designs = {design("rails", {{"rail_l", box(0, 0, 0, 1600, 40, 40)}, {"rail_r", box(0, 400, 0, 1600, 440, 40)}}),
                 design("legs", {{"leg_fl", box(0, 0, 0, 40, 40, 800)},
                                 {"leg_fr", box(400, 0, 0, 440, 40, 800)},
                                 {"leg_bl", box(0, 400, 0, 40, 440, 800)},
                                 {"leg_br", box(400, 400, 0, 440, 440, 800)}})};
  const Decomposition d = run("mirrored_rails_vs_4_legs", set);
  EXPECT_EQ(d.stats.common_parts, 4u);
  EXPECT_TRUE(d.unmatched.empty());
  EXPECT_EQ(d.stats.splits, 2u);
  EXPECT_EQ(d.stats.max_resize, 0.0);
  const DecomposedDesign& a = d.designs[0];
  ASSERT_EQ(a.cages.size(), 4u);
  ASSERT_EQ(a.splits.size(), 2u);
  for (const CageSplit& s : a.splits) {
    EXPECT_EQ(s.axis, 0) << s.cage;
    EXPECT_EQ(s.at, mm(800)) << s.cage;
  }
  for (const char* r : {"rail_l", "rail_r"}) {
    const double y = std::string(r) == "rail_l" ? 0 : 400;
    ASSERT_NE(a.find(std::string(r) + ".a"), nullptr) << r;
    ASSERT_NE(a.find(std::string(r) + ".b"), nullptr) << r;
    EXPECT_EQ(a.find(std::string(r) + ".a")->box, box(0, y, 0, 800, y + 40, 40)) << r;
    EXPECT_EQ(a.find(std::string(r) + ".b")->box, box(800, y, 0, 1600, y + 40, 40)) << r;
  }
  ASSERT_EQ(d.parts.size(), 4u);
  for (const DecompositionPart& p : d.parts) {
    EXPECT_EQ(p.designs.size(), 2u) << p.name;
    EXPECT_EQ(p.size, (Vec3i{mm(800), mm(40), mm(40)})) << p.name;
  }
  for (const DecomposedDesign& dd : d.designs) {
    std::vector<int> uses(4, 0);
    for (const DecomposedCage& c : dd.cages) ++uses.at(c.part.value);
    for (int n : uses) EXPECT_EQ(n, 1) << dd.design;
  }
}

// 4. A cabinet whose two sides were fused onto the ends of its bottom board (each side stands
//    on the bottom's last 20 mm; bottom 440) against the same cabinet with the sides beside a
//    400 bottom; both have a 30 mm shelf between the sides. Growing the "apart" bottom would
//    push the sides off the shelf, and shrinking the fused bottom with the sides pulled in would
//    push them into the shelf (no neighbour is resized), so the fused bottom shrinks to 400
//    about its centre and both sides slide down 20 mm into the freed strips: then every cage
//    matches exactly. Resize 1 - 400 / 440; #C = 4, nothing unmatched.
TEST(GuidedSplits, NeighbourSlidesIntoFreedSpace) {
  CageSet set;
  set.designs = {design("fused", {{"bottom", box(0, 0, 0, 440, 300, 20)},
                                  {"side_l", box(0, 0, 20, 20, 300, 420)},
                                  {"side_r", box(420, 0, 20, 440, 300, 420)},
                                  {"shelf", box(20, 0, 200, 420, 300, 230)}}),
                 design("apart", {{"side_l", box(0, 0, 0, 20, 300, 400)},
                                  {"bottom", box(20, 0, 0, 420, 300, 20)},
                                  {"side_r", box(420, 0, 0, 440, 300, 400)},
                                  {"shelf", box(20, 0, 200, 420, 300, 230)}})};
  const Decomposition d = run("bottom_shrinks_sides_slide", set);
  EXPECT_EQ(d.stats.common_parts, 4u);
  EXPECT_EQ(d.stats.splits, 0u);
  EXPECT_TRUE(d.unmatched.empty());
  const DecomposedDesign& f = d.designs[0];
  EXPECT_EQ(f.find("bottom")->box, box(20, 0, 0, 420, 300, 20));
  EXPECT_NEAR(f.find("bottom")->resize, 1.0 - 400.0 / 440.0, 1e-9);
  EXPECT_EQ(f.find("side_l")->box, box(0, 0, 0, 20, 300, 400));
  EXPECT_EQ(f.find("side_r")->box, box(420, 0, 0, 440, 300, 400));
  EXPECT_EQ(f.find("side_l")->moved, (Vec3i{0, 0, mm(-20)}));
  EXPECT_EQ(f.find("side_r")->moved, (Vec3i{0, 0, mm(-20)}));
  EXPECT_EQ(f.find("shelf")->box, box(20, 0, 200, 420, 300, 230));
  for (const DecomposedCage& c : d.designs[1].cages) {
    EXPECT_EQ(c.moved, Vec3i{}) << c.label;
    EXPECT_EQ(c.resize, 0.0) << c.label;
  }
  EXPECT_NEAR(d.stats.max_resize, 1.0 - 400.0 / 440.0, 1e-9);
}

// The same answers from other seeds (the fixtures have one optimum each).
TEST(GuidedSplits, AnswersDoNotDependOnTheSeed) {
  CageSet one;
  one.designs = {rail(1600), two_legs()};
  CageSet within;
  within.designs = {rail(1560), two_legs()};
  CageSet beyond;
  beyond.designs = {rail(1200), two_legs()};
  CageSet mirrored;
  mirrored.designs = {
      design("rails", {{"rail_l", box(0, 0, 0, 1600, 40, 40)}, {"rail_r", box(0, 400, 0, 1600, 440, 40)}}),
      design("legs", {{"leg_fl", box(0, 0, 0, 40, 40, 800)},
                      {"leg_fr", box(400, 0, 0, 440, 40, 800)},
                      {"leg_bl", box(0, 400, 0, 40, 440, 800)},
                      {"leg_br", box(400, 400, 0, 440, 440, 800)}})};
  const std::vector<std::tuple<std::string, const CageSet*, std::size_t, std::size_t, std::size_t>> cases = {
      {"rail_1600", &one, 2, 1, 0},
      {"rail_1560", &within, 2, 1, 0},
      {"rail_1200", &beyond, 3, 0, 3},
      {"mirrored", &mirrored, 4, 2, 0}};
  const Options options;
  for (const auto& [name, set, parts, splits, lone] : cases) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const Decomposition d = plugins::decomposers::decompose(*set, options, seed, 2);
      EXPECT_EQ(d.stats.common_parts, parts) << name << " seed " << seed;
      EXPECT_EQ(d.stats.splits, splits) << name << " seed " << seed;
      EXPECT_EQ(d.unmatched.size(), lone) << name << " seed " << seed;
      for (const std::string& p : check_decomposition(d, *set, options.alpha)) ADD_FAILURE() << name << ": " << p;
    }
  }
}

}  // namespace
}  // namespace rif
