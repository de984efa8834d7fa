// Tests for rif::CorrespondenceGraph: splits with history, and exact matching up to axis order.

#include "rif/graph/correspondence_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace rif {
namespace {

using Node = CorrespondenceNodeId;

Box box(Length x0, Length y0, Length z0, Length x1, Length y1, Length z1) {
  return Box{Vec3i{x0, y0, z0}, Vec3i{x1, y1, z1}};
}
Box sized(Length x, Length y, Length z) { return box(0, 0, 0, x, y, z); }

Vec3i abs_vec(const Vec3i& v) { return {std::llabs(v.x), std::llabs(v.y), std::llabs(v.z)}; }

TEST(CorrespondenceGraph, SplitKeepsHistoryRemovesEdgesAndTilesTheParent) {
  CorrespondenceGraph g;
  const Node p = g.add_node(Side::Left, box(0, 0, 0, 10, 4, 2), CageId(3));
  const Node q1 = g.add_node(Side::Right, sized(6, 4, 2), CageId(0));
  const Node q2 = g.add_node(Side::Right, sized(2, 4, 4), CageId(1));
  g.add_edge(p, q1, 0.8, Rotation());
  g.add_edge(p, q2, 0.5, Rotation());
  EXPECT_EQ(g.edge_count(), 2u);

  const auto [lo, hi] = g.split(Side::Left, p, 0, 6);
  // History.
  EXPECT_FALSE(g.is_leaf(p));
  EXPECT_TRUE(g.is_leaf(lo));
  EXPECT_TRUE(g.is_leaf(hi));
  EXPECT_EQ(g.parent(lo), p);
  EXPECT_EQ(g.parent(hi), p);
  EXPECT_FALSE(g.parent(p).has_value());
  ASSERT_TRUE(g.node(p).children.has_value());
  EXPECT_EQ(g.node(p).children->first, lo);
  EXPECT_EQ(g.node(p).children->second, hi);
  EXPECT_EQ(g.node(p).split_axis, 0);
  EXPECT_EQ(g.node(p).split_offset, 6);
  EXPECT_EQ(g.origin(lo), CageId(3));
  EXPECT_EQ(g.origin(hi), CageId(3));
  EXPECT_EQ(g.side(lo), Side::Left);
  EXPECT_EQ(g.leaves(Side::Left), (std::vector<Node>{lo, hi}));
  EXPECT_EQ(g.leaves(Side::Right), (std::vector<Node>{q1, q2}));
  EXPECT_EQ(g.node_count(), 5u);

  // Edges of the split node are gone.
  EXPECT_EQ(g.edge_count(), 0u);
  EXPECT_TRUE(g.edges_of(Side::Right, q1).empty());
  EXPECT_TRUE(g.edges_of(Side::Left, p).empty());

  // The children tile the parent: cut at x = 0 + 6.
  EXPECT_EQ(g.box(lo), box(0, 0, 0, 6, 4, 2));
  EXPECT_EQ(g.box(hi), box(6, 0, 0, 10, 4, 2));
  EXPECT_EQ(g.box(lo).volume() + g.box(hi).volume(), g.box(p).volume());
  EXPECT_EQ(g.box(lo).united(g.box(hi)), g.box(p));
  EXPECT_FALSE(g.box(lo).overlaps_interior(g.box(hi)));

  // The lower child now matches q1 exactly; a grandchild keeps the root's origin.
  g.add_edge(lo, q1, 1.0, Rotation());
  const auto [a, b] = g.split(Side::Left, hi, 2, 1);
  EXPECT_EQ(g.box(a), box(6, 0, 0, 10, 4, 1));
  EXPECT_EQ(g.box(b), box(6, 0, 1, 10, 4, 2));
  EXPECT_EQ(g.origin(b), CageId(3));
  EXPECT_EQ(g.parent(b), hi);
  EXPECT_EQ(g.parent(*g.parent(b)), p);
  EXPECT_EQ(g.leaves(Side::Left), (std::vector<Node>{lo, a, b}));
  EXPECT_EQ(g.edge_count(), 1u);  // the edge at lo is untouched by splitting its sibling
}

TEST(CorrespondenceGraph, SplitRejectsBadArguments) {
  CorrespondenceGraph g;
  const Node p = g.add_node(Side::Left, sized(10, 4, 2), CageId(0));
  const Node q = g.add_node(Side::Right, sized(10, 4, 2), CageId(0));
  EXPECT_THROW(g.split(Side::Right, p, 0, 5), std::invalid_argument);  // wrong side
  EXPECT_THROW(g.split(Side::Left, p, 3, 5), std::invalid_argument);   // no such axis
  EXPECT_THROW(g.split(Side::Left, p, 0, 0), std::invalid_argument);   // empty child
  EXPECT_THROW(g.split(Side::Left, p, 0, 10), std::invalid_argument);  // empty child
  EXPECT_THROW(g.split(Side::Left, Node(9), 0, 5), std::out_of_range);
  g.split(Side::Left, p, 1, 2);
  EXPECT_THROW(g.split(Side::Left, p, 1, 1), std::invalid_argument);  // already split
  EXPECT_THROW(g.add_edge(p, q, 1.0, Rotation()), std::invalid_argument);  // not a leaf
  EXPECT_EQ(g.node_count(), 4u);
}

TEST(CorrespondenceGraph, ExactMatchesUpToAxisPermutation) {
  const std::vector<Box> left = {sized(10, 4, 2), sized(3, 3, 3), box(1, 1, 1, 6, 7, 8)};
  const std::vector<Box> right = {
      sized(2, 10, 4),          // left 0 permuted
      box(5, 5, 5, 8, 8, 8),    // left 1, elsewhere in space
      sized(7, 5, 6),           // left 2 (5, 6, 7) permuted
      sized(4, 10, 2),          // left 0 permuted again
      sized(5, 6, 8),           // close to left 2, not exact
  };
  const CorrespondenceGraph g = CorrespondenceGraph::exact_matches(left, right);
  EXPECT_EQ(g.node_count(), 8u);
  EXPECT_EQ(g.leaves(Side::Left), (std::vector<Node>{Node(0), Node(1), Node(2)}));
  EXPECT_EQ(g.leaves(Side::Right),
            (std::vector<Node>{Node(3), Node(4), Node(5), Node(6), Node(7)}));
  EXPECT_EQ(g.origin(Node(5)), CageId(2));  // right[2]

  const auto edges = g.edges();
  ASSERT_EQ(edges.size(), 4u);
  const std::vector<std::pair<Node, Node>> expected = {
      {Node(0), Node(3)}, {Node(0), Node(6)}, {Node(1), Node(4)}, {Node(2), Node(5)}};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_EQ(edges[i].left, expected[i].first);
    EXPECT_EQ(edges[i].right, expected[i].second);
    EXPECT_EQ(edges[i].score, 1.0);
    EXPECT_EQ(abs_vec(edges[i].rotation.apply(g.box(edges[i].left).size())),
              g.box(edges[i].right).size());
    const auto& all = Rotation::all();
    EXPECT_NE(std::find(all.begin(), all.end(), edges[i].rotation), all.end());
  }
  EXPECT_EQ(edges[2].rotation, Rotation());  // the cube matches with the identity
  EXPECT_FALSE(g.has_edge(Node(2), Node(7)));
}

TEST(CorrespondenceGraph, AligningRotation) {
  EXPECT_EQ(CorrespondenceGraph::aligning_rotation({1, 2, 3}, {1, 2, 3}), Rotation());
  const auto r = CorrespondenceGraph::aligning_rotation({1, 2, 3}, {3, 1, 2});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(abs_vec(r->apply(Vec3i{1, 2, 3})), (Vec3i{3, 1, 2}));
  EXPECT_FALSE(CorrespondenceGraph::aligning_rotation({1, 2, 3}, {1, 2, 4}).has_value());
  EXPECT_FALSE(CorrespondenceGraph::aligning_rotation({1, 1, 3}, {1, 3, 3}).has_value());
}

TEST(CorrespondenceGraph, EdgeEditing) {
  CorrespondenceGraph g;
  const Node l0 = g.add_node(Side::Left, sized(1, 2, 3), CageId(0));
  const Node l1 = g.add_node(Side::Left, sized(1, 2, 3), CageId(1));
  const Node r0 = g.add_node(Side::Right, sized(3, 2, 1), CageId(0));
  const Node r1 = g.add_node(Side::Right, sized(1, 2, 3), CageId(1));
  const Rotation quarter = Rotation::about_axis(1, 1);
  g.add_edge(l0, r1, 0.9, Rotation());
  g.add_edge(l0, r0, 0.7, quarter);
  g.add_edge(l1, r0, 0.6, quarter);
  EXPECT_THROW(g.add_edge(l0, r0, 0.1, quarter), std::invalid_argument);   // duplicate
  EXPECT_THROW(g.add_edge(l0, l1, 0.1, quarter), std::invalid_argument);   // both left
  EXPECT_THROW(g.add_edge(r0, l1, 0.1, quarter), std::invalid_argument);   // sides swapped

  const auto of_l0 = g.edges_of(Side::Left, l0);
  ASSERT_EQ(of_l0.size(), 2u);
  EXPECT_EQ(of_l0[0].right, r0);  // sorted by the partner
  EXPECT_EQ(of_l0[0].rotation, quarter);
  EXPECT_EQ(of_l0[1].right, r1);
  const auto of_r0 = g.edges_of(Side::Right, r0);
  ASSERT_EQ(of_r0.size(), 2u);
  EXPECT_EQ(of_r0[0].left, l0);
  EXPECT_EQ(of_r0[1].left, l1);
  EXPECT_THROW(g.edges_of(Side::Right, l0), std::invalid_argument);

  g.set_score(l1, r0, 0.95);
  EXPECT_EQ(g.edge(l1, r0)->score, 0.95);
  EXPECT_THROW(g.set_score(l1, r1, 0.5), std::invalid_argument);

  EXPECT_TRUE(g.remove_edge(l0, r0));
  EXPECT_FALSE(g.remove_edge(l0, r0));
  EXPECT_FALSE(g.has_edge(l0, r0));
  EXPECT_EQ(g.edge_count(), 2u);
  EXPECT_EQ(g.edges().front().right, r1);

  // A deep copy does not share edges with the original.
  CorrespondenceGraph copy = g;
  copy.remove_edge(l0, r1);
  EXPECT_TRUE(g.has_edge(l0, r1));
  EXPECT_FALSE(copy.has_edge(l0, r1));
  CorrespondenceGraph moved = std::move(copy);
  EXPECT_EQ(moved.edge_count(), 1u);
}

}  // namespace
}  // namespace rif
