#include "rif/render/pictures.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>

#include "rif/geometry/solid_mesh.hpp"
#include "rif/io/mesh_write.hpp"

namespace rif::render {

namespace {

// The meshes of one design, in the parts' own frames (mm), and where each placement puts its
// part.
struct DesignScene {
  std::vector<TriangleMesh> meshes;        // per common part, mm
  std::vector<std::size_t> part_of;        // per placement
  std::vector<Affine> place;               // per placement, part frame (mm) -> world (mm)
};

TriangleMesh in_mm(TriangleMesh m) {
  for (auto& v : m.vertices)
    for (double& c : v) c /= static_cast<double>(kUnitsPerMm);
  return m;
}

Affine placement(const Transform& pose) {
  Affine a;
  const Vec3i cols[3] = {pose.rotation.apply(Vec3i{1, 0, 0}), pose.rotation.apply(Vec3i{0, 1, 0}),
                         pose.rotation.apply(Vec3i{0, 0, 1})};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) a.linear[r][c] = static_cast<double>(cols[c][static_cast<int>(r)]);
  for (std::size_t r = 0; r < 3; ++r)
    a.offset[r] = static_cast<double>(pose.translation[static_cast<int>(r)]) / kUnitsPerMm;
  return a;
}

DesignScene design_scene(const JointPlan& plan, std::size_t design, const PartSolids* solids) {
  if (design >= plan.designs.size() || design >= plan.decomposition.designs.size())
    throw std::out_of_range("render: no design " + std::to_string(design) + " in the plan");
  DesignScene s;
  const Decomposition& d = plan.decomposition;
  s.meshes.resize(d.parts.size());
  for (std::size_t p = 0; p < d.parts.size(); ++p) {
    const bool solid = solids && p < solids->parts.size() && !solids->parts[p].mesh.triangles.empty();
    s.meshes[p] = in_mm(solid ? solids->parts[p].mesh : box_mesh(Box{{0, 0, 0}, d.parts[p].size}));
  }
  for (const DecomposedCage& c : d.designs[design].cages) {
    s.part_of.push_back(c.part.value);
    s.place.push_back(placement(c.pose));
  }
  return s;
}

SceneMesh scene_mesh(const DesignScene& s, std::size_t placement, const Vec3d& offset) {
  SceneMesh m;
  m.mesh = &s.meshes[s.part_of[placement]];
  m.place = s.place[placement];
  for (std::size_t a = 0; a < 3; ++a) m.place.offset[a] += offset[a];
  m.colour = part_colour(s.part_of[placement]);
  return m;
}

double largest_extent(const JointPlan& plan, std::size_t design) {
  const std::vector<Box> bounds = placement_bounds(plan, design, nullptr);
  if (bounds.empty()) return 1;
  Box all = bounds.front();
  for (const Box& b : bounds) all = all.united(b);
  const Vec3i size = all.size();
  return static_cast<double>(std::max({size.x, size.y, size.z})) / kUnitsPerMm;
}

}  // namespace

Colour part_colour(std::size_t part) { return io::palette_colour(part); }

Image design_picture(const JointPlan& plan, std::size_t design, const PartSolids* solids,
                     const std::vector<Vec3d>& offsets, const View& view) {
  const DesignScene s = design_scene(plan, design, solids);
  Scene scene;
  for (std::size_t i = 0; i < s.part_of.size(); ++i)
    scene.meshes.push_back(scene_mesh(s, i, i < offsets.size() ? offsets[i] : Vec3d{0, 0, 0}));
  return render(scene, view);
}

Image exploded_picture(const JointPlan& plan, std::size_t design, const PartSolids* solids, const View& view) {
  if (design >= plan.designs.size()) throw std::out_of_range("render: no design " + std::to_string(design));
  const DesignMotion m = design_motion(plan.designs[design], placement_bounds(plan, design, solids));
  return design_picture(plan, design, solids, m.exploded, view);
}

Image step_picture(const JointPlan& plan, std::size_t design, const PartSolids* solids,
                   const std::vector<std::size_t>& placed, const std::vector<std::size_t>& moving,
                   std::optional<Direction> direction, const View& view) {
  const DesignScene s = design_scene(plan, design, solids);
  const std::size_t n = s.part_of.size();
  Scene scene;
  // Each placement once, whatever the lists repeat.
  std::vector<bool> drawn(n, false);
  for (const std::size_t i : moving)
    if (i < n) drawn[i] = true;
  for (const std::size_t i : placed)
    if (i < n && !drawn[i]) {
      drawn[i] = true;
      scene.meshes.push_back(scene_mesh(s, i, {0, 0, 0}));
    }
  // The moving parts wait a third of the design's size back along their way in.
  Vec3d back{0, 0, 0};
  if (direction) {
    const Vec3d u = unit_vector(*direction);
    const double gap = 0.35 * largest_extent(plan, design);
    back = {-u[0] * gap, -u[1] * gap, -u[2] * gap};
  }
  Vec3d centre{0, 0, 0};
  std::size_t count = 0;
  std::vector<bool> moved(n, false);
  for (const std::size_t i : moving) {
    if (i >= n || moved[i]) continue;
    moved[i] = true;
    SceneMesh m = scene_mesh(s, i, back);
    m.highlight = true;
    scene.meshes.push_back(m);
    // The arrow runs from the centre of the parts' bounds, where they wait, to their place.
    const Box b = placement_bounds(plan, design, solids)[i];
    for (int a = 0; a < 3; ++a) centre[static_cast<std::size_t>(a)] += static_cast<double>(b.min[a] + b.max[a]) / 2 / kUnitsPerMm;
    ++count;
  }
  if (direction && count > 0) {
    for (double& c : centre) c /= static_cast<double>(count);
    SceneArrow arrow;
    arrow.from = {centre[0] + back[0], centre[1] + back[1], centre[2] + back[2]};
    arrow.to = {centre[0] + back[0] * 0.25, centre[1] + back[1] * 0.25, centre[2] + back[2] * 0.25};
    scene.arrows.push_back(arrow);
  }
  return render(scene, view);
}

}  // namespace rif::render
