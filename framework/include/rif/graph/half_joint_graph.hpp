#pragma once
/// @file The half-joint (joint connection) graph of a reconfigurable assembly (paper section 5,
/// Fig. 9(c)).
///
/// A node is a half joint J_{i,j}: the portion of a joint on common part P_i. An edge is a
/// connection: in design k, half joint J_{a,x} on one instance of P_a is joined to half joint
/// J_{b,y} on one instance of P_b. A half joint may take part in several connections (one per
/// design, or more when a part is used several times), and all half joints of one connected
/// subgraph have their free directions d_{i,j} tied together by Eq. 3,
/// T_{k,a} d_{a,x} = -T_{k,b} d_{b,y}; so each subgraph is one free choice of the search.

#include <cstddef>
#include <memory>
#include <vector>

#include "rif/model/ids.hpp"

namespace rif {

/// What a node of the half-joint graph holds.
struct HalfJointNode {
  /// The common part the half joint is cut into.
  PartId part;
  /// The half joint's own (global) id.
  HalfJointId id;
};

/// One connection (edge) of the half-joint graph: in `design`, half joint `a` on instance
/// `instance_a` of its part is joined to half joint `b` on instance `instance_b` of its part.
/// Stored exactly as passed to HalfJointGraph::connect.
struct HalfJointConnection {
  HalfJointId a;
  HalfJointId b;
  DesignId design;
  InstanceId instance_a;
  InstanceId instance_b;
};

/// The half-joint graph. Half joints are numbered globally (HalfJointId 0, 1, 2, ... across all
/// parts, in the order they are added). The graph is an undirected multigraph with self-loops:
/// the same pair may be connected in several designs, and a half joint may be connected to
/// itself on two instances of one part (the recursive, tileable connections of section 7).
/// Copying makes an independent deep copy; a moved-from graph may only be destroyed or assigned.
///
/// Unknown half-joint ids throw std::out_of_range.
class HalfJointGraph {
 public:
  /// An empty graph.
  HalfJointGraph();
  ~HalfJointGraph();
  HalfJointGraph(const HalfJointGraph& other);
  HalfJointGraph& operator=(const HalfJointGraph& other);
  HalfJointGraph(HalfJointGraph&& other) noexcept;
  HalfJointGraph& operator=(HalfJointGraph&& other) noexcept;

  /// Adds a half joint on `part` (which must be a valid id, else std::invalid_argument); returns
  /// its id (the previous half_joint_count()).
  HalfJointId add_half_joint(PartId part);

  /// Records that `a` on instance `instance_a` and `b` on instance `instance_b` are joined in
  /// `design`. `a` and `b` may be half joints of the same part, and even the same half joint, as
  /// long as the two instances differ. Throws std::invalid_argument when an id is invalid, when
  /// both ends are on the same instance of the same part (a part cannot be joined to itself), or
  /// when the same connection (in either orientation) already exists in that design.
  void connect(HalfJointId a, HalfJointId b, DesignId design, InstanceId instance_a,
               InstanceId instance_b);

  /// Number of half joints.
  std::size_t half_joint_count() const;
  /// Number of connections (a self-connection counts once).
  std::size_t connection_count() const;

  /// The payload of a half joint.
  const HalfJointNode& half_joint(HalfJointId id) const;
  /// Shorthand for half_joint(id).part.
  PartId part_of(HalfJointId id) const;
  /// The half joints on `part`, in increasing id order (empty for a part without any).
  std::vector<HalfJointId> half_joints_of(PartId part) const;

  /// Every connection, in the order connect() was called.
  std::vector<HalfJointConnection> connections() const;
  /// The connections made in `design`, in the order connect() was called.
  std::vector<HalfJointConnection> connections_in(DesignId design) const;
  /// The connections with `id` at either end, in the order connect() was called; a
  /// self-connection is listed once.
  std::vector<HalfJointConnection> connections_of(HalfJointId id) const;

  /// The disjoint connected subgraphs (g in the paper), each as its half joints in increasing
  /// order; subgraphs are ordered by their smallest half joint. A half joint without any
  /// connection is a subgraph of its own (its direction is still a free choice).
  std::vector<std::vector<HalfJointId>> subgraphs() const;
  /// Number of subgraphs (subgraphs().size()).
  std::size_t subgraph_count() const;
  /// The index in subgraphs() of the subgraph holding `id`. Recomputes the components: O(V + E).
  std::size_t subgraph_of(HalfJointId id) const;

  /// log10 of the size of the search space m^g * l_1 * ... * l_n of section 5: each of the g
  /// subgraphs has `directions_per_subgraph` (m) free-direction choices and part i has
  /// `pose_choices_per_part[i]` pose choices (the paper's l, "generally four"). Computed as a sum
  /// of logarithms so that it never overflows. Throws std::invalid_argument when any count is < 1.
  double log10_search_space(int directions_per_subgraph,
                            const std::vector<int>& pose_choices_per_part) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rif
