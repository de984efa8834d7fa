// exporters.laser: rectilinear outlines of unions of rectangles against hand computations
// (perimeter, area, holes, corner contacts, overlaps), the kerf offset, slicing into layers,
// nesting (no overlap, inside the sheet, oversize pieces reported), and the stage's SVG files
// (well-formed, mm units, red hairlines, a hole where a mortise goes through).

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "fabrication/fabrication_support.hpp"
#include "plugins/exporters/laser/laser.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;
using namespace plugins::exporters;
using fab_test::mm;

Rect2 r(double x0, double y0, double x1, double y1) { return {mm(x0), mm(y0), mm(x1), mm(y1)}; }

std::size_t holes(const std::vector<OutlineLoop>& loops) {
  std::size_t n = 0;
  for (const OutlineLoop& l : loops) n += l.hole ? 1 : 0;
  return n;
}

// Every edge axis-aligned, no two consecutive edges collinear.
void expect_rectilinear(const std::vector<OutlineLoop>& loops) {
  for (const OutlineLoop& l : loops) {
    ASSERT_GE(l.points.size(), 4u);
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 a = l.points[i], b = l.points[(i + 1) % n], c = l.points[(i + 2) % n];
      EXPECT_TRUE((a.x == b.x) != (a.y == b.y)) << "edge " << i << " is not axis-aligned or is empty";
      EXPECT_NE(a.x == b.x, b.x == c.x) << "corner " << (i + 1) % n << " is not a corner";
    }
  }
}

TEST(LaserOutline, RectangleWithAHole) {
  // 100 x 60 with a 20 x 20 through mortise at (40, 20), given as the four boxes around it.
  const std::vector<Rect2> rects = {r(0, 0, 100, 20), r(0, 40, 100, 60), r(0, 20, 40, 40), r(60, 20, 100, 40)};
  const auto loops = union_outline(rects);
  expect_rectilinear(loops);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_FALSE(loops[0].hole);
  EXPECT_TRUE(loops[1].hole);
  EXPECT_EQ(loops[0].points,
            (std::vector<Point2>{{0, 0}, {mm(100), 0}, {mm(100), mm(60)}, {0, mm(60)}}));  // counter-clockwise
  EXPECT_EQ(loops[1].points.size(), 4u);
  EXPECT_EQ(loops[1].points.front(), (Point2{mm(40), mm(20)}));
  EXPECT_EQ(outline_perimeter(loops), mm(2 * (100 + 60) + 4 * 20));
  EXPECT_EQ(outline_area(loops), mm(100) * mm(60) - mm(20) * mm(20));
}

TEST(LaserOutline, LShapeAndTabPerimeterAndArea) {
  // A 200 x 40 board with a 30 x 20 tab centred on its +x end: perimeter 2 (200 + 40) + 2 * 30,
  // area 8000 + 600.
  const std::vector<Rect2> tab = {r(0, 0, 200, 40), r(200, 10, 230, 30)};
  const auto loops = union_outline(tab);
  expect_rectilinear(loops);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].points.size(), 8u);
  EXPECT_EQ(outline_perimeter(loops), mm(540));
  EXPECT_EQ(outline_area(loops), mm(200) * mm(40) + mm(30) * mm(20));

  // Overlapping rectangles: an L of 50 x 10 and 10 x 50 sharing the corner square.
  const std::vector<Rect2> ell = {r(0, 0, 50, 10), r(0, 0, 10, 50)};
  const auto l = union_outline(ell);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].points.size(), 6u);
  EXPECT_EQ(outline_perimeter(l), mm(200));
  EXPECT_EQ(outline_area(l), mm(50) * mm(10) + mm(10) * mm(40));
}

TEST(LaserOutline, CornerContactsStaySeparateAndHolesNest) {
  // Two squares touching at one corner are two pieces.
  const std::vector<Rect2> diag = {r(0, 0, 10, 10), r(10, 10, 20, 20)};
  const auto loops = union_outline(diag);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(holes(loops), 0u);
  EXPECT_EQ(outline_perimeter(loops), mm(80));
  for (const OutlineLoop& l : loops) EXPECT_EQ(l.points.size(), 4u);

  // A frame with an island in its hole: outer, hole, island.
  const std::vector<Rect2> frame = {r(0, 0, 50, 10), r(0, 40, 50, 50), r(0, 10, 10, 40), r(40, 10, 50, 40),
                                    r(20, 20, 30, 30)};
  const auto f = union_outline(frame);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(holes(f), 1u);
  EXPECT_EQ(outline_area(f), mm(50) * mm(50) - mm(30) * mm(30) + mm(10) * mm(10));
  EXPECT_EQ(outline_perimeter(f), mm(200 + 120 + 40));
  EXPECT_TRUE(union_outline(std::vector<Rect2>{}).empty());
  EXPECT_TRUE(union_outline(std::vector<Rect2>{r(0, 0, 0, 10)}).empty());
}

TEST(LaserOutline, KerfOffsetGrowsOutlinesAndShrinksHoles) {
  const Length d = 50;  // half of a 0.1 mm kerf
  const std::vector<Rect2> tab = {r(0, 0, 200, 40), r(200, 10, 230, 30)};
  const auto grown = union_outline(grow_rects(tab, d));
  ASSERT_EQ(grown.size(), 1u);
  // A rectilinear loop offset by d gains 8 d of perimeter (4 more convex corners than reflex
  // ones) and perimeter * d + 4 d^2 of area.
  EXPECT_EQ(outline_perimeter(grown), mm(540) + 8 * d);
  EXPECT_EQ(outline_area(grown), mm(200) * mm(40) + mm(30) * mm(20) + mm(540) * d + 4 * d * d);
  EXPECT_EQ(grown[0].points.front(), (Point2{-d, -d}));

  const std::vector<Rect2> holed = {r(0, 0, 100, 20), r(0, 40, 100, 60), r(0, 20, 40, 40), r(60, 20, 100, 40)};
  const auto h = union_outline(grow_rects(holed, d));
  ASSERT_EQ(h.size(), 2u);
  ASSERT_TRUE(h[1].hole);
  EXPECT_EQ(h[1].points.front(), (Point2{mm(40) + d, mm(20) + d}));
  EXPECT_EQ(outline_area(std::vector<OutlineLoop>{h[1]}), -(mm(20) - 2 * d) * (mm(20) - 2 * d));

  // A slot narrower than the kerf closes.
  const std::vector<Rect2> slot = {r(0, 0, 10, 10), r(10.05, 0, 20, 10)};
  EXPECT_EQ(union_outline(slot).size(), 2u);
  EXPECT_EQ(union_outline(grow_rects(slot, d)).size(), 1u);
}

BoxSolid solid(std::vector<Box> boxes) {
  BoxSolid s;
  s.boxes = std::move(boxes);
  return s;
}

TEST(LaserSlice, LayersFollowTheThinnestAxis) {
  // 200 x 40 x 12 along z, a 30 x 20 x 6 tenon on its +x end in the lower half: two 6 mm layers,
  // the lower with the tab.
  const auto part = solid({fab_test::box(0, 0, 0, 200, 40, 12), fab_test::box(200, 10, 0, 230, 30, 6)});
  const PartLayers layers = slice_part("P2", {mm(200), mm(40), mm(12)}, part, mm(6), mm(0.5));
  EXPECT_EQ(layers.axis, 2);
  EXPECT_EQ(layers.body_layers, 2u);
  EXPECT_TRUE(layers.warnings.empty());
  ASSERT_EQ(layers.layers.size(), 2u);
  EXPECT_EQ(layers.layers[0].from, 0);
  EXPECT_EQ(layers.layers[0].to, mm(6));
  EXPECT_EQ(outline_perimeter(layers.layers[0].outline), mm(540));
  EXPECT_EQ(outline_area(layers.layers[0].outline), mm(8600) * kUnitsPerMm);
  EXPECT_EQ(outline_perimeter(layers.layers[1].outline), mm(480));
  EXPECT_EQ(outline_area(layers.layers[1].outline), mm(8000) * kUnitsPerMm);

  // Stacked across x (20 x 100 x 60: x thinnest): (u, v) = (y, z).
  const auto upright = solid({fab_test::box(0, 0, 0, 20, 100, 60)});
  const PartLayers up = slice_part("P5", {mm(20), mm(100), mm(60)}, upright, mm(6), mm(0.5));
  EXPECT_EQ(up.axis, 0);
  EXPECT_EQ(up.body_layers, 3u);  // 20 / 6 rounds to 3
  ASSERT_EQ(up.warnings.size(), 1u);
  EXPECT_NE(up.warnings[0].find("not a multiple"), std::string::npos) << up.warnings[0];
  ASSERT_EQ(up.layers.size(), 3u);
  EXPECT_EQ(up.layers[2].to, mm(20));
  EXPECT_EQ(up.layers[0].outline[0].points,
            (std::vector<Point2>{{0, 0}, {mm(100), 0}, {mm(100), mm(60)}, {0, mm(60)}}));

  // A tenon across the stacking axis (on the big face) gets layers of its own, and one that
  // ends inside a layer is reported.
  const auto peg = solid({fab_test::box(0, 0, 0, 100, 50, 6), fab_test::box(40, 20, 6, 60, 30, 16)});
  const PartLayers pg = slice_part("P7", {mm(100), mm(50), mm(6)}, peg, mm(6), mm(0.5));
  ASSERT_EQ(pg.layers.size(), 3u);  // body, then [6, 12] and [12, 18] for the peg
  EXPECT_EQ(outline_area(pg.layers[1].outline), mm(20) * mm(10));
  ASSERT_EQ(pg.warnings.size(), 1u);
  EXPECT_NE(pg.warnings[0].find("z = 16"), std::string::npos) << pg.warnings[0];
}

void expect_valid_nest(const std::vector<NestPiece>& pieces, const NestResult& n, Length w, Length h, Length margin) {
  std::vector<int> placed(pieces.size(), 0);
  struct R {
    std::size_t sheet;
    Length x0, y0, x1, y1;
  };
  std::vector<R> rects;
  for (const NestPlacement& p : n.placements) {
    ASSERT_LT(p.piece, pieces.size());
    ++placed[p.piece];
    const Length pw = p.rotated ? pieces[p.piece].height : pieces[p.piece].width;
    const Length ph = p.rotated ? pieces[p.piece].width : pieces[p.piece].height;
    EXPECT_LT(p.sheet, n.sheets);
    EXPECT_GE(p.x, margin);
    EXPECT_GE(p.y, margin);
    EXPECT_LE(p.x + pw + margin, w) << pieces[p.piece].name;
    EXPECT_LE(p.y + ph + margin, h) << pieces[p.piece].name;
    rects.push_back({p.sheet, p.x, p.y, p.x + pw, p.y + ph});
  }
  for (std::size_t i = 0; i < rects.size(); ++i) {
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      if (rects[i].sheet != rects[j].sheet) continue;
      // Apart by at least the margin on one axis.
      const bool apart = rects[i].x1 + margin <= rects[j].x0 || rects[j].x1 + margin <= rects[i].x0 ||
                         rects[i].y1 + margin <= rects[j].y0 || rects[j].y1 + margin <= rects[i].y0;
      EXPECT_TRUE(apart) << "placements " << i << " and " << j << " overlap on sheet " << rects[i].sheet;
    }
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) EXPECT_LE(placed[i], 1) << pieces[i].name;
}

TEST(LaserNest, RandomPiecesNeverOverlapAndStayOnTheSheet) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<Length> side(mm(5), mm(250));
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<NestPiece> pieces;
    const int count = 5 + trial * 3;
    for (int i = 0; i < count; ++i) pieces.push_back({"piece " + std::to_string(i), side(rng), side(rng)});
    const NestResult n = nest_pieces(pieces, mm(600), mm(400), mm(5));
    EXPECT_TRUE(n.errors.empty());
    EXPECT_EQ(n.placements.size(), pieces.size()) << "every piece is placed";
    expect_valid_nest(pieces, n, mm(600), mm(400), mm(5));
    // The sheets hold at least the pieces' area.
    long double area = 0;
    for (const NestPiece& p : pieces) area += static_cast<long double>(p.width) * p.height;
    EXPECT_GE(static_cast<long double>(n.sheets) * mm(600) * mm(400), area);
  }
}

TEST(LaserNest, PiecesTurnWhenTheyOnlyFitTurned) {
  const std::vector<NestPiece> pieces = {{"tall", mm(350), mm(80)}};
  const NestResult n = nest_pieces(pieces, mm(100), mm(400), mm(5));
  ASSERT_TRUE(n.errors.empty());
  ASSERT_EQ(n.placements.size(), 1u);
  EXPECT_TRUE(n.placements[0].rotated);
  expect_valid_nest(pieces, n, mm(100), mm(400), mm(5));
}

TEST(LaserNest, APieceBiggerThanTheSheetIsAnError) {
  const std::vector<NestPiece> pieces = {{"small", mm(100), mm(100)}, {"P9 layer 1", mm(700), mm(450)}};
  const NestResult n = nest_pieces(pieces, mm(600), mm(400), mm(5));
  ASSERT_EQ(n.errors.size(), 1u);
  EXPECT_NE(n.errors[0].find("P9 layer 1"), std::string::npos) << n.errors[0];
  EXPECT_NE(n.errors[0].find("700 x 450"), std::string::npos) << n.errors[0];
  ASSERT_EQ(n.placements.size(), 1u);
  EXPECT_EQ(n.placements[0].piece, 0u);
  // The margin counts: 590 + 2 * 5 fits a 600 sheet exactly, 591 does not.
  EXPECT_TRUE(nest_pieces(std::vector<NestPiece>{{"a", mm(590), mm(390)}}, mm(600), mm(400), mm(5)).errors.empty());
  EXPECT_EQ(nest_pieces(std::vector<NestPiece>{{"b", mm(591), mm(390)}}, mm(600), mm(400), mm(5)).errors.size(), 1u);
}

// A plan of two parts used by one design: P1 a 100 x 60 x 6 plate with a 20 x 20 mortise
// through it; P2 the 200 x 40 x 12 board with its tab, used twice.
JointPlan two_part_plan() {
  Decomposition d;
  fab_test::add_part(d, 100, 60, 6);
  fab_test::add_part(d, 200, 40, 12);
  fab_test::add_design(d, "shelf");
  fab_test::add_cage(d, 0, "plate", fab_test::box(0, 0, 0, 100, 60, 6), 0);
  fab_test::add_cage(d, 0, "board_a", fab_test::box(0, 0, 6, 200, 40, 18), 1);
  fab_test::add_cage(d, 0, "board_b", fab_test::box(0, 0, 18, 200, 40, 30), 1);
  JointPlan plan;
  plan.decomposition = d;
  return plan;
}

PartSolids two_part_solids() {
  PartSolids s;
  s.parts.resize(2);
  s.parts[0].part = PartId(0);
  s.parts[0].name = "P1";
  s.parts[0].size = {mm(100), mm(60), mm(6)};
  s.parts[0].solid = solid({fab_test::box(0, 0, 0, 100, 20, 6), fab_test::box(0, 40, 0, 100, 60, 6),
                            fab_test::box(0, 20, 0, 40, 40, 6), fab_test::box(60, 20, 0, 100, 40, 6)});
  s.parts[1].part = PartId(1);
  s.parts[1].name = "P2";
  s.parts[1].size = {mm(200), mm(40), mm(12)};
  s.parts[1].solid = solid({fab_test::box(0, 0, 0, 200, 40, 12), fab_test::box(200, 10, 0, 230, 30, 6)});
  return s;
}

std::vector<std::vector<double>> path_points(const fab_test::XmlDoc& doc) {
  std::vector<std::vector<double>> out;
  for (const fab_test::XmlElement* p : doc.named("path")) out.push_back(fab_test::numbers_in(p->attrs.at("d")));
  return out;
}

TEST(LaserStage, WritesWellFormedSvgsWithHolesAndNestedSheets) {
  const std::string out = test::scratch_dir("fabrication_laser");
  auto ctx = fab_test::context_in(out, "laser");
  ctx->put_value(two_part_plan());
  ctx->put_value(two_part_solids());
  LaserExporter stage{LaserExporter::Options{}};
  EXPECT_EQ(stage.needs(), (std::vector<std::string>{"plan", "solids"}));
  stage.run(*ctx);
  EXPECT_TRUE(ctx->warnings().empty());
  const std::string dir = out + "/fabrication/laser/";

  // P1: one layer, an outer loop and the mortise's hole, kerf-compensated (0.05 mm a side),
  // placed with the 5 mm margin.
  const std::string p1 = test::read_text(dir + "P1_layer1.svg");
  const auto doc1 = fab_test::expect_cut_svg(p1, "P1_layer1.svg");
  EXPECT_EQ(doc1.elements.front().attrs.at("width"), "110.1mm");
  EXPECT_EQ(doc1.elements.front().attrs.at("height"), "70.1mm");
  const auto paths1 = path_points(doc1);
  ASSERT_EQ(paths1.size(), 2u) << "outline and mortise hole";
  EXPECT_EQ(paths1[0], (std::vector<double>{5, 65.1, 105.1, 65.1, 105.1, 5, 5, 5}));  // v flipped
  EXPECT_EQ(paths1[1].size(), 8u);
  double hx0 = 1e9, hx1 = -1e9;
  for (std::size_t i = 0; i < paths1[1].size(); i += 2) {
    hx0 = std::min(hx0, paths1[1][i]);
    hx1 = std::max(hx1, paths1[1][i]);
  }
  EXPECT_NEAR(hx1 - hx0, 19.9, 1e-9) << "the hole shrinks by the kerf";
  EXPECT_FALSE(fs::exists(dir + "P1_layer2.svg"));

  // P2: two layers; the lower one has the tab (8 corners), the upper is a rectangle.
  const auto doc21 = fab_test::expect_cut_svg(test::read_text(dir + "P2_layer1.svg"), "P2_layer1.svg");
  const auto doc22 = fab_test::expect_cut_svg(test::read_text(dir + "P2_layer2.svg"), "P2_layer2.svg");
  ASSERT_EQ(path_points(doc21).size(), 1u);
  EXPECT_EQ(path_points(doc21)[0].size(), 16u);
  EXPECT_EQ(doc21.elements.front().attrs.at("width"), "240.1mm");
  ASSERT_EQ(path_points(doc22).size(), 1u);
  EXPECT_EQ(path_points(doc22)[0].size(), 8u);
  EXPECT_EQ(doc22.elements.front().attrs.at("width"), "210.1mm");

  // One sheet: P1 once, each P2 layer twice (the design uses two boards), all on the sheet.
  const auto sheet = fab_test::expect_cut_svg(test::read_text(dir + "sheet1.svg"), "sheet1.svg");
  EXPECT_FALSE(fs::exists(dir + "sheet2.svg"));
  EXPECT_EQ(sheet.elements.front().attrs.at("width"), "600mm");
  EXPECT_EQ(sheet.elements.front().attrs.at("height"), "400mm");
  std::set<std::string> ids;
  for (const auto* g : sheet.named("g")) EXPECT_TRUE(ids.insert(g->attrs.at("id")).second) << "ids are unique";
  EXPECT_EQ(ids, (std::set<std::string>{"P1_layer1", "P2_layer1_copy1", "P2_layer1_copy2", "P2_layer2_copy1",
                                        "P2_layer2_copy2"}));
  EXPECT_EQ(sheet.named("path").size(), 2u + 4u);
  for (const auto& pts : path_points(sheet)) {
    for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
      EXPECT_GE(pts[i], 0);
      EXPECT_LE(pts[i], 600);
      EXPECT_GE(pts[i + 1], 0);
      EXPECT_LE(pts[i + 1], 400);
    }
  }
  EXPECT_EQ(sheet.named("text").size(), 5u);
}

TEST(LaserStage, OversizePieceFailsNamingIt) {
  const std::string out = test::scratch_dir("fabrication_laser_big");
  auto ctx = fab_test::context_in(out, "laser");
  ctx->put_value(two_part_plan());
  ctx->put_value(two_part_solids());
  LaserExporter::Options options;
  options.sheet_width = 150;
  options.sheet_height = 100;
  try {
    LaserExporter(options).run(*ctx);
    FAIL() << "a 230 mm piece on a 150 x 100 sheet must be an error";
  } catch (const pipeline::NoSolutionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("P2 layer 1"), std::string::npos) << what;
    EXPECT_NE(what.find("P2 layer 2"), std::string::npos) << what;
    EXPECT_EQ(what.find("P1 layer"), std::string::npos) << what;
  }
  // The per-part files and the sheet with what fits are still written.
  EXPECT_TRUE(fs::exists(out + "/fabrication/laser/P2_layer1.svg"));
  EXPECT_TRUE(fs::exists(out + "/fabrication/laser/sheet1.svg"));
}

TEST(LaserStage, WarnsAboutThicknessesAndMissingSolids) {
  const std::string out = test::scratch_dir("fabrication_laser_warn");
  auto ctx = fab_test::context_in(out, "laser");
  ctx->put_value(two_part_plan());
  PartSolids solids = two_part_solids();
  solids.parts.pop_back();  // no solid for P2
  ctx->put_value(solids);
  LaserExporter::Options options;
  options.thickness = 5;  // 6 / 5 and 12 / 5 are not whole
  LaserExporter(options).run(*ctx);
  const auto& w = ctx->warnings();
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].find("P1 is 6 mm thick"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("P2 has no solid"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("P2 is 12 mm thick"), std::string::npos) << w[2];
  EXPECT_TRUE(fs::exists(out + "/fabrication/laser/P2_layer2.svg"));
  EXPECT_FALSE(fs::exists(out + "/fabrication/laser/P2_layer3.svg"));
}

}  // namespace
}  // namespace rif
