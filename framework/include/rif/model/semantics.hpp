#pragma once
/// @file Geometric semantics of a design (paper section 3, Fig. 5; DESIGN.md section 1, the stage
/// between cage fitting and co-decomposition): what co-decomposition must keep while it resizes
/// and splits cages (paper section 4, step 3).
///
/// - **Contacts** (Fig. 5a): the cages' face contacts, as DesignCages::contacts gives them.
/// - **Symmetries and symmetry groups** (Fig. 5b): the reflections through planes x = c, y = c and
///   z = c, and the half-turn about a vertical line, that map the set of cage boxes onto itself;
///   the groups are the orbits of cages under them (cages that must be resized in sync).
/// - **Alignments** (Fig. 5c): planes on which faces of several cages lie although those cages
///   do not all touch (the top faces of two back posts, the front faces of drawers); and, per
///   contact, the planes on which both touching cages have a face (flush contacts, e.g. a seat's
///   edge flush with a leg's outer face).
///
/// Everything is exact on integer micrometres unless a tolerance is asked for, and every list
/// comes out sorted, so two runs on the same cages give identical semantics.
///
/// ```cpp
/// rif::DesignCages table = ...;                         // a top and four corner legs
/// rif::DesignSemantics s = rif::compute_semantics(table);
/// // s.symmetries: mirror x = W/2, mirror y = D/2 (the half-turn is their product: not listed)
/// // s.groups: one group, the four legs, produced by both mirrors; the top is in no group
/// for (const rif::Symmetry& m : s.symmetries) std::cout << m.describe() << "\n";
/// ```

#include <cstddef>
#include <compare>
#include <string>
#include <string_view>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/vec.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/ids.hpp"

namespace rif {

/// How semantics are looked for.
struct SemanticsOptions {
  /// Symmetry matching, in micrometres: a cage's mirror image matches a cage when every corner
  /// coordinate differs by at most this. 0 (the default) asks for exact images.
  Length tolerance = 0;
  /// Face planes whose coordinates differ by at most this (micrometres) count as one plane for
  /// alignments and flush contacts. 0 (the default): only exactly equal coordinates.
  Length alignment_tolerance = 0;
  /// Also look for a reflection through a horizontal plane z = c. Furniture stands on the floor,
  /// so such a symmetry is a fact about the boxes rather than about function, but when it holds
  /// (a frame shelf, a cube stool) resizing should still respect it.
  bool z_mirror = true;
  /// Also look for the half-turn (180 degrees) about a vertical line, which can hold without any
  /// mirror (a pinwheel of boards). It is listed only when the x and y mirrors do not both hold:
  /// then it is their product and adds no constraint.
  bool half_turn = true;
};

/// An axis-aligned plane carrying cage faces, seen from one side.
struct FacePlane {
  /// The faces' outward normal; its axis is the plane's normal axis.
  Direction normal = Direction::PosX;
  /// Where the plane is on that axis (micrometres). With an alignment tolerance, the smallest
  /// coordinate of the faces merged into it.
  Length coordinate = 0;

  /// Ordered by axis, then coordinate, then normal (+ before -), so that the two sides of one
  /// plane are neighbours.
  std::strong_ordering operator<=>(const FacePlane& other) const;
  /// Field-wise equality.
  bool operator==(const FacePlane&) const = default;
  /// E.g. "+z at 450 mm".
  std::string describe() const;
};

/// What kind of isometry a symmetry is.
enum class SymmetryKind {
  /// A reflection through the plane {p : p[axis] = c}.
  Mirror,
  /// A rotation by 180 degrees about the line {p : p.x = cx, p.y = cy} (vertical, axis 2).
  HalfTurn,
};

/// A symmetry of a design: an isometry mapping the set of its cage boxes onto itself.
struct Symmetry {
  /// Mirror or half-turn.
  SymmetryKind kind = SymmetryKind::Mirror;
  /// For a mirror, the plane's normal axis (0 x, 1 y, 2 z); for a half-turn, the rotation axis
  /// (always 2: vertical).
  int axis = 0;
  /// Twice a point the symmetry fixes, so that half-micrometre positions stay integers: the sum
  /// of the design bounds' min and max corners. A mirror's plane is p[axis] = twice_centre[axis]
  /// / 2 (a mirror at c maps x to 2c - x, an integer); a half-turn's line passes through
  /// (twice_centre.x / 2, twice_centre.y / 2). The other components carry no meaning.
  Vec3i twice_centre;
  /// The permutation of cages: image[i] is the cage that cage i is mapped onto (with a tolerance,
  /// the one matched to its image).
  std::vector<CageId> image;

  /// The box `b` mapped by the symmetry (exact: every coordinate stays an integer).
  Box apply(const Box& b) const;
  /// Whether cage `c` is mapped onto itself.
  bool fixes(CageId c) const;
  /// The plane's coordinate (mirror) in mm, exactly, e.g. "mirror x = 200 mm" or
  /// "half-turn about x = 200, y = 150 mm".
  std::string describe() const;
  /// Field-wise equality.
  bool operator==(const Symmetry&) const = default;
};

/// An orbit of cages under the design's symmetries, of at least two cages: cages that are images
/// of one another and so must keep the same dimensions (paper section 4, step 3).
struct SymmetryGroup {
  /// The cages, in increasing id order.
  std::vector<CageId> cages;
  /// The symmetries (indices into DesignSemantics::symmetries, increasing) that move some cage
  /// of the group, i.e. that produce it.
  std::vector<std::size_t> symmetries;
  /// Field-wise equality.
  bool operator==(const SymmetryGroup&) const = default;
};

/// Cages with a face on one plane, on the same side, which do not all touch one another.
struct Alignment {
  /// The plane (and the side the faces look to).
  FacePlane plane;
  /// Every cage with a face on the plane, in increasing id order (at least two, and at least two
  /// of them not in contact with each other).
  std::vector<CageId> cages;
  /// Field-wise equality.
  bool operator==(const Alignment&) const = default;
};

/// A contact whose two cages also have faces on one plane: flush (e.g. a seat whose side edge is
/// in the plane of the outer face of the leg below it).
struct FlushContact {
  /// The contact's cage with the smaller id (as in CageContact).
  CageId a;
  /// The contact's cage with the larger id.
  CageId b;
  /// The planes on which both a and b have a face, sorted.
  std::vector<FacePlane> planes;
  /// Field-wise equality.
  bool operator==(const FlushContact&) const = default;
};

/// The geometric semantics of one design (paper Fig. 5).
struct DesignSemantics {
  /// The design's name (DesignCages::design).
  std::string design;
  /// The face contacts, a copy of DesignCages::contacts (ordered by (a, b)).
  std::vector<CageContact> contacts;
  /// The symmetries found: mirrors x, y, z (in that order), then the half-turn.
  std::vector<Symmetry> symmetries;
  /// The orbits of size >= 2 under all symmetries, ordered by their smallest cage id.
  std::vector<SymmetryGroup> groups;
  /// Every alignment, ordered by plane.
  std::vector<Alignment> alignments;
  /// Every contact with at least one flush plane, ordered by (a, b).
  std::vector<FlushContact> flush_contacts;

  /// The symmetry group holding cage `c`, or nullptr when no symmetry moves it.
  const SymmetryGroup* group_of(CageId c) const;
  /// Field-wise equality.
  bool operator==(const DesignSemantics&) const = default;
};

/// The artifact "semantics": every design's semantics, in the experiment's design order (the
/// order of the CageSet it was computed from). Read by co-decomposition to keep contacts,
/// symmetry groups and alignments while it modifies cages.
struct SemanticsSet {
  /// The artifact name stages list in needs()/provides().
  static constexpr const char* kArtifact = "semantics";
  /// One entry per design.
  std::vector<DesignSemantics> designs;

  /// The design with this name, or nullptr.
  const DesignSemantics* find(std::string_view design) const;
};

/// The semantics of `design` (see the file comment). The design should be sound (validate_cages
/// empty); its contacts are copied, not recomputed.
DesignSemantics compute_semantics(const DesignCages& design, const SemanticsOptions& options = {});

/// compute_semantics for every design of `cages`, in order.
SemanticsSet compute_semantics(const CageSet& cages, const SemanticsOptions& options = {});

/// Half of `twice` micrometres written in mm, exactly and as short as possible: 400000 ->
/// "200", 1 -> "0.0005", -3 -> "-0.0015". For symmetry planes, which may sit half-way between
/// micrometres.
std::string format_half_mm(Length twice);

/// "mirror" or "half_turn" (as written in semantics files).
std::string_view to_string(SymmetryKind kind);

}  // namespace rif
