#pragma once
/// @file Units and exact lengths. Every reader of lengths written by people (YAML files) goes
/// through parse_length, so that "same dimensions" and "in contact" never depend on rounding.

#include <optional>
#include <string>
#include <string_view>

#include "rif/geometry/vec.hpp"

namespace rif::io {

/// Micrometres per unit for the units files may use: "mm", "cm", "m", "in"; nullopt otherwise.
std::optional<Length> micrometres_per(const std::string& units);

/// Lengths are limited to 1000 km, far beyond furniture, so that sums of a few never overflow.
inline constexpr Length kMaxLength = 1'000'000'000'000'000;

/// Outcome of parse_length.
enum class LengthParse {
  Ok,         ///< parsed; the value is a whole number of micrometres
  NotNumber,  ///< not a YAML core-schema decimal
  NotWhole,   ///< a number, but not a whole number of micrometres in that unit
  TooLarge,   ///< beyond kMaxLength
};

/// Parses a YAML core-schema decimal ("12", "-0.5", ".5", "1.25e1") as an exact decimal in a
/// unit of `per_unit` micrometres and stores it in `out` (micrometres).
LengthParse parse_length(std::string_view text, Length per_unit, Length& out);

}  // namespace rif::io
