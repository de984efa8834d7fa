#include "gltf.hpp"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rif/geometry/solid_mesh.hpp"
#include "rif/io/files.hpp"
#include "rif/plugin/registry.hpp"
#include "rif/render/motion.hpp"
#include "rif/render/pictures.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;
using render::Vec3d;

// The parts of the model that every accessor goes through: one buffer, views 4-byte aligned.
class Builder {
 public:
  Builder() { model_.buffers.emplace_back(); }
  tinygltf::Model& model() { return model_; }

  // An accessor over `values` (floats, `components` per element), with min and max when asked
  // (positions and animation times must have them).
  int floats(const std::vector<float>& values, int type, int components, bool bounds, int target = 0) {
    const int view = add_view(values.data(), values.size() * sizeof(float), target);
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = values.size() / static_cast<std::size_t>(components);
    if (bounds && a.count > 0) {
      a.minValues.assign(static_cast<std::size_t>(components), 1e300);
      a.maxValues.assign(static_cast<std::size_t>(components), -1e300);
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(components);
        a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[i]));
        a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  int add_view(const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data.size();
    v.byteLength = size;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model_.bufferViews.push_back(v);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  tinygltf::Model model_;
};

// The unit quaternion (x, y, z, w) of a proper rotation matrix.
std::vector<double> quaternion(const Rotation& r) {
  const Vec3i c0 = r.apply(Vec3i{1, 0, 0}), c1 = r.apply(Vec3i{0, 1, 0}), c2 = r.apply(Vec3i{0, 0, 1});
  const double m[3][3] = {{double(c0.x), double(c1.x), double(c2.x)},
                          {double(c0.y), double(c1.y), double(c2.y)},
                          {double(c0.z), double(c1.z), double(c2.z)}};
  const double trace = m[0][0] + m[1][1] + m[2][2];
  double x, y, z, w;
  if (trace > 0) {
    const double s = std::sqrt(trace + 1.0) * 2;
    w = 0.25 * s;
    x = (m[2][1] - m[1][2]) / s;
    y = (m[0][2] - m[2][0]) / s;
    z = (m[1][0] - m[0][1]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2;
    w = (m[2][1] - m[1][2]) / s;
    x = 0.25 * s;
    y = (m[0][1] + m[1][0]) / s;
    z = (m[0][2] + m[2][0]) / s;
  } else if (m[1][1] > m[2][2]) {
    const double s = std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2;
    w = (m[0][2] - m[2][0]) / s;
    x = (m[0][1] + m[1][0]) / s;
    y = 0.25 * s;
    z = (m[1][2] + m[2][1]) / s;
  } else {
    const double s = std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2;
    w = (m[1][0] - m[0][1]) / s;
    x = (m[0][2] + m[2][0]) / s;
    y = (m[1][2] + m[2][1]) / s;
    z = 0.25 * s;
  }
  return {x, y, z, w};
}

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// The mesh of one common part: flat-shaded triangles in mm, in the part's frame.
int part_mesh(Builder& b, const std::string& name, const TriangleMesh& mesh, int material) {
  std::vector<float> positions, normals;
  positions.reserve(mesh.triangles.size() * 9);
  normals.reserve(mesh.triangles.size() * 9);
  for (const auto& t : mesh.triangles) {
    const auto& p = mesh.vertices[t[0]];
    const auto& q = mesh.vertices[t[1]];
    const auto& r = mesh.vertices[t[2]];
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len == 0) continue;  // a degenerate triangle shows nothing
    for (double& c : n) c /= len;
    for (const auto* vertex : {&p, &q, &r})
      for (int a = 0; a < 3; ++a) {
        positions.push_back(static_cast<float>((*vertex)[static_cast<std::size_t>(a)] / kUnitsPerMm));
        normals.push_back(static_cast<float>(n[a]));
      }
  }
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = b.floats(positions, TINYGLTF_TYPE_VEC3, 3, true, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["NORMAL"] = b.floats(normals, TINYGLTF_TYPE_VEC3, 3, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.material = material;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh m;
  m.name = name;
  m.primitives.push_back(prim);
  b.model().meshes.push_back(m);
  return static_cast<int>(b.model().meshes.size()) - 1;
}

int part_material(Builder& b, const DecompositionPart& part) {
  const render::Colour c = render::part_colour(part.id.value);
  tinygltf::Material m;
  m.name = "part_" + part.name;
  m.pbrMetallicRoughness.baseColorFactor = {srgb_to_linear(c[0]), srgb_to_linear(c[1]), srgb_to_linear(c[2]), 1.0};
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 0.8;
  b.model().materials.push_back(m);
  return static_cast<int>(b.model().materials.size()) - 1;
}

// A channel of `node`'s `path` through `values` at the animation's times.
void add_channel(tinygltf::Animation& anim, Builder& b, int times, int node, const std::string& path,
                 const std::vector<float>& values, const std::string& interpolation) {
  tinygltf::AnimationSampler s;
  s.input = times;
  s.output = b.floats(values, TINYGLTF_TYPE_VEC3, 3, false);
  s.interpolation = interpolation;
  anim.samplers.push_back(s);
  tinygltf::AnimationChannel c;
  c.sampler = static_cast<int>(anim.samplers.size()) - 1;
  c.target_node = node;
  c.target_path = path;
  anim.channels.push_back(c);
}

// The disassembly: move k runs from (k + 1/4) S to (k + 1) S; a part's scale drops to 0 at the
// end of the move after which it is gone.
tinygltf::Animation disassembly_animation(Builder& b, const render::DesignMotion& motion, const std::vector<Vec3d>& base,
                                          const std::vector<int>& nodes, double step_seconds) {
  const std::size_t n = base.size(), steps = motion.steps.size();
  std::vector<float> times{0.0f};
  for (std::size_t k = 0; k < steps; ++k) {
    times.push_back(static_cast<float>((static_cast<double>(k) + 0.25) * step_seconds));
    times.push_back(static_cast<float>((static_cast<double>(k) + 1.0) * step_seconds));
  }
  tinygltf::Animation anim;
  anim.name = "disassembly";
  const int input = b.floats(times, TINYGLTF_TYPE_SCALAR, 1, true);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<float> translation, scale;
    bool gone = false;
    const auto key = [&](const Vec3d& offset) {
      for (int a = 0; a < 3; ++a) translation.push_back(static_cast<float>(base[i][static_cast<std::size_t>(a)] + offset[static_cast<std::size_t>(a)]));
      for (int a = 0; a < 3; ++a) scale.push_back(gone ? 0.0f : 1.0f);
    };
    key({0, 0, 0});
    for (std::size_t k = 0; k < steps; ++k) {
      key(render::offsets_after(motion, k, n)[i]);
      const auto& g = motion.steps[k].gone;
      if (std::find(g.begin(), g.end(), i) != g.end()) gone = true;
      key(render::offsets_after(motion, k + 1, n)[i]);
    }
    add_channel(anim, b, input, nodes[i], "translation", translation, "LINEAR");
    add_channel(anim, b, input, nodes[i], "scale", scale, "STEP");
  }
  return anim;
}

tinygltf::Animation exploded_animation(Builder& b, const render::DesignMotion& motion, const std::vector<Vec3d>& base,
                                       const std::vector<int>& nodes) {
  tinygltf::Animation anim;
  anim.name = "exploded";
  const int input = b.floats({0.0f, 1.0f}, TINYGLTF_TYPE_SCALAR, 1, true);
  for (std::size_t i = 0; i < base.size(); ++i) {
    std::vector<float> t;
    for (int a = 0; a < 3; ++a) t.push_back(static_cast<float>(base[i][static_cast<std::size_t>(a)]));
    for (int a = 0; a < 3; ++a)
      t.push_back(static_cast<float>(base[i][static_cast<std::size_t>(a)] + motion.exploded[i][static_cast<std::size_t>(a)]));
    add_channel(anim, b, input, nodes[i], "translation", t, "LINEAR");
  }
  return anim;
}

}  // namespace

std::string design_glb(const JointPlan& plan, std::size_t design, const PartSolids* solids, double step_seconds) {
  const DesignPlan& dp = plan.designs.at(design);
  const DecomposedDesign& dd = plan.decomposition.designs.at(design);
  Builder b;
  tinygltf::Model& m = b.model();
  m.asset.version = "2.0";
  m.asset.generator = "rif";

  // The root: rif's z-up millimetres as glTF's y-up metres (a quarter turn about x).
  tinygltf::Node root;
  root.name = dp.design;
  root.rotation = {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  root.scale = {0.001, 0.001, 0.001};
  m.nodes.push_back(root);

  std::map<std::uint32_t, int> mesh_of;  // common part -> mesh
  std::vector<int> nodes;
  std::vector<Vec3d> base;
  std::vector<bool> is_key(dd.cages.size(), false);
  for (const CageId k : dp.keys)
    if (k.value < is_key.size()) is_key[k.value] = true;
  for (std::size_t i = 0; i < dd.cages.size(); ++i) {
    const DecomposedCage& c = dd.cages[i];
    const DecompositionPart& part = plan.decomposition.part(c.part);
    if (!mesh_of.count(c.part.value)) {
      const bool solid = solids && c.part.value < solids->parts.size() && !solids->parts[c.part.value].mesh.triangles.empty();
      const TriangleMesh mesh = solid ? solids->parts[c.part.value].mesh : box_mesh(Box{{0, 0, 0}, part.size});
      mesh_of[c.part.value] = part_mesh(b, part.name, mesh, part_material(b, part));
    }
    tinygltf::Node node;
    node.name = i < dp.assembly.parts.size() ? dp.assembly.parts[i].name : part.name;
    node.mesh = mesh_of[c.part.value];
    node.rotation = quaternion(c.pose.rotation);
    base.push_back({static_cast<double>(c.pose.translation.x) / kUnitsPerMm,
                    static_cast<double>(c.pose.translation.y) / kUnitsPerMm,
                    static_cast<double>(c.pose.translation.z) / kUnitsPerMm});
    node.translation = {base.back()[0], base.back()[1], base.back()[2]};
    node.extras = tinygltf::Value(tinygltf::Value::Object{{"part", tinygltf::Value(part.name)},
                                                          {"cage", tinygltf::Value(c.label)},
                                                          {"key", tinygltf::Value(static_cast<bool>(is_key[i]))}});
    m.nodes.push_back(node);
    nodes.push_back(static_cast<int>(m.nodes.size()) - 1);
    m.nodes[0].children.push_back(nodes.back());
  }

  tinygltf::Scene scene;
  scene.name = dp.design;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  if (!nodes.empty() && nodes.size() == dp.assembly.parts.size()) {
    const render::DesignMotion motion = render::design_motion(dp, render::placement_bounds(plan, design, solids));
    if (!motion.steps.empty()) m.animations.push_back(disassembly_animation(b, motion, base, nodes, step_seconds));
    m.animations.push_back(exploded_animation(b, motion, base, nodes));
  }

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true))
    throw std::runtime_error("exporters.gltf: tinygltf could not encode design '" + dp.design + "'");
  return out.str();
}

const config::Schema<GltfExporter::Options>& GltfExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.gltf options");
    s.field("step_seconds", &Options::step_seconds, "seconds per move of the disassembly animation").gt(0).le(60);
    return s;
  }();
  return schema;
}

GltfExporter::GltfExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> GltfExporter::needs() const { return {JointPlan::kArtifact}; }

void GltfExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();
  const PartSolids* solids = ctx.has<PartSolids>() ? &ctx.get<PartSolids>() : nullptr;
  pipeline::Progress written = ctx.progress("files written", plan.designs.size());
  for (std::size_t di = 0; di < plan.designs.size(); ++di) {
    const std::string& name = plan.designs[di].design;
    const fs::path file = fs::path(ctx.output_dir()) / "designs" / name / (name + ".glb");
    io::write_file_atomically(file.string(), design_glb(plan, di, solids, options_.step_seconds));
    written.advance();
  }
  written.finish();
  ctx.info("exporters.gltf: wrote " + std::to_string(plan.designs.size()) + " glTF files (designs/<name>/<name>.glb)");
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_gltf(Registry& registry) {
  registry.add_plugin<exporters::GltfExporter>(
      PluginKind::Exporter, "gltf",
      "writes each design as glTF 2.0 (.glb): a named node per placed part, a material per common part, the "
      "disassembly as an animation");
}

}  // namespace rif::plugins
