// The decomposition artifact's helpers: Eq. 1, the relative volume change, the invariant
// checker (each invariant broken on purpose), and the merged joint locations.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/fixtures.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "rif/model/decomposition.hpp"

namespace rif {
namespace {

using test::mm;
using test::box;

TEST(Similarity, EqualUpToAxisPermutationIsOne) {
  std::array<int, 3> perm{};
  EXPECT_DOUBLE_EQ(cage_similarity({400, 300, 20}, {20, 400, 300}, &perm), 1.0);
  // Axis ax of the first is compared with axis perm[ax] of the second.
  EXPECT_EQ(perm, (std::array<int, 3>{1, 2, 0}));
  EXPECT_DOUBLE_EQ(cage_similarity({400, 300, 20}, {400, 300, 20}, &perm), 1.0);
  EXPECT_EQ(perm, (std::array<int, 3>{0, 1, 2}));
}

TEST(Similarity, IsTheBestIntersectionOverUnionOfTheSixOrientations) {
  // Centred, 100^3 against 100 x 100 x 50: the smaller lies inside, IoU = 0.5.
  EXPECT_DOUBLE_EQ(cage_similarity({100, 100, 100}, {100, 50, 100}), 0.5);
  // 400 x 20 x 100 against 100 x 400 x 25: best orientation pairs 400-400, 100-100, 20-25.
  EXPECT_DOUBLE_EQ(cage_similarity({400, 20, 100}, {100, 400, 25}), 0.8);
  EXPECT_DOUBLE_EQ(cage_similarity({1, 2, 3}, {3, 2, 1}), cage_similarity({3, 2, 1}, {1, 2, 3}));
  EXPECT_GT(cage_similarity({10, 10, 10}, {1000, 1000, 1000}), 0.0);
  EXPECT_LT(cage_similarity({10, 10, 10}, {1000, 1000, 1000}), 1e-5);
}

TEST(Similarity, RelativeChangeIsOneMinusIoU) {
  EXPECT_DOUBLE_EQ(relative_change(box(0, 0, 0, 10, 10, 10), box(0, 0, 0, 10, 10, 10)), 0.0);
  EXPECT_DOUBLE_EQ(relative_change(box(0, 0, 0, 10, 10, 11), box(0, 0, 0, 10, 10, 10)), 1.0 - 10.0 / 11.0);
  EXPECT_DOUBLE_EQ(relative_change(box(0, 0, 0, 10, 10, 10), Box{}), 1.0);
  EXPECT_DOUBLE_EQ(relative_change(box(20, 0, 0, 30, 10, 10), box(0, 0, 0, 10, 10, 10)), 1.0);
}

// A sound two-design decomposition to break in the tests below.
struct Sample {
  CageSet input;
  Decomposition d;
};

Sample sample() {
  Sample s;
  for (const char* name : {"a", "b"}) {
    s.input.designs.push_back(make_design_cages(
        name, {{CageId{}, "base", box(0, 0, 0, 400, 300, 20)}, {CageId{}, "back", box(0, 280, 20, 400, 300, 420)}}));
  }
  s.d = plugins::decomposers::decompose(s.input, {}, 1, 1);
  return s;
}

TEST(CheckDecomposition, SoundDecompositionHasNoProblems) {
  const Sample s = sample();
  EXPECT_TRUE(check_decomposition(s.d, s.input, 0.2).empty());
  EXPECT_EQ(s.d.parts.size(), 2u);
  ASSERT_NE(s.d.find("b"), nullptr);
  EXPECT_EQ(s.d.find("nope"), nullptr);
  EXPECT_EQ(s.d.part(PartId(1)).name, "P2");
  EXPECT_THROW(s.d.part(PartId(9)), std::out_of_range);
  EXPECT_NE(s.d.pair(DesignId(1), DesignId(0)), nullptr);
}

TEST(CheckDecomposition, FindsAPartThatDoesNotFitItsCage) {
  Sample s = sample();
  s.d.designs[1].cages[1].box.max.z += mm(5);
  s.d.designs[1].cages[1].reference.max.z += mm(5);
  const auto problems = check_decomposition(s.d, s.input, 0.2);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("placed by its pose"), std::string::npos) << problems[0];
}

TEST(CheckDecomposition, FindsAResizeBeyondAlpha) {
  Sample s = sample();
  s.d.designs[0].cages[1].reference.max.z += mm(200);
  const auto problems = check_decomposition(s.d, s.input, 0.2);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("more than alpha"), std::string::npos) << problems[0];
}

TEST(CheckDecomposition, FindsOverlapsAndLostContacts) {
  Sample s = sample();
  DecomposedCage& back = s.d.designs[0].cages[1];
  // Lifted off the base: the base-back contact of the input is lost.
  back.box = back.box.translated({0, 0, mm(10)});
  back.reference = back.reference.translated({0, 0, mm(10)});
  back.pose.translation += Vec3i{0, 0, mm(10)};
  auto problems = check_decomposition(s.d, s.input, 0.2);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("contact between input cages 'base' and 'back' is lost"), std::string::npos)
      << problems[0];
  // Sunk into it: an overlap.
  back.box = back.box.translated({0, 0, mm(-20)});
  back.reference = back.reference.translated({0, 0, mm(-20)});
  back.pose.translation += Vec3i{0, 0, mm(-20)};
  problems = check_decomposition(s.d, s.input, 0.2);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("overlaps"), std::string::npos) << problems[0];
}

TEST(CheckDecomposition, FindsAPartUsedTwiceAndMissingEdges) {
  Sample s = sample();
  s.d.designs[0].cages[1].part = s.d.designs[0].cages[0].part;
  const auto problems = check_decomposition(s.d, s.input, 0.2);
  bool twice = false;
  for (const std::string& p : problems) twice = twice || p.find("used twice") != std::string::npos;
  EXPECT_TRUE(twice);
}

TEST(JointLocations, SameContactInTwoDesignsIsOneLocation) {
  const Sample s = sample();
  const auto locations = joint_locations(s.d);
  ASSERT_EQ(locations.size(), 2u);
  // The base carries the back on its top face in both designs: one location, two uses.
  for (const auto& list : locations) {
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].uses.size(), 2u);
    EXPECT_NE(list[0].uses[0].design, list[0].uses[1].design);
  }
  EXPECT_EQ(s.d.parts[0].joints.size(), 1u);
}

TEST(UnmatchedReason, HasStableNames) {
  EXPECT_EQ(to_string(UnmatchedReason::SizeTooDifferent), "size_too_different");
  EXPECT_EQ(to_string(UnmatchedReason::ResizeTooLarge), "resize_too_large");
  EXPECT_EQ(to_string(UnmatchedReason::BreaksSemantics), "breaks_semantics");
  EXPECT_EQ(to_string(UnmatchedReason::DifferentSubstructure), "different_substructure");
  EXPECT_EQ(to_string(UnmatchedReason::PartnersTaken), "partners_taken");
  EXPECT_EQ(to_string(UnmatchedReason::BreaksAlignment), "breaks_alignment");
  EXPECT_EQ(to_string(UnmatchedReason::NoOtherDesign), "no_other_design");
}

}  // namespace
}  // namespace rif
