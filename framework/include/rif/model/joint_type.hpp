#pragma once
/// @file The joint-type interface (paper section 5, "joint geometry" constraint, after Fu et al.
/// 2015): a joints.* plugin looks at one contact between two part boxes and says in which
/// principal directions part A may slide away from part B with a joint of its type there, and
/// which axis-aligned boxes to cut from (or add to) each part to make that joint.
///
/// Conventions: everything is in the world frame, in integer units (micrometres). A and B are
/// proper boxes in face contact; `contact.normal` points from A to B. A free direction f is the
/// direction in which A leaves B (B leaves A along -f); it is never the contact normal, since A
/// moving along the normal pushes into B.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/model/model.hpp"
#include "rif/plugin/registry.hpp"

namespace rif {

/// Which of the two parts of a JointContext a cutter applies to.
enum class JointPart : std::uint8_t { A, B };

/// What a cutter does to its part.
enum class CutterOp : std::uint8_t {
  /// Material taken away from the part (a mortise, socket, notch).
  Remove,
  /// Material added to the part, sticking out of its box into the partner's (a tenon, tail, lap).
  Add
};

/// One box of joint geometry, for the geometry stage that builds each part's solid.
struct Cutter {
  /// The part it applies to.
  JointPart part = JointPart::A;
  /// Remove from or add to that part.
  CutterOp op = CutterOp::Remove;
  /// The box, world frame, proper.
  Box box;
  /// The role of this piece of the half joint (tenon, mortise, lap, tail, socket, other).
  JointRole role = JointRole::Other;
  /// Memberwise equality.
  bool operator==(const Cutter&) const = default;
};

/// How two touching boxes sit relative to each other at their contact, decided from which part
/// "runs past" the contact rectangle on which side along the two axes of the contact plane.
enum class JointConfiguration : std::uint8_t {
  /// Both faces coincide with the contact rectangle (two ends butted together).
  Butt,
  /// A's face lies wholly on the contact and B runs past it: A's end meets B's face (a T, e.g. a
  /// leg under a seat).
  EndToFace,
  /// The mirror of EndToFace: B's end meets A's face.
  FaceToEnd,
  /// An L: one part's end meets the other flush at the other's end (the face part runs past the
  /// contact on exactly one side), or two parts overlap end over end (each runs past on one side
  /// only, along different axes).
  Corner,
  /// Neither part ends on the contact: A runs past on both sides along one axis of the contact
  /// plane and B on both sides along the other (two sticks crossing).
  Cross,
  /// Like Cross, but one of the two runs past on one side only (a lapped T).
  TeeLap,
  /// Anything else (e.g. both run past along the same axis: boxes offset side by side).
  Offset
};

/// "butt", "end_to_face", "face_to_end", "corner", "cross", "tee_lap", "offset".
std::string_view to_string(JointConfiguration c);

/// The contact configuration a joint type looks at. Build it with make_joint_context.
struct JointContext {
  /// Part A's box (world frame).
  Box a;
  /// Part B's box (world frame).
  Box b;
  /// Their face contact (normal from A to B, rectangle flat along the normal's axis).
  BoxContact contact;
  /// The two axes of the contact plane (the axes other than axis(contact.normal)), ascending.
  std::array<int, 2> tangent_axes{};
  /// a_past[k][s]: A extends beyond the contact rectangle along tangent_axes[k] on side s
  /// (0: towards -axis, 1: towards +axis).
  std::array<std::array<bool, 2>, 2> a_past{};
  /// The same for B.
  std::array<std::array<bool, 2>, 2> b_past{};
  /// The classification of the above.
  JointConfiguration configuration = JointConfiguration::Offset;

  /// True when A's face lies wholly on the contact (A runs past on no side): A ends here.
  bool a_ends() const;
  /// True when B's face lies wholly on the contact: B ends here.
  bool b_ends() const;
  /// On how many sides (0, 1, 2) A runs past the rectangle along tangent_axes[k].
  int a_past_count(int k) const { return int(a_past[k][0]) + int(a_past[k][1]); }
  /// On how many sides (0, 1, 2) B runs past the rectangle along tangent_axes[k].
  int b_past_count(int k) const { return int(b_past[k][0]) + int(b_past[k][1]); }
  /// Thickness of A along the normal's axis.
  Length a_thickness() const;
  /// Thickness of B along the normal's axis.
  Length b_thickness() const;
  /// The coordinate of the contact plane along the normal's axis.
  Length plane() const;
};

/// The context of boxes a and b (proper), or nullopt when they are not in face contact.
std::optional<JointContext> make_joint_context(const Box& a, const Box& b);

/// A rounded conversion of millimetres to units (kUnitsPerMm per mm).
Length mm_to_units(double mm);

/// The pocket that receives `added` in `host`: `added` grown by `clearance` on every side, then
/// clipped to `host` (so faces on the contact plane do not grow out of the host). With clearance
/// 0 it is `added` itself when `added` lies in `host`.
Box pocket_for(const Box& added, const Box& host, Length clearance);

/// The contact rectangle extruded by `depth` into `part` (A lies on the -normal side, B on the
/// +normal side), clipped to that part's box.
Box extrude_into(const JointContext& ctx, JointPart part, Length depth);

/// `box` narrowed along `axis` to its central `fraction` (0 < fraction <= 1), rounded inwards.
Box central(const Box& box, int axis, double fraction);

/// The part-specific facts of a context seen from the part that ends on the contact (the "end
/// part", e.g. a tenon's) and the other (the "face part").
struct EndFace {
  /// The part that ends on the contact.
  JointPart end = JointPart::A;
  /// The other part.
  JointPart face = JointPart::B;
  /// past[k][s] of the face part (see JointContext::a_past).
  std::array<std::array<bool, 2>, 2> face_past{};
};

/// The end/face roles at ctx: A is the end part when A ends on the contact (also for Butt),
/// else B when B ends; nullopt when neither ends.
std::optional<EndFace> end_and_face(const JointContext& ctx);

/// The box of `part` in ctx.
const Box& box_of(const JointContext& ctx, JointPart part);

class JointType;

/// Whether the joint that `type` makes at `ctx` with A's free direction `free_of_a` puts the
/// same geometry on both parts, each seen in its own frame (`pose_a` and `pose_b` place the two
/// parts: world = pose * local): the test a half joint that meets itself on another instance of
/// its part (a recursive connection) must pass, since one half joint has one geometry. Boxes
/// are compared to within `tolerance` on every coordinate.
bool mates_with_itself(const JointType& type, const JointContext& ctx, Direction free_of_a, const Transform& pose_a,
                       const Transform& pose_b, Length tolerance = 2);

/// A joint type: a joints.* plugin (see the file comment). Implementations are stateless apart
/// from their options, and so safe to call from several threads.
class JointType : public Plugin {
 public:
  ~JointType() override = default;

  /// The directions (subset of the six, no duplicates, in index order +x -x +y -y +z -z) in
  /// which A may slide away from B with this joint type at `ctx`, each realisable on its own with
  /// every other direction blocked. Empty when the type cannot be used there. Never contains
  /// ctx.contact.normal.
  virtual std::vector<Direction> free_directions(const JointContext& ctx) const = 0;

  /// The boxes to remove from and add to A and B to make the joint with A's free direction
  /// `free_of_a`. Every box lies inside the bounding box of A and B. Throws
  /// std::invalid_argument when `free_of_a` is not in free_directions(ctx).
  virtual std::vector<Cutter> cutters(const JointContext& ctx, Direction free_of_a) const = 0;

  /// The same joint (same free direction `free_of_a`, same contact) with the roles of the two
  /// parts exchanged: the part that cutters() gives the added material (a tenon) gets the
  /// pocket, and the other part the added material; nullopt when the type cannot exchange them
  /// there and keep the joint's free direction. The geometry stage uses it to keep a tenon off
  /// a face that must stay flat (paper section 7: an unused tenon pointing down unsettles a
  /// leg on the ground). Throws like cutters() when `free_of_a` is not free at ctx.
  ///
  /// The default asks the type for the joint with the parts' sides exchanged (B as the first
  /// part, leaving along -free_of_a, which is the same motion) and keeps it when that moves the
  /// added material to the other part: right for types that put their added material on a
  /// fixed side (a dovetail's tail on A), and nullopt for those whose roles follow the contact
  /// (a tenon always grows from the part that ends there: override it) or that add to both.
  virtual std::optional<std::vector<Cutter>> swapped_cutters(const JointContext& ctx, Direction free_of_a) const {
    require_free(ctx, free_of_a, "joint type");
    const std::optional<JointContext> other = make_joint_context(ctx.b, ctx.a);
    if (!other) return std::nullopt;
    bool allowed = false;
    for (Direction d : free_directions(*other)) allowed = allowed || d == opposite(free_of_a);
    if (!allowed) return std::nullopt;
    const auto adds_on = [](const std::vector<Cutter>& cs, JointPart p) {
      for (const Cutter& c : cs)
        if (c.op == CutterOp::Add && c.part == p) return true;
      return false;
    };
    std::vector<Cutter> out = cutters(*other, opposite(free_of_a));
    for (Cutter& c : out) c.part = c.part == JointPart::A ? JointPart::B : JointPart::A;
    const std::vector<Cutter> before = cutters(ctx, free_of_a);
    for (JointPart p : {JointPart::A, JointPart::B})
      if (adds_on(before, p) && !adds_on(out, p)) return out;
    return std::nullopt;
  }

 protected:
  /// Throws std::invalid_argument unless `free_of_a` is one of free_directions(ctx); for the
  /// implementations of cutters().
  void require_free(const JointContext& ctx, Direction free_of_a, std::string_view type) const;
};

}  // namespace rif
