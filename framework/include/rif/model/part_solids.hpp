#pragma once
/// @file The artifact "solids": every common part of a JointPlan with its joint geometry, made by
/// exporters.meshes (paper section 6.3, end: "adopt the joint geometry onto the associated
/// common part by constructive solid geometry operations") and read by the other exporters.
///
/// Everything is axis-aligned, so a part's solid is held exactly as a union of disjoint integer
/// boxes (BoxSolid, micrometres, part frame: the part's box is [0, size] before joints), and
/// also as a closed triangle mesh made by CGAL corefinement (for STL/OBJ output).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/mesh_query.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/geometry/solid_mesh.hpp"
#include "rif/model/ids.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/model/model.hpp"

namespace rif {

/// A solid made of axis-aligned boxes: the union of `boxes`, which are proper and have
/// pairwise disjoint interiors.
struct BoxSolid {
  /// The boxes.
  std::vector<Box> boxes;
  /// The exact volume in cubic units (sum of the boxes' volumes; 128-bit-safe as a double of
  /// cubic millimetres is not exact).
  Int128 volume() const;
  /// The bounding box (empty box when there are no boxes).
  Box bounds() const;
};

/// (base ∪ adds) minus removes, exactly, as disjoint boxes: the grid of every box coordinate,
/// each cell kept or not, cells merged into maximal runs so that the count stays small.
/// Improper (flat or empty) boxes are ignored; an improper base counts as empty.
BoxSolid make_box_solid(const Box& base, std::span<const Box> adds, std::span<const Box> removes);

/// The volume (cubic units) of the intersection of two solids' interiors: 0 when they only
/// touch.
Int128 overlap_volume(const BoxSolid& a, const BoxSolid& b);

/// Whether the interiors of `a` moved by `shift` and of `b` meet (overlap_volume > 0), without
/// summing: stops at the first meeting pair of boxes.
bool interiors_meet(const BoxSolid& a, const BoxSolid& b, const Vec3i& shift = {});

/// `solid` under `t` (world = R * local + t).
BoxSolid transformed(const BoxSolid& solid, const Transform& t);

/// One cutter of a part, in the part's own frame.
struct PartCutter {
  /// The half joint it belongs to.
  HalfJointId half_joint;
  /// Remove or add.
  CutterOp op = CutterOp::Remove;
  /// The box, part frame.
  Box box;
  /// Its role (tenon, mortise, lap, ...).
  JointRole role = JointRole::Other;
};

/// One part with its joints.
struct PartSolid {
  /// The part.
  PartId part;
  /// Its name ("P3").
  std::string name;
  /// Its size before joints (part frame extent [0, size]).
  Vec3i size;
  /// Every cutter of every half joint on it, part frame (the union over all designs' partners:
  /// a pocket receives every tenon it ever meets).
  std::vector<PartCutter> cutters;
  /// The exact solid.
  BoxSolid solid;
  /// The same as a closed, outward-oriented triangle mesh (micrometres), made by
  /// rif::box_with_cutters: one CGAL corefinement with all the added boxes, one with all the
  /// pockets. Empty when the solids were built without meshes (SolidOptions::meshes).
  TriangleMesh mesh;
};

/// The undesirable features of one design (paper section 7, "Implementation": unused half
/// joints on the outer sides hurt the looks; an unused tenon pointing down unsettles a part on
/// the ground). "Outer" faces are part faces lying on the design's bounding box; the floor is
/// its lowest z. Each part instance counts separately.
struct DesignUndesirable {
  /// The design's name.
  std::string design;
  /// Half joints that this design does not use and that sit on an outer face.
  std::size_t unused_outer = 0;
  /// Their total area (the half joints' locations), mm².
  double unused_outer_area_mm2 = 0;
  /// Of those, the ones on a face on the floor.
  std::size_t unused_on_floor = 0;
  /// Unused half joints with material added (a tenon, tail, lap or cheek) that stands out of
  /// a face on the floor: the part does not sit flat.
  std::size_t ground_tenons = 0;
  /// The same on outer faces other than the floor.
  std::size_t outer_tenons = 0;
  /// Pairs of placed parts whose solids overlap (positive volume): added material running into
  /// a neighbour that has no pocket for it there.
  std::size_t collisions = 0;
};

/// The undesirable features of a plan, per design, and a score for ranking plans.
struct UndesirableReport {
  /// Per design, in plan order.
  std::vector<DesignUndesirable> designs;
  /// Sum over the designs of DesignUndesirable::unused_outer.
  std::size_t total_unused_outer() const;
  /// Sum over the designs.
  std::size_t total_ground_tenons() const;
  /// Sum over the designs.
  std::size_t total_outer_tenons() const;
  /// Sum over the designs.
  std::size_t total_collisions() const;
  /// A penalty to minimise (0: nothing undesirable): 100 per collision, 10 per ground tenon,
  /// 2 per outer tenon, 1 per unused outer half joint, plus the unused outer area in units
  /// of 100 x 100 mm.
  double penalty() const;
};

/// The artifact "solids".
struct PartSolids {
  /// Its name in needs()/provides().
  static constexpr const char* kArtifact = "solids";
  /// Per part, indexed by PartId::value.
  std::vector<PartSolid> parts;
  /// The clearance per side used for pockets, in units.
  Length clearance = 0;
  /// Joints (one connection of one design each) whose roles were swapped so that no tenon
  /// stands out of a face that must stay flat (rif::build_part_solids).
  std::size_t swaps = 0;
  /// Problems found and kept (e.g. a tenon on a ground face that could not be swapped), one
  /// sentence each.
  std::vector<std::string> warnings;
  /// The undesirable features of the plan with these solids (after the swaps).
  UndesirableReport undesirable;
};

/// The role a half joint ended up with in `solids` (after mortise/tenon swaps, which the plan's
/// PlannedHalfJoint::role does not know about): the role of its first added box, else of its
/// first pocket, else JointRole::Other (no geometry).
JointRole solid_role(const PartSolids& solids, PartId part, HalfJointId half_joint);

}  // namespace rif
