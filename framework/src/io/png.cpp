#include "rif/io/png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

namespace rif::io {

namespace {

// libpng's way out of an error: the message is kept and control jumps back to the setjmp in
// png_bytes / decode_png (no C++ exception crosses libpng's C frames; the frames it jumps over
// hold nothing that needs destroying).
[[noreturn]] void png_fail(png_structp png, png_const_charp message) {
  char* keep = static_cast<char*>(png_get_error_ptr(png));
  std::strncpy(keep, message, 199);
  keep[199] = '\0';
  png_longjmp(png, 1);
}

void png_warn(png_structp, png_const_charp) {}

struct Writer {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Writer() { png_destroy_write_struct(&png, &info); }
};

struct Reader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~Reader() { png_destroy_read_struct(&png, &info, nullptr); }
};

struct Input {
  std::string_view bytes;
  std::size_t at = 0;
};

}  // namespace

std::string png_bytes(int width, int height, std::span<const std::uint8_t> rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    throw std::invalid_argument("png_bytes: the pixels do not match the picture's size");
  Writer w;
  char error[200] = "";
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, png_fail, png_warn);
  if (!w.png) throw std::runtime_error("libpng: cannot make a write struct");
  w.info = png_create_info_struct(w.png);
  if (!w.info) throw std::runtime_error("libpng: cannot make an info struct");
  std::string out;
  if (setjmp(png_jmpbuf(w.png))) throw std::runtime_error(std::string("libpng: ") + error);
  png_set_write_fn(
      w.png, &out,
      [](png_structp p, png_bytep data, png_size_t size) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), size);
      },
      [](png_structp) {});
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(w.png, 9);
  png_write_info(w.png, w.info);
  for (int y = 0; y < height; ++y)
    png_write_row(w.png, const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width) * 3));
  png_write_end(w.png, nullptr);
  return out;
}

RgbPicture decode_png(std::string_view bytes, const std::string& what) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw std::runtime_error(what + ": not a PNG file");
  Reader r;
  char error[200] = "";
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, png_fail, png_warn);
  if (!r.png) throw std::runtime_error("libpng: cannot make a read struct");
  r.info = png_create_info_struct(r.png);
  if (!r.info) throw std::runtime_error("libpng: cannot make an info struct");
  Input in{bytes};
  RgbPicture out;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(r.png))) throw std::runtime_error(what + ": libpng: " + error);
  {
    png_set_read_fn(r.png, &in, [](png_structp p, png_bytep data, png_size_t size) {
      Input& src = *static_cast<Input*>(png_get_io_ptr(p));
      if (src.at + size > src.bytes.size()) png_error(p, "the file ends early");
      std::memcpy(data, src.bytes.data() + src.at, size);
      src.at += size;
    });
    png_set_user_limits(r.png, 16384, 16384);  // no picture rif reads is larger
    png_read_info(r.png, r.info);
    png_set_expand(r.png);
    png_set_strip_16(r.png);
    png_set_strip_alpha(r.png);
    png_set_gray_to_rgb(r.png);
    png_read_update_info(r.png, r.info);
    out.width = static_cast<int>(png_get_image_width(r.png, r.info));
    out.height = static_cast<int>(png_get_image_height(r.png, r.info));
    if (png_get_rowbytes(r.png, r.info) != static_cast<std::size_t>(out.width) * 3)
      png_error(r.png, "unexpected row size");
    out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
    rows.resize(static_cast<std::size_t>(out.height));
    for (int y = 0; y < out.height; ++y) rows[static_cast<std::size_t>(y)] = out.rgb.data() + static_cast<std::size_t>(y) * out.width * 3;
    png_read_image(r.png, rows.data());
    png_read_end(r.png, nullptr);
  }
  return out;
}

}  // namespace rif::io
