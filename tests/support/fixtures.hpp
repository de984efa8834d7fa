#pragma once
/// @file Small builders shared by tests: lengths in mm, boxes, cage designs, the built-in
/// plugin registry, whole-file reads.

#include <string>
#include <utility>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/model/cages.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::test {

/// Millimetres to integer micrometres (test fixtures use whole or half mm).
constexpr Length mm(double v) { return static_cast<Length>(v * 1000.0); }

/// The box [x0, x1] x [y0, y1] x [z0, z1] given in mm.
inline Box box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Box{{mm(x0), mm(y0), mm(z0)}, {mm(x1), mm(y1), mm(z1)}};
}

/// A design made of labelled cages (ids and contacts filled in); records a test failure when the
/// cages are not a valid design.
DesignCages design(const std::string& name, const std::vector<std::pair<std::string, Box>>& cages);

/// A registry holding every built-in plugin.
Registry builtin_registry();

/// The whole content of a file ("" when it cannot be read).
std::string read_text(const std::string& path);

}  // namespace rif::test
