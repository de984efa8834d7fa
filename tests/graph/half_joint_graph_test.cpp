// Tests for rif::HalfJointGraph: subgraphs, same-part (tileable) connections, search-space size.

#include "rif/graph/half_joint_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rif {
namespace {

using J = HalfJointId;
std::vector<J> js(std::initializer_list<J::value_type> values) {
  std::vector<J> out;
  for (auto v : values) out.emplace_back(v);
  return out;
}
InstanceId inst(InstanceId::value_type v) { return InstanceId(v); }

// Three parts; half joints J0, J1 on P0, J2, J3 on P1, J4, J5, J6 on P2.
//   design 0: J0-J2, J1-J4        design 1: J0-J5, J3-J6
// So the subgraphs are {J0, J2, J5}, {J1, J4}, {J3, J6}.
HalfJointGraph example() {
  HalfJointGraph g;
  for (auto p : {0u, 0u, 1u, 1u, 2u, 2u, 2u}) g.add_half_joint(PartId(p));
  g.connect(J(0), J(2), DesignId(0), inst(0), inst(0));
  g.connect(J(1), J(4), DesignId(0), inst(0), inst(0));
  g.connect(J(0), J(5), DesignId(1), inst(0), inst(0));
  g.connect(J(3), J(6), DesignId(1), inst(0), inst(0));
  return g;
}

TEST(HalfJointGraph, SubgraphsOfAHandMadeExample) {
  HalfJointGraph g = example();
  EXPECT_EQ(g.half_joint_count(), 7u);
  EXPECT_EQ(g.connection_count(), 4u);
  EXPECT_EQ(g.half_joints_of(PartId(2)), js({4, 5, 6}));
  EXPECT_EQ(g.part_of(J(3)), PartId(1));
  EXPECT_EQ(g.half_joint(J(3)).id, J(3));

  const auto sub = g.subgraphs();
  ASSERT_EQ(sub.size(), 3u);
  EXPECT_EQ(sub[0], js({0, 2, 5}));
  EXPECT_EQ(sub[1], js({1, 4}));
  EXPECT_EQ(sub[2], js({3, 6}));
  EXPECT_EQ(g.subgraph_of(J(5)), 0u);
  EXPECT_EQ(g.subgraph_of(J(4)), 1u);
  EXPECT_EQ(g.subgraph_of(J(6)), 2u);

  const auto d1 = g.connections_in(DesignId(1));
  ASSERT_EQ(d1.size(), 2u);
  EXPECT_EQ(d1[0].a, J(0));
  EXPECT_EQ(d1[0].b, J(5));
  EXPECT_EQ(d1[1].a, J(3));
  EXPECT_EQ(d1[1].b, J(6));
  EXPECT_TRUE(g.connections_in(DesignId(2)).empty());
  EXPECT_EQ(g.connections_of(J(0)).size(), 2u);
  EXPECT_EQ(g.connections().size(), 4u);
  EXPECT_EQ(g.connections()[1].b, J(4));

  // A half joint with no connection is its own subgraph, numbered by its smallest member.
  const J lone = g.add_half_joint(PartId(0));
  EXPECT_EQ(lone, J(7));
  EXPECT_EQ(g.half_joints_of(PartId(0)), js({0, 1, 7}));
  EXPECT_EQ(g.subgraph_count(), 4u);
  EXPECT_EQ(g.subgraphs()[3], js({7}));
  // Joining {J1, J4} to {J3, J6} in a third design merges them; indices follow smallest members.
  g.connect(J(4), J(3), DesignId(2), inst(0), inst(0));
  const auto merged = g.subgraphs();
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[1], js({1, 3, 4, 6}));
  EXPECT_EQ(g.subgraph_of(J(7)), 2u);
}

TEST(HalfJointGraph, SamePartAcrossTwoInstancesAndSelfConnection) {
  HalfJointGraph g;
  const J a = g.add_half_joint(PartId(0));
  const J b = g.add_half_joint(PartId(0));
  const J c = g.add_half_joint(PartId(0));
  const J other = g.add_half_joint(PartId(1));
  // Two half joints of one part, on two instances of it (a tileable connection).
  g.connect(a, b, DesignId(0), inst(0), inst(1));
  // The same half joint on two instances: a self-loop.
  g.connect(c, c, DesignId(0), inst(1), inst(2));
  EXPECT_EQ(g.connection_count(), 2u);

  const auto of_c = g.connections_of(c);
  ASSERT_EQ(of_c.size(), 1u);  // listed once although both ends are c
  EXPECT_EQ(of_c[0].a, c);
  EXPECT_EQ(of_c[0].b, c);
  EXPECT_EQ(of_c[0].instance_a, inst(1));
  EXPECT_EQ(of_c[0].instance_b, inst(2));

  const auto sub = g.subgraphs();
  ASSERT_EQ(sub.size(), 3u);
  EXPECT_EQ(sub[0], js({0, 1}));
  EXPECT_EQ(sub[1], js({2}));  // the self-loop does not join c to anything else
  EXPECT_EQ(sub[2], js({3}));

  // The same pair may be joined again in another design (a parallel edge), and c's self-loop
  // links it with `other` once c also meets `other`.
  g.connect(b, a, DesignId(1), inst(3), inst(4));
  g.connect(c, other, DesignId(1), inst(0), inst(0));
  EXPECT_EQ(g.connection_count(), 4u);
  EXPECT_EQ(g.connections_of(a).size(), 2u);
  EXPECT_EQ(g.connections_of(c).size(), 2u);
  EXPECT_EQ(g.subgraph_count(), 2u);
  EXPECT_EQ(g.subgraph_of(other), g.subgraph_of(c));
}

TEST(HalfJointGraph, ConnectRejectsImpossibleOrRepeatedConnections) {
  HalfJointGraph g;
  const J a = g.add_half_joint(PartId(0));
  const J b = g.add_half_joint(PartId(0));
  const J x = g.add_half_joint(PartId(1));
  EXPECT_THROW(g.connect(a, a, DesignId(0), inst(0), inst(0)), std::invalid_argument);
  EXPECT_THROW(g.connect(a, b, DesignId(0), inst(2), inst(2)), std::invalid_argument);
  EXPECT_THROW(g.connect(a, J(9), DesignId(0), inst(0), inst(0)), std::out_of_range);
  EXPECT_THROW(g.connect(a, x, DesignId{}, inst(0), inst(0)), std::invalid_argument);
  EXPECT_THROW(g.add_half_joint(PartId{}), std::invalid_argument);

  g.connect(a, x, DesignId(0), inst(0), inst(0));
  EXPECT_THROW(g.connect(a, x, DesignId(0), inst(0), inst(0)), std::invalid_argument);
  EXPECT_THROW(g.connect(x, a, DesignId(0), inst(0), inst(0)), std::invalid_argument);
  g.connect(a, a, DesignId(0), inst(0), inst(1));
  EXPECT_THROW(g.connect(a, a, DesignId(0), inst(1), inst(0)), std::invalid_argument);  // mirror
  // Different instances or design: a new connection.
  g.connect(a, x, DesignId(0), inst(1), inst(0));
  g.connect(a, x, DesignId(1), inst(0), inst(0));
  EXPECT_EQ(g.connection_count(), 4u);
  EXPECT_EQ(g.connections_in(DesignId(0)).size(), 3u);
}

TEST(HalfJointGraph, SearchSpaceOfASmallCase) {
  const HalfJointGraph g = example();  // g = 3 subgraphs
  // m = 4 directions per subgraph, three parts with 4, 4 and 2 poses:
  // 4^3 * 4 * 4 * 2 = 64 * 32 = 2048.
  EXPECT_NEAR(g.log10_search_space(4, {4, 4, 2}), std::log10(2048.0), 1e-12);
  // With one direction per subgraph only the poses count: 32.
  EXPECT_NEAR(g.log10_search_space(1, {4, 4, 2}), std::log10(32.0), 1e-12);
  // No parts: 4^3 = 64.
  EXPECT_NEAR(g.log10_search_space(4, {}), std::log10(64.0), 1e-12);
  EXPECT_THROW(g.log10_search_space(0, {4}), std::invalid_argument);
  EXPECT_THROW(g.log10_search_space(4, {4, 0}), std::invalid_argument);
}

TEST(HalfJointGraph, SearchSpaceNeverOverflows) {
  // 600 isolated half joints with 6 directions each: 6^600 is far beyond a double (~1e308).
  HalfJointGraph g;
  for (int i = 0; i < 600; ++i) g.add_half_joint(PartId(static_cast<PartId::value_type>(i)));
  const std::vector<int> poses(600, 4);
  const double expected = 600 * std::log10(6.0) + 600 * std::log10(4.0);
  const double got = g.log10_search_space(6, poses);
  EXPECT_TRUE(std::isfinite(got));
  EXPECT_NEAR(got, expected, 1e-9);
}

TEST(HalfJointGraph, CopiesAreDeep) {
  const HalfJointGraph g = example();
  HalfJointGraph copy = g;
  copy.connect(J(2), J(4), DesignId(3), inst(0), inst(0));
  EXPECT_EQ(g.connection_count(), 4u);
  EXPECT_EQ(g.subgraph_count(), 3u);
  EXPECT_EQ(copy.connection_count(), 5u);
  EXPECT_EQ(copy.subgraph_count(), 2u);
  HalfJointGraph moved = std::move(copy);
  EXPECT_EQ(moved.subgraph_count(), 2u);
  HalfJointGraph empty;
  EXPECT_TRUE(empty.subgraphs().empty());
  EXPECT_EQ(empty.log10_search_space(4, {}), 0.0);
}

}  // namespace
}  // namespace rif
