#pragma once
/// @file Reading and writing `.puz` voxel assemblies (DESIGN.md section 5).
///
/// A `.puz` file holds whitespace-separated integers: Nx Ny Nz, then Nz blocks of Ny rows of Nx
/// integers (x fastest, then y, then z); 0 is an empty cell, a positive integer a part id. Text
/// from '#' to the end of a line is a comment.

#include <string>

#include "rif/analysis/voxel.hpp"

namespace rif::io {

/// Parses .puz text. `file` names the source in error messages. Throws config::ConfigError with
/// `file:line:col: message` for a bad token, a missing or extra value, or bad dimensions.
VoxelAssembly parse_puz(const std::string& text, const std::string& file);
/// Reads a .puz file (errors as parse_puz; a missing file too).
VoxelAssembly read_puz(const std::string& path);
/// The .puz text of an assembly, one z-block after another (labels are the part names).
std::string format_puz(const VoxelAssembly& assembly);

}  // namespace rif::io
