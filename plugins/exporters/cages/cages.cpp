#include "cages.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "rif/io/files.hpp"
#include "rif/model/semantics.hpp"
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

std::string semantics_yaml(const DesignCages& design, const DesignSemantics& semantics, Length tolerance) {
  const auto label = [&](CageId id) { return yaml_scalar(design.cage(id).label); };
  const auto labels = [&](const std::vector<CageId>& ids) {
    std::string out = "[";
    for (std::size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + label(ids[i]);
    return out + "]";
  };
  const auto plane = [](const FacePlane& p) {
    return "normal: " + std::string(to_string(p.normal)) + ", at: " + format_mm(p.coordinate);
  };
  // The fields that say where a symmetry is; written again inside each group's `by:` so that a
  // group reads on its own without cross-references.
  const auto where = [](const Symmetry& s) {
    std::string out = "kind: " + std::string(to_string(s.kind));
    if (s.kind == SymmetryKind::Mirror) {
      out += ", axis: ";
      out += s.axis == 0 ? "x" : (s.axis == 1 ? "y" : "z");
      out += ", at: " + format_half_mm(s.twice_centre[s.axis]);
    } else {
      out += ", axis: z, through: [" + format_half_mm(s.twice_centre.x) + ", " + format_half_mm(s.twice_centre.y) + "]";
    }
    return out;
  };

  std::string out;
  out += "# Geometric semantics of design '" + design.design + "' (paper section 3, Fig. 5), written by rif\n";
  out += "# (exporters.cages) from the cages in cages.yaml beside this file. Lengths in mm, z up.\n";
  out += "format: rif-semantics/1\n";
  out += "design: " + yaml_scalar(design.design) + "\n";
  out += "units: mm\n";
  out += "tolerance: " + format_mm(tolerance) + "   # boxes and face planes matched within this\n";

  // Flush contacts are a subsequence of the contacts in the same (a, b) order, so one pass pairs
  // them up.
  std::vector<const FlushContact*> flush_of(semantics.contacts.size(), nullptr);
  std::size_t next_flush = 0;
  for (std::size_t k = 0; k < semantics.contacts.size() && next_flush < semantics.flush_contacts.size(); ++k) {
    const FlushContact& f = semantics.flush_contacts[next_flush];
    if (semantics.contacts[k].a == f.a && semantics.contacts[k].b == f.b) {
      flush_of[k] = &f;
      ++next_flush;
    }
  }
  if (semantics.contacts.empty()) {
    out += "contacts: []\n";
  } else {
    out += "contacts:   # normal points from a to b; flush: planes on which both cages have a face\n";
    for (std::size_t k = 0; k < semantics.contacts.size(); ++k) {
      const CageContact& c = semantics.contacts[k];
      out += "  - { a: " + label(c.a) + ", b: " + label(c.b) + ", normal: " + std::string(to_string(c.normal)) +
             ", rectangle: " + format_mm(c.rectangle);
      if (flush_of[k] != nullptr) {
        out += ", flush: [";
        for (std::size_t i = 0; i < flush_of[k]->planes.size(); ++i) {
          out += (i ? ", { " : "{ ") + plane(flush_of[k]->planes[i]) + " }";
        }
        out += "]";
      }
      out += " }\n";
    }
  }

  if (semantics.symmetries.empty()) {
    out += "symmetries: []\n";
  } else {
    out += "symmetries:   # maps of the cage set onto itself; swaps: the cages it exchanges\n";
    for (const Symmetry& s : semantics.symmetries) {
      // The permutation's cycles, each from its smallest cage: for a mirror or a half-turn these
      // are pairs, but a tolerant matching is only known to be a permutation.
      std::vector<char> done(s.image.size(), 0);
      std::string swaps = "[";
      bool first = true;
      for (std::size_t i = 0; i < s.image.size(); ++i) {
        if (done[i] || s.image[i].value == i) continue;
        std::vector<CageId> cycle;
        for (std::size_t j = i; !done[j]; j = s.image[j].value) {
          done[j] = 1;
          cycle.push_back(CageId(static_cast<CageId::value_type>(j)));
        }
        swaps += (first ? "" : ", ") + labels(cycle);
        first = false;
      }
      swaps += "]";
      out += "  - { " + where(s) + ", swaps: " + swaps + " }\n";
    }
  }

  if (semantics.groups.empty()) {
    out += "symmetry_groups: []\n";
  } else {
    out += "symmetry_groups:   # cages that are images of one another; by: the symmetries that make the group\n";
    for (const SymmetryGroup& g : semantics.groups) {
      out += "  - { cages: " + labels(g.cages) + ", by: [";
      for (std::size_t i = 0; i < g.symmetries.size(); ++i) {
        out += (i ? ", { " : "{ ") + where(semantics.symmetries.at(g.symmetries[i])) + " }";
      }
      out += "] }\n";
    }
  }

  if (semantics.alignments.empty()) {
    out += "alignments: []\n";
  } else {
    out += "alignments:   # faces on one plane of cages that do not all touch; normal: the faces' outward normal\n";
    for (const Alignment& a : semantics.alignments) {
      out += "  - { " + plane(a.plane) + ", cages: " + labels(a.cages) + " }\n";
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


const config::Schema<CagesExporter::Options>& CagesExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.cages options");
    s.field("obj", &Options::obj, "also write designs/<name>/cages.obj");
    s.field("obj_faces", &Options::obj_faces, "how box faces are written in the OBJ").one_of({"quads", "triangles"});
    s.field("contacts", &Options::contacts, "list the contacts in designs/<name>/cages.yaml");
    s.field("semantics", &Options::semantics,
            "also write designs/<name>/semantics.yaml: contacts, symmetry groups, alignments");
    s.field("semantics_tolerance", &Options::semantics_tolerance,
            "match mirrored boxes and co-planar faces within this (mm); 0: exactly")
        .ge(0)
        .le(1000);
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
    io::write_file_atomically((folder / "cages.yaml").string(), cages_yaml(design, options_.contacts));
    if (options_.obj) {
      io::write_file_atomically((folder / "cages.obj").string(), cages_obj(design, options_.obj_faces == "triangles"));
    }
    if (options_.semantics) {
      // Computed here from the cages rather than read from a "semantics" artifact: the file
      // describes the cages written beside it, whichever stage (if any) computed semantics.
      const Length tolerance = std::llround(options_.semantics_tolerance * static_cast<double>(kUnitsPerMm));
      SemanticsOptions semantics_options;
      semantics_options.tolerance = tolerance;
      semantics_options.alignment_tolerance = tolerance;
      io::write_file_atomically((folder / "semantics.yaml").string(),
                            semantics_yaml(design, compute_semantics(design, semantics_options), tolerance));
    }
    std::string written = "cages.yaml";
    if (options_.obj) written += options_.semantics ? ", cages.obj" : " and cages.obj";
    if (options_.semantics) written += " and semantics.yaml";
    ctx.info("exporters.cages: " + design.design + ": wrote designs/" + design.design + "/" + written);
  }
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_cages(Registry& registry) {
  registry.add_plugin<exporters::CagesExporter>(PluginKind::Exporter, "cages",
                                                "writes each design's cages as YAML (with contacts) and OBJ, and their "
                                                "semantics as YAML, in mm");
}

}  // namespace rif::plugins
