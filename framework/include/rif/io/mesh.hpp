#pragma once
/// @file Reading design meshes (OBJ, OFF, STL ASCII and binary, PLY) into a checked, repaired
/// rif::TriangleMesh in millimetres. OpenMesh parses the files (inside mesh.cpp only); the checks
/// and repairs below are rif's own, so that every bad mesh gets one clear message rather than a
/// reader's complaint or, worse, a fitter's silent nonsense.
///
/// ```cpp
/// rif::io::MeshReadResult r = rif::io::read_mesh("configs/designs/chair.obj", "mm");
/// for (const std::string& w : r.warnings) std::cerr << "warning: " << w << "\n";
/// rif::MeshQuery q(r.mesh);
/// ```
///
/// ## Policy
///
/// A design mesh must be one closed, manifold, consistently oriented solid of furniture size.
/// read_mesh either returns such a mesh (outward-facing, in mm) with a warning for every repair
/// it made, or throws rif::config::ConfigError whose diagnostics name the file (Diagnostic::mark
/// .file is the mesh path, no line) and say what is wrong, with numbers. It never crashes on bad
/// input. Steps, in order:
///
/// 1. **File.** A missing file, an extension other than .obj .off .stl .ply (any case), an
///    empty file, a file the reader cannot parse, or one with no faces at all: error, and
///    nothing else is checked. Before OpenMesh sees a file it is looked over, because its
///    readers trust their input: a PLY header must end (`end_header`) and its element counts,
///    like an OFF header's, must fit in the file; OFF must be ASCII with three coordinates
///    (comments are allowed: they are removed first); every OBJ `v` line must hold three
///    numbers (the OBJ reader would skip one silently and shift every later index). Polygons
///    with more than three corners are split into a fan of triangles (meant for convex polygons,
///    which is what exporters write). A face naming a vertex that does not exist is an error.
/// 2. **Numbers.** Any NaN or infinite coordinate: error, naming the first such vertex (and
///    for text formats its line). Then the coordinates are scaled by the unit (`units` = mm,
///    cm, m or in) to mm.
/// 3. **Repairs** (each reported once as a warning with a count):
///    - vertices at exactly the same position are merged (STL stores each corner separately, so
///      its reader merges them before rif sees them: no warning for STL);
///    - vertices no triangle uses are dropped;
///    - degenerate triangles are removed: two corners the same, or zero area (all three corners
///      on a line, judged exactly with |(b - a) x (c - a)| = 0 in doubles); OBJ faces that the
///      reader drops for repeated corners count too;
///    - triangles facing against their neighbours are flipped to agree with the majority of
///      their component ("inconsistent orientation fixed");
///    - a mesh whose signed volume is negative (facing inwards) is flipped as a whole.
/// 4. **Checks** (every failing one reported, in this order):
///    - size: the bounding box's largest side must be at least MeshReadOptions::min_size_mm and
///      at most max_size_mm; otherwise the message gives the size, says the units are probably
///      wrong and which unit would give a plausible size (largest side 100 mm to 10 m);
///    - open: edges used by only one triangle ("N boundary edges in M holes", with the position
///      of one), which is also what a degenerate triangle removed from a crack leaves;
///    - non-manifold edges: edges used by three or more triangles (with the position of one);
///    - non-manifold vertices: where the triangles around a vertex form two or more separate fans
///      (two solids touching at a corner);
///    - components: more than one edge-connected piece ("3 separate components with 1200, 12
///      and 12 triangles"); a design is one solid, and loose pieces or hidden inner shells are
///      mistakes in the model;
///    - orientation: a component that cannot be oriented consistently (a Moebius-like surface),
///      or a closed mesh enclosing no volume.
///    The topological checks can be turned off one by one (MeshReadOptions), e.g. for a viewer
///    that shows whatever it gets; the fitters keep them all on.

#include <string>
#include <vector>

#include "rif/geometry/mesh_query.hpp"

namespace rif::io {

/// The mesh type read_mesh produces (see rif/geometry/mesh_query.hpp).
using TriangleMesh = rif::TriangleMesh;

/// What read_mesh checks and repairs (the defaults are the policy in the file comment).
struct MeshReadOptions {
  /// Merge vertices at exactly the same position (warning with the count).
  bool merge_duplicate_vertices = true;
  /// Remove triangles with two equal corners or zero area (warning with the count).
  bool remove_degenerate_triangles = true;
  /// Flip triangles to a consistent orientation and the whole mesh to face outwards (warnings).
  bool fix_orientation = true;
  /// Reject meshes with boundary edges (holes).
  bool require_closed = true;
  /// Reject non-manifold edges and vertices.
  bool require_manifold = true;
  /// Reject meshes made of more than one connected component.
  bool require_single_component = true;
  /// The smallest allowed largest side of the bounding box, in mm (after units).
  double min_size_mm = 1.0;
  /// The largest allowed largest side of the bounding box, in mm (after units): 100 m.
  double max_size_mm = 100'000.0;
};

/// A mesh that passed read_mesh.
struct MeshReadResult {
  /// The mesh, in mm, outward-facing, closed and manifold (as far as the options required).
  TriangleMesh mesh;
  /// One sentence per repair made, e.g. "merged 12 duplicate vertices".
  std::vector<std::string> warnings;
};

/// Reads the mesh file at `path` in `units` (mm, cm, m or in) and checks and repairs it as the
/// file comment describes. Throws rif::config::ConfigError listing every problem found (each
/// Diagnostic's mark names `path`); also for an unknown unit. May be called from several threads
/// (the OpenMesh readers, which share global state, run one at a time).
MeshReadResult read_mesh(const std::string& path, const std::string& units = "mm",
                         const MeshReadOptions& options = {});

/// The file extensions read_mesh accepts, lower case with the dot: .obj .off .ply .stl.
const std::vector<std::string>& mesh_extensions();

/// Millimetres per unit for "mm", "cm", "m", "in"; 0 for anything else.
double mm_per_unit(const std::string& units);

}  // namespace rif::io
