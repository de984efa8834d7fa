#pragma once
/// @file The domain model shared by all stages: common parts with half joints, designs made of
/// placed part instances, and joint-level assemblies (the input of the interlocking analyzer).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/model/ids.hpp"

namespace rif {

/// Which side of a joint a half joint is (a tenon fits a mortise; halved joints pair two laps).
enum class JointRole { Tenon, Mortise, Lap, Tail, Socket, Other };

/// "tenon", "mortise", "lap", "tail", "socket", "other".
std::string_view to_string(JointRole role);

/// One half of a joint, fixed on a common part, in the part's own frame.
struct HalfJoint {
  HalfJointId id;
  PartId part;
  /// Joint type name, e.g. "mortise_tenon" (the joints.* plugin that made it).
  std::string type;
  JointRole role = JointRole::Other;
  /// Where the half joint sits on the part (a box on or in the part, part frame).
  Box region;
  /// The direction in which this part may slide away from its partner (part frame).
  Direction free_direction = Direction::PosZ;
};

/// A part of the common set: a box of given size (its own frame starts at the origin) plus the
/// half joints cut into it. The same part is reused, in different poses, by several designs.
struct CommonPart {
  PartId id;
  /// Display name, e.g. "P3".
  std::string name;
  /// Extent in its own frame: the part occupies [0, size].
  Vec3i size;
  std::vector<HalfJointId> half_joints;
};

/// One instance of a common part placed in a design: world = rotation * local + translation.
struct Placement {
  PartId part;
  Transform pose;
};

/// One furniture design as an assembly of placed common parts.
struct Design {
  DesignId id;
  std::string name;
  std::vector<Placement> placements;
};

// ---------------------------------------------------------------------------------------------
// Joint-level assemblies: what the analyzer reads. Parts are placed boxes; contacts are found from
// the boxes; a joint at a contact restricts the relative motion of its two parts to one direction.

/// A part of a joint-level assembly, already placed in the world frame.
struct AssemblyPart {
  std::string name;
  Box box;
};

/// A joint between parts a and b (indices into Assembly::parts): relative to b, part a can move
/// only along `free_direction_of_a` (and so b only along its opposite).
struct AssemblyJoint {
  std::size_t a = 0;
  std::size_t b = 0;
  Direction free_direction_of_a = Direction::PosZ;
};

/// A joint-level assembly: placed boxes plus joints. Keys, when given, are the keys a plan claims.
struct Assembly {
  std::string name;
  std::vector<AssemblyPart> parts;
  std::vector<AssemblyJoint> joints;
  /// Keys declared by whoever made the assembly (a planner); empty when not given.
  std::vector<std::size_t> declared_keys;
};

}  // namespace rif
