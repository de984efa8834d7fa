#include "cutlist.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "rif/io/files.hpp"
#include "rif/model/cages.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;

std::string row(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csv_field(fields[i]);
  }
  return out + "\n";
}

std::string design_name(const JointPlan& plan, DesignId id) {
  const auto& designs = plan.decomposition.designs;
  return id.valid() && id.value < designs.size() ? designs[id.value].design : std::string("?");
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ";" : "") + names[i];
  return out;
}

// The designs that really place the part, read from the cages rather than from
// DecompositionPart::designs: a strategy may have re-planned on a changed decomposition and the
// cages are what gets built.
std::vector<std::string> designs_using(const JointPlan& plan, PartId part) {
  std::vector<std::string> names;
  for (const DecomposedDesign& d : plan.decomposition.designs) {
    const bool uses = std::any_of(d.cages.begin(), d.cages.end(),
                                  [&](const DecomposedCage& c) { return c.part == part; });
    if (uses) names.push_back(d.design);
  }
  return names;
}

std::string_view short_type(std::string_view type) {
  constexpr std::string_view prefix = "joints.";
  return type.substr(0, prefix.size()) == prefix ? type.substr(prefix.size()) : type;
}

}  // namespace

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string cutlist_csv(const JointPlan& plan, const std::string& material) {
  std::string out = row({"id", "qty", "length_mm", "width_mm", "thickness_mm", "material", "designs"});
  for (const DecompositionPart& p : plan.decomposition.parts) {
    std::array<Length, 3> e{p.size.x, p.size.y, p.size.z};
    std::sort(e.begin(), e.end(), std::greater<>());
    out += row({p.name, std::to_string(copies_needed(plan.decomposition, p.id)), format_mm(e[0]), format_mm(e[1]), format_mm(e[2]),
                material, join(designs_using(plan, p.id))});
  }
  return out;
}

std::string joints_csv(const JointPlan& plan) {
  std::string out = row({"part", "joint", "type", "role", "face", "offset_x_mm", "offset_y_mm", "offset_z_mm",
                         "size_x_mm", "size_y_mm", "size_z_mm", "free_direction", "designs"});
  const auto& parts = plan.decomposition.parts;
  for (const PlannedHalfJoint& h : plan.half_joints) {
    const std::string part = h.part.valid() && h.part.value < parts.size() ? parts[h.part.value].name : "?";
    const Vec3i size = h.location.size();
    std::vector<std::string> designs;
    for (const DesignId d : h.designs) designs.push_back(design_name(plan, d));
    out += row({part, h.label, std::string(short_type(h.type)), std::string(to_string(h.role)),
                std::string(to_string(h.face)), format_mm(h.location.min.x), format_mm(h.location.min.y),
                format_mm(h.location.min.z), format_mm(size.x), format_mm(size.y), format_mm(size.z),
                std::string(to_string(h.free_direction)), join(designs)});
  }
  return out;
}

const config::Schema<CutlistExporter::Options>& CutlistExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.cutlist options");
    s.field("material", &Options::material, "material written in every cutlist row").non_empty();
    s.field("joints", &Options::joints, "also write fabrication/joints.csv (one row per half joint)");
    return s;
  }();
  return schema;
}

CutlistExporter::CutlistExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> CutlistExporter::needs() const { return {JointPlan::kArtifact}; }

void CutlistExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();
  const fs::path folder = fs::path(ctx.output_dir()) / "fabrication";
  io::write_file_atomically((folder / "cutlist.csv").string(), cutlist_csv(plan, options_.material));
  std::string written = "fabrication/cutlist.csv (" + std::to_string(plan.decomposition.parts.size()) + " parts)";
  if (options_.joints) {
    io::write_file_atomically((folder / "joints.csv").string(), joints_csv(plan));
    written += " and fabrication/joints.csv (" + std::to_string(plan.half_joints.size()) + " half joints)";
  }
  ctx.info("exporters.cutlist: wrote " + written);
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_cutlist(Registry& registry) {
  registry.add_plugin<exporters::CutlistExporter>(
      PluginKind::Exporter, "cutlist",
      "writes fabrication/cutlist.csv (parts, quantities, sorted sizes) and fabrication/joints.csv (half joints)");
}

}  // namespace rif::plugins
