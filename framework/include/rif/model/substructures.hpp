#pragma once
/// @file Cyclic substructures common to several designs and the co-construction tree (paper
/// section 6.3, steps i and ii): the candidate local interlocking groups of a reconfigurable
/// assembly and the order in which a strategy plans them.
///
/// A substructure is a 3- or 4-cycle of a design's parts-graph. Two cycles of different designs
/// are the same substructure only when their half-joint connections are the same (the same
/// pairs of half joints among their parts), not merely the same parts: the paper's
/// [P5, P6, P7, P8] of Fig. 11, present in four parts-graphs but joined through different half
/// joints, is four substructures.

#include <cstddef>
#include <utility>
#include <vector>

#include "rif/model/decomposition.hpp"
#include "rif/model/ids.hpp"
#include "rif/model/joint_graph.hpp"

namespace rif {

/// One occurrence of a substructure in a design.
struct SubstructureInstance {
  /// The design.
  DesignId design;
  /// Its cages, in cycle order.
  std::vector<CageId> cages;
};

/// A cyclic substructure and the designs it is common to.
struct Substructure {
  /// The common parts in cycle order (of the first occurrence).
  std::vector<PartId> parts;
  /// Its signature: every connection among its cages as a pair of half joints (lower id
  /// first), sorted.
  std::vector<std::pair<HalfJointId, HalfJointId>> connections;
  /// One occurrence per design that has it, in design order.
  std::vector<SubstructureInstance> instances;
  /// The subgraphs (indices into JointGraphModel::subgraphs) of its half joints, increasing.
  std::vector<std::size_t> subgraphs;
};

/// Every 3- to `max_length`-cycle of every design (PartsGraph::cycles on the cages), merged into
/// substructures by signature. Sorted by number of designs (descending), then length, then the
/// first occurrence's (design, cages); deterministic.
std::vector<Substructure> find_substructures(const Decomposition& d, const JointGraphModel& model,
                                             std::size_t max_length = 4);

/// One node of a co-construction tree.
struct CoConstructionNode {
  /// The substructure (index into the list given to build_co_construction_tree).
  std::size_t substructure = 0;
  /// The parent node (index into CoConstructionForest::nodes), or -1 for a root.
  int parent = -1;
  /// Its depth (0 for a root).
  std::size_t depth = 0;
};

/// The co-construction trees (several roots when the substructures do not all connect).
struct CoConstructionForest {
  /// The nodes, in breadth-first order over all trees (roots first, then depth 1, ...).
  std::vector<CoConstructionNode> nodes;
  /// Per design, the cages covered by no node (they join the plan outside any LIG).
  std::vector<std::vector<CageId>> uncovered;
};

/// Greedy aggregation (paper step ii): substructures common to more designs first; a
/// substructure becomes a node when it covers a cage that no earlier node covers in one of its
/// designs; its parent is the earliest node sharing a cage with it in the most designs (none:
/// a new root). Nodes are then put in breadth-first order.
CoConstructionForest build_co_construction_tree(const Decomposition& d, const std::vector<Substructure>& subs);

}  // namespace rif
