#pragma once
/// @file Building the artifact "solids" from a plan (paper section 6.3, end, and section 7): for
/// every joint of every design, the joint type's cutters at the two cages' world boxes, moved
/// into each part's own frame by the inverse of its pose there; per part the union over all its
/// joints in all designs (a pocket receives every tenon it ever meets); then each part's exact
/// box solid and its triangle mesh. Also the checks of section 7's "undesirable results".
///
/// ```cpp
/// const rif::JointPlan& plan = ctx.get<rif::JointPlan>();
/// rif::PartSolids solids = rif::build_part_solids(plan, catalog, {.clearance = 0.2});
/// for (const std::string& w : solids.warnings) ctx.warn(w);
/// double penalty = rif::score_undesirable(plan, catalog).penalty();   // for a planner
/// ```
///
/// ## Pockets and clearance
/// The joint types' added boxes (tenons, tails, laps, cheeks) are used as they are. Their
/// pockets are made here: each added box grown by the clearance on every side and clipped to
/// the partner's box (rif::pocket_for), so the fit is the same for every joint type; a type's
/// own Remove boxes that receive an added box of the partner are replaced by these pockets, and
/// Remove boxes that receive nothing (plain notches) are kept as they are. A half joint carries
/// every box added to it at any of its connections (in every design: it is one board), so at
/// each connection the partner gets a pocket for each of them that reaches into it, and that
/// pocket runs on along the direction in which the part leaves the partner there, out to the
/// partner's side, so that it can slide out (for a joint's own boxes this adds nothing: the
/// types already open them that way). With clearance 0 two mated parts touch without
/// overlapping; with clearance c every pocket wall stands c away from the added box, except
/// on the contact plane, where the pocket opens.
///
/// Added boxes are first clipped, in the part's frame, to the intersection of the boxes of all
/// the partners their half joint meets in any design (an add left empty is dropped), so that no
/// tenon stands out of one partner into a third part. Then they are cut back, in every design,
/// (1) to outside the box of every part they have no joint with there (a half joint unused in a
/// design keeps no tenon in a neighbour that touches it), (2) to outside the added material of
/// other parts, with a wall of 2 * clearance + 1 mm between tenons side by side in one partner
/// (the one of a half joint the design does not use, else the later cage's, gives way), and
/// (3) to outside the path of another part's added material at each disassembly step. Some
/// choices are judged on the exact box solids by how many of the plan's blockings (a part held
/// by its partner along every direction but the joint's free one) they keep: whether a leaving
/// tenon that would run into a staying part is cut back or that part gets a channel; which
/// tenons close to another design's tenon in a shared partner are cut back (each only when it
/// gives back a blocking); and the swaps below, whose penalty counts the blockings lost. At
/// every connection the partner gets a
/// pocket for the added material of every half joint of the part that reaches into it (also of
/// half joints that design does not use). Finally each step of a design's disassembly gets
/// channels: a staying part's tenon in a leaving part's path (standing in a leaving partner's
/// box, or out in the open, from a half joint the design does not use) is swept along the move
/// through the leaving parts it meets, and a leaving tenon through the staying parts it would
/// run into.
///
/// ## Ground and flat faces (section 7)
/// A half joint unused by some design may still carry a tenon (from a design that uses it). When
/// the part face it sits on lies, in a design that does not use it, on the floor (a face facing
/// -z at the design's lowest z) or elsewhere on the design's bounding box, the tenon would stand
/// out of the floor (the leg wobbles) or out of the outer side. With `swap_ground_tenons` the
/// joint's roles may then be exchanged at that connection (also at other connections whose
/// type can swap, where that keeps more of the plan's blockings) (JointType::swapped_cutters: the
/// partner gets the tenon, this part the mortise), when the type can. Swaps are chosen greedily
/// on the exact box solids: each candidate swap is kept when it lowers the plan's
/// UndesirableReport::penalty, so a swap that only moves the tenon onto an exposed face of the
/// partner, or drives it into a neighbour, is not made. What stays is counted in the report and
/// stated in a warning that says why (the type cannot swap, swapping would not help, swapping
/// is off).

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"

namespace rif {

/// How part solids are made.
struct SolidOptions {
  /// Gap between added material and the walls of its pocket, per side, in mm (>= 0).
  double clearance = 0.2;
  /// Exchange mortise and tenon where a tenon would stand out of a face on the floor or on a
  /// design's bounding box in a design that does not use the half joint.
  bool swap_ground_tenons = true;
  /// Also make each part's triangle mesh (CGAL corefinement); false gives the exact box solids
  /// only (fast, e.g. for scoring plans).
  bool meshes = true;
  /// Check every design for parts whose placed solids overlap (PartSolids::undesirable).
  bool check_collisions = true;
  /// Worker threads for the meshes (1: on the calling thread).
  int threads = 1;
  /// Called (from the worker threads) as each part's solid is done, e.g. for a progress
  /// counter; may be empty.
  std::function<void()> on_part_built = nullptr;
};

/// The solids of every common part of `plan` (see the file comment). `catalog` must hold the
/// joint type named by every half joint (PlannedHalfJoint::type); half joints of the
/// placeholder type "joint" (a model built without types) get no geometry and a warning.
/// Contacts the type cannot joint with the planned direction are skipped with a warning.
/// Throws std::invalid_argument when a type is missing from the catalog, or a clearance is
/// negative.
PartSolids build_part_solids(const JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                             const SolidOptions& options = {});

/// The undesirable features of `plan` exactly as build_part_solids finds them (after swaps,
/// with collisions), without making meshes.
UndesirableReport score_undesirable(const JointPlan& plan, const std::vector<JointCatalogEntry>& catalog,
                                    const SolidOptions& options = {});

/// A quick estimate from the plan alone, without joint geometry: the unused half joints on
/// outer faces and on the floor are exact; a half joint counts as carrying a tenon when its
/// planned role (PlannedHalfJoint::role, from its first connection, before any swap) adds
/// material (tenon, tail, lap), so ground_tenons and outer_tenons are estimates; collisions
/// are not looked for (0).
UndesirableReport score_undesirable(const JointPlan& plan);

/// A blocking the joint model relies on that a plan's solids do not give: at joint `joint`
/// (index into plan.designs[design].joints) cage a, shifted a little more than a pocket's play
/// along world direction `direction` (not its free one), meets nothing of cage b (a channel, a
/// cut-back tenon or another half joint's pocket opened the way).
struct LostBlocking {
  std::size_t design = 0;
  std::size_t joint = 0;
  Direction direction = Direction::PosX;
  bool operator==(const LostBlocking&) const = default;
};

/// Every lost blocking of `plan` with `solids` (build_part_solids of that plan) in the designs
/// flagged in `designs` (one flag per design, DesignId order).
std::vector<LostBlocking> find_lost_blockings(const JointPlan& plan, const PartSolids& solids,
                                              const std::vector<bool>& designs);

/// The quick estimate's penalty, score_undesirable(make_joint_plan(d, model, codes,
/// catalog)).penalty(), for many plans of one problem (a planner's tidy pass): where half
/// joints sit and which instances use them does not depend on the directions and is worked out
/// once, and the roles come from one JointRoles. Keeps references to its arguments.
class UndesirableEstimator {
 public:
  /// `codes`: any complete plan of the problem.
  UndesirableEstimator(const Decomposition& d, const JointGraphModel& model,
                       const std::vector<JointCatalogEntry>& catalog, std::span<const DirectionCode> codes);
  ~UndesirableEstimator();
  UndesirableEstimator(const UndesirableEstimator&) = delete;
  UndesirableEstimator& operator=(const UndesirableEstimator&) = delete;

  /// The penalty of the complete plan `codes`.
  double penalty(std::span<const DirectionCode> codes);

 private:
  struct Facts;
  JointRoles roles_;
  JointPlan reference_;
  std::unique_ptr<Facts> facts_;
};

}  // namespace rif
