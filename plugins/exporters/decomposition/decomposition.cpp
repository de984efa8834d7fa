#include "decomposition.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "rif/io/files.hpp"
#include "rif/model/cages.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;

// Messages hold quotes and colons; a double-quoted YAML scalar takes anything once '"' and '\'
// are escaped.
std::string quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string num(double v) { return config::detail::format_double(v); }

std::string rounded(double v, int digits) {
  // Figures for people (percentages, objective terms) are rounded so that 0.1 + 0.2 does not
  // print as 0.30000000000000004; the YAML keeps full precision.
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

const char* axis_name(int axis) { return axis == 0 ? "x" : (axis == 1 ? "y" : "z"); }

std::string rotation_text(const Rotation& r) {
  std::string out = "[";
  for (int row = 0; row < 3; ++row) {
    out += row ? ", [" : "[";
    for (int col = 0; col < 3; ++col) {
      if (col) out += ", ";
      out += std::to_string(r.at(row, col));
    }
    out += "]";
  }
  return out + "]";
}

std::string part_name(const Decomposition& d, PartId id) {
  return id.valid() && id.value < d.parts.size() ? d.parts[id.value].name : std::string("?");
}

std::string cage_label(const DecomposedDesign& design, CageId id) {
  return id.valid() && id.value < design.cages.size() ? design.cages[id.value].label : std::string("?");
}

std::string design_name(const Decomposition& d, DesignId id) {
  return id.valid() && id.value < d.designs.size() ? d.designs[id.value].design : std::string("?");
}


}  // namespace

std::string decomposition_yaml(const Decomposition& d, bool with_joints, const CageSet* input) {
  const DecompositionStats& st = d.stats;
  std::string out;
  out += "# Co-decomposition written by rif (exporters.decomposition); lengths in mm.\n";
  out += "format: rif-decomposition/1\nunits: mm\n";
  out += "summary:\n";
  out += "  common_parts: " + std::to_string(st.common_parts) + "\n";
  out += "  correspondences: " + std::to_string(st.correspondences) + "\n";
  out += "  objective: " + num(st.objective) + "\n";
  out += "  c1: " + num(st.c1) + "\n";
  out += "  c2: " + num(st.c2) + "\n";
  out += "  c3: " + num(st.c3) + "\n";
  out += "  total_resize: " + num(st.total_resize) + "\n";
  out += "  max_resize: " + num(st.max_resize) + "\n";
  out += "  splits: " + std::to_string(st.splits) + "\n";
  out += "  unmatched: " + std::to_string(d.unmatched.size()) + "\n";
  out += "  runs: " + std::to_string(st.runs) + "\n";
  out += "  kept: " + std::to_string(d.alternatives.size() + 1) + "\n";
  out += "  run: " + std::to_string(st.run) + "\n";
  out += "  seed: " + std::to_string(st.seed) + "\n";
  out += "  seconds: " + num(st.seconds) + "\n";
  out += "  parts_used: {";
  for (std::size_t i = 0; i < d.designs.size(); ++i) {
    out += (i ? ", " : " ") + d.designs[i].design + ": " + std::to_string(d.designs[i].parts_used());
  }
  out += d.designs.empty() ? "}\n" : " }\n";

  out += d.parts.empty() ? "parts: []\n" : "parts:\n";
  for (const DecompositionPart& p : d.parts) {
    out += "  - { id: " + p.name + ", size: " + format_mm(p.size) + ", designs: [";
    for (std::size_t i = 0; i < p.designs.size(); ++i) out += (i ? ", " : "") + design_name(d, p.designs[i]);
    out += "], joint_locations: " + std::to_string(p.joints.size());
    if (p.extra) out += ", extra: true";
    out += " }\n";
  }

  out += d.designs.empty() ? "designs: []\n" : "designs:\n";
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& design = d.designs[di];
    out += "  - name: " + design.design + "\n";
    out += "    parts_used: " + std::to_string(design.parts_used()) + "\n";
    out += "    input_cages: " + std::to_string(design.input_cages) + "\n";
    out += "    c3: " + num(design.c3) + "\n";
    out += "    alignments: { kept: " + std::to_string(design.alignments_kept) +
           ", total: " + std::to_string(design.alignments_total) + " }\n";
    out += "    cages:   # rotation, translation: world = rotation * local + translation\n";
    for (const DecomposedCage& c : design.cages) {
      out += "      - { name: " + c.label + ", part: " + part_name(d, c.part) + ", box: " + format_mm(c.box);
      if (c.extra) {
        out += ", extra: true";
      } else {
        // The input cage by its label when the input is at hand, else by its index.
        const DesignCages* in = input && di < input->designs.size() ? &input->designs[di] : nullptr;
        const bool named = in && c.origin.valid() && c.origin.value < in->cages.size();
        out += ", origin: " + (named ? in->cages[c.origin.value].label : std::to_string(c.origin.value));
      }
      out += ", resize: " + num(c.resize) + ", moved: " + format_mm(c.moved) +
             ", rotation: " + rotation_text(c.pose.rotation) + ", translation: " + format_mm(c.pose.translation) +
             ", candidate_poses: " + std::to_string(c.candidate_poses.size()) + " }\n";
    }
    if (design.splits.empty()) {
      out += "    splits: []\n";
    } else {
      out += "    splits:\n";
      for (const CageSplit& s : design.splits) {
        out += "      - { cage: " + s.cage + ", axis: " + axis_name(s.axis) + ", at: " + format_mm(s.at) +
               ", lower: " + s.lower + ", upper: " + s.upper + " }\n";
      }
    }
    out += "    weak_edges: [";
    for (std::size_t i = 0; i < design.weak_edges.size(); ++i) {
      out += (i ? ", [" : "[") + cage_label(design, design.weak_edges[i].a) + ", " +
             cage_label(design, design.weak_edges[i].b) + "]";
    }
    out += "]\n";
    if (design.extra_parts.empty()) {
      out += "    extra_parts: []\n";
    } else {
      out += "    extra_parts:\n";
      for (const ExtraPartProposal& e : design.extra_parts) {
        out += "      - { a: " + cage_label(design, e.a) + ", b: " + cage_label(design, e.b) +
               ", box: " + (e.box.is_proper() ? format_mm(e.box) : std::string("null")) +
               ", inserted: " + (e.inserted ? "true" : "false") + ", message: " + quote(e.message) + " }\n";
      }
    }
  }

  out += d.unmatched.empty() ? "unmatched: []\n" : "unmatched:\n";
  for (const UnmatchedCage& u : d.unmatched) {
    out += "  - { design: " + design_name(d, u.design) + ", cage: " + u.label +
           ", reason: " + std::string(to_string(u.reason));
    if (!u.closest_design.empty()) {
      out += ", closest: { design: " + u.closest_design + ", cage: " + u.closest_cage +
             ", similarity: " + num(u.closest_similarity) + " }";
    }
    out += ", message: " + quote(u.message) + " }\n";
  }

  if (with_joints) {
    bool any = false;
    for (const DecompositionPart& p : d.parts) any = any || !p.joints.empty();
    out += any ? "joints:   # merged joint locations, part frame\n" : "joints: []\n";
    for (const DecompositionPart& p : d.parts) {
      for (const JointLocation& j : p.joints) {
        out += "  - { part: " + p.name + ", face: " + std::string(to_string(j.face)) +
               ", region: " + format_mm(j.region) + ", uses: [";
        for (std::size_t i = 0; i < j.uses.size(); ++i) {
          const JointLocation::Use& u = j.uses[i];
          const DecomposedDesign& design = d.designs.at(u.design.value);
          out += (i ? ", { design: " : "{ design: ") + design.design + ", cage: " + cage_label(design, u.cage) +
                 ", neighbour: " + cage_label(design, u.neighbour) + " }";
        }
        out += "] }\n";
      }
    }
  }

  out += d.alternatives.empty() ? "alternatives: []\n" : "alternatives:\n";
  for (const Decomposition& a : d.alternatives) {
    out += "  - { rank: " + std::to_string(a.stats.rank) + ", run: " + std::to_string(a.stats.run) +
           ", objective: " + num(a.stats.objective) + ", common_parts: " + std::to_string(a.stats.common_parts) +
           ", unmatched: " + std::to_string(a.unmatched.size()) + " }\n";
  }
  return out;
}

std::string decomposition_markdown(const Decomposition& d, const std::string& title) {
  const DecompositionStats& st = d.stats;
  std::string out;
  out += "# Co-decomposition: " + title + "\n\n";
  out += "| | |\n|---|---|\n";
  out += "| common parts (#C) | " + std::to_string(st.common_parts) + " |\n";
  out += "| correspondences | " + std::to_string(st.correspondences) + " |\n";
  out += "| objective (Eq. 2) | " + rounded(st.objective, 3) + " (C1 " + rounded(st.c1, 0) + ", C2 " +
         rounded(st.c2, 0) + ", C3 " + rounded(st.c3, 3) + ") |\n";
  out += "| total resize | " + rounded(st.total_resize * 100.0, 1) + "% (largest " + rounded(st.max_resize * 100.0, 1) +
         "%) |\n";
  out += "| splits | " + std::to_string(st.splits) + " |\n";
  out += "| unmatched cages | " + std::to_string(d.unmatched.size()) + " |\n";
  out += "| parts used |";
  for (std::size_t i = 0; i < d.designs.size(); ++i) {
    out += (i ? ", " : " ") + d.designs[i].design + " " + std::to_string(d.designs[i].parts_used());
  }
  out += " |\n";
  out += "| runs | " + std::to_string(st.runs) + " (best: run " + std::to_string(st.run) + ", seed " +
         std::to_string(st.seed) + "), " + rounded(st.seconds, 3) + " s |\n\n";

  out += "## Common parts\n\n| part | size (mm) | designs | joint locations |\n|---|---|---|---|\n";
  for (const DecompositionPart& p : d.parts) {
    out += "| " + p.name + (p.extra ? " (extra)" : "") + " | " + format_mm(p.size.x) + " x " + format_mm(p.size.y) +
           " x " + format_mm(p.size.z) + " | ";
    for (std::size_t i = 0; i < p.designs.size(); ++i) out += (i ? ", " : "") + design_name(d, p.designs[i]);
    out += " | " + std::to_string(p.joints.size()) + " |\n";
  }

  for (const DecomposedDesign& design : d.designs) {
    out += "\n## " + design.design + " (" + std::to_string(design.parts_used()) + " parts from " +
           std::to_string(design.input_cages) + " cages)\n\n";
    out += "| cage | part | box (mm) | resize | moved (mm) |\n|---|---|---|---|---|\n";
    for (const DecomposedCage& c : design.cages) {
      out += "| " + c.label + " | " + part_name(d, c.part) + " | " + format_mm(c.box) + " | " +
             rounded(c.resize * 100.0, 1) + "% | " + format_mm(c.moved) + " |\n";
    }
    for (const CageSplit& s : design.splits) {
      out += "\n- split " + s.cage + " across " + axis_name(s.axis) + " at " + format_mm(s.at) + " mm into " + s.lower +
             " and " + s.upper;
    }
    if (!design.splits.empty()) out += "\n";
    out += "\nAlignments kept: " + std::to_string(design.alignments_kept) + " of " +
           std::to_string(design.alignments_total) + ".\n";
    if (!design.extra_parts.empty()) {
      out += "\nParts-graph edges in no 3- or 4-cycle:\n\n";
      for (const ExtraPartProposal& e : design.extra_parts) out += "- " + e.message + "\n";
    }
  }

  out += "\n## Unmatched cages\n\n";
  if (d.unmatched.empty()) {
    out += "None: every cage shares its part with another design.\n";
  } else {
    out += "| design | cage | reason | details |\n|---|---|---|---|\n";
    for (const UnmatchedCage& u : d.unmatched) {
      out += "| " + design_name(d, u.design) + " | " + u.label + " | " + std::string(to_string(u.reason)) + " | " +
             u.message + " |\n";
    }
  }

  if (!d.alternatives.empty()) {
    out += "\n## Other kept decompositions\n\n| rank | run | objective | #C | unmatched |\n|---|---|---|---|---|\n";
    for (const Decomposition& a : d.alternatives) {
      out += "| " + std::to_string(a.stats.rank) + " | " + std::to_string(a.stats.run) + " | " +
             rounded(a.stats.objective, 3) + " | " + std::to_string(a.stats.common_parts) + " | " +
             std::to_string(a.unmatched.size()) + " |\n";
    }
  }
  return out;
}

const config::Schema<DecompositionExporter::Options>& DecompositionExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.decomposition options");
    s.field("markdown", &Options::markdown, "also write decomposition.md, a readable summary");
    s.field("joints", &Options::joints, "list the merged joint locations of every part in decomposition.yaml");
    return s;
  }();
  return schema;
}

DecompositionExporter::DecompositionExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> DecompositionExporter::needs() const { return {Decomposition::kArtifact}; }

void DecompositionExporter::run(pipeline::Context& ctx) {
  const Decomposition& d = ctx.get<Decomposition>();
  const fs::path folder(ctx.output_dir());
  const CageSet* input = ctx.has<CageSet>() ? &ctx.get<CageSet>() : nullptr;
  io::write_file_atomically((folder / "decomposition.yaml").string(), decomposition_yaml(d, options_.joints, input));
  std::string written = "decomposition.yaml";
  if (options_.markdown) {
    io::write_file_atomically((folder / "decomposition.md").string(), decomposition_markdown(d, ctx.config().name));
    written += " and decomposition.md";
  }
  ctx.info("exporters.decomposition: wrote " + written + " (" + std::to_string(d.stats.common_parts) +
           " common parts)");
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_decomposition(Registry& registry) {
  registry.add_plugin<exporters::DecompositionExporter>(
      PluginKind::Exporter, "decomposition",
      "writes the co-decomposition (common parts, cage -> part tables, unmatched cages) as YAML and Markdown");
}

}  // namespace rif::plugins
