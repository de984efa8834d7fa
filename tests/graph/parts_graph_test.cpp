// Tests for rif::PartsGraph. Every expected value below is worked out by hand from the boxes.

#include "rif/graph/parts_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rif {
namespace {

Box box(Length x0, Length y0, Length z0, Length x1, Length y1, Length z1) {
  return Box{Vec3i{x0, y0, z0}, Vec3i{x1, y1, z1}};
}

CageId c(CageId::value_type v) { return CageId(v); }

std::vector<CageId> ids(std::initializer_list<CageId::value_type> values) {
  std::vector<CageId> out;
  for (auto v : values) out.emplace_back(v);
  return out;
}

// A contact whose geometry is irrelevant to the test (used for hand-built abstract graphs).
BoxContact dummy_contact() { return BoxContact{Direction::PosX, box(0, 0, 0, 0, 1, 1)}; }

PartsGraph complete_graph(std::size_t n) {
  PartsGraph g;
  for (std::size_t i = 0; i < n; ++i) g.add_node(box(0, 0, 0, 1, 1, 1));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      g.add_edge(c(static_cast<CageId::value_type>(i)), c(static_cast<CageId::value_type>(j)),
                 dummy_contact());
    }
  }
  return g;
}

std::vector<std::pair<CageId, CageId>> endpoints(const std::vector<PartsGraphEdge>& edges) {
  std::vector<std::pair<CageId, CageId>> out;
  for (const auto& e : edges) out.emplace_back(e.a, e.b);
  return out;
}

// 2x2 grid of flat tiles in the z = 0..1 slab:
//   2 | 3
//   --+--
//   0 | 1
// Tiles 0-3 and 1-2 meet only along the vertical line x = 10, y = 10 (an edge), not a face.
std::vector<Box> grid_2x2() {
  return {box(0, 0, 0, 10, 10, 1), box(10, 0, 0, 20, 10, 1), box(0, 10, 0, 10, 20, 1),
          box(10, 10, 0, 20, 20, 1)};
}

TEST(PartsGraph, GridOfFourHasFourEdgesAndOneFourCycle) {
  const PartsGraph g = PartsGraph::from_boxes(grid_2x2());
  EXPECT_EQ(g.node_count(), 4u);
  EXPECT_EQ(g.edge_count(), 4u);
  const std::vector<std::pair<CageId, CageId>> expected = {
      {c(0), c(1)}, {c(0), c(2)}, {c(1), c(3)}, {c(2), c(3)}};
  EXPECT_EQ(endpoints(g.edges()), expected);
  EXPECT_FALSE(g.has_edge(c(0), c(3)));
  EXPECT_FALSE(g.has_edge(c(1), c(2)));

  EXPECT_TRUE(g.cycles(3).empty());
  const auto four = g.cycles(4);
  ASSERT_EQ(four.size(), 1u);
  // 0's cycle neighbours are 1 and 2; the smaller, 1, comes second.
  EXPECT_EQ(four[0], ids({0, 1, 3, 2}));
  EXPECT_TRUE(g.edges_in_no_short_cycle().empty());
  EXPECT_EQ(g.neighbours(c(3)), ids({1, 2}));
}

TEST(PartsGraph, GridContactGeometryFollowsTheConvention) {
  const PartsGraph g = PartsGraph::from_boxes(grid_2x2());
  const auto e01 = g.edge(c(1), c(0));  // asked in reverse: still stored as (0, 1)
  ASSERT_TRUE(e01.has_value());
  EXPECT_EQ(e01->a, c(0));
  EXPECT_EQ(e01->b, c(1));
  EXPECT_EQ(e01->contact.normal, Direction::PosX);
  EXPECT_EQ(e01->contact.rectangle, box(10, 0, 0, 10, 10, 1));
  const auto e23 = g.edge(c(2), c(3));
  ASSERT_TRUE(e23.has_value());
  EXPECT_EQ(e23->contact.normal, Direction::PosX);
  const auto e13 = g.edge(c(1), c(3));
  ASSERT_TRUE(e13.has_value());
  EXPECT_EQ(e13->contact.normal, Direction::PosY);
  EXPECT_EQ(e13->contact.rectangle, box(10, 10, 0, 20, 10, 1));
}

TEST(PartsGraph, AddEdgeInReverseOrderFlipsTheNormal) {
  PartsGraph g;
  const CageId a = g.add_node(box(0, 0, 0, 1, 1, 1));
  const CageId b = g.add_node(box(1, 0, 0, 2, 1, 1));
  // Normal from b to a is -x; stored from a (lower id) to b it must be +x.
  g.add_edge(b, a, BoxContact{Direction::NegX, box(1, 0, 0, 1, 1, 1)});
  const auto edges = g.edges();
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].a, a);
  EXPECT_EQ(edges[0].b, b);
  EXPECT_EQ(edges[0].contact.normal, Direction::PosX);
  EXPECT_EQ(edges[0].contact.rectangle, box(1, 0, 0, 1, 1, 1));
}

TEST(PartsGraph, EdgeOrCornerContactIsNoEdge) {
  const std::vector<Box> boxes = {
      box(0, 0, 0, 1, 1, 1),
      box(1, 1, 0, 2, 2, 1),  // shares only the edge x = 1, y = 1 with box 0
      box(1, 1, 1, 2, 2, 2),  // shares only the corner (1, 1, 1) with box 0; a face with box 1
      box(5, 5, 5, 6, 6, 6),  // far away
  };
  const PartsGraph g = PartsGraph::from_boxes(boxes);
  EXPECT_EQ(g.node_count(), 4u);
  EXPECT_FALSE(g.has_edge(c(0), c(1)));
  EXPECT_FALSE(g.has_edge(c(0), c(2)));
  EXPECT_TRUE(g.has_edge(c(1), c(2)));
  EXPECT_EQ(g.edge_count(), 1u);
  const auto comps = g.connected_components();
  ASSERT_EQ(comps.size(), 3u);
  EXPECT_EQ(comps[0], ids({0}));
  EXPECT_EQ(comps[1], ids({1, 2}));
  EXPECT_EQ(comps[2], ids({3}));
}

TEST(PartsGraph, LShapedChainHasEveryEdgeInNoShortCycle) {
  // 0 runs along x, 1 caps its end, 2 runs up y from 1, 3 steps along x off the top of 2.
  // 0 and 2 meet only along an edge (x = 10, y = 2); 1 and 3 are apart.
  const std::vector<Box> boxes = {box(0, 0, 0, 10, 2, 2), box(10, 0, 0, 12, 2, 2),
                                  box(10, 2, 0, 12, 12, 2), box(12, 10, 0, 22, 12, 2)};
  const PartsGraph g = PartsGraph::from_boxes(boxes);
  EXPECT_EQ(g.edge_count(), 3u);
  EXPECT_TRUE(g.cycles(4).empty());
  const std::vector<std::pair<CageId, CageId>> expected = {
      {c(0), c(1)}, {c(1), c(2)}, {c(2), c(3)}};
  EXPECT_EQ(endpoints(g.edges_in_no_short_cycle()), expected);
  EXPECT_EQ(g.connected_components().size(), 1u);
}

TEST(PartsGraph, TwoLegsAndATopFormOneTriangle) {
  const std::vector<Box> boxes = {box(0, 0, 0, 2, 2, 10),  // leg
                                  box(2, 0, 0, 4, 2, 10),  // leg, against the first
                                  box(0, 0, 10, 4, 2, 12)};  // top on both
  const PartsGraph g = PartsGraph::from_boxes(boxes);
  EXPECT_EQ(g.edge_count(), 3u);
  const auto tri = g.cycles(3);
  ASSERT_EQ(tri.size(), 1u);
  EXPECT_EQ(tri[0], ids({0, 1, 2}));
  EXPECT_EQ(g.cycles(4), tri);  // three nodes have no 4-cycle
  EXPECT_TRUE(g.edges_in_no_short_cycle().empty());
  EXPECT_EQ(g.edge(c(0), c(2))->contact.normal, Direction::PosZ);
  EXPECT_EQ(g.edge(c(1), c(2))->contact.rectangle, box(2, 0, 10, 4, 2, 10));
}

TEST(PartsGraph, CompleteGraphOnFourNodesCycleCounts) {
  const PartsGraph g = complete_graph(4);
  EXPECT_EQ(g.edge_count(), 6u);
  const auto cyc = g.cycles(4);
  const std::vector<std::vector<CageId>> expected = {
      ids({0, 1, 2}), ids({0, 1, 3}), ids({0, 2, 3}), ids({1, 2, 3}),
      ids({0, 1, 2, 3}), ids({0, 1, 3, 2}), ids({0, 2, 1, 3})};
  EXPECT_EQ(cyc, expected);
  EXPECT_EQ(g.cycles(3).size(), 4u);
  EXPECT_EQ(g.cycles(5), expected);  // no 5-cycle on four nodes
  EXPECT_TRUE(g.cycles(2).empty());
}

TEST(PartsGraph, CompleteGraphOnFiveNodesCycleCounts) {
  // K5: C(5,3) = 10 triangles, C(5,4) * 3 = 15 four-cycles, 4!/2 = 12 five-cycles.
  const PartsGraph g = complete_graph(5);
  const auto cyc = g.cycles(5);
  std::size_t counts[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& cy : cyc) ++counts[cy.size()];
  EXPECT_EQ(counts[3], 10u);
  EXPECT_EQ(counts[4], 15u);
  EXPECT_EQ(counts[5], 12u);
  // Canonical form, listed once: smallest first, second smaller than last, no repeats.
  std::set<std::vector<CageId>> unique(cyc.begin(), cyc.end());
  EXPECT_EQ(unique.size(), cyc.size());
  for (const auto& cy : cyc) {
    EXPECT_EQ(*std::min_element(cy.begin(), cy.end()), cy.front());
    EXPECT_LT(cy[1], cy.back());
  }
}

TEST(PartsGraph, DuplicateAndSelfLoopEdgesAreRejected) {
  PartsGraph g;
  const CageId a = g.add_node(box(0, 0, 0, 1, 1, 1));
  const CageId b = g.add_node(box(1, 0, 0, 2, 1, 1));
  g.add_edge(a, b, dummy_contact());
  EXPECT_THROW(g.add_edge(a, b, dummy_contact()), std::invalid_argument);
  EXPECT_THROW(g.add_edge(b, a, dummy_contact()), std::invalid_argument);
  EXPECT_THROW(g.add_edge(a, a, dummy_contact()), std::invalid_argument);
  EXPECT_THROW(g.add_edge(a, c(7), dummy_contact()), std::out_of_range);
  EXPECT_THROW(g.neighbours(CageId{}), std::out_of_range);
  EXPECT_EQ(g.edge_count(), 1u);
}

TEST(PartsGraph, NoShortCycleMatchesBruteForceOverCycles) {
  // A 5-cycle 0..4 (no 3- or 4-cycle: all five edges flagged), a triangle 5-6-7 with a pendant
  // 7-8 (only 7-8 flagged), and a square 9-10-11-12 with diagonal 9-11 (nothing flagged).
  PartsGraph g;
  for (int i = 0; i < 13; ++i) g.add_node(box(0, 0, 0, 1, 1, 1));
  const std::vector<std::pair<int, int>> pairs = {{0, 1}, {1, 2}, {2, 3}, {3, 4},  {4, 0},
                                                  {5, 6}, {6, 7}, {7, 5}, {7, 8},  {9, 10},
                                                  {10, 11}, {11, 12}, {12, 9}, {9, 11}};
  for (auto [x, y] : pairs) g.add_edge(c(x), c(y), dummy_contact());
  const std::vector<std::pair<CageId, CageId>> expected = {
      {c(0), c(1)}, {c(0), c(4)}, {c(1), c(2)}, {c(2), c(3)}, {c(3), c(4)}, {c(7), c(8)}};
  EXPECT_EQ(endpoints(g.edges_in_no_short_cycle()), expected);

  // Same answer from the cycle list.
  std::set<std::pair<CageId, CageId>> covered;
  for (const auto& cy : g.cycles(4)) {
    for (std::size_t i = 0; i < cy.size(); ++i) {
      CageId u = cy[i];
      CageId v = cy[(i + 1) % cy.size()];
      covered.insert(std::minmax(u, v));
    }
  }
  std::vector<std::pair<CageId, CageId>> brute;
  for (const auto& e : g.edges()) {
    if (!covered.count({e.a, e.b})) brute.emplace_back(e.a, e.b);
  }
  EXPECT_EQ(brute, expected);
  // 2 triangles + 1 four-cycle in the square with its diagonal, 1 triangle 5-6-7.
  EXPECT_EQ(g.cycles(4).size(), 4u);
}

TEST(PartsGraph, CopiesAreDeepAndPartsCanBeAssigned) {
  PartsGraph g = PartsGraph::from_boxes(grid_2x2());
  EXPECT_FALSE(g.node(c(0)).part.has_value());
  g.set_part(c(0), PartId(5));
  PartsGraph copy = g;
  copy.add_node(box(30, 0, 0, 31, 1, 1));
  copy.set_part(c(0), PartId(6));
  EXPECT_EQ(g.node_count(), 4u);
  EXPECT_EQ(copy.node_count(), 5u);
  EXPECT_EQ(g.node(c(0)).part, PartId(5));
  EXPECT_EQ(copy.node(c(0)).part, PartId(6));
  g.clear_part(c(0));
  EXPECT_FALSE(g.node(c(0)).part.has_value());

  PartsGraph moved = std::move(copy);
  EXPECT_EQ(moved.node_count(), 5u);
  EXPECT_EQ(moved.connected_components().size(), 2u);
  g = moved;
  EXPECT_EQ(g.node_count(), 5u);
  EXPECT_EQ(g.box(c(4)), box(30, 0, 0, 31, 1, 1));
}

TEST(PartsGraph, EmptyGraph) {
  const PartsGraph g;
  EXPECT_EQ(g.node_count(), 0u);
  EXPECT_TRUE(g.edges().empty());
  EXPECT_TRUE(g.connected_components().empty());
  EXPECT_TRUE(g.cycles(4).empty());
  EXPECT_TRUE(g.edges_in_no_short_cycle().empty());
}

}  // namespace
}  // namespace rif
