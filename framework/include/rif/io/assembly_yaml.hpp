#pragma once
/// @file The joint-level assembly YAML read by `rif analyze` (schema in README.md):
///
/// ```yaml
/// name: three_part_lig          # optional, default: the file name without extension
/// units: mm                     # mm (default), cm, m or in; lengths become integer micrometres
/// parts:                        # required, at least one
///   - { name: K, box: [[0, 0, 0], [10, 10, 10]] }          # min and max corners, or
///   - { name: A, min: [10, 0, 0], size: [10, 10, 10] }     # min corner and size
/// joints:                       # optional
///   - { a: K, b: A, free: +z }  # relative to b, part a can move only along `free`
/// keys: [K]                     # optional: the keys a planner claims; checked, not assumed
/// ```
/// Face contacts are found from the boxes; parts may touch but not overlap.

#include <string>

#include "rif/model/model.hpp"

namespace rif::io {

/// Reads an assembly YAML file. Throws config::ConfigError with every problem found, each as
/// `file:line:col: path: message` (unknown keys, wrong types, unknown part names, overlapping
/// parts, joints between parts that do not touch, ...).
Assembly read_assembly_yaml(const std::string& path);

/// Converts a length in `units` to integer micrometres; nullopt when the unit is unknown or the
/// value is not a whole number of micrometres.
std::optional<Length> to_micrometres(double value, const std::string& units);

}  // namespace rif::io
