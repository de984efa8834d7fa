#pragma once
/// @file Writing triangle meshes as STL (binary or ASCII) and OBJ with a material library, in
/// millimetres. Meshes come in rif's units (micrometres, rif::kUnitsPerMm per mm) and are scaled
/// on the way out. The functions return the file's bytes; write them with
/// rif::io::write_file_atomically so that no reader sees half a file.
///
/// ```cpp
/// rif::io::write_file_atomically("out/parts/P1.stl", rif::io::stl_binary(mesh, "rif part P1"));
/// std::vector<rif::io::ObjObject> objects = {{"P1", "part_P1", &mesh1}, {"P2", "part_P2", &mesh2}};
/// rif::io::write_file_atomically("out/a/assembly.obj", rif::io::obj_text(objects, "assembly.mtl"));
/// ```

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "rif/geometry/mesh_query.hpp"

namespace rif::io {

/// A binary STL: an 80-byte header (`header`, cut or padded with spaces), the triangle count
/// (uint32, little-endian), then per triangle its unit normal and three corners as
/// little-endian float32 in mm, and a zero attribute word. Triangles with an index out of range
/// are skipped; a degenerate triangle gets the normal (0, 0, 0).
std::string stl_binary(const TriangleMesh& mesh_units, std::string_view header);

/// An ASCII STL (`solid <name>` ... `endsolid <name>`), coordinates in mm with up to 6 decimals
/// (1 nm, exact for micrometre coordinates). Whitespace in `name` becomes '_'.
std::string stl_ascii(const TriangleMesh& mesh_units, std::string_view name);

/// One object of an OBJ file.
struct ObjObject {
  /// The object's name (`o <name>`); whitespace and '#' become '_'.
  std::string name;
  /// Its material in the library (`usemtl <material>`); empty for none.
  std::string material;
  /// Its triangles (units); not owned.
  const TriangleMesh* mesh = nullptr;
};

/// One material of an MTL file.
struct ObjMaterial {
  /// Its name (`newmtl <name>`).
  std::string name;
  /// Diffuse colour, each channel in [0, 1].
  std::array<double, 3> diffuse{0.8, 0.8, 0.8};
};

/// An OBJ with one `o` per object, in order: its vertices (mm, exact decimals), then its faces
/// (1-based indices counting across objects, counter-clockwise seen from outside). `mtllib`
/// names the material library (omitted when empty). A header comment names the writer.
std::string obj_text(std::span<const ObjObject> objects, std::string_view mtllib);

/// An MTL file with the materials (`newmtl`, `Kd`, and a neutral `Ka`, `Ks`, `d 1`, `illum 1`).
std::string mtl_text(std::span<const ObjMaterial> materials);

/// A distinct, stable colour for the i-th thing of a set (golden-angle hues, saturation and
/// value fixed), so that the same part has the same colour in every file.
std::array<double, 3> palette_colour(std::size_t i);

/// A length in units as mm text, exact for integer units ("12.5", "-0.001", "40").
std::string mm_text(double units);

}  // namespace rif::io
