// exporters.gltf, read back with tinygltf's own loader: a named node per placement (a part
// placed twice gets two nodes sharing its mesh), a material per common part, poses as in the
// plan, y-up metres at the root, and the disassembly animation: every move along its
// direction, every part gone at the end.

#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "export_fixtures.hpp"
#include "plugins/exporters/gltf/gltf.hpp"
#include "rif/render/motion.hpp"

namespace rif::export_test {
namespace {

using plugins::exporters::GltfExporter;

tinygltf::Model load_glb(const std::string& bytes) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned>(bytes.size()));
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  return m;
}

// The floats an accessor holds (tightly packed, as rif writes them).
std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(accessor));
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  const int n = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  std::vector<float> out(a.count * static_cast<std::size_t>(n));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  std::memcpy(out.data(), m.buffers[0].data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(float));
  return out;
}

const tinygltf::Animation* animation(const tinygltf::Model& m, const std::string& name) {
  for (const auto& a : m.animations)
    if (a.name == name) return &a;
  return nullptr;
}

TEST(Gltf, NodePerPlacementSharedMeshesMaterialsAndPoses) {
  const PlanWithSolids& p = bench_and_table();
  GltfExporter stage(GltfExporter::Options{});
  const std::string dir = run_stage(stage, p, "gltf-bench");
  const tinygltf::Model m = load_glb(test::read_text(dir + "/designs/bench/bench.glb"));
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.scenes[0].name, "bench");
  const tinygltf::Node& root = m.nodes.at(static_cast<std::size_t>(m.scenes[0].nodes.at(0)));
  EXPECT_EQ(root.name, "bench");
  ASSERT_EQ(root.rotation.size(), 4u);
  EXPECT_NEAR(root.rotation[0], -std::sqrt(0.5), 1e-9);  // z up becomes y up
  EXPECT_EQ(root.scale, (std::vector<double>{0.001, 0.001, 0.001}));
  std::vector<std::string> names;
  std::map<std::string, int> mesh_of;
  for (const int c : root.children) {
    const tinygltf::Node& n = m.nodes.at(static_cast<std::size_t>(c));
    names.push_back(n.name);
    mesh_of[n.name] = n.mesh;
    EXPECT_TRUE(n.extras.Has("part") && n.extras.Has("key") && n.extras.Has("cage")) << n.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"P1", "P1#2", "P2"}));
  EXPECT_EQ(mesh_of["P1"], mesh_of["P1#2"]);  // one mesh per common part
  EXPECT_NE(mesh_of["P1"], mesh_of["P2"]);
  EXPECT_EQ(m.meshes.size(), 2u);
  EXPECT_EQ(m.meshes.at(static_cast<std::size_t>(mesh_of["P1"])).name, "P1");
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].name, "part_P1");
  EXPECT_NE(m.materials[0].pbrMetallicRoughness.baseColorFactor, m.materials[1].pbrMetallicRoughness.baseColorFactor);
  // The second leg stands at x = 360 mm, as placed.
  const tinygltf::Node& right = m.nodes.at(static_cast<std::size_t>(root.children[1]));
  EXPECT_EQ(right.translation, (std::vector<double>{360, 0, 0}));
  // The leg's mesh spans its part: 40 x 40 x 300 mm with its joints.
  const tinygltf::Accessor& pos = m.accessors.at(
      static_cast<std::size_t>(m.meshes.at(static_cast<std::size_t>(mesh_of["P1"])).primitives.at(0).attributes.at("POSITION")));
  ASSERT_EQ(pos.maxValues.size(), 3u);
  EXPECT_NEAR(pos.maxValues[2] - pos.minValues[2], 300, 30);
  EXPECT_EQ(pos.count % 3, 0u);
  // The table: one leg, one node.
  const tinygltf::Model t = load_glb(test::read_text(dir + "/designs/table/table.glb"));
  EXPECT_EQ(t.nodes.size(), 3u);
}

// The main job: the animation plays the plan's moves along their directions and ends with
// every part scaled to nothing.
TEST(Gltf, DisassemblyAnimationFollowsThePlan) {
  const PlanWithSolids& p = main_job();
  for (std::size_t di = 0; di < p.plan.designs.size(); ++di) {
    const DesignPlan& d = p.plan.designs[di];
    const tinygltf::Model m = load_glb(plugins::exporters::design_glb(p.plan, di, &p.solids, 1.5));
    const tinygltf::Animation* anim = animation(m, "disassembly");
    ASSERT_NE(anim, nullptr) << d.design;
    ASSERT_NE(animation(m, "exploded"), nullptr);
    const render::DesignMotion motion =
        render::design_motion(d, render::placement_bounds(p.plan, di, &p.solids));
    std::map<int, std::vector<float>> translation, scale;
    std::vector<float> times;
    for (const tinygltf::AnimationChannel& c : anim->channels) {
      const tinygltf::AnimationSampler& s = anim->samplers.at(static_cast<std::size_t>(c.sampler));
      times = floats(m, s.input);
      (c.target_path == "translation" ? translation : scale)[c.target_node] = floats(m, s.output);
      EXPECT_EQ(s.interpolation, c.target_path == "scale" ? "STEP" : "LINEAR");
    }
    ASSERT_EQ(times.size(), 1 + 2 * d.disassembly.moves.size()) << d.design;
    EXPECT_FLOAT_EQ(times.back(), static_cast<float>(1.5 * static_cast<double>(d.disassembly.moves.size())));
    ASSERT_EQ(translation.size(), d.assembly.parts.size());
    const std::vector<int>& nodes = m.nodes[0].children;
    for (std::size_t k = 0; k < motion.steps.size(); ++k) {
      const Vec3i u = unit(motion.steps[k].direction);
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::vector<float>& t = translation[nodes[i]];
        const bool moves = std::count(motion.steps[k].placements.begin(), motion.steps[k].placements.end(), i) > 0;
        // Keys 1 + 2k (start of move k) and 2 + 2k (its end).
        for (int a = 0; a < 3; ++a) {
          const double delta = t[(2 + 2 * k) * 3 + static_cast<std::size_t>(a)] - t[(1 + 2 * k) * 3 + static_cast<std::size_t>(a)];
          if (moves) EXPECT_NEAR(delta, u[a] * motion.steps[k].distance, 1e-2) << d.design << " move " << k;
          else EXPECT_EQ(delta, 0) << d.design << " move " << k << " node " << m.nodes[static_cast<std::size_t>(nodes[i])].name;
        }
      }
    }
    for (const int n : nodes) {
      const std::vector<float>& s = scale[n];
      EXPECT_EQ(s[0], 1.0f);
      EXPECT_EQ(s[s.size() - 3], 0.0f) << d.design << ": " << m.nodes[static_cast<std::size_t>(n)].name << " is not gone";
    }
  }
}

TEST(Gltf, OutOfRangeDesignIsAnError) {
  EXPECT_THROW(plugins::exporters::design_glb(bench_and_table().plan, 9, nullptr, 1.0), std::out_of_range);
}

}  // namespace
}  // namespace rif::export_test
