#pragma once
/// @file The dynamic bipartite graph of the co-decomposition (paper section 4, Fig. 6) between
/// the cages of two designs: design A on the left, design B on the right.
///
/// Nodes are cages; an edge is a candidate (or established) correspondence between a left cage
/// and a right cage, with a score and the rotation that aligns them. The graph is dynamic because
/// a cage may be split in two (step 4 of the paper's iterative method): the node is retired, its
/// edges dropped, and two child nodes take its place. Retired nodes stay in the graph as history.

#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/geometry/vec.hpp"
#include "rif/model/ids.hpp"

namespace rif {

/// A node of a CorrespondenceGraph. Ids are dense and shared by both sides (0, 1, 2, ... in the
/// order nodes are created, left and right interleaved as they were added), so an id alone names a
/// node; the Side passed alongside it is checked, never used to look it up.
using CorrespondenceNodeId = StrongId<struct CorrespondenceNodeTag>;

/// Which design of the pair a node belongs to: Left is design A, Right is design B.
enum class Side { Left, Right };

/// What a node of the correspondence graph holds.
struct CorrespondenceNode {
  /// The design the cage belongs to.
  Side side = Side::Left;
  /// The cage, in its design's world frame. For correspondences only its size matters.
  Box box;
  /// The input cage this node is (or was split from).
  CageId origin;
  /// The node this one was split from; unset for an input cage.
  std::optional<CorrespondenceNodeId> parent;
  /// The two children (lower part first) once this node has been split; unset for a leaf.
  std::optional<std::pair<CorrespondenceNodeId, CorrespondenceNodeId>> children;
  /// The axis (0, 1, 2) and offset from box.min of the cut, once split.
  int split_axis = -1;
  /// See split_axis.
  Length split_offset = 0;
};

/// One edge of the correspondence graph: left cage `left` may become (or has become) the same
/// common part as right cage `right`.
///
/// Rotation convention: `rotation` is one of the 24 proper rotations of Rotation::all() (not a
/// bare axis permutation, so that it can be used directly as a pose) and maps the left cage's
/// extent onto the right's: the absolute value of `rotation.apply(left size)`, taken per axis,
/// is the right cage's size when the match is exact. For an inexact candidate it is the
/// orientation in which the two cages are compared (the R_i of the paper's Eq. 1).
struct CorrespondenceEdge {
  CorrespondenceNodeId left;
  CorrespondenceNodeId right;
  /// Higher is better; exact_matches uses 1 (similarity S = 1 of Eq. 1).
  double score = 0.0;
  Rotation rotation;
};

/// The dynamic bipartite graph between two designs. Edges only ever join a current (unsplit) left
/// node to a current right node. Copying makes an independent deep copy; a moved-from graph may
/// only be destroyed or assigned to.
///
/// Unknown node ids throw std::out_of_range; a Side that does not match the node, an edge between
/// two nodes on the same side, or an edge at a split node throws std::invalid_argument.
class CorrespondenceGraph {
 public:
  /// An empty graph.
  CorrespondenceGraph();
  ~CorrespondenceGraph();
  CorrespondenceGraph(const CorrespondenceGraph& other);
  CorrespondenceGraph& operator=(const CorrespondenceGraph& other);
  CorrespondenceGraph(CorrespondenceGraph&& other) noexcept;
  CorrespondenceGraph& operator=(CorrespondenceGraph&& other) noexcept;

  /// A node per box: left[i] becomes node i with origin CageId(i), then right[j] becomes node
  /// left.size() + j with origin CageId(j). An edge with score 1 joins every left/right pair whose
  /// sizes are equal up to a permutation of the axes; its rotation is the first of
  /// Rotation::all() that maps the left size onto the right one.
  static CorrespondenceGraph exact_matches(const std::vector<Box>& left,
                                           const std::vector<Box>& right);

  /// The first rotation of Rotation::all() that maps size `from` onto size `to` (per-axis
  /// absolute values compared), or nullopt when the sizes are not equal up to an axis permutation.
  static std::optional<Rotation> aligning_rotation(const Vec3i& from, const Vec3i& to);

  /// Adds an input cage of one design; returns its node id.
  CorrespondenceNodeId add_node(Side side, const Box& box, CageId origin);

  /// Replaces leaf `node` (on `side`) by two children cut by the plane at
  /// `box.min[axis] + offset`: the first child is the lower part [min, plane], the second the
  /// upper part [plane, max]; together they tile the parent exactly. The children inherit the
  /// side and origin. The node's edges are removed; the node itself stays as history (no longer a
  /// leaf). Throws std::invalid_argument unless axis is 0..2, 0 < offset < the box's size along
  /// axis, and the node is a leaf on `side`.
  std::pair<CorrespondenceNodeId, CorrespondenceNodeId> split(Side side, CorrespondenceNodeId node,
                                                              int axis, Length offset);

  /// Number of nodes ever created (split ones included), both sides.
  std::size_t node_count() const;
  /// Number of edges.
  std::size_t edge_count() const;

  /// The payload of a node.
  const CorrespondenceNode& node(CorrespondenceNodeId id) const;
  /// Shorthand for node(id).side.
  Side side(CorrespondenceNodeId id) const;
  /// Shorthand for node(id).box.
  const Box& box(CorrespondenceNodeId id) const;
  /// The input cage the node comes from (itself for an input cage, else its root's origin).
  CageId origin(CorrespondenceNodeId id) const;
  /// The node it was split from; nullopt for an input cage.
  std::optional<CorrespondenceNodeId> parent(CorrespondenceNodeId id) const;
  /// Whether the node is current (has not been split).
  bool is_leaf(CorrespondenceNodeId id) const;
  /// The current (unsplit) nodes of one side, in increasing id order.
  std::vector<CorrespondenceNodeId> leaves(Side side) const;

  /// Adds a correspondence between current nodes `left` (on the left side) and `right` (on the
  /// right side). Throws std::invalid_argument when the sides are wrong, either node is split, or
  /// the edge already exists.
  void add_edge(CorrespondenceNodeId left, CorrespondenceNodeId right, double score,
                const Rotation& rotation);
  /// Whether the edge exists.
  bool has_edge(CorrespondenceNodeId left, CorrespondenceNodeId right) const;
  /// The edge, or nullopt.
  std::optional<CorrespondenceEdge> edge(CorrespondenceNodeId left,
                                         CorrespondenceNodeId right) const;
  /// Removes the edge; returns false (and changes nothing) when there was none.
  bool remove_edge(CorrespondenceNodeId left, CorrespondenceNodeId right);
  /// Changes the score of an existing edge; throws std::invalid_argument when there is none.
  void set_score(CorrespondenceNodeId left, CorrespondenceNodeId right, double score);
  /// Every edge, sorted by (left, right).
  std::vector<CorrespondenceEdge> edges() const;
  /// The edges at `node` (which must be on `side`), sorted by the node on the other side.
  std::vector<CorrespondenceEdge> edges_of(Side side, CorrespondenceNodeId node) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rif
