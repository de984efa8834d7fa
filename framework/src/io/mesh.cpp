// Mesh input (rif/io/mesh.hpp). OpenMesh only parses: its readers feed a raw importer that keeps
// the file's vertices and polygons exactly as written, with no topology of its own. OpenMesh's
// own mesh kernel would quietly drop or duplicate faces it cannot fit into a halfedge structure
// (a non-manifold edge becomes two boundary edges there), so every check below runs on the raw
// polygon soup, where a problem can still be named for what it is.

#include "rif/io/mesh.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "rif/config/diagnostics.hpp"

namespace rif::io {

namespace {

namespace fs = std::filesystem;
using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// Collects what a reader finds; everything but positions and face corners is ignored.
class RawImporter : public OpenMesh::IO::BaseImporter {
 public:
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<int>> faces;
  // At most this many vertices plus faces are kept; beyond it `overflow` is set (a reader fed a
  // lying header must not exhaust memory).
  std::size_t limit = SIZE_MAX;
  bool overflow = false;

  bool full() {
    if (points.size() + faces.size() < limit) return false;
    overflow = true;
    return true;
  }

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    if (full()) return VertexHandle();
    points.push_back({p[0], p[1], p[2]});
    return VertexHandle(static_cast<int>(points.size()) - 1);
  }
  // Readers that parse doubles (PLY with double properties) call this one: keep the digits.
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    if (full()) return VertexHandle();
    points.push_back({p[0], p[1], p[2]});
    return VertexHandle(static_cast<int>(points.size()) - 1);
  }
  VertexHandle add_vertex() override {
    if (full()) return VertexHandle();
    points.push_back({0, 0, 0});
    return VertexHandle(static_cast<int>(points.size()) - 1);
  }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(const VHandles& corners) override {
    if (full()) return FaceHandle();
    std::vector<int> f;
    f.reserve(corners.size());
    for (const VertexHandle& v : corners) f.push_back(v.idx());
    faces.push_back(std::move(f));
    return FaceHandle(static_cast<int>(faces.size()) - 1);
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void set_point(VertexHandle v, const OpenMesh::Vec3f& p) override {
    if (v.idx() >= 0 && static_cast<std::size_t>(v.idx()) < points.size()) {
      points[static_cast<std::size_t>(v.idx())] = {p[0], p[1], p[2]};
    }
  }
  std::size_t n_vertices() const override { return points.size(); }
  std::size_t n_faces() const override { return faces.size(); }
  std::size_t n_edges() const override { return 0; }

  // Attributes rif has no use for.
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// OpenMesh's reader registry and its log streams are process-wide and not thread-safe.
std::mutex& openmesh_mutex() {
  static std::mutex m;
  return m;
}

// Reads with OpenMesh, capturing what its readers print (they report parse errors on omerr)
// so that the text can go into rif's own message instead of appearing out of context.
// `text`, when given, is what the reader parses instead of the file (a cleaned-up copy).
bool read_raw(const std::string& path, const std::string* text, const std::string& ext, RawImporter& importer,
              std::string& reader_messages) {
  std::lock_guard<std::mutex> lock(openmesh_mutex());
  std::ostringstream captured;
  const bool err_to_cerr = ::omerr().disconnect(std::cerr);
  const bool log_to_cerr = ::omlog().disconnect(std::cerr);
  const bool log_to_clog = ::omlog().disconnect(std::clog);
  const bool out_to_cout = ::omout().disconnect(std::cout);
  ::omerr().connect(captured);
  bool ok = false;
  try {
    OpenMesh::IO::Options options;
    if (text) {
      std::istringstream in(*text);
      ok = OpenMesh::IO::IOManager().read(in, ext, importer, options);
    } else {
      ok = OpenMesh::IO::IOManager().read(path, importer, options);
    }
  } catch (const std::exception& e) {
    // A reader that throws (e.g. std::bad_alloc on an absurd element count in a header)
    // has still only failed to read.
    captured << e.what() << "\n";
    ok = false;
  }
  ::omerr().flush();
  ::omerr().disconnect(captured);
  // Put the streams back as they were: other code in the process may use OpenMesh too.
  if (err_to_cerr) ::omerr().connect(std::cerr);
  if (log_to_cerr) ::omlog().connect(std::cerr);
  if (log_to_clog) ::omlog().connect(std::clog);
  if (out_to_cout) ::omout().connect(std::cout);
  reader_messages = captured.str();
  return ok;
}


// Up to six significant digits, no trailing zeros: "430", "0.125", "1.5e+06".
std::string num(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string point(const std::array<double, 3>& p) { return "(" + num(p[0]) + ", " + num(p[1]) + ", " + num(p[2]) + ")"; }

std::string plural(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The reader's complaints, cleaned up to one line (empty when it said nothing).
std::string reader_lines(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  int kept = 0;
  while (std::getline(in, line) && kept < 3) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (line.empty()) continue;
    out += (out.empty() ? "" : "; ") + line;
    ++kept;
  }
  return out;
}

// The same as a parenthesised note for an error message.
std::string reader_note(const std::string& text) {
  const std::string lines = reader_lines(text);
  return lines.empty() ? "" : " (the reader said: " + lines + ")";
}

// ---- Prechecks. OpenMesh's readers trust their input: a PLY header without end_header makes
// the PLY reader loop forever, an OFF or PLY header announcing a billion vertices makes it try
// to read (and store) them, the OFF reader stops at comment lines, and the OBJ reader silently
// skips a vertex line it cannot parse, shifting every later index. The files are therefore
// looked at first, and only handed over when these cannot happen.

// The whitespace-separated tokens of `text` with '#' comments removed, with their lines.
struct Token {
  std::string text;
  int line = 0;
};

std::vector<Token> tokens_of(const std::string& text, std::size_t limit) {
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size() && out.size() < limit) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '#') ++j;
      out.push_back({text.substr(i, j - i), line});
      i = j;
    }
  }
  return out;
}

bool parse_count(const std::string& token, unsigned long long& out) {
  if (token.empty() || token.size() > 18) return false;
  for (char c : token) {
    if (c < '0' || c > '9') return false;
  }
  out = std::stoull(token);
  return true;
}

// ASCII OFF: checks the header and counts, and returns the text without comments (which the
// reader cannot skip). Empty error when fine.
std::string precheck_off(const std::string& bytes, std::string& cleaned) {
  const std::vector<Token> head = tokens_of(bytes, 4);
  if (head.empty()) return "an OFF file must start with OFF";
  const std::string& h = head[0].text;
  if (h.size() < 3 || h.compare(h.size() - 3, 3, "OFF") != 0) {
    if (h.find("OFF") != std::string::npos && h.find("BINARY") != std::string::npos) {
      return "binary OFF is not supported; write ASCII OFF, or OBJ, PLY or STL";
    }
    return "an OFF file must start with OFF (found '" + h.substr(0, 20) + "')";
  }
  if (head.size() >= 2 && head[1].text == "BINARY") return "binary OFF is not supported; write ASCII OFF, or OBJ, PLY or STL";
  if (h.find('n') != std::string::npos || h.find('4') != std::string::npos) {
    return "OFF variants with other than 3 dimensions (" + h + ") are not supported";
  }
  unsigned long long nv = 0, nf = 0, ne = 0;
  if (head.size() < 4 || !parse_count(head[1].text, nv) || !parse_count(head[2].text, nf) ||
      !parse_count(head[3].text, ne)) {
    return "the OFF header must give the numbers of vertices, faces and edges";
  }
  // Every vertex takes at least three numbers and every face at least four, each a character
  // and a separator.
  if (nv * 6 + nf * 8 > bytes.size()) {
    return "the OFF header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
           " faces, more than a file of " + std::to_string(bytes.size()) + " bytes can hold";
  }
  cleaned.clear();
  cleaned.reserve(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i] == '#') {
      while (i < bytes.size() && bytes[i] != '\n') ++i;
      if (i < bytes.size()) cleaned += '\n';
    } else {
      cleaned += bytes[i];
    }
  }
  // Non-finite coordinates: the reader would stop at them; report them as what they are.
  const std::vector<Token> all = tokens_of(cleaned, 4 + 3 * nv);
  for (std::size_t t = 4; t < all.size(); ++t) {
    const std::string& w = all[t].text;
    const std::string lw = lower(w);
    if (lw.find("nan") != std::string::npos || lw.find("inf") != std::string::npos) {
      return "vertex " + std::to_string((t - 4) / 3 + 1) + " has a non-finite coordinate '" + w + "' (line " +
             std::to_string(all[t].line) + ")";
    }
  }
  return "";
}

// PLY: the header must end, and its element counts must fit the file.
std::string precheck_ply(const std::string& bytes) {
  if (bytes.compare(0, 3, "ply") != 0) return "a PLY file must start with 'ply'";
  std::size_t end = std::string::npos;
  for (std::size_t pos = bytes.find("end_header"); pos != std::string::npos; pos = bytes.find("end_header", pos + 1)) {
    if (pos > 0 && (bytes[pos - 1] == '\n' || bytes[pos - 1] == '\r')) {
      end = pos;
      break;
    }
  }
  if (end == std::string::npos) return "the PLY header has no end_header line (truncated file?)";
  const std::size_t body_start = bytes.find('\n', end);
  const std::size_t body = body_start == std::string::npos ? 0 : bytes.size() - body_start - 1;
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  bool ascii = false, format = false;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string kind;
      words >> kind;
      format = true;
      ascii = kind == "ascii";
      if (!ascii && kind != "binary_little_endian" && kind != "binary_big_endian") {
        return "unknown PLY format '" + kind + "'";
      }
    } else if (keyword == "element") {
      std::string name, count_text;
      words >> name >> count_text;
      unsigned long long count = 0;
      if (!parse_count(count_text, count)) return "bad PLY element line '" + line + "'";
      // An ASCII element takes at least a character and a separator, a binary one a byte.
      if (count > (ascii ? body / 2 + 1 : body)) {
        return "the PLY header announces " + std::to_string(count) + " " + name + " elements, more than the " +
               std::to_string(body) + " bytes after it can hold";
      }
    }
  }
  if (!format) return "the PLY header has no format line";
  return "";
}

// OBJ: vertex lines must hold finite numbers, since the reader skips the ones it cannot parse.
// Returns the error, and counts the vertex lines.
std::string precheck_obj(const std::string& bytes, std::size_t& vertex_lines, std::size_t& face_lines) {
  vertex_lines = 0;
  face_lines = 0;
  std::size_t i = 0;
  int line = 0;
  while (i < bytes.size()) {
    std::size_t j = bytes.find('\n', i);
    if (j == std::string::npos) j = bytes.size();
    ++line;
    std::size_t k = i;
    while (k < j && (bytes[k] == ' ' || bytes[k] == '\t')) ++k;
    if (k + 1 < j && bytes[k] == 'f' && (bytes[k + 1] == ' ' || bytes[k + 1] == '\t')) ++face_lines;
    if (k + 1 < j && bytes[k] == 'v' && (bytes[k + 1] == ' ' || bytes[k + 1] == '\t')) {
      ++vertex_lines;
      const std::string rest = bytes.substr(k + 2, j - k - 2);
      const char* p = rest.c_str();
      for (int c = 0; c < 3; ++c) {
        char* after = nullptr;
        const double value = std::strtod(p, &after);
        if (after == p) {
          return "vertex " + std::to_string(vertex_lines) + " (line " + std::to_string(line) +
                 ") does not have three numbers";
        }
        if (!std::isfinite(value)) {
          std::string word(p, static_cast<std::size_t>(after - p));
          word.erase(0, word.find_first_not_of(" \t"));
          return "vertex " + std::to_string(vertex_lines) + " (line " + std::to_string(line) +
                 ") has a non-finite coordinate '" + word + "'";
        }
        p = after;
      }
    }
    i = j + 1;
  }
  return "";
}

// STL: coordinates must be finite (the reader merges corners in a map that NaN would corrupt).
std::string precheck_stl(const std::string& bytes) {
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count)) {
      for (std::uint32_t f = 0; f < count; ++f) {
        for (int c = 0; c < 9; ++c) {
          float value = 0;
          std::memcpy(&value, bytes.data() + 84 + 50 * static_cast<std::size_t>(f) + 12 + 4 * static_cast<std::size_t>(c), 4);
          if (!std::isfinite(value)) {
            return "vertex " + std::to_string(c / 3 + 1) + " of facet " + std::to_string(f + 1) +
                   " has a non-finite coordinate";
          }
        }
      }
      return "";
    }
  }
  const std::vector<Token> tokens = tokens_of(bytes, SIZE_MAX);
  for (std::size_t t = 0; t + 3 < tokens.size(); ++t) {
    if (tokens[t].text != "vertex") continue;
    for (std::size_t c = 1; c <= 3; ++c) {
      const std::string lw = lower(tokens[t + c].text);
      if (lw.find("nan") != std::string::npos || lw.find("inf") != std::string::npos) {
        return "vertex (line " + std::to_string(tokens[t].line) + ") has a non-finite coordinate '" +
               tokens[t + c].text + "'";
      }
    }
  }
  return "";
}

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

using Triangle = std::array<std::uint32_t, 3>;

// One use of an undirected edge by a triangle.
struct EdgeUse {
  std::uint32_t lo = 0, hi = 0;  // the endpoints, lo < hi
  std::uint32_t triangle = 0;
  bool forward = false;  // the triangle runs lo -> hi
};

// The groups of uses of the same edge, from uses sorted by (lo, hi).
template <class F>
void for_each_edge(const std::vector<EdgeUse>& uses, F&& f) {
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    f(i, j);
    i = j;
  }
}

// The units that would make a mesh whose largest side is `raw` file units plausible furniture.
std::string unit_suggestion(double raw, const std::string& units) {
  std::string out;
  for (const char* u : {"mm", "cm", "m", "in"}) {
    if (units == u) continue;
    const double size = raw * mm_per_unit(u);
    if (size >= 100.0 && size <= 10'000.0) {
      out += (out.empty() ? "" : "; ") + std::string("with units '") + u + "' it would be " + num(size) + " mm";
    }
  }
  return out.empty() ? "" : "; probably the wrong units: " + out;
}

class Reader {
 public:
  Reader(std::string path, std::string units, const MeshReadOptions& options)
      : path_(std::move(path)), units_(std::move(units)), options_(options) {}

  MeshReadResult read() {
    const double scale = mm_per_unit(units_);
    if (scale == 0) fail("unknown units '" + units_ + "'; expected one of mm, cm, m, in");
    load();
    check_numbers(scale);
    repair();
    check();
    diags_.throw_if_any();
    return MeshReadResult{std::move(mesh_), std::move(warnings_)};
  }

 private:
  [[noreturn]] void fail(const std::string& message) {
    error(message);
    diags_.throw_if_any();
    throw std::logic_error("unreachable");
  }
  void error(const std::string& message) { diags_.error(config::SourceMark{path_, 0, 0}, "", message); }

  void load() {
    std::error_code ec;
    if (!fs::exists(path_, ec)) fail("cannot open mesh file: no such file");
    if (!fs::is_regular_file(path_, ec)) fail("cannot open mesh file: not a regular file");
    const std::string ext = lower(fs::path(path_).extension().string());
    const auto& known = mesh_extensions();
    if (std::find(known.begin(), known.end(), ext) == known.end()) {
      fail("unsupported mesh format '" + (ext.empty() ? std::string("(no extension)") : ext) +
           "'; supported: .obj, .off, .stl (ASCII or binary), .ply");
    }
    std::string bytes;
    {
      std::ifstream in(path_, std::ios::binary);
      if (!in) fail("cannot open mesh file: not readable");
      std::ostringstream all;
      all << in.rdbuf();
      bytes = all.str();
    }
    if (bytes.empty()) fail("the mesh file is empty");
    const std::string format = ext.substr(1);
    std::string cleaned;
    const std::string* text = nullptr;
    std::size_t obj_vertices = 0, obj_faces = 0;
    std::string problem;
    if (ext == ".off") {
      problem = precheck_off(bytes, cleaned);
      text = &cleaned;
    } else if (ext == ".ply") {
      problem = precheck_ply(bytes);
    } else if (ext == ".obj") {
      problem = precheck_obj(bytes, obj_vertices, obj_faces);
    } else if (ext == ".stl") {
      problem = precheck_stl(bytes);
    }
    // Non-finite numbers are reported as such; anything else means the file is not what it claims.
    if (!problem.empty()) fail(problem.rfind("vertex ", 0) == 0 ? problem : "cannot read the mesh as " + format + ": " + problem);
    // A bound on what any reader may store: no element of any format takes less than a byte.
    raw_.limit = bytes.size();
    std::string said;
    if (!read_raw(path_, text, format, raw_, said)) fail("cannot read the mesh as " + format + reader_note(said));
    if (raw_.overflow) fail("cannot read the mesh as " + format + ": the reader produced more elements than the file can hold");
    if (ext == ".obj" && raw_.points.size() != obj_vertices) {
      fail("cannot read the mesh as obj: the reader kept " + std::to_string(raw_.points.size()) + " of the " +
           std::to_string(obj_vertices) + " vertex lines" + reader_note(said));
    }
    // The OBJ reader drops faces with repeated corners itself: count them as degenerate.
    if (ext == ".obj" && obj_faces > raw_.faces.size()) degenerate_ += obj_faces - raw_.faces.size();
    if (raw_.faces.empty()) {
      fail("the mesh has no faces (" + plural(raw_.points.size(), "vertex", "vertices") + " read)" + reader_note(said));
    }
    // Readers warn on recoverable oddities (e.g. a missing material file); pass them on.
    if (!said.empty()) warnings_.push_back("the " + format + " reader reported: " + reader_lines(said));
  }

  void check_numbers(double scale) {
    for (std::size_t i = 0; i < raw_.points.size(); ++i) {
      const auto& p = raw_.points[i];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
        fail("vertex " + std::to_string(i + 1) + " has a non-finite coordinate " + point(p));
      }
    }
    for (auto& p : raw_.points) {
      for (double& c : p) c *= scale;
    }
    // Triangulate: a fan from each polygon's first corner. Faces must name existing vertices.
    const std::size_t n = raw_.points.size();
    for (std::size_t f = 0; f < raw_.faces.size(); ++f) {
      const auto& face = raw_.faces[f];
      for (int v : face) {
        if (v < 0 || static_cast<std::size_t>(v) >= n) {
          fail("face " + std::to_string(f + 1) + " refers to vertex " + std::to_string(v + 1) + ", but the mesh has " +
               plural(n, "vertex", "vertices"));
        }
      }
      if (face.size() < 3) {
        ++degenerate_;  // a face with fewer than three corners has no area
        continue;
      }
      for (std::size_t k = 1; k + 1 < face.size(); ++k) {
        triangles_.push_back({static_cast<std::uint32_t>(face[0]), static_cast<std::uint32_t>(face[k]),
                              static_cast<std::uint32_t>(face[k + 1])});
      }
    }
  }

  void repair() {
    const auto& points = raw_.points;
    const std::size_t n = points.size();
    // Merge exact duplicates: sort the indices by position, map each to the first of its run.
    std::vector<std::uint32_t> rep(n);
    std::iota(rep.begin(), rep.end(), 0u);
    std::size_t merged = 0;
    if (options_.merge_duplicate_vertices) {
      std::vector<std::uint32_t> order(n);
      std::iota(order.begin(), order.end(), 0u);
      std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return points[a] != points[b] ? points[a] < points[b] : a < b;
      });
      for (std::size_t i = 1; i < n; ++i) {
        if (points[order[i]] == points[order[i - 1]]) {
          rep[order[i]] = rep[order[i - 1]];
          ++merged;
        }
      }
    }
    std::vector<bool> used_by_file(n, false);
    for (auto& t : triangles_) {
      for (auto& v : t) {
        v = rep[v];
        used_by_file[v] = true;
      }
    }
    std::size_t unused = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (rep[i] == i && !used_by_file[i]) ++unused;
    }

    // Degenerate triangles: repeated corners, or an exactly zero cross product.
    std::vector<Triangle> kept;
    kept.reserve(triangles_.size());
    for (const Triangle& t : triangles_) {
      bool degenerate = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
      if (!degenerate) {
        const auto& a = points[t[0]];
        const auto& b = points[t[1]];
        const auto& c = points[t[2]];
        const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
        const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
        degenerate = uy * vz - uz * vy == 0 && uz * vx - ux * vz == 0 && ux * vy - uy * vx == 0;
      }
      if (degenerate && options_.remove_degenerate_triangles) {
        ++degenerate_;
      } else {
        kept.push_back(t);
      }
    }
    if (kept.empty()) {
      fail("the mesh has no triangles with positive area (" + plural(raw_.faces.size(), "face", "faces") +
           " read, all degenerate)");
    }
    triangles_ = std::move(kept);

    // Compact: only vertices that triangles use, in first-use order of the original indices.
    std::vector<std::uint32_t> index(n, UINT32_MAX);
    for (const Triangle& t : triangles_) {
      for (std::uint32_t v : t) index[v] = 0;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (index[i] == 0) {
        index[i] = static_cast<std::uint32_t>(mesh_.vertices.size());
        mesh_.vertices.push_back(points[i]);
      }
    }
    for (Triangle& t : triangles_) {
      for (std::uint32_t& v : t) v = index[v];
    }
    mesh_.triangles = triangles_;

    if (merged > 0) warnings_.push_back("merged " + plural(merged, "duplicate vertex", "duplicate vertices") + " (same position)");
    if (unused > 0) warnings_.push_back("ignored " + plural(unused, "vertex", "vertices") + " that no face uses");
    if (degenerate_ > 0) {
      warnings_.push_back("removed " + plural(degenerate_, "degenerate triangle", "degenerate triangles") +
                          " (zero area or repeated corners)");
    }
  }

  void check() {
    const auto& v = mesh_.vertices;
    auto& tris = mesh_.triangles;

    // Size.
    const BoundsD b = mesh_bounds(mesh_);
    const double largest = std::max({b.extent(0), b.extent(1), b.extent(2)});
    const std::string size = num(b.extent(0)) + " x " + num(b.extent(1)) + " x " + num(b.extent(2)) + " mm";
    const double raw_largest = largest / mm_per_unit(units_);
    if (!std::isfinite(largest) || largest > options_.max_size_mm) {
      error("the mesh is " + size + " with units '" + units_ + "', larger than " + num(options_.max_size_mm / 1000) +
            " m" + unit_suggestion(raw_largest, units_));
    } else if (largest < options_.min_size_mm) {
      error("the mesh is " + size + " with units '" + units_ + "', smaller than " + num(options_.min_size_mm) + " mm" +
            unit_suggestion(raw_largest, units_));
    }

    // Edges.
    std::vector<EdgeUse> uses;
    uses.reserve(tris.size() * 3);
    for (std::uint32_t t = 0; t < tris.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = tris[t][static_cast<std::size_t>(k)];
        const std::uint32_t c = tris[t][static_cast<std::size_t>((k + 1) % 3)];
        uses.push_back({std::min(a, c), std::max(a, c), t, a < c});
      }
    }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
      return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle);
    });
    std::size_t boundary = 0, nonmanifold = 0;
    std::string boundary_example, nonmanifold_example;
    UnionFind components(tris.size());
    UnionFind boundary_loops(v.size());
    std::vector<bool> on_boundary(v.size(), false);
    // Triangle corners (3 t + k) joined around their vertex through manifold edges.
    UnionFind fans(tris.size() * 3);
    auto corner = [&](std::uint32_t t, std::uint32_t vertex) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (tris[t][k] == vertex) return 3 * static_cast<std::size_t>(t) + k;
      }
      return std::size_t{0};
    };
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
      const EdgeUse& e = uses[i];
      const std::string where = "the edge from " + point(v[e.lo]) + " to " + point(v[e.hi]);
      for (std::size_t k = i + 1; k < j; ++k) components.unite(uses[i].triangle, uses[k].triangle);
      if (j - i == 1) {
        if (boundary++ == 0) boundary_example = where;
        boundary_loops.unite(e.lo, e.hi);
        on_boundary[e.lo] = on_boundary[e.hi] = true;
      } else if (j - i > 2) {
        if (nonmanifold++ == 0) nonmanifold_example = where + " (" + std::to_string(j - i) + " triangles)";
      } else {
        const EdgeUse& f = uses[i + 1];
        fans.unite(corner(e.triangle, e.lo), corner(f.triangle, e.lo));
        fans.unite(corner(e.triangle, e.hi), corner(f.triangle, e.hi));
      }
    });
    if (boundary > 0 && options_.require_closed) {
      std::vector<std::size_t> roots;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (on_boundary[i]) roots.push_back(boundary_loops.find(i));
      }
      std::sort(roots.begin(), roots.end());
      const auto holes = static_cast<std::size_t>(std::unique(roots.begin(), roots.end()) - roots.begin());
      error("the mesh is open: " + plural(boundary, "boundary edge", "boundary edges") + " (used by one triangle only) in " +
            plural(holes, "hole", "holes") + ", e.g. " + boundary_example +
            " mm; a design must be a closed surface" + (degenerate_ > 0 ? " (degenerate triangles were removed first)" : ""));
    }
    if (nonmanifold > 0 && options_.require_manifold) {
      error(plural(nonmanifold, "non-manifold edge", "non-manifold edges") + " (used by more than two triangles), e.g. " +
            nonmanifold_example + " mm; a design must be one solid whose surface separates inside from outside");
    }
    if (options_.require_manifold) {
      // A vertex is manifold when all its corners form one fan.
      std::vector<std::size_t> first_root(v.size(), SIZE_MAX);
      std::vector<bool> bad(v.size(), false);
      std::size_t count = 0;
      std::string example;
      for (std::uint32_t t = 0; t < tris.size(); ++t) {
        for (std::size_t k = 0; k < 3; ++k) {
          const std::uint32_t vertex = tris[t][k];
          const std::size_t root = fans.find(3 * static_cast<std::size_t>(t) + k);
          if (first_root[vertex] == SIZE_MAX) {
            first_root[vertex] = root;
          } else if (first_root[vertex] != root && !bad[vertex]) {
            bad[vertex] = true;
            if (count++ == 0) example = point(v[vertex]);
          }
        }
      }
      if (count > 0) {
        error(plural(count, "non-manifold vertex", "non-manifold vertices") +
              " (where parts of the surface touch at a single point), e.g. at " + example + " mm");
      }
    }

    std::map<std::size_t, std::size_t> sizes;
    for (std::uint32_t t = 0; t < tris.size(); ++t) ++sizes[components.find(t)];
    if (sizes.size() > 1 && options_.require_single_component) {
      std::vector<std::size_t> counts;
      for (const auto& [root, count] : sizes) counts.push_back(count);
      std::sort(counts.rbegin(), counts.rend());
      std::string listed;
      for (std::size_t i = 0; i < counts.size() && i < 6; ++i) {
        if (i > 0) listed += (i + 1 == counts.size()) ? " and " : ", ";
        listed += std::to_string(counts[i]);
      }
      if (counts.size() > 6) listed += ", ...";
      error("the mesh has " + std::to_string(counts.size()) + " separate components with " + listed +
            " triangles; a design must be one connected solid (remove loose pieces and inner shells, or join them)");
    }

    if (!options_.fix_orientation || nonmanifold > 0 || !diags_.empty()) return;
    orient(uses);
  }

  // Makes neighbouring triangles agree (two triangles on an edge run it in opposite directions),
  // keeping the majority orientation of each component, then faces the whole mesh outwards.
  void orient(const std::vector<EdgeUse>& uses) {
    auto& tris = mesh_.triangles;
    const std::size_t n = tris.size();
    // Each manifold edge links its two triangles with "same" (they must end up in the same state
    // of flipped-ness) or "different".
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> links(n);
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
      if (j - i != 2) return;
      const bool agree = uses[i].forward != uses[i + 1].forward;
      links[uses[i].triangle].push_back({uses[i + 1].triangle, agree});
      links[uses[i + 1].triangle].push_back({uses[i].triangle, agree});
    });
    std::vector<int> state(n, -1);
    std::vector<std::uint32_t> stack;
    std::size_t flipped = 0;
    for (std::uint32_t seed = 0; seed < n; ++seed) {
      if (state[seed] >= 0) continue;
      std::vector<std::uint32_t> members;
      state[seed] = 0;
      stack.push_back(seed);
      while (!stack.empty()) {
        const std::uint32_t t = stack.back();
        stack.pop_back();
        members.push_back(t);
        for (const auto& [u, agree] : links[t]) {
          const int want = agree ? state[t] : 1 - state[t];
          if (state[u] < 0) {
            state[u] = want;
            stack.push_back(u);
          } else if (state[u] != want) {
            error("the surface cannot be oriented consistently (it is one-sided, like a Moebius strip), near " +
                  point(mesh_.vertices[tris[t][0]]) + " mm");
            return;
          }
        }
      }
      std::size_t ones = 0;
      for (std::uint32_t t : members) ones += static_cast<std::size_t>(state[t]);
      const int flip = ones * 2 > members.size() ? 0 : 1;  // flip the minority
      for (std::uint32_t t : members) {
        if (state[t] == flip) {
          std::swap(tris[t][1], tris[t][2]);
          ++flipped;
        }
      }
    }
    if (flipped > 0) {
      warnings_.push_back("inconsistent orientation fixed: flipped " +
                          plural(flipped, "triangle", "triangles") + " to agree with their neighbours");
    }
    const double volume = signed_volume(mesh_);
    if (volume == 0) {
      error("the mesh encloses no volume");
    } else if (volume < 0) {
      for (auto& t : tris) std::swap(t[1], t[2]);
      warnings_.push_back("the mesh faced inwards (negative volume " + num(volume) + " mm^3); flipped all triangles");
    }
  }

  std::string path_;
  std::string units_;
  MeshReadOptions options_;
  config::Diagnostics diags_;
  RawImporter raw_;
  std::vector<Triangle> triangles_;
  std::size_t degenerate_ = 0;
  TriangleMesh mesh_;
  std::vector<std::string> warnings_;
};

}  // namespace

const std::vector<std::string>& mesh_extensions() {
  static const std::vector<std::string> extensions{".obj", ".off", ".ply", ".stl"};
  return extensions;
}

double mm_per_unit(const std::string& units) {
  if (units == "mm") return 1.0;
  if (units == "cm") return 10.0;
  if (units == "m") return 1000.0;
  if (units == "in") return 25.4;
  return 0.0;
}

MeshReadResult read_mesh(const std::string& path, const std::string& units, const MeshReadOptions& options) {
  return Reader(path, units, options).read();
}

}  // namespace rif::io
