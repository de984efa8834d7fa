#pragma once
/// @file Writing output files so that nothing is ever half-written.

#include <string>

namespace rif::io {

/// Writes `text` to `path` through a temporary file beside it, then renames it into place (one
/// step on POSIX file systems: readers see the old file or the new one, never a mixture).
/// Creates missing parent folders. Throws std::runtime_error naming the file on failure, and
/// leaves no temporary file behind.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace rif::io
