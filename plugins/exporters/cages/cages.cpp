#include "cages.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "rif/plugin/registry.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;

// YAML 1.1 readers turn these plain words into booleans or null; quote them so that a cage
// called "on" stays a name in every reader, not only in yaml-cpp.
bool is_yaml_keyword(const std::string& s) {
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::array<const char*, 12> words = {"true", "false", "yes", "no", "on", "off",
                                                    "y",    "n",     "null", "~",  "nan", "inf"};
  for (const char* w : words) {
    if (lower == w) return true;
  }
  return false;
}

// A string as a YAML scalar: plain when it is a simple identifier, else double-quoted. Labels
// from the YAML fitter are simple, but labels made by mesh fitters need not be.
std::string yaml_scalar(const std::string& s) {
  bool simple = !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_');
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) simple = false;
  }
  if (simple && !is_yaml_keyword(s)) return s;
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char* hex = "0123456789abcdef";
          out += "\\x";
          out += hex[(c >> 4) & 0xf];
          out += hex[c & 0xf];
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// OBJ names end at whitespace in many readers; keep the label recognisable in one word.
std::string obj_name(const std::string& label) {
  if (label.empty()) return "cage";
  std::string out = label;
  for (char& c : out) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return out;
}

// The folder of a design below OUT/designs/: its name must stay one path component.
fs::path design_folder(const std::string& output_dir, const std::string& design) {
  if (design.empty() || design == "." || design == ".." || design.find('/') != std::string::npos ||
      design.find('\\') != std::string::npos) {
    throw std::logic_error("exporters.cages: design name '" + design + "' cannot name a folder");
  }
  return fs::path(output_dir) / "designs" / design;
}

}  // namespace

std::string cages_yaml(const DesignCages& design, bool with_contacts) {
  std::string out;
  out += "# Cages of design '" + design.design + "', written by rif (exporters.cages). Lengths in mm, z up.\n";
  out += "# The file can be listed back as a design's cages: file (cage_fitters.yaml).\n";
  out += "format: rif-cages/1\n";
  out += "design: " + yaml_scalar(design.design) + "\n";
  out += "units: mm\n";
  out += "cages:\n";
  for (const Cage& c : design.cages) {
    out += "  - { name: " + yaml_scalar(c.label) + ", box: " + format_mm(c.box) + " }\n";
  }
  if (with_contacts) {
    if (design.contacts.empty()) {
      out += "contacts: []\n";
    } else {
      out += "contacts:   # normal points from a to b; rectangle: the shared patch, flat along the normal\n";
      for (const CageContact& k : design.contacts) {
        out += "  - { a: " + yaml_scalar(design.cage(k.a).label) + ", b: " + yaml_scalar(design.cage(k.b).label) +
               ", normal: " + std::string(to_string(k.normal)) + ", rectangle: " + format_mm(k.rectangle) + " }\n";
      }
    }
  }
  return out;
}

std::string cages_obj(const DesignCages& design, bool triangles) {
  // Corner i of a box has x from bit 0, y from bit 1, z from bit 2 (0: min, 1: max). Each face
  // lists its corners counter-clockwise seen from outside, so normals point out.
  static constexpr std::array<std::array<int, 4>, 6> kFaces = {{
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
  }};
  std::string out;
  out += "# Cages of design '" + design.design + "', written by rif (exporters.cages): one object per cage, mm, z up.\n";
  std::size_t base = 1;  // OBJ vertex indices are 1-based and count across objects
  for (const Cage& c : design.cages) {
    out += "o " + obj_name(c.label) + "\n";
    for (int corner = 0; corner < 8; ++corner) {
      const Length x = (corner & 1) ? c.box.max.x : c.box.min.x;
      const Length y = (corner & 2) ? c.box.max.y : c.box.min.y;
      const Length z = (corner & 4) ? c.box.max.z : c.box.min.z;
      out += "v " + format_mm(x) + " " + format_mm(y) + " " + format_mm(z) + "\n";
    }
    const auto v = [&](int corner) { return std::to_string(base + static_cast<std::size_t>(corner)); };
    for (const auto& f : kFaces) {
      if (triangles) {
        out += "f " + v(f[0]) + " " + v(f[1]) + " " + v(f[2]) + "\n";
        out += "f " + v(f[0]) + " " + v(f[2]) + " " + v(f[3]) + "\n";
      } else {
        out += "f " + v(f[0]) + " " + v(f[1]) + " " + v(f[2]) + " " + v(f[3]) + "\n";
      }
    }
    base += 8;
  }
  return out;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw std::runtime_error("cannot create folder " + target.parent_path().string() + ": " + ec.message());
  }
  fs::path temporary = target;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (out) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      out.flush();
    }
    if (!out) {
      const std::string reason = std::strerror(errno);
      fs::remove(temporary, ec);
      throw std::runtime_error("cannot write " + temporary.string() + ": " + reason);
    }
  }
  // rename() replaces the target in one step on POSIX file systems: readers see the old file or
  // the new one, never a mixture.
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + target.string() + ": " + ec.message());
  }
}

const config::Schema<CagesExporter::Options>& CagesExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.cages options");
    s.field("obj", &Options::obj, "also write designs/<name>/cages.obj");
    s.field("obj_faces", &Options::obj_faces, "how box faces are written in the OBJ").one_of({"quads", "triangles"});
    s.field("contacts", &Options::contacts, "list the contacts in designs/<name>/cages.yaml");
    return s;
  }();
  return schema;
}

CagesExporter::CagesExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> CagesExporter::needs() const { return {CageSet::kArtifact}; }

void CagesExporter::run(pipeline::Context& ctx) {
  const CageSet& set = ctx.get<CageSet>();
  for (const DesignCages& design : set.designs) {
    const fs::path folder = design_folder(ctx.output_dir(), design.design);
    write_file_atomically((folder / "cages.yaml").string(), cages_yaml(design, options_.contacts));
    if (options_.obj) {
      write_file_atomically((folder / "cages.obj").string(), cages_obj(design, options_.obj_faces == "triangles"));
    }
    ctx.info("exporters.cages: " + design.design + ": wrote designs/" + design.design + "/cages.yaml" +
             (options_.obj ? " and cages.obj" : ""));
  }
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_cages(Registry& registry) {
  registry.add_plugin<exporters::CagesExporter>(PluginKind::Exporter, "cages",
                                                "writes each design's cages as YAML (with contacts) and OBJ, in mm");
}

}  // namespace rif::plugins
