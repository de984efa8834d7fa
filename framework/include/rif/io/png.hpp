#pragma once
/// @file PNG files (libpng): 8-bit RGB pictures in and out, for the rendered pictures
/// (rif/render/raster.hpp) and the tests that read them back.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rif::io {

/// An 8-bit RGB picture, rows from the top, 3 bytes per pixel.
struct RgbPicture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

/// The PNG file of a `width` x `height` RGB picture (`rgb`: 3 bytes a pixel, rows from the
/// top). Throws std::invalid_argument when `rgb` has the wrong size, std::runtime_error when
/// libpng fails.
std::string png_bytes(int width, int height, std::span<const std::uint8_t> rgb);

/// A PNG file's picture as 8-bit RGB (grey, palette and alpha are converted; alpha dropped).
/// Throws std::runtime_error naming `what` when `bytes` is not a PNG libpng can read.
RgbPicture decode_png(std::string_view bytes, const std::string& what = "PNG data");

}  // namespace rif::io
