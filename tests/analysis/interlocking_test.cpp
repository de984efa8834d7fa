#include <gtest/gtest.h>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/analysis/synthetic.hpp"

namespace rif {
namespace {

PartSet set_of(std::size_t n, std::initializer_list<std::size_t> members) { return PartSet(n, members); }

TEST(BlockingGraphs, TransposeInvariantAndJointRule) {
  BlockingGraphs g(3);
  g.add_joint(0, 1, Direction::PosZ);
  for (Direction d : kAllDirections) {
    EXPECT_EQ(g.blocks(0, 1, d), d != Direction::PosZ) << to_string(d);
    EXPECT_EQ(g.blocks(1, 0, d), d != Direction::NegZ) << to_string(d);
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t b = 0; b < 3; ++b) EXPECT_EQ(g.blocks(a, b, d), g.blocks(b, a, opposite(d)));
    }
  }
  EXPECT_EQ(g.edge_count(Direction::PosX), 2u);
  EXPECT_EQ(g.edge_count(Direction::PosZ), 1u);
}

TEST(Contacts, FoundFromBoxes) {
  const Assembly a = synthetic::lig3();
  const auto contacts = find_contacts(a);
  ASSERT_EQ(contacts.size(), 3u);  // K-A, K-B, A-B
  EXPECT_EQ(contacts[0].a, 0u);
  EXPECT_EQ(contacts[0].b, 1u);
  EXPECT_EQ(contacts[0].contact.normal, Direction::NegZ);  // K sits on A
  EXPECT_EQ(contacts[2].contact.normal, Direction::PosX);  // A is left of B
}

// Hand analysis of the 3-part LIG (parts K, A, B): K slides only +z off A and off B; relative to
// B, A slides only -y. Alone, A is held by K (only -z allowed) and by B (only -y): locked; B
// likewise (-z vs +y). {A, B} leaves K along -z (that is K leaving along +z). {A, K} vs B needs
// -y (A) and +z (K): locked. {B, K} vs A: +y and +z: locked. So the only key is K, and every
// split that can happen has K alone on one side.
TEST(Interlocking, ThreePartLigHasOneKey) {
  const Assembly a = synthetic::lig3();
  ASSERT_TRUE(validate(a).empty());
  const BlockingGraphs g = blocking_graphs(a);
  EXPECT_EQ(find_keys(g), set_of(3, {0}));
  EXPECT_TRUE(is_interlocking(g, set_of(3, {0})));
  const InterlockingReport r = analyze_interlocking(g);
  EXPECT_TRUE(r.interlocking);
  EXPECT_EQ(r.keys, set_of(3, {0}));
  for (Direction d : kAllDirections) {
    if (d == Direction::PosZ) {
      ASSERT_EQ(r.movable[index(d)].size(), 1u);
      EXPECT_EQ(r.movable[index(d)][0], set_of(3, {0}));
    } else {
      EXPECT_TRUE(r.movable[index(d)].empty()) << to_string(d);
    }
  }
}

// Flipping the A-B joint to -z makes A slide -z relative to both K and B: A becomes a second key,
// and with K as the only key the assembly no longer interlocks ({A} moves alone along -z).
// (With keys = every part that can move alone, a 3-part assembly always passes the multi-key
// test: any split of three parts has a single part on one side, which is then a key. So the
// flipped case is judged against the single key K the design intends.)
TEST(Interlocking, FlippedJointBreaksSingleKeyInterlocking) {
  const Assembly a = synthetic::lig3(/*flip_ab=*/true);
  ASSERT_TRUE(validate(a).empty());
  const BlockingGraphs g = blocking_graphs(a);
  EXPECT_EQ(find_keys(g), set_of(3, {0, 1}));
  EXPECT_FALSE(is_interlocking(g, set_of(3, {0})));
  const InterlockingReport r = analyze_interlocking(g);
  ASSERT_EQ(r.movable[index(Direction::NegZ)].size(), 1u);
  EXPECT_EQ(r.movable[index(Direction::NegZ)][0], set_of(3, {1}));
}

TEST(Interlocking, LockedTriangleHasNoKeyAndNoMovableSplit) {
  const BlockingGraphs g = blocking_graphs(synthetic::locked_triangle());
  const InterlockingReport r = analyze_interlocking(g);
  EXPECT_TRUE(r.keys.empty());
  EXPECT_TRUE(r.interlocking);  // locked solid
  for (const auto& list : r.movable) EXPECT_TRUE(list.empty());
}

TEST(Interlocking, PlainStackIsAllKeysAndSplitsEverywhere) {
  // Three boxes stacked with no joints: every part slides sideways on its neighbours.
  Assembly a;
  for (int i = 0; i < 3; ++i) a.parts.push_back({"S" + std::to_string(i), {{0, 0, 10 * i}, {10, 10, 10 * (i + 1)}}});
  const BlockingGraphs g = blocking_graphs(a);
  EXPECT_EQ(find_keys(g).count(), 3u);
  // The middle one alone is not a key side in +z: S1 moving up is blocked by S2.
  EXPECT_TRUE(g.blocks(1, 2, Direction::PosZ));
  // A non-key set {S1}: the split {S0} | {S1, S2} along -z has non-keys on both sides.
  EXPECT_FALSE(is_interlocking(g, set_of(3, {2})));
}

TEST(Interlocking, WorstCaseGridIsStronglyConnectedEverywhere) {
  for (auto [rows, cols] : {std::pair{2, 2}, std::pair{4, 5}, std::pair{10, 10}, std::pair{20, 50}}) {
    const Assembly a = synthetic::locked_grid(rows, cols);
    ASSERT_TRUE(validate(a).empty()) << validate(a)[0];
    const BlockingGraphs g = blocking_graphs(a);
    EXPECT_TRUE(find_keys(g).empty());
    EXPECT_TRUE(is_interlocking(g, PartSet(a.parts.size())));
    // Free one part (drop its joints): then the others are no longer locked to it.
    Assembly b = a;
    b.joints.erase(std::remove_if(b.joints.begin(), b.joints.end(), [](const AssemblyJoint& j) { return j.a == 0 || j.b == 0; }),
                   b.joints.end());
    const BlockingGraphs h = blocking_graphs(b);
    EXPECT_TRUE(find_keys(h).contains(0));
    EXPECT_FALSE(is_interlocking(h, PartSet(a.parts.size())));
  }
}

TEST(Validate, ReportsBadAssemblies) {
  Assembly a = synthetic::lig3();
  a.parts.push_back({"X", {{5, 5, 5}, {15, 15, 15}}});  // overlaps A and K
  a.joints.push_back({1, 1, Direction::PosX});
  a.joints.push_back({1, 2, Direction::PosX});  // points into B, and A-B joined twice
  const auto problems = validate(a);
  const auto has = [&](const std::string& text) {
    return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return p.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has("parts 'A' and 'X' overlap"));
  EXPECT_TRUE(has("joint of part 'A' with itself"));
  EXPECT_TRUE(has("joined twice"));
  EXPECT_TRUE(has("free direction +x of 'A' points into 'B'"));
}

}  // namespace
}  // namespace rif
