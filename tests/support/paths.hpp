#pragma once
/// @file Where tests find the source tree, the build tree and the rif command line.

#include <string>

namespace rif::test {

/// The repository root (absolute).
std::string source_dir();
/// A path below the repository root, e.g. source_path("tests/data/x.puz").
std::string source_path(const std::string& relative);
/// The build tree root (absolute).
std::string binary_dir();
/// A fresh, empty scratch folder below the build tree, unique per call.
std::string scratch_dir(const std::string& tag);

}  // namespace rif::test
