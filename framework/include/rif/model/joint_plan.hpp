#pragma once
/// @file The artifact "plan": the joints planned on a co-decomposition by an interlocking.*
/// strategy (paper sections 5 and 6) — one free direction d_{i,j} and one joint type per half
/// joint, the poses T_{k,i}, and per design its joints, keys, local interlocking groups and
/// disassembly, all re-judged by the general analyzer.
///
/// A plan carries the decomposition it was made for: a strategy may have picked another of the
/// co-decomposition's K results, or broken the orientation association of a part (flipped it in
/// one design, which moves and splits its half joints), so the geometry and export stages read
/// the parts, poses and half joints from here, not from the "decomposition" artifact.
///
/// ```cpp
/// const rif::JointPlan& plan = ctx.get<rif::JointPlan>();
/// for (const rif::DesignPlan& d : plan.designs)
///   std::cout << d.design << ": " << d.keys.size() << " keys, " << d.joints.size() << " joints\n";
/// ```

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/plan_check.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/model/model.hpp"

namespace rif {

/// One half joint J_{i,j} with its planned geometry choice.
struct PlannedHalfJoint {
  /// Its id in JointPlan::model.
  HalfJointId id;
  /// The part it is on.
  PartId part;
  /// "J<i>.<j>": i the part's number (P<i>), j counted from 1 on that part.
  std::string label;
  /// The face of the part (part frame) it sits on.
  Direction face = Direction::PosX;
  /// Its location, part frame (a flat box on the face).
  Box location;
  /// d_{i,j}: the direction in which its part leaves every partner, part frame.
  Direction free_direction = Direction::PosX;
  /// The joint type's full name ("joints.mortise_tenon"); "joint" when the model was built
  /// without a catalog.
  std::string type;
  /// Its role in that joint type (tenon, mortise, lap, ...), from the type's cutters at its
  /// first connection.
  JointRole role = JointRole::Other;
  /// The designs that use it.
  std::vector<DesignId> designs;
};

/// One joint of one design: a connection with its world free direction.
struct PlannedJoint {
  /// The two cages (instances), cage_a < cage_b.
  CageId cage_a;
  /// See cage_a.
  CageId cage_b;
  /// The half joints on each side.
  HalfJointId half_a;
  /// See half_a.
  HalfJointId half_b;
  /// The direction in which cage_a's part leaves cage_b's, world frame (T_{k,a} d_{a,x}).
  Direction free_of_a = Direction::PosX;
};

/// One local interlocking group of a design's plan (a node of the co-construction tree as it
/// appears in that design).
struct LigGroup {
  /// The node's index in JointPlan::tree.
  std::size_t node = 0;
  /// The cages of the substructure, in cycle order.
  std::vector<CageId> cages;
  /// Its local key (the one cage of the group that can move alone).
  CageId key;
  /// The parent group (index into DesignPlan::ligs), or -1 for a root.
  int parent = -1;
  /// Backward dependency holds: this group's joints immobilize the parent's local key.
  bool immobilizes_parent = false;
};

/// One node of a co-construction tree.
struct TreeNode {
  /// The common parts of the cyclic substructure, in cycle order.
  std::vector<PartId> parts;
  /// The designs it is common to.
  std::vector<DesignId> designs;
  /// The parent node (index into JointPlan::tree), or -1 for a root.
  int parent = -1;
};

/// The plan of one design.
struct DesignPlan {
  /// The design's name.
  std::string design;
  /// Its joints, one per connection, in JointGraphModel::connections order.
  std::vector<PlannedJoint> joints;
  /// The joint-level assembly (a part per cage, in cage order, named by its common part;
  /// a second instance of a part is named "P3#2"), with the keys as declared keys.
  Assembly assembly;
  /// Its keys (cages), from the general analyzer.
  std::vector<CageId> keys;
  /// Interlocking with those keys (general analyzer).
  bool interlocking = false;
  /// The straight-line disassembly (general planner); world directions.
  DisassemblyPlan disassembly;
  /// Its local interlocking groups (empty for strategies without LIGs).
  std::vector<LigGroup> ligs;
};

/// How the strategy got there.
struct PlanSearchStats {
  /// The strategy (plugin full name).
  std::string strategy;
  /// Seconds spent planning.
  double seconds = 0.0;
  /// Candidate assignments looked at (tree-node assignments, or trials for the baselines).
  std::size_t candidates = 0;
  /// Backtracking steps.
  std::size_t backtracks = 0;
  /// Which of the co-decomposition's results was used (0: the best).
  std::size_t decomposition_rank = 0;
  /// Orientation associations broken (part instances flipped away from their association).
  std::size_t association_breaks = 0;
  /// The largest number of keys of any design.
  std::size_t max_keys = 0;
  /// The total number of keys over the designs.
  std::size_t total_keys = 0;
  /// True when a search proved that no plan on this decomposition has fewer keys in the sense
  /// of `key_bound_note` (the search was exhausted, not cut short).
  bool fewer_keys_impossible = false;
  /// What the key search established, in words ("no plan with at most 1 key per design: search
  /// exhausted after 1234 nodes").
  std::string key_bound_note;
  /// Strategy-specific figures, in the order reported (e.g. the baselines' Table 2 columns:
  /// {"trials", 1e6}, {"non_compatible", ...}).
  std::vector<std::pair<std::string, double>> figures;

  /// The figure called `name` (the first one so called), or nothing.
  std::optional<double> figure(std::string_view name) const;
  /// Adds `amount` to the figure called `name`, appending it (as `amount`) when there is none.
  void add_to_figure(std::string_view name, double amount);
};

/// The artifact "plan" (see the file comment).
struct JointPlan {
  /// Its name in needs()/provides().
  static constexpr const char* kArtifact = "plan";
  /// The decomposition the plan is for.
  Decomposition decomposition;
  /// Its half-joint model (built with the joint catalog).
  JointGraphModel model;
  /// d_{i,j} per half joint (indexed by HalfJointId::value), part frame.
  std::vector<Direction> directions;
  /// Per half joint, the planned details.
  std::vector<PlannedHalfJoint> half_joints;
  /// Per design, in decomposition order.
  std::vector<DesignPlan> designs;
  /// The co-construction tree (empty for strategies without one).
  std::vector<TreeNode> tree;
  /// Search figures.
  PlanSearchStats stats;
};

/// Turns a complete assignment into a plan: fills half_joints (labels, types, roles), and per
/// design the joints, the assembly, and the general analyzer's keys, verdict and straight-line
/// disassembly. `catalog` is the one `model` was built with (roles come from its cutters).
/// Throws std::invalid_argument when `codes` leaves a half joint unassigned or breaks Eq. 3.
JointPlan make_joint_plan(Decomposition d, JointGraphModel model, std::span<const DirectionCode> codes,
                          const std::vector<JointCatalogEntry>& catalog);

/// The roles make_joint_plan gives the half joints (PlannedHalfJoint::role) for many plans of
/// one decomposition and model: a half joint takes its role from the type's cutters at its first
/// connection (designs, then connections, in order) whose joint the type can make. Joint
/// contexts and the types' cutters are worked out once per connection, type and direction, so
/// a planner can weigh thousands of alternatives without building each plan. Keeps references
/// to its arguments, which must outlive it.
class JointRoles {
 public:
  JointRoles(const Decomposition& d, const JointGraphModel& model, const std::vector<JointCatalogEntry>& catalog);

  /// Per half joint (HalfJointId::value), its role under the complete plan `codes`
  /// (JointRole::Other where no cutter gives one). The reference stays valid until the next
  /// call. Throws std::invalid_argument when `codes` picks no solution of some subgraph.
  const std::vector<JointRole>& of(std::span<const DirectionCode> codes);

  /// Per half joint, the catalog index of its type under `codes` (as set by the last of()),
  /// or npos for a model built without types.
  const std::vector<std::size_t>& types() const { return type_of_; }

 private:
  // What one connection's joint gives, per type and world direction of cage a: the roles of
  // the cutters (part, role), worked out when first asked for.
  struct Cached {
    bool done = false;
    std::vector<std::pair<JointPart, JointRole>> roles;  // none when the type cannot make the joint
  };
  const Cached& cached(std::size_t flat, std::size_t design, const DesignConnection& c, std::size_t type,
                       Direction wa);

  const Decomposition& d_;
  const JointGraphModel& model_;
  const std::vector<JointCatalogEntry>& catalog_;
  std::vector<std::size_t> first_connection_;  // per design, its first flat connection index
  std::vector<std::optional<std::optional<JointContext>>> context_;  // per flat connection, once made
  std::vector<Cached> cache_;  // [flat connection][type][direction]
  std::vector<std::size_t> type_of_;
  std::vector<JointRole> roles_;
  std::vector<bool> has_role_;
};

/// Whether a half joint with this role carries material added to its part (tenon, tail, lap).
inline bool adds_material(JointRole role) {
  return role == JointRole::Tenon || role == JointRole::Tail || role == JointRole::Lap;
}

/// The analyzer's objections to `plan` (empty when it stands): each design interlocking with
/// the keys reported, at least one and at most `max_keys` of them, disassembled by straight-line
/// removal, every joint compatible (Eq. 3) and allowed by its half joints' type.
std::vector<std::string> judge_joint_plan(const JointPlan& plan, std::size_t max_keys);

}  // namespace rif
