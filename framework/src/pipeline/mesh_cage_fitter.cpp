#include "rif/pipeline/mesh_cage_fitter.hpp"

#include <filesystem>
#include <optional>
#include <set>

#include "rif/io/mesh.hpp"

namespace rif::pipeline {
namespace {

std::string cages_design_message(std::string_view stage, const config::DesignInput& d) {
  return "design '" + d.name + "' is given as cages: (boxes in YAML); " + std::string(stage) +
         " fits cages to meshes (mesh: FILE); use cage_fitters.yaml for designs given as cages";
}

// Reads one design's mesh, adding its problems to `diags` (located in the mesh file, prefixed
// with the design) and returning nothing when it is bad.
std::optional<io::MeshReadResult> read_design(const config::DesignInput& d, const std::string& units,
                                              const std::string& path, config::Diagnostics& diags) {
  try {
    return io::read_mesh(d.source, units);
  } catch (const config::ConfigError& e) {
    for (const config::Diagnostic& diag : e.diagnostics()) {
      diags.error(diag.mark, path, "design '" + d.name + "': " + diag.message);
    }
    return std::nullopt;
  }
}

}  // namespace

std::vector<std::string> MeshCageFitter::needs() const { return {kDesignsArtifact}; }

std::vector<std::string> MeshCageFitter::provides() const { return {CageSet::kArtifact}; }

std::string MeshCageFitter::check_mesh(const TriangleMesh&) const { return ""; }

void MeshCageFitter::validate(const ValidationContext& check) const {
  std::set<std::string> read;
  for (const config::DesignInput& d : check.config.designs) {
    if (d.source_key != "mesh") {
      check.diags.error(d.source_mark.known() ? d.source_mark : d.mark, check.path,
                        cages_design_message(stage_name(), d));
      continue;
    }
    // A missing file was already reported by the experiment loader.
    std::error_code ec;
    if (d.source.empty() || !std::filesystem::is_regular_file(d.source, ec)) continue;
    if (!read.insert(d.source).second) continue;
    const auto mesh = read_design(d, check.config.units, check.path, check.diags);
    if (!mesh) continue;
    if (const std::string problem = check_mesh(mesh->mesh); !problem.empty()) {
      check.diags.error(check.spec.options_mark.known() ? check.spec.options_mark : check.spec.mark, check.path,
                        "design '" + d.name + "': " + problem);
    }
  }
}

void MeshCageFitter::run(Context& ctx) {
  const std::string stage(stage_name());
  config::Diagnostics diags;
  CageSet set;
  for (const config::DesignInput& d : ctx.config().designs) {
    if (d.source_key != "mesh") {
      diags.error(d.source_mark.known() ? d.source_mark : d.mark, stage, cages_design_message(stage, d));
      continue;
    }
    const auto mesh = read_design(d, ctx.config().units, stage, diags);
    if (!mesh) continue;
    for (const std::string& w : mesh->warnings) ctx.warn(stage + ": design '" + d.name + "': " + d.source + ": " + w);
    if (const std::string problem = check_mesh(mesh->mesh); !problem.empty()) {
      diags.error(config::SourceMark{ctx.config().file, 0, 0}, stage, "design '" + d.name + "': " + problem);
      continue;
    }
    DesignCages cages = fit(d.name, mesh->mesh);
    if (cages.cages.empty()) {
      diags.error(config::SourceMark{d.source, 0, 0}, stage, "design '" + d.name + "': " + no_cages_message());
      continue;
    }
    ctx.info(stage + ": " + d.name + ": " + std::to_string(cages.cages.size()) + " cages, " +
             std::to_string(cages.contacts.size()) + " contacts");
    set.designs.push_back(std::move(cages));
  }
  diags.throw_if_any();
  ctx.put_value(std::move(set));
}

}  // namespace rif::pipeline
