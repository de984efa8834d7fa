#include "rif/io/puz.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "rif/config/diagnostics.hpp"

namespace rif::io {
namespace {

struct Token {
  long long value;
  int line;
  int column;
};

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& message) {
  config::Diagnostics diags;
  diags.error({file, line, column}, "", message);
  diags.throw_if_any();
  throw std::logic_error("unreachable");
}

}  // namespace

VoxelAssembly parse_puz(const std::string& text, const std::string& file) {
  std::vector<Token> tokens;
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') { ++line; column = 1; ++i; continue; }
    if (c == ' ' || c == '\t' || c == '\r' || c == ',') { ++column; ++i; continue; }
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '#' && text[j] != ',') ++j;
    const std::string_view word(text.data() + i, j - i);
    long long value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size()) {
      fail(file, line, column, "expected an integer, found '" + std::string(word) + "'");
    }
    tokens.push_back({value, line, column});
    column += static_cast<int>(j - i);
    i = j;
  }
  if (tokens.size() < 3) fail(file, line, column, "expected the grid size Nx Ny Nz");
  for (int k = 0; k < 3; ++k) {
    if (tokens[k].value <= 0 || tokens[k].value > 4096) {
      fail(file, tokens[k].line, tokens[k].column,
           "grid size must be between 1 and 4096, got " + std::to_string(tokens[k].value));
    }
  }
  const long long nx = tokens[0].value, ny = tokens[1].value, nz = tokens[2].value;
  const long long cells = nx * ny * nz;
  if (cells > 64LL * 1024 * 1024) fail(file, tokens[0].line, tokens[0].column, "grid of " + std::to_string(cells) + " cells is too large");
  const long long given = static_cast<long long>(tokens.size()) - 3;
  if (given < cells) {
    fail(file, line, column, "the " + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz) +
                                 " grid needs " + std::to_string(cells) + " cells, found " + std::to_string(given));
  }
  if (given > cells) {
    const Token& extra = tokens[static_cast<std::size_t>(3 + cells)];
    fail(file, extra.line, extra.column,
         "extra value after the " + std::to_string(cells) + " cells of the grid");
  }
  std::vector<int> labels(static_cast<std::size_t>(cells));
  for (long long k = 0; k < cells; ++k) {
    const Token& t = tokens[static_cast<std::size_t>(3 + k)];
    if (t.value < 0 || t.value > 1'000'000) {
      fail(file, t.line, t.column, "cell value must be 0 (empty) or a positive part id, got " + std::to_string(t.value));
    }
    labels[static_cast<std::size_t>(k)] = static_cast<int>(t.value);
  }
  try {
    return VoxelAssembly::from_labels(static_cast<int>(nx), static_cast<int>(ny), static_cast<int>(nz), labels);
  } catch (const std::invalid_argument& e) {
    fail(file, tokens[0].line, tokens[0].column, e.what());
  }
}

VoxelAssembly read_puz(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_puz(ss.str(), path);
}

std::string format_puz(const VoxelAssembly& v) {
  std::ostringstream out;
  out << v.nx() << ' ' << v.ny() << ' ' << v.nz() << '\n';
  for (int z = 0; z < v.nz(); ++z) {
    for (int y = 0; y < v.ny(); ++y) {
      for (int x = 0; x < v.nx(); ++x) {
        const int p = v.at(x, y, z);
        out << (x ? " " : "") << (p < 0 ? std::string("0") : v.name(static_cast<std::size_t>(p)));
      }
      out << '\n';
    }
    if (z + 1 < v.nz()) out << '\n';
  }
  return out.str();
}

}  // namespace rif::io
