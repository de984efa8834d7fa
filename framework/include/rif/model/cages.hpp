#pragma once
/// @file Cages: the axis-aligned boxes that stand for the boards of one design before parts exist
/// (the output of cage fitting, DESIGN.md section 1, and the input of co-decomposition). Every
/// cage fitter, whether it reads boxes from YAML or fits them to a mesh, produces a CageSet; its
/// contacts are always derived from the boxes by rif::face_contact, never given independently.
///
/// ```cpp
/// rif::DesignCages chair = rif::make_design_cages("chair", {
///     {rif::CageId{}, "seat", {{0, 0, 430'000}, {400'000, 400'000, 450'000}}},
///     {rif::CageId{}, "leg",  {{0, 0, 0}, {40'000, 40'000, 430'000}}}});
/// // chair.contacts: one contact, seat -> leg with normal -z on [[0,0,430000],[40000,40000,430000]]
/// for (const rif::CageProblem& p : rif::validate_cages(chair)) std::cerr << p.message << "\n";
/// ```

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/vec.hpp"
#include "rif/model/ids.hpp"

namespace rif {

/// One cage: a named box of one design.
struct Cage {
  /// Its index in DesignCages::cages (0, 1, 2, ... in order).
  CageId id;
  /// Its name, unique within the design (e.g. "seat", "leg_front_left"); used in messages and as
  /// the OBJ object name.
  std::string label;
  /// The box, in integer micrometres (world frame of the design); proper (min < max on every axis).
  Box box;

  /// Field-wise equality.
  bool operator==(const Cage&) const = default;
};

/// A face contact between two cages of one design (the boxes touch on a patch of positive area).
struct CageContact {
  /// The cage with the smaller id.
  CageId a;
  /// The cage with the larger id.
  CageId b;
  /// The contact normal, pointing from a to b.
  Direction normal = Direction::PosX;
  /// The shared patch: a box that is flat along the normal's axis.
  Box rectangle;

  /// The patch's area in square micrometres (the product of its two non-flat extents).
  Length area() const;
  /// Field-wise equality.
  bool operator==(const CageContact&) const = default;
};

/// The cages of one design with the contacts between them.
struct DesignCages {
  /// The design's name (as in the experiment's `designs:`).
  std::string design;
  /// The cages; cages[i].id.value == i.
  std::vector<Cage> cages;
  /// Every face contact between two cages, ordered by (a, b); computed by find_contacts.
  std::vector<CageContact> contacts;

  /// The cage with this label, or nullptr.
  const Cage* find(std::string_view label) const;
  /// The cage with this id; throws std::out_of_range for an id that is not in the design.
  const Cage& cage(CageId id) const;
  /// The smallest box holding every cage (a default Box when there are none).
  Box bounds() const;
};

/// The artifact "cages": every design's cages, in the experiment's design order. Provided by the
/// cage_fitters.* stages, read by co-decomposition and by exporters.cages.
struct CageSet {
  /// The artifact name stages list in needs()/provides().
  static constexpr const char* kArtifact = "cages";
  /// One entry per design, in the order of the experiment's `designs:`.
  std::vector<DesignCages> designs;

  /// The design with this name, or nullptr.
  const DesignCages* find(std::string_view design) const;
};

/// Every face contact between two of `cages` (pairs a < b by position, normal from a to b),
/// ordered by (a, b). Ids are taken to be the positions. Overlapping cages have no contact.
std::vector<CageContact> find_contacts(const std::vector<Cage>& cages);

/// A DesignCages made from boxes: ids are set to the positions 0, 1, 2, ... and the contacts are
/// computed. Does not validate (see validate_cages).
DesignCages make_design_cages(std::string design, std::vector<Cage> cages);

/// One thing wrong with a DesignCages.
struct CageProblem {
  /// What kind of problem.
  enum class Kind {
    /// A cage's box is not proper (empty or inverted on some axis).
    ImproperBox,
    /// Two cages' interiors intersect.
    Overlap,
    /// Two cages have the same label.
    DuplicateLabel,
    /// A cage has an empty label.
    EmptyLabel,
    /// A cage's id is not its position.
    BadId,
    /// The stored contacts differ from the ones the boxes give.
    StaleContacts,
  };
  /// Which.
  Kind kind = Kind::ImproperBox;
  /// The cage the problem is about (by position); for Overlap and DuplicateLabel the later one.
  /// Invalid for StaleContacts.
  CageId cage;
  /// The other cage, for Overlap and DuplicateLabel (the earlier one); invalid otherwise.
  CageId other;
  /// For Overlap, the intersection of the two boxes; for ImproperBox, the box; else empty.
  Box region;
  /// A sentence for the user naming the cages by label, lengths in mm, e.g.
  /// `cage 'b' overlaps cage 'a' in [[5, 0, 0], [10, 10, 10]] mm; cages may touch but not overlap`.
  std::string message;
};

/// Everything wrong with `design`, in cage order: improper boxes, empty and duplicate labels,
/// ids that are not positions, overlapping pairs, and contacts that do not match the boxes.
/// Empty when the design is sound. Contact-connectedness is not required here (see
/// contact_pieces): a design may legitimately be in several pieces while it is being built.
std::vector<CageProblem> validate_cages(const DesignCages& design);

/// The contact-connected pieces of `design`: cages joined by a chain of contacts share a piece.
/// Each piece lists its ids in increasing order; pieces are ordered by their smallest id. One
/// piece means the design holds together (as furniture must).
std::vector<std::vector<CageId>> contact_pieces(const DesignCages& design);

/// A length in micrometres written in mm, exactly and as short as possible: 18000 -> "18",
/// 12500 -> "12.5", -1 -> "-0.001".
std::string format_mm(Length micrometres);
/// "[x, y, z]" in mm (format_mm for each).
std::string format_mm(const Vec3i& micrometres);
/// "[[x0, y0, z0], [x1, y1, z1]]" in mm.
std::string format_mm(const Box& micrometres);

}  // namespace rif
