#pragma once
/// @file The joint connection graph (half-joint graph) of a co-decomposed reconfigurable
/// assembly (paper section 5, Fig. 9(c)), built from the artifact "decomposition".
///
/// * One half joint per merged joint location of each common part (DecompositionPart::joints):
///   contacts that fall on the same place of a part in several designs share one half joint.
/// * One connection per face contact of two cages in each design, between the half joint on
///   each side. The two cages are the two *instances*; instances are the cages' ids in their
///   design, so two cages filled by the same part are two instances of it (a recursive
///   connection when they touch).
/// * The disjoint subgraphs (the paper's g) with, for each, every assignment of free directions
///   d_{i,j} (part frame) that satisfies Eq. 3, T_{k,a} d_{a,x} = -T_{k,b} d_{b,y}, on every
///   connection under the parts' chosen poses and that the joint geometry allows (m choices).
/// * Per part its candidate poses T_{k,i} and the orientation association (the same flip of the
///   part in every design, so that merged half joints stay merged), and the search-space report
///   m^g l^n.
///
/// ```cpp
/// const rif::JointGraphModel g = rif::build_joint_graph(ctx.get<rif::Decomposition>());
/// std::cout << g.graph.half_joint_count() << " half joints, " << g.search.g << " subgraphs, "
///           << "log10 search space " << g.search.log10_space << "\n";
/// for (const std::string& p : rif::check_joint_graph(g, d)) std::cerr << p << "\n";
/// ```

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/graph/half_joint_graph.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/ids.hpp"

namespace rif {

class JointType;

/// One half joint J_{i,j} of the model.
struct HalfJointInfo {
  /// Its id in JointGraphModel::graph (global numbering).
  HalfJointId id;
  /// The common part it is cut into.
  PartId part;
  /// Its index j among the part's half joints (= index into DecompositionPart::joints).
  std::size_t index = 0;
  /// The face of the part (part frame, outward normal) it sits on.
  Direction face = Direction::PosX;
  /// Its location: the merged contact patch, a box in the part's local frame (flat along the
  /// face's axis).
  Box location;
  /// The designs that use it, increasing, without duplicates.
  std::vector<DesignId> designs;
};

/// One connection of one design: two touching cages (instances) and the half joint on each.
struct DesignConnection {
  /// The design.
  DesignId design;
  /// The lower cage id of the pair (an id of DecomposedDesign::cages); also its instance id.
  CageId cage_a;
  /// The higher cage id.
  CageId cage_b;
  /// The parts filling them (equal for a recursive connection).
  PartId part_a;
  /// See part_a.
  PartId part_b;
  /// The half joint on cage_a's part; invalid when the decomposition has no joint location for
  /// this contact (then the connection is listed in JointGraphModel::unresolved only).
  HalfJointId half_a;
  /// The half joint on cage_b's part.
  HalfJointId half_b;
  /// The contact normal in the design's world frame, from cage_a to cage_b.
  Direction normal = Direction::PosX;
  /// The world directions in which cage_a may slide away from cage_b there (joint geometry
  /// constraint): every direction but `normal` when no joint type was given, else the union of
  /// the given types' free_directions. Index order.
  std::vector<Direction> allowed;
  /// Per given joint type (in the order given), its free_directions here; empty when no type
  /// was given.
  std::vector<std::vector<Direction>> allowed_by_type;
};

/// One disjoint subgraph of the half-joint graph and its free-direction choices.
struct JointSubgraph {
  /// Its half joints, increasing (as HalfJointGraph::subgraphs()).
  std::vector<HalfJointId> half_joints;
  /// Every consistent assignment: solutions[s][t] is d (part frame) of half_joints[t]. An
  /// assignment satisfies Eq. 3 and the allowed directions on every connection of the
  /// subgraph under the chosen poses (DecomposedCage::pose). Its size is the subgraph's m.
  std::vector<std::vector<Direction>> solutions;
  /// solutions.size(): the subgraph's number of direction choices (0: no compatible choice
  /// under the chosen poses).
  std::size_t directions() const { return solutions.size(); }
  /// Parallel to `solutions` when joint types were given: the index (into
  /// JointGraphModel::joint_types) of the first type that allows the solution on every
  /// connection of the subgraph, so that every half joint of a subgraph has one type and mates
  /// with each of its partners. Solutions no single type allows are not listed. Empty when no
  /// type was given.
  std::vector<std::size_t> types;
};

/// The candidate poses of one common part and their orientation association.
struct PartPoses {
  /// The part.
  PartId part;
  /// The designs using it, one entry per cage (instance) filled by it, in design then cage
  /// order.
  std::vector<DesignId> designs;
  /// The cages (instances), parallel to `designs`.
  std::vector<CageId> cages;
  /// The candidate pose count of each instance (DecomposedCage::candidate_poses.size()).
  std::vector<std::size_t> candidates;
  /// The symmetries S of the part's box (rotations mapping its extent onto itself, up to
  /// sign), identity first: the associated pose choices T_{k,i} = R_k S.
  std::vector<Rotation> symmetries;
  /// associated[s][u]: the rotation of instance u when symmetry s is chosen for the part in
  /// every design (the chosen pose for s = 0).
  std::vector<std::vector<Rotation>> associated;
  /// True when every associated rotation is a candidate pose of its instance (the soft
  /// constraint can be met); false when an instance's candidates disagree with the part.
  bool association_holds = true;
  /// The part's l: the number of associated pose choices (symmetries.size(), at least 1).
  std::size_t pose_choices() const { return symmetries.empty() ? 1 : symmetries.size(); }
  /// log10 of the pose choices without the association: the sum of log10(candidates).
  double log10_free_choices = 0.0;
};

/// The search space report of section 5: m^g l^n.
struct SearchSpace {
  /// g: the number of disjoint subgraphs.
  std::size_t g = 0;
  /// n: the number of common parts.
  std::size_t n = 0;
  /// The direction choices m of each subgraph (as JointSubgraph::directions()).
  std::vector<std::size_t> m;
  /// The pose choices l of each part (PartPoses::pose_choices()).
  std::vector<std::size_t> l;
  /// Mean of m (0 when g == 0) and of l (0 when n == 0).
  double mean_m = 0.0;
  /// See mean_m.
  double mean_l = 0.0;
  /// Subgraphs with m == 0 (no compatible directions under the chosen poses).
  std::size_t infeasible_subgraphs = 0;
  /// log10(prod m_s * prod l_i) with each m_s == 0 counted as 1 (so it stays finite).
  double log10_space = 0.0;
  /// The paper's rough figure with its average m = 4: g log10 4 + sum log10 l_i
  /// (HalfJointGraph::log10_search_space(4, l)).
  double log10_paper = 0.0;
  /// log10 of the space without orientation association: sum log10 m_s + sum over parts of
  /// PartPoses::log10_free_choices.
  double log10_unassociated = 0.0;
};

/// The half-joint model of a decomposition (see the file comment).
struct JointGraphModel {
  /// The names of the joint types the model was built with (JointCatalogEntry::name), in the
  /// order given; empty when built without types.
  std::vector<std::string> joint_types;
  /// The graph: node ids are HalfJointInfo::id, part ids are the decomposition's.
  HalfJointGraph graph;
  /// Per half joint (indexed by HalfJointId::value).
  std::vector<HalfJointInfo> half_joints;
  /// Per design (indexed by DesignId::value), its connections ordered by (cage_a, cage_b).
  std::vector<std::vector<DesignConnection>> connections;
  /// Contacts whose half joint is missing on one side (the decomposition's joint locations do
  /// not cover them); not in `graph`. Empty for a decomposition made by decomposers.*.
  std::vector<DesignConnection> unresolved;
  /// Per design (indexed by DesignId::value), its plain contacts
  /// (DecomposedDesign::plain_contacts) ordered by (cage_a, cage_b): boards that butt against
  /// each other without a joint (half_a and half_b invalid, `allowed` empty); not in `graph`.
  std::vector<std::vector<DesignConnection>> plain;
  /// The disjoint subgraphs, in HalfJointGraph::subgraphs() order.
  std::vector<JointSubgraph> subgraphs;
  /// Per part (indexed by PartId::value).
  std::vector<PartPoses> parts;
  /// The search space numbers.
  SearchSpace search;

  /// The total number of design connections in `graph` (graph.connection_count()).
  std::size_t connection_count() const { return graph.connection_count(); }
};

/// Per half joint (indexed by HalfJointId::value), the index in model.subgraphs of the
/// subgraph holding it (the subgraph of a connection holds both its half joints).
std::vector<std::size_t> subgraph_of_half_joints(const JointGraphModel& model);

/// Builds the model of `d` (see the file comment). Each part's half joints are its
/// DecompositionPart::joints, in that order; fill them with rif::joint_locations for a
/// hand-made decomposition. `joint_type`, when given, restricts each connection's allowed
/// directions to its free_directions at the two cages' world boxes; otherwise every direction
/// but the contact normal is allowed. Throws std::invalid_argument when a joint location's use
/// names a design, cage or part that does not exist.
JointGraphModel build_joint_graph(const Decomposition& d, const JointType* joint_type = nullptr);

/// One joint type of a catalog, with the name it is known by ("joints.mortise_tenon").
struct JointCatalogEntry {
  /// The plugin's full name.
  std::string name;
  /// The type (not owned; outlives the model build).
  const JointType* type = nullptr;
};

/// The same with a catalog of joint types (the `joints:` list of an interlocking stage): a
/// connection allows the union of the types' free directions, and each subgraph solution is
/// kept only when one type allows it on all the subgraph's connections (JointSubgraph::types
/// says which; earlier types are preferred). An empty list is the same as no type.
JointGraphModel build_joint_graph(const Decomposition& d, const std::vector<JointCatalogEntry>& joint_types);

/// The search-space figures of a decomposition's model that an association break is judged by.
struct PoseChangeScore {
  /// SearchSpace::infeasible_subgraphs.
  std::size_t infeasible_subgraphs = 0;
  /// SearchSpace::log10_space (here as the model's figure plus the changed subgraphs' terms, so
  /// it may differ from a fresh build in the last bits).
  double log10_space = 0.0;
  /// The number of half joints.
  std::size_t half_joints = 0;
};

/// Scores changes of one part's poses against a model without building the changed model: a
/// part's poses decide only its own joint locations and the directions of the subgraphs its
/// half joints are in, so only those are recomputed (the other subgraphs, and the allowed
/// directions of every connection, which depend on the cages' boxes alone, are the model's).
/// Keeps a reference to the model.
class PoseChangeScorer {
 public:
  /// `model` is build_joint_graph(d, catalog) of the unchanged decomposition d.
  explicit PoseChangeScorer(const JointGraphModel& model);

  /// The figures build_joint_graph(changed, catalog) would report, where `changed` equals d
  /// except for the poses of `part`'s cages and that part's joint locations, which are taken
  /// as joint_locations_of(changed, part, merge_iou) whatever changed.parts[part].joints holds.
  PoseChangeScore score(const Decomposition& changed, PartId part, double merge_iou = 0.5) const;

  /// The unchanged model's figures.
  PoseChangeScore unchanged() const;

 private:
  const JointGraphModel& model_;
  std::vector<std::uint32_t> subgraph_of_;  // half joint -> its subgraph
  std::vector<std::vector<const DesignConnection*>> of_part_;  // part -> connections with an end on it
};

/// The consistency problems of `model` against `d` (empty when fine): every face contact of
/// every design is a connection of its design in the graph or one of its plain contacts, every half joint is on exactly one
/// part and listed by that part, the subgraphs partition the half joints, and every stored
/// solution satisfies Eq. 3 on every connection.
std::vector<std::string> check_joint_graph(const JointGraphModel& model, const Decomposition& d);

}  // namespace rif
