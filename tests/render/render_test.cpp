// The offscreen renderer, PNG files, the disassembly as motion, and the pictures of a real plan:
// what is drawn lands where the camera says, with light, outlines and arrows; PNGs read back
// as written; every move clears the group it leaves and every part is gone at the end; the
// pictures of the main job's designs are neither blank nor the same.

#include <gtest/gtest.h>

#include <set>

#include "rif/analysis/disassembly.hpp"
#include "rif/geometry/solid_mesh.hpp"
#include "rif/io/png.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/render/motion.hpp"
#include "rif/render/pictures.hpp"
#include "rif/render/raster.hpp"
#include "support/experiments.hpp"
#include "support/fixtures.hpp"

namespace rif::render {
namespace {

// The main job up to its part solids, once per process.
const pipeline::ExperimentRun& main_job() {
  static const pipeline::ExperimentRun run = [] {
    pipeline::RunOptions options;
    options.output_dir = test::scratch_dir("render-main-job");
    return pipeline::run_experiment(test::source_path("configs/step_ladder_chair.yaml"), {}, test::shared_registry(),
                                    options, "meshes");
  }();
  return run;
}

// A 100 mm cube at the origin, in mm.
TriangleMesh cube_mm() {
  TriangleMesh m = box_mesh(test::box(0, 0, 0, 100, 100, 100));
  for (auto& v : m.vertices)
    for (double& c : v) c /= kUnitsPerMm;
  return m;
}

bool is_background(const Image& img, int x, int y) {
  const auto p = img.at(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

std::size_t covered(const Image& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += !is_background(img, x, y);
  return n;
}

TEST(Raster, CubeFillsTheMiddleLitFromAbove) {
  const TriangleMesh cube = cube_mm();
  Scene scene;
  scene.meshes.push_back({&cube, Affine::identity(), {0.2, 0.4, 0.8}});
  View view;
  view.width = 200;
  view.height = 150;
  const Image img = render(scene, view);
  ASSERT_EQ(img.rgb.size(), 200u * 150u * 3u);
  EXPECT_FALSE(is_background(img, 100, 75));
  EXPECT_TRUE(is_background(img, 2, 2));
  EXPECT_TRUE(is_background(img, 197, 147));
  // Fitted with the margin: the drawing spans most of the height, none of the margin.
  int top = -1, bottom = -1;
  for (int y = 0; y < img.height; ++y)
    if (!is_background(img, 100, y)) {
      if (top < 0) top = y;
      bottom = y;
    }
  EXPECT_LE(top, 12);
  EXPECT_GE(bottom, 137);
  EXPECT_GE(top, 5);
  // The top face (seen from above) is lighter than the sides; all are the cube's blue.
  const auto upper = img.at(100, top + 12), lower = img.at(100, bottom - 12);
  EXPECT_GT(upper[2], upper[0]);
  EXPECT_GT(upper[0] + upper[1] + upper[2], lower[0] + lower[1] + lower[2]);
  // Same scene, same pixels.
  EXPECT_EQ(render(scene, view).rgb, img.rgb);
}

TEST(Raster, OutlinesArrowsAndGhosts) {
  const TriangleMesh cube = cube_mm();
  Scene scene;
  scene.meshes.push_back({&cube, Affine::identity(), {0.9, 0.9, 0.2}});
  View view;
  view.width = 240;
  view.height = 180;
  view.outlines = false;
  const Image plain = render(scene, view);
  view.outlines = true;
  const Image lined = render(scene, view);
  // The silhouette and the cube's three visible edges are drawn dark.
  std::size_t darker = 0;
  for (std::size_t i = 0; i < lined.rgb.size(); i += 3) {
    const int before = plain.rgb[i] + plain.rgb[i + 1] + plain.rgb[i + 2];
    const int after = lined.rgb[i] + lined.rgb[i + 1] + lined.rgb[i + 2];
    darker += before - after > 90;
  }
  EXPECT_GT(darker, 300u);
  // An arrow beside the cube draws red.
  Affine right = Affine::identity();
  right.offset = {300, 0, 0};
  scene.meshes.push_back({&cube, right, {0.9, 0.9, 0.2}});
  scene.arrows.push_back({{150, 50, 250}, {150, 50, 120}, {0.85, 0.1, 0.1}});
  const Image arrow = render(scene, view);
  std::size_t red = 0;
  for (std::size_t i = 0; i < arrow.rgb.size(); i += 3) red += arrow.rgb[i] > 180 && arrow.rgb[i + 1] < 60 && arrow.rgb[i + 2] < 60;
  EXPECT_GT(red, 30u);
  // A ghost is drawn lighter than the same part opaque.
  scene.arrows.clear();
  const Image opaque = render(scene, view);
  scene.meshes[1].opacity = 0.3;
  const Image ghost = render(scene, view);
  const auto brightness_right = [](const Image& img) {
    long sum = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = img.width / 2; x < img.width; ++x) {
        const auto p = img.at(x, y);
        sum += p[0] + p[1] + p[2];
      }
    return sum;
  };
  EXPECT_GT(brightness_right(ghost), brightness_right(opaque));
  EXPECT_LT(brightness_right(ghost), 255L * 3 * (view.width - view.width / 2) * view.height);
}

TEST(Raster, RejectsBadSizesAndDrawsEmptyScenes) {
  View v;
  v.width = 0;
  EXPECT_THROW(render(Scene{}, v), std::invalid_argument);
  v.width = 10;
  v.supersample = 9;
  EXPECT_THROW(render(Scene{}, v), std::invalid_argument);
  v.supersample = 1;
  v.height = 10;
  EXPECT_EQ(covered(render(Scene{}, v)), 0u);
}

TEST(Png, RoundTripAndErrors) {
  std::vector<std::uint8_t> rgb(7 * 5 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 37);
  const std::string png = io::png_bytes(7, 5, rgb);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const io::RgbPicture back = io::decode_png(png);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, rgb);
  EXPECT_THROW(io::png_bytes(7, 6, rgb), std::invalid_argument);
  try {
    io::decode_png("not a png at all", "x.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.png: not a PNG file"), std::string::npos);
  }
  EXPECT_THROW(io::decode_png(png.substr(0, png.size() / 2), "half.png"), std::runtime_error);
}

// Three boxes in a row with no joints: each move clears what it leaves, all are gone at the end.
TEST(Motion, MovesClearTheGroupTheyLeave) {
  DesignPlan d;
  d.design = "row";
  d.assembly.parts = {{"A", test::box(0, 0, 0, 10, 10, 10)}, {"B", test::box(10, 0, 0, 20, 10, 10)},
                      {"C", test::box(20, 0, 0, 30, 10, 10)}};
  d.disassembly = plan_disassembly(d.assembly);
  ASSERT_EQ(d.disassembly.status, DisassemblyStatus::Disassembled);
  std::vector<Box> bounds;
  for (const AssemblyPart& p : d.assembly.parts) bounds.push_back(p.box);
  const DesignMotion m = design_motion(d, bounds);
  ASSERT_EQ(m.steps.size(), d.disassembly.moves.size());
  EXPECT_TRUE(m.complete);
  std::multiset<std::size_t> gone;
  for (std::size_t k = 0; k < m.steps.size(); ++k) {
    const MotionStep& s = m.steps[k];
    gone.insert(s.gone.begin(), s.gone.end());
    const std::vector<Vec3d> after = offsets_after(m, k + 1, 3);
    // Along the move's axis, the moved box and the boxes left behind no longer overlap.
    const int a = axis(s.direction);
    for (const std::size_t i : s.placements)
      for (const std::size_t j : s.staying) {
        const double lo_i = bounds[i].min[a] / 1000.0 + after[i][static_cast<std::size_t>(a)];
        const double hi_i = bounds[i].max[a] / 1000.0 + after[i][static_cast<std::size_t>(a)];
        const double lo_j = bounds[j].min[a] / 1000.0 + after[j][static_cast<std::size_t>(a)];
        const double hi_j = bounds[j].max[a] / 1000.0 + after[j][static_cast<std::size_t>(a)];
        EXPECT_TRUE(hi_i <= lo_j || hi_j <= lo_i) << "step " << k;
      }
  }
  EXPECT_EQ(gone, (std::multiset<std::size_t>{0, 1, 2}));
  // The exploded view moves parts less far than the disassembly, but apart.
  const std::vector<Vec3d> end = offsets_after(m, m.steps.size(), 3);
  double explode = 0, travel = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t a = 0; a < 3; ++a) {
      explode += std::abs(m.exploded[i][a]);
      travel += std::abs(end[i][a]);
    }
  EXPECT_GT(explode, 0);
  EXPECT_LT(explode, travel);
  EXPECT_THROW(design_motion(d, {}), std::invalid_argument);
}

// The main job's chair: a group leaves whole ({P1, P5} along -x) and is taken apart afterwards.
TEST(Motion, SubAssembliesComeApartAfterTheyLeave) {
  const pipeline::ExperimentRun& run = main_job();
  const JointPlan& plan = run.context->get<JointPlan>();
  const PartSolids& solids = run.context->get<PartSolids>();
  for (std::size_t di = 0; di < plan.designs.size(); ++di) {
    const DesignPlan& d = plan.designs[di];
    const DesignMotion m = design_motion(d, placement_bounds(plan, di, &solids));
    EXPECT_TRUE(m.complete) << d.design;
    std::multiset<std::size_t> gone;
    bool group_then_apart = false;
    for (std::size_t k = 0; k < m.steps.size(); ++k) {
      gone.insert(m.steps[k].gone.begin(), m.steps[k].gone.end());
      EXPECT_GT(m.steps[k].distance, 0);
      if (m.steps[k].placements.size() < 2) continue;
      for (std::size_t later = k + 1; later < m.steps.size(); ++later) {
        std::vector<std::size_t> inside = m.steps[later].placements;
        inside.insert(inside.end(), m.steps[later].staying.begin(), m.steps[later].staying.end());
        std::sort(inside.begin(), inside.end());
        if (inside == m.steps[k].placements) group_then_apart = true;
      }
    }
    EXPECT_TRUE(group_then_apart) << d.design << ": a group left whole and was then taken apart";
    EXPECT_EQ(gone.size(), d.assembly.parts.size()) << d.design;
    EXPECT_EQ(std::set<std::size_t>(gone.begin(), gone.end()).size(), d.assembly.parts.size()) << d.design;
  }
}

TEST(Pictures, MainJobDesignsAreDrawnAssembledExplodedAndByStep) {
  const pipeline::ExperimentRun& run = main_job();
  const JointPlan& plan = run.context->get<JointPlan>();
  const PartSolids& solids = run.context->get<PartSolids>();
  View view;
  view.width = 320;
  view.height = 240;
  view.supersample = 2;
  const Image assembled = design_picture(plan, 1, &solids, {}, view);
  const Image exploded = exploded_picture(plan, 1, &solids, view);
  const Image boxes = design_picture(plan, 1, nullptr, {}, view);
  EXPECT_GT(covered(assembled), 320u * 240u / 10);
  EXPECT_GT(covered(exploded), 320u * 240u / 10);
  EXPECT_NE(assembled.rgb, exploded.rgb);
  EXPECT_NE(assembled.rgb, boxes.rgb);  // the joints show
  // Many colours: parts are coloured by common part.
  std::set<std::array<std::uint8_t, 3>> colours;
  for (int y = 0; y < assembled.height; y += 3)
    for (int x = 0; x < assembled.width; x += 3) colours.insert(assembled.at(x, y));
  EXPECT_GT(colours.size(), 20u);
  // A step: one part going in with an arrow; the first step has no arrow.
  const Image step = step_picture(plan, 1, &solids, {0, 1, 2}, {3}, Direction::NegZ, view);
  const Image first = step_picture(plan, 1, &solids, {}, {0}, std::nullopt, view);
  const auto reds = [](const Image& img) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3)
      n += img.rgb[i] > 180 && img.rgb[i + 1] < 60 && img.rgb[i + 2] < 60;
    return n;
  };
  EXPECT_GT(reds(step), 20u);
  EXPECT_EQ(reds(first), 0u);
  EXPECT_THROW(design_picture(plan, 7, &solids, {}, view), std::out_of_range);
}

}  // namespace
}  // namespace rif::render
