#pragma once
/// @file Independent geometric verification of a run's output (`rif verify OUT`): what a sceptical
/// reviewer would run. It reads only the part meshes `OUT/parts/*.stl` and, from
/// `OUT/result.json`, the placements, the claimed keys and the claimed disassembly of every
/// design; it never looks at the joints, half joints or free directions the planner wrote, so a
/// wrong joint model cannot hide a wrong answer.
///
/// ## What is recovered
///
/// Every rif part solid is a union of axis-aligned boxes (a board with mortises, laps and tenons
/// cut or added). read_stl_solid turns a part STL (ASCII or binary, mm) into that union exactly,
/// as disjoint integer boxes in micrometres: vertex coordinates are rounded to whole
/// micrometres; every facet must lie in a plane x = c, y = c or z = c; the distinct vertex
/// coordinates per axis make a grid whose cells are each wholly inside or outside; each cell is
/// classified by the parity of a ray along +x from a point of the cell chosen off every
/// triangle edge; inside cells are merged into boxes. Closedness (every edge shared by exactly
/// two triangles, in opposite directions) and the mesh's signed volume are checked against the
/// boxes as sanity checks.
///
/// ## What is checked, per design
///
/// World boxes are R * local + t for each placement (R a signed permutation with determinant
/// +1). Two boxes *meet* when their intersection is thicker than `tolerance` on all three axes.
///
/// 1. **Overlaps.** No two placed solids meet (the pair and the overlap volume are reported).
/// 2. **Blocking, keys, interlocking** (DESIGN.md section 4) from geometry alone: a -> b in G(d)
///    when a box of a, swept along d by `delta`, meets a box of b. A key is a part with no
///    outgoing edge in some G(d). The design is interlocking with keys K when K is not empty and,
///    in every G(d), every non-key reaches every other non-key. The keys found must equal the
///    keys result.json claims, and the verdict must equal the claimed one (`"interlocking"` in
///    the design when present, otherwise true); the verdict with the claimed keys is reported too.
/// 3. **Disassembly.** Every step of the claimed sequence moves its group along its direction
///    to infinity (or by `distance` mm when a step gives one) without its swept boxes meeting
///    any box of a part still in place; afterwards at most one part remains.
///
/// ```cpp
/// rif::GeometricReport r = rif::check_output_dir("OUT", {.clearance_mm = 0.2});
/// std::cout << rif::to_text(r);
/// return r.ok ? 0 : 1;
/// ```

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/rotation.hpp"

namespace rif {

/// A volume in cubic micrometres, exact (a 128-bit integer, a GCC/Clang extension; `__extension__`
/// keeps -Wpedantic quiet about it).
__extension__ typedef __int128 VolumeUm3;

/// Unreadable or malformed input (a missing file, a broken STL, a result.json without
/// placements...). `what()` is "file: reason"; the command line maps it to exit code 2.
class GeometricInputError : public std::runtime_error {
 public:
  /// An error about `file` (as given, e.g. "OUT/parts/P1.stl") for `reason` (one sentence).
  GeometricInputError(std::string file, std::string reason);
  /// The offending file.
  const std::string& file() const { return file_; }
  /// What is wrong with it.
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string reason_;
};

/// A part solid recovered from an STL file.
struct StlSolid {
  /// The file read.
  std::string file;
  /// True for a binary STL, false for ASCII.
  bool binary = false;
  /// Triangles in the file.
  std::size_t triangles = 0;
  /// Triangles of zero area (after rounding to micrometres), ignored.
  std::size_t degenerate_triangles = 0;
  /// The solid as proper boxes with pairwise disjoint interiors, micrometres, the file's frame.
  std::vector<Box> boxes;
  /// Sum of the boxes' volumes, cubic micrometres.
  VolumeUm3 box_volume = 0;
  /// Six times the signed volume enclosed by the triangles (exact), cubic micrometres.
  VolumeUm3 signed_volume_x6 = 0;
  /// Every edge is shared by exactly two triangles, which use it in opposite directions.
  bool closed = false;
  /// The signed volume equals the boxes' volume (false for an inside-out or broken mesh).
  bool volume_matches = false;
  /// Sanity findings, one sentence each (open edges, degenerate triangles, volume mismatch).
  std::vector<std::string> messages;
};

/// Reads a part STL (ASCII or binary, mm) and recovers its boxes. Throws GeometricInputError
/// naming `path` for a file that cannot be read, is not an STL, has a non-finite coordinate, a
/// facet that does not lie in an axis-aligned plane, or a surface that a ray crosses an odd
/// number of times (so that no solid is defined).
StlSolid read_stl_solid(const std::string& path);

/// The same from the file's bytes; `name` is used in messages.
StlSolid parse_stl_solid(const std::string& bytes, const std::string& name);

/// Options of check_output_dir.
struct GeometricCheckOptions {
  /// Clearance per side that the exporter leaves in pockets, mm. Gaps up to twice this still
  /// count as contact for blocking (a tenon pushed to one side of its mortise).
  double clearance_mm = 0.2;
  /// Intersections no thicker than this (micrometres) on some axis count as touching, not
  /// overlapping: room for the rounding of mesh coordinates to whole micrometres.
  Length tolerance = 1;
  /// The small move that decides blocking, micrometres; 0 means 2 * clearance + tolerance + 1.
  Length delta = 0;
  /// Also count a part mesh that is not closed and manifold (see StlSolid::closed) as a failure.
  /// Off by default: the edge check is a sanity message, since a solid written as several
  /// touching closed shells is still the right solid. A mesh whose signed volume does not match
  /// its solid (inside out, or a hole) always fails.
  bool require_closed_meshes = false;
};

/// The delta check_output_dir uses with these options, micrometres.
Length blocking_delta(const GeometricCheckOptions& options);

/// One part mesh as read.
struct PartMeshReport {
  /// The part id in result.json ("P1").
  std::string part;
  /// The file, relative to OUT ("parts/P1.stl").
  std::string file;
  /// The recovered solid.
  StlSolid solid;
  /// False when the mesh's signed volume does not match its solid, or (with
  /// require_closed_meshes) when it is not closed.
  bool ok = true;
};

/// Two placed solids that overlap.
struct OverlapReport {
  /// Placement labels ("P2", "P2#2").
  std::string a, b;
  /// Total overlap volume, cubic micrometres.
  VolumeUm3 volume = 0;
  /// The bounding box of the overlap, world micrometres.
  Box region;
};

/// One claimed disassembly step.
struct StepReport {
  /// The moving placements.
  std::vector<std::string> parts;
  /// World direction.
  Direction direction = Direction::PosZ;
  /// Distance in micrometres; empty for removal to infinity.
  std::optional<Length> distance;
  /// Free of collisions along the whole path.
  bool ok = false;
  /// Why not (empty when ok).
  std::string problem;
};

/// The verdict on one design.
struct DesignGeometricReport {
  /// Design name.
  std::string name;
  /// Placement labels, in placement order: the part id, "#n" added for its n-th placement
  /// (n >= 2), or the placement's "instance" when it is a string.
  std::vector<std::string> placements;
  /// Pairs of placed solids overlapping with positive volume.
  std::vector<OverlapReport> overlaps;
  /// Blocking edges recomputed from geometry, per direction index: (a, b) placement indices.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> blocking;
  /// Keys found from geometry, sorted by placement index.
  std::vector<std::string> keys_found;
  /// For each key found, the directions along which it moves alone ("+z", ...).
  std::vector<std::vector<Direction>> key_directions;
  /// Keys result.json claims, in its order.
  std::vector<std::string> keys_claimed;
  /// keys_found == keys_claimed as sets.
  bool keys_match = false;
  /// Interlocking with the keys found (false when there are none).
  bool interlocking = false;
  /// Interlocking with the keys claimed (false when none are claimed).
  bool interlocking_with_claimed_keys = false;
  /// The verdict result.json claims (its "interlocking" when present, otherwise true).
  bool interlocking_claimed = true;
  /// The claimed disassembly steps, in order, checked up to the first failure.
  std::vector<StepReport> steps;
  /// Steps in the claimed sequence.
  std::size_t steps_total = 0;
  /// Steps checked and found free (those before the first failure).
  std::size_t steps_checked = 0;
  /// Index (0-based) of the first failing step, if any.
  std::optional<std::size_t> first_failing_step;
  /// Placements left after the steps that were checked.
  std::vector<std::string> remaining;
  /// Every check passed.
  bool ok = false;
  /// One sentence per finding, failures first explained, e.g. "P1 and P2 overlap by 64 mm^3".
  std::vector<std::string> messages;
};

/// Everything check_output_dir found.
struct GeometricReport {
  /// The OUT directory checked.
  std::string out_dir;
  /// The blocking delta used, micrometres.
  Length delta = 0;
  /// The touching tolerance used, micrometres.
  Length tolerance = 0;
  /// Every part mesh read, in result.json's part order.
  std::vector<PartMeshReport> parts;
  /// Every design, in result.json's order.
  std::vector<DesignGeometricReport> designs;
  /// Wall-clock seconds of the whole check (reading included).
  double seconds = 0;
  /// Every part mesh and every design passed.
  bool ok = false;
};

/// One placement of a part in a design, as check_geometry takes it.
struct GeometricPlacement {
  /// Index into GeometricInput::parts.
  std::size_t part = 0;
  /// Its label in messages ("P2", "P2#2").
  std::string label;
  /// World pose of the part's frame.
  Transform pose;
};

/// One claimed disassembly step: placement indices moved together along a direction.
struct GeometricStep {
  /// The moving placements (indices into GeometricDesign::placements).
  std::vector<std::size_t> parts;
  /// World direction.
  Direction direction = Direction::PosZ;
  /// Distance in micrometres; empty for removal to infinity.
  std::optional<Length> distance;
};

/// One design with what is claimed about it.
struct GeometricDesign {
  /// Design name.
  std::string name;
  /// Its placements.
  std::vector<GeometricPlacement> placements;
  /// Claimed keys (placement indices, no repeats).
  std::vector<std::size_t> keys;
  /// Claimed verdict.
  bool interlocking = true;
  /// A disassembly sequence is claimed (possibly empty for a one-part design).
  bool has_steps = false;
  /// The claimed disassembly.
  std::vector<GeometricStep> steps;
};

/// Everything check_geometry judges: part solids (boxes in each part's frame) and designs.
struct GeometricInput {
  /// The part solids, each with its id and where it came from.
  std::vector<PartMeshReport> parts;
  /// The designs.
  std::vector<GeometricDesign> designs;
};

/// The checks of check_output_dir (overlaps, blocking, keys, interlocking, disassembly) on
/// solids already in memory: check_output_dir reads the files and calls this, and a planner
/// can judge the solids it would write before writing anything (the same code decides both).
/// GeometricReport::out_dir is left empty. Throws GeometricInputError for a bad clearance or a
/// placement, key or step that names no part.
GeometricReport check_geometry(const GeometricInput& input, const GeometricCheckOptions& options = {});

/// Checks OUT/result.json against OUT/parts/*.stl (each part's "mesh" in result.json, or
/// parts/<id>.stl when it has none). Throws GeometricInputError for unreadable or malformed
/// input; a failed check is not an exception but `ok == false` with messages.
GeometricReport check_output_dir(const std::string& out_dir, const GeometricCheckOptions& options = {});

/// Human-readable report, several lines, ending in a newline; the last line is the verdict.
std::string to_text(const GeometricReport& report);

/// The report as JSON, keys in this order: { "out", "ok", "delta_mm", "tolerance_mm", "seconds",
/// "parts": [ { "id", "file", "format" ("binary" | "ascii"), "triangles", "boxes", "volume_mm3",
/// "closed", "ok", "messages" } ], "designs": [ { "name", "ok", "parts" (placement labels),
/// "overlaps": [ { "a", "b", "volume_mm3", "region" } ], "keys_found", "key_directions"
/// ({ key: ["+z", ...] }), "keys_claimed", "keys_match", "interlocking", "interlocking_claimed",
/// "interlocking_with_claimed_keys", "disassembly": { "steps", "checked", "first_failing_step"
/// (0-based or null), "remaining", "moves": [ { "parts", "direction", "distance", "ok",
/// "problem" (only when not ok) } ] }, "messages" } ] }. Volumes in mm^3, lengths in mm.
nlohmann::ordered_json to_json(const GeometricReport& report);

}  // namespace rif
