#include "meshes.hpp"

#include <cctype>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "rif/config/diagnostics.hpp"
#include "rif/geometry/solid_mesh.hpp"
#include "rif/io/files.hpp"
#include "rif/io/mesh_write.hpp"
#include "rif/model/build_solids.hpp"
#include "rif/pipeline/joint_catalog.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;

// The folder of a design below OUT/designs/: its name must stay one path component.
fs::path design_folder(const std::string& output_dir, const std::string& design) {
  if (design.empty() || design == "." || design == ".." || design.find('/') != std::string::npos ||
      design.find('\\') != std::string::npos) {
    throw std::logic_error("exporters.meshes: design name '" + design + "' cannot name a folder");
  }
  return fs::path(output_dir) / "designs" / design;
}

}  // namespace

std::string instance_stem(const std::string& instance) {
  std::string out;
  for (char c : instance) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    out += plain ? c : '_';
  }
  return out.empty() || out == "." || out == ".." ? std::string("part") : out;
}

std::string part_material(const std::string& part_name) { return "part_" + instance_stem(part_name); }

const config::Schema<MeshesExporter::Options>& MeshesExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.meshes options");
    s.field("clearance", &Options::clearance, "gap between a tenon and its pocket's walls, per side (mm)").ge(0).le(100);
    s.field("swap_ground_tenons", &Options::swap_ground_tenons,
            "swap mortise and tenon where a tenon would stand out of the floor or the outside of a design");
    s.field("stl", &Options::stl, "STL encoding").one_of({"binary", "ascii"});
    s.field("design_parts", &Options::design_parts, "also write designs/<name>/P<i>.stl, placed in the design");
    s.field("assembly", &Options::assembly, "also write designs/<name>/assembly.obj and assembly.mtl");
    return s;
  }();
  return schema;
}

MeshesExporter::MeshesExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> MeshesExporter::needs() const { return {JointPlan::kArtifact}; }

std::vector<std::string> MeshesExporter::provides() const { return {PartSolids::kArtifact}; }

void MeshesExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();

  // The catalog: the types the plan names, made with their default options as the planner made
  // them (the plan keeps names, not options).
  std::set<std::string> names;
  for (const PlannedHalfJoint& h : plan.half_joints)
    if (h.type != "joint") names.insert(h.type);
  const pipeline::JointCatalog catalog = pipeline::make_joint_catalog(
      ctx.registry(), std::vector<std::string>(names.begin(), names.end()), "exporters.meshes", ctx.config().file);

  SolidOptions so;
  so.clearance = options_.clearance;
  so.swap_ground_tenons = options_.swap_ground_tenons;
  so.threads = ctx.threads();
  pipeline::Progress built = ctx.progress("parts built", plan.decomposition.parts.size());
  so.on_part_built = [&built] { built.advance(); };
  PartSolids solids = build_part_solids(plan, catalog.entries, so);
  built.finish();

  const bool binary = options_.stl == "binary";
  const auto stl = [&](const TriangleMesh& m, const std::string& name) {
    return binary ? io::stl_binary(m, "rif " + name + ", mm") : io::stl_ascii(m, name);
  };
  const fs::path out(ctx.output_dir());
  std::size_t files = solids.parts.size();
  for (const DecomposedDesign& dd : plan.decomposition.designs)
    files += (options_.design_parts ? dd.cages.size() : 0) + (options_.assembly ? 2 : 0);
  pipeline::Progress written = ctx.progress("files written", files);
  for (const PartSolid& p : solids.parts) {
    io::write_file_atomically((out / "parts" / (instance_stem(p.name) + ".stl")).string(), stl(p.mesh, "part " + p.name));
    written.advance();
  }

  const Decomposition& d = plan.decomposition;
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    if (!options_.design_parts && !options_.assembly) break;
    const fs::path folder = design_folder(ctx.output_dir(), dd.design);
    std::vector<TriangleMesh> placed;
    std::vector<std::string> stems;
    placed.reserve(dd.cages.size());
    for (std::size_t ci = 0; ci < dd.cages.size(); ++ci) {
      const DecomposedCage& c = dd.cages[ci];
      const std::string instance = di < plan.designs.size() && ci < plan.designs[di].assembly.parts.size()
                                       ? plan.designs[di].assembly.parts[ci].name
                                       : d.part(c.part).name;
      placed.push_back(transformed(solids.parts.at(c.part.value).mesh, c.pose));
      stems.push_back(instance_stem(instance));
      if (options_.design_parts) {
        io::write_file_atomically((folder / (stems.back() + ".stl")).string(),
                                  stl(placed.back(), dd.design + " " + instance));
        written.advance();
      }
    }
    if (options_.assembly) {
      std::vector<io::ObjObject> objects;
      std::vector<io::ObjMaterial> materials;
      std::set<std::uint32_t> listed;
      for (std::size_t ci = 0; ci < dd.cages.size(); ++ci) {
        const DecompositionPart& part = d.part(dd.cages[ci].part);
        objects.push_back({stems[ci], part_material(part.name), &placed[ci]});
        if (listed.insert(part.id.value).second)
          materials.push_back({part_material(part.name), io::palette_colour(part.id.value)});
      }
      io::write_file_atomically((folder / "assembly.obj").string(), io::obj_text(objects, "assembly.mtl"));
      io::write_file_atomically((folder / "assembly.mtl").string(), io::mtl_text(materials));
      written.advance(2);
    }
  }

  written.finish();
  for (const std::string& w : solids.warnings) ctx.warn("exporters.meshes: " + w);
  std::size_t triangles = 0;
  for (const PartSolid& p : solids.parts) triangles += p.mesh.triangles.size();
  ctx.info("exporters.meshes: " + std::to_string(solids.parts.size()) + " parts (" + std::to_string(triangles) +
           " triangles), " + std::to_string(solids.swaps) + " mortise/tenon swaps, " +
           std::to_string(solids.warnings.size()) + " warnings");
  ctx.put_value(std::move(solids));
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_meshes(Registry& registry) {
  registry.add_plugin<exporters::MeshesExporter>(
      PluginKind::Exporter, "meshes",
      "cuts the planned joints into every common part and writes the parts and each design's placed parts "
      "as STL and a coloured OBJ, in mm");
}

}  // namespace rif::plugins
