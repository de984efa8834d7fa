#include "rif/io/mesh_write.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "rif/geometry/vec.hpp"

namespace rif::io {

namespace {

// STL is little-endian by definition; write byte by byte so that the file is right on any host.
void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void put_f32(std::string& out, float f) {
  std::uint32_t bits = 0;
  static_assert(sizeof(bits) == sizeof(f));
  std::memcpy(&bits, &f, sizeof(bits));
  put_u32(out, bits);
}

bool valid(const TriangleMesh& m, const std::array<std::uint32_t, 3>& t) {
  const std::size_t n = m.vertices.size();
  return t[0] < n && t[1] < n && t[2] < n;
}

std::array<double, 3> unit_normal(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                  const std::array<double, 3>& c) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  std::array<double, 3> n{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len == 0 || !std::isfinite(len)) return {0, 0, 0};
  for (double& x : n) x /= len;
  return n;
}

std::string one_word(std::string_view s, const char* fallback) {
  std::string out;
  for (char c : s) out += (std::isspace(static_cast<unsigned char>(c)) || c == '#') ? '_' : c;
  return out.empty() ? std::string(fallback) : out;
}

}  // namespace

std::string mm_text(double units) {
  // Integer micrometres print exactly as a decimal of mm; anything else (never made by rif's
  // solids, whose corners are integers) as the shortest round-trip double.
  if (std::isfinite(units) && units == std::floor(units) && std::abs(units) < 9.0e15) {
    const auto v = static_cast<long long>(units);
    const long long whole = v / kUnitsPerMm;
    long long frac = std::llabs(v % kUnitsPerMm);
    std::string out = (v < 0 && whole == 0) ? "-" : "";
    out += std::to_string(whole);
    if (frac != 0) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "%03lld", frac);
      std::string f(buf);
      while (!f.empty() && f.back() == '0') f.pop_back();
      out += "." + f;
    }
    return out;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", units / double(kUnitsPerMm));
  return buf;
}

std::string stl_binary(const TriangleMesh& mesh, std::string_view header) {
  std::string out;
  std::uint32_t count = 0;
  for (const auto& t : mesh.triangles) count += valid(mesh, t) ? 1u : 0u;
  out.reserve(84 + 50 * std::size_t(count));
  std::string h(header.substr(0, 80));
  // A header starting with "solid" makes some readers take the file for ASCII.
  if (h.rfind("solid", 0) == 0) h[0] = 'S';
  h.resize(80, ' ');
  out += h;
  put_u32(out, count);
  const double s = 1.0 / double(kUnitsPerMm);
  for (const auto& t : mesh.triangles) {
    if (!valid(mesh, t)) continue;
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    for (double x : unit_normal(a, b, c)) put_f32(out, static_cast<float>(x));
    for (const auto* p : {&a, &b, &c})
      for (double x : *p) put_f32(out, static_cast<float>(x * s));
    out.push_back('\0');
    out.push_back('\0');
  }
  return out;
}

std::string stl_ascii(const TriangleMesh& mesh, std::string_view name) {
  const std::string n = one_word(name, "rif");
  std::string out = "solid " + n + "\n";
  char buf[64];
  for (const auto& t : mesh.triangles) {
    if (!valid(mesh, t)) continue;
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    const auto nn = unit_normal(a, b, c);
    std::snprintf(buf, sizeof buf, "  facet normal %.6g %.6g %.6g\n", nn[0], nn[1], nn[2]);
    out += buf;
    out += "    outer loop\n";
    for (const auto* p : {&a, &b, &c})
      out += "      vertex " + mm_text((*p)[0]) + " " + mm_text((*p)[1]) + " " + mm_text((*p)[2]) + "\n";
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid " + n + "\n";
  return out;
}

std::string obj_text(std::span<const ObjObject> objects, std::string_view mtllib) {
  std::string out = "# written by rif (rif::io::obj_text): one object per part, mm, z up\n";
  if (!mtllib.empty()) out += "mtllib " + std::string(mtllib) + "\n";
  std::size_t base = 1;  // OBJ indices are 1-based and count across objects
  for (const ObjObject& o : objects) {
    out += "o " + one_word(o.name, "object") + "\n";
    if (!o.material.empty()) out += "usemtl " + one_word(o.material, "material") + "\n";
    if (o.mesh == nullptr) continue;
    for (const auto& p : o.mesh->vertices) out += "v " + mm_text(p[0]) + " " + mm_text(p[1]) + " " + mm_text(p[2]) + "\n";
    for (const auto& t : o.mesh->triangles) {
      if (!valid(*o.mesh, t)) continue;
      out += "f " + std::to_string(base + t[0]) + " " + std::to_string(base + t[1]) + " " + std::to_string(base + t[2]) + "\n";
    }
    base += o.mesh->vertices.size();
  }
  return out;
}

std::string mtl_text(std::span<const ObjMaterial> materials) {
  std::string out = "# written by rif (rif::io::mtl_text)\n";
  char buf[96];
  for (const ObjMaterial& m : materials) {
    out += "newmtl " + one_word(m.name, "material") + "\n";
    std::snprintf(buf, sizeof buf, "Kd %.4f %.4f %.4f\n", m.diffuse[0], m.diffuse[1], m.diffuse[2]);
    out += buf;
    out += "Ka 0.1000 0.1000 0.1000\nKs 0.0000 0.0000 0.0000\nd 1\nillum 1\n";
  }
  return out;
}

std::array<double, 3> palette_colour(std::size_t i) {
  // Golden-angle steps around the hue circle keep consecutive indices far apart in colour.
  const double h = std::fmod(double(i) * 137.50776405003785, 360.0) / 60.0;
  const double s = 0.55, v = 0.9;
  const double c = v * s;
  const double x = c * (1 - std::abs(std::fmod(h, 2.0) - 1));
  const double m = v - c;
  std::array<double, 3> rgb{};
  switch (static_cast<int>(h)) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
  }
  for (double& ch : rgb) ch += m;
  return rgb;
}

}  // namespace rif::io
