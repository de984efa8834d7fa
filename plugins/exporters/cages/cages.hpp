#pragma once
/// @file `exporters.cages`: writes every design's cages (the "cages" artifact) for people and
/// other tools to look at. For each design `<name>`, below the run's output folder:
///
/// - `designs/<name>/cages.yaml`: the cages in mm and the contacts between them, in the cage
///   file schema of cage_fitters.yaml (so the file can be listed back as a design's `cages:`):
///   ```yaml
///   format: rif-cages/1
///   design: chair
///   units: mm
///   cages:
///     - { name: seat, box: [[0, 0, 430], [400, 400, 450]] }
///     - { name: leg, box: [[0, 0, 0], [40, 40, 430]] }
///   contacts:   # normal points from a to b; rectangle: the shared patch, flat along the normal
///     - { a: seat, b: leg, normal: -z, rectangle: [[0, 0, 430], [40, 40, 430]] }
///   ```
/// - `designs/<name>/cages.obj`: one object `o <name>` per cage, its box as 8 vertices and 6
///   quads (or 12 triangles), faces wound counter-clockwise seen from outside, in mm.
/// - `designs/<name>/semantics.yaml` (option `semantics`): the design's geometric semantics
///   (rif/model/semantics.hpp, paper Fig. 5) computed from its cages, cages named by label:
///   ```yaml
///   format: rif-semantics/1
///   design: chair
///   units: mm
///   tolerance: 0
///   contacts:          # as in cages.yaml, plus the planes on which both cages have a face
///     - { a: side_left, b: seat, normal: +z, rectangle: [[0, 0, 430], [20, 400, 430]],
///         flush: [{ normal: -x, at: 0 }, { normal: -y, at: 0 }, { normal: +y, at: 400 }] }
///   symmetries:        # mirrors (axis, at: the plane) and the half-turn (through: the line's x, y)
///     - { kind: mirror, axis: x, at: 200, swaps: [[side_left, side_right]] }
///   symmetry_groups:   # orbits of >= 2 cages, with the symmetries that make them
///     - { cages: [side_left, side_right], by: [{ kind: mirror, axis: x, at: 200 }] }
///   alignments:        # faces on one plane of cages that do not all touch
///     - { normal: -x, at: 0, cages: [side_left, seat, back_lower, back_upper] }
///   ```
///   Empty lists are written `[]`.
///
/// Each file is written under a temporary name beside its final one and then renamed, so a
/// reader never sees half a file.

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/semantics.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.cages` (see the file comment). Needs "cages", provides nothing.
class CagesExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// Also write `cages.obj` next to `cages.yaml`.
    bool obj = true;
    /// How the OBJ writes each box face: "quads" (6 faces a box) or "triangles" (12 a box,
    /// for viewers that take only triangles).
    std::string obj_faces = "quads";
    /// List the contacts in `cages.yaml` (without them the file holds only the boxes).
    bool contacts = true;
    /// Also write `semantics.yaml`: contacts, symmetries, symmetry groups and alignments.
    bool semantics = true;
    /// In mm, 0 to 1000: mirrored boxes whose corners differ by at most this match, and face planes
    /// this close count as one (SemanticsOptions::tolerance and alignment_tolerance). 0: exact.
    double semantics_tolerance = 0;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit CagesExporter(Options options);

  /// Writes the files of every design of the CageSet below ctx.output_dir(). Throws
  /// std::runtime_error when a file cannot be written, std::logic_error for a design name that
  /// cannot be a folder name (the experiment loader never lets one through).
  void run(pipeline::Context& ctx) override;
  /// {"cages"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// The text of `designs/<name>/cages.yaml` for `design` (contacts listed when `with_contacts`).
std::string cages_yaml(const DesignCages& design, bool with_contacts);

/// The text of `designs/<name>/semantics.yaml` for `design` and its `semantics` (computed from
/// it); `tolerance` (micrometres) is the one they were computed with, recorded in the file.
std::string semantics_yaml(const DesignCages& design, const DesignSemantics& semantics, Length tolerance);

/// The text of `designs/<name>/cages.obj` for `design` (triangles instead of quads when
/// `triangles`). Whitespace in a label becomes '_' in its object name.
std::string cages_obj(const DesignCages& design, bool triangles);


}  // namespace rif::plugins::exporters
