#include "rif/io/units.hpp"

#include <string>

namespace rif::io {

// Micrometres per unit; the same four units as the experiment file accepts.
std::optional<Length> micrometres_per(const std::string& units) {
  if (units == "mm") return 1'000;
  if (units == "cm") return 10'000;
  if (units == "m") return 1'000'000;
  if (units == "in") return 25'400;
  return std::nullopt;
}






// Parses a YAML core-schema decimal ("12", "-0.5", ".5", "1.25e1") as an exact decimal and
// converts it to micrometres. Going through double would make 0.1 mm a matter of rounding;
// here a value either is a whole number of micrometres or is rejected, so contacts, which are
// decided by equal coordinates, never depend on floating point.
LengthParse parse_length(std::string_view text, Length per_unit, Length& out) {
  __extension__ typedef unsigned __int128 Wide;
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string digits;
  int fraction_digits = 0;
  bool any_digit = false;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
    digits += text[i++];
    any_digit = true;
  }
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
      digits += text[i++];
      ++fraction_digits;
      any_digit = true;
    }
  }
  if (!any_digit) return LengthParse::NotNumber;
  long long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exponent_negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) exponent_negative = text[i++] == '-';
    bool exponent_digit = false;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
      // Saturate: an exponent beyond this is absurd either way and is judged below.
      if (exponent < 100'000) exponent = exponent * 10 + (text[i] - '0');
      ++i;
      exponent_digit = true;
    }
    if (!exponent_digit) return LengthParse::NotNumber;
    if (exponent_negative) exponent = -exponent;
  }
  if (i != text.size()) return LengthParse::NotNumber;

  // value = digits * 10^power10 (units); drop zeros that carry no information.
  long long power10 = exponent - fraction_digits;
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) {
    out = 0;
    return LengthParse::Ok;
  }
  digits.erase(0, first);
  while (digits.back() == '0') {
    digits.pop_back();
    ++power10;
  }
  // More than 30 significant digits cannot be a whole number of micrometres within kMaxLength
  // (the unit factors bring at most 10^6); tell "too large" from "too fine" by magnitude.
  if (digits.size() > 30) {
    const long long magnitude = static_cast<long long>(digits.size()) - 1 + power10 + 6;
    return magnitude >= 15 ? LengthParse::TooLarge : LengthParse::NotWhole;
  }
  Wide value = 0;
  for (char c : digits) value = value * 10 + static_cast<Wide>(c - '0');
  value *= static_cast<Wide>(per_unit);  // < 10^30 * 10^6, well inside 128 bits
  const Wide max = static_cast<Wide>(kMaxLength);
  if (power10 >= 0) {
    for (long long k = 0; k < power10; ++k) {
      value *= 10;
      if (value > max) return LengthParse::TooLarge;
    }
  } else {
    // 10^38 is the largest power of ten in 128 bits; value is below it, so a larger divisor
    // leaves a fraction.
    if (power10 < -38) return LengthParse::NotWhole;
    Wide divisor = 1;
    for (long long k = 0; k < -power10; ++k) divisor *= 10;
    if (value % divisor != 0) return LengthParse::NotWhole;
    value /= divisor;
  }
  if (value > max) return LengthParse::TooLarge;
  out = negative ? -static_cast<Length>(value) : static_cast<Length>(value);
  return LengthParse::Ok;
}

}  // namespace rif::io
