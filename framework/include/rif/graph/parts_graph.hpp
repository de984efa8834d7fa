#pragma once
/// @file The parts-graph of one design (paper sections 4 and 5, Fig. 8 and 9(b)): a node per cage
/// or part instance, an edge per face contact or joint between two of them.
///
/// The post-processing step of the co-decomposition looks for 3- and 4-cycles in this graph (the
/// candidate local interlocking groups of Fu et al. 2015) and flags edges that lie in none of them:
/// those connections need an extra part before interlocking can be planned around them.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/model/ids.hpp"

namespace rif {

/// What a node of the parts-graph holds.
struct PartsGraphNode {
  /// The cage (or placed part) in the design's world frame.
  Box box;
  /// The common part that fills this cage, once the co-decomposition has decided it; unset before.
  std::optional<PartId> part;
};

/// One edge of the parts-graph, as returned by PartsGraph::edges().
///
/// Convention: `a < b` always, and `contact.normal` points from `a` to `b` (from the lower id to
/// the higher). The contact rectangle is the patch where the two boxes touch, flat along the
/// normal's axis.
struct PartsGraphEdge {
  CageId a;
  CageId b;
  BoxContact contact;
};

/// An undirected simple graph of the cages of one design. Node ids are dense CageIds 0, 1, 2, ...
/// in the order the nodes were added. Copying makes an independent deep copy; a moved-from graph
/// may only be destroyed or assigned to.
///
/// Invalid ids (not returned by add_node) make every method throw std::out_of_range.
class PartsGraph {
 public:
  /// An empty graph.
  PartsGraph();
  ~PartsGraph();
  PartsGraph(const PartsGraph& other);
  PartsGraph& operator=(const PartsGraph& other);
  PartsGraph(PartsGraph&& other) noexcept;
  PartsGraph& operator=(PartsGraph&& other) noexcept;

  /// A node per box (CageId i for boxes[i]) and an edge for every pair of boxes in face contact
  /// (rif::face_contact: a shared patch of positive area; edges or corners alone do not count).
  static PartsGraph from_boxes(const std::vector<Box>& boxes);

  /// Adds a node with that box and no part; returns its id (the previous node_count()).
  CageId add_node(const Box& box);
  /// Adds the edge {a, b}. `contact.normal` is read as pointing from `a` to `b`, as
  /// face_contact(box(a), box(b)) returns it; when a > b the edge is stored as (b, a) with the
  /// normal reversed, so that stored normals always point from the lower id to the higher.
  /// Throws std::invalid_argument on a self-loop (a == b) or when the edge already exists.
  void add_edge(CageId a, CageId b, const BoxContact& contact);

  /// Number of nodes.
  std::size_t node_count() const;
  /// Number of edges.
  std::size_t edge_count() const;

  /// The payload of a node.
  const PartsGraphNode& node(CageId id) const;
  /// Shorthand for node(id).box.
  const Box& box(CageId id) const;
  /// Records which common part fills the cage (replacing any earlier choice).
  void set_part(CageId id, PartId part);
  /// Forgets the part of a cage.
  void clear_part(CageId id);

  /// The nodes adjacent to `id`, in increasing id order.
  std::vector<CageId> neighbours(CageId id) const;
  /// Whether {a, b} is an edge (in either order). False for a == b.
  bool has_edge(CageId a, CageId b) const;
  /// The edge {a, b} (in either order) in the stored orientation (lower id first, normal from the
  /// lower id to the higher); nullopt when there is no such edge.
  std::optional<PartsGraphEdge> edge(CageId a, CageId b) const;
  /// Every edge once, sorted by (a, b).
  std::vector<PartsGraphEdge> edges() const;

  /// The connected components. Each component lists its nodes in increasing order; components are
  /// ordered by their smallest node. An isolated node is a component of its own.
  std::vector<std::vector<CageId>> connected_components() const;

  /// Every simple cycle with 3 to `max_length` nodes (the paper uses 4), each listed once as its
  /// node sequence in canonical form: the smallest id first, then the smaller of that node's two
  /// cycle neighbours, then on around the cycle. The list is sorted by length, then
  /// lexicographically. Empty when max_length < 3. The number of cycles grows quickly with
  /// max_length on dense graphs; keep it small.
  std::vector<std::vector<CageId>> cycles(std::size_t max_length) const;

  /// The edges that lie in no 3-cycle and no 4-cycle, sorted by (a, b): the connections the
  /// post-processing step flags for an extra part (paper section 4, "Facilitate interlocking").
  std::vector<PartsGraphEdge> edges_in_no_short_cycle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rif
