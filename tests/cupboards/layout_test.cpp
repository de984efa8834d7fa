// Cupboard layouts and boards (rif/model/cupboard.hpp): what a layout may be, the boards a cell
// gets, how boards of neighbouring cells meet, and the parts a set has.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "rif/model/cupboard.hpp"
#include "support/fixtures.hpp"

namespace rif {
namespace {

using test::mm;

const CupboardUnit kUnit{mm(400), mm(300), mm(250), mm(18), true};
const std::vector<ConnectionRule> kRules{side_by_side_rule(), stacked_rule()};

CupboardLayout parsed(const std::vector<std::string>& rows) {
  std::vector<std::pair<std::pair<int, int>, std::string>> problems;
  const auto layout = parse_layout("l", rows, problems);
  EXPECT_TRUE(problems.empty()) << problems.front().second;
  return layout.value_or(CupboardLayout{});
}

std::vector<std::string> problems_of(const std::vector<std::string>& rows) {
  std::vector<std::pair<std::pair<int, int>, std::string>> problems;
  if (parse_layout("l", rows, problems)) return check_layout(parsed(rows), kRules);
  std::vector<std::string> out;
  for (const auto& [at, m] : problems) out.push_back(std::to_string(at.first) + ":" + std::to_string(at.second) + " " + m);
  return out;
}

bool any_contains(const std::vector<std::string>& list, const std::string& text) {
  return std::any_of(list.begin(), list.end(), [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

TEST(CupboardLayout, ReadsCellsTopRowFirstWithSpans) {
  const CupboardLayout l = parsed({"AAB", "C DB", "EEF"});
  ASSERT_EQ(l.cells.size(), 6U);
  std::map<std::string, CupboardCell> by;
  for (const CupboardCell& c : l.cells) by[c.name] = c;
  EXPECT_EQ(by["A"].row, 2);
  EXPECT_EQ(by["A"].columns, 2);
  EXPECT_EQ(by["B"].column, 2);
  EXPECT_EQ(by["B"].row, 1);
  EXPECT_EQ(by["B"].rows, 2);
  EXPECT_EQ(by["D"].column, 1);
  EXPECT_EQ(by["E"].column, 0);
  EXPECT_EQ(by["E"].columns, 2);
  EXPECT_EQ(by["C"].row, 1);
}

TEST(CupboardLayout, RefusesBadDrawingsWithTheirPlace) {
  EXPECT_TRUE(any_contains(problems_of({"AB", "C"}), "units, the first has 2"));
  EXPECT_TRUE(any_contains(problems_of({"A#"}), "'#' is not a cell name"));
  EXPECT_TRUE(any_contains(problems_of({"0:1 "}), "':' is not a cell name"));
  // An L of one letter is no rectangle; the place named is the unit inside its extent.
  const auto l = problems_of({"AB", "AA"});
  ASSERT_TRUE(any_contains(l, "cell A is not a rectangle"));
  EXPECT_TRUE(any_contains(l, "0:1 "));
  EXPECT_TRUE(any_contains(problems_of({"...", ""}), "no row") || any_contains(problems_of({"..."}), "no cell"));
}

TEST(CupboardLayout, RefusesCellsOverEmptySpaceUnjoinedOrWithoutARule) {
  EXPECT_TRUE(any_contains(problems_of({"AA", "B."}), "stands over empty space"));
  EXPECT_TRUE(any_contains(problems_of({"A.B"}), "is not joined"));
  std::vector<std::pair<std::pair<int, int>, std::string>> p;
  const CupboardLayout two = *parse_layout("two", {"AB"}, p);
  EXPECT_TRUE(any_contains(check_layout(two, {stacked_rule()}), "add connections.side_by_side"));
  const CupboardLayout tower = *parse_layout("tower", {"A", "B"}, p);
  EXPECT_TRUE(any_contains(check_layout(tower, {side_by_side_rule()}), "add connections.stacked"));
  EXPECT_TRUE(check_layout(tower, kRules).empty());
}

TEST(CupboardLayout, RefusesUnitsThatCannotHoldAJoint) {
  CupboardUnit thin = kUnit;
  thin.thickness = mm(2);
  EXPECT_TRUE(any_contains(check_unit(thin), "cannot hold a joint"));
  CupboardUnit shallow = kUnit;
  shallow.depth = mm(50);
  EXPECT_TRUE(any_contains(check_unit(shallow), "depth"));
  EXPECT_TRUE(check_unit(kUnit).empty());
}

TEST(CupboardBoards, EveryCellGetsItsBoardsWhichTouchButNeverOverlap) {
  const CupboardLayout l = parsed({"AAB", "CDB", "EEF"});
  ASSERT_TRUE(check_layout(l, kRules).empty());
  const std::vector<CupboardBoard> boards = cupboard_boards(kUnit, l);
  for (std::size_t i = 0; i < boards.size(); ++i)
    for (std::size_t j = i + 1; j < boards.size(); ++j)
      EXPECT_FALSE(boards[i].box.overlaps_interior(boards[j].box)) << boards[i].label << " / " << boards[j].label;
  std::map<std::string, int> per_cell;
  std::set<std::string> labels;
  for (const CupboardBoard& b : boards) {
    ++per_cell[b.label.substr(0, b.label.find('.'))];
    EXPECT_TRUE(labels.insert(b.label).second) << b.label;
  }
  // Bottom, two sides and a back each, plus a top for A and B, on which nothing stands.
  ASSERT_EQ(per_cell.size(), 6U);
  for (const auto& [cell, n] : per_cell) EXPECT_EQ(n, cell == "A" || cell == "B" ? 5 : 4) << cell;
  // The boards of one design are one connected structure.
  std::vector<Cage> cages;
  for (const CupboardBoard& b : boards) cages.push_back({CageId{}, b.label, b.box});
  EXPECT_EQ(contact_pieces(make_design_cages("l", cages)).size(), 1U);
}

TEST(CupboardSet, AUnitGridHasThreeUniquePartsAndOneKeyCandidatePerColumn) {
  const TiledCupboards set = make_cupboards(kUnit, {grid_layout("g", 3, 2)}, kRules);
  EXPECT_EQ(set.decomposition.parts.size(), 3U);
  const DecomposedDesign& g = set.decomposition.designs.front();
  // 3 x 2 cells: 3 x (2 + 1) shelves, 2 sides and a back per cell.
  EXPECT_EQ(g.cages.size(), 9U + 12U + 6U);
  std::size_t tops = 0;
  for (const DecomposedCage& c : g.cages) tops += c.label.find(".top") != std::string::npos ? 1 : 0;
  EXPECT_EQ(tops, 3U);
  // Every part placed exactly onto its cage by its pose, and marked tileable.
  for (const DecomposedCage& c : g.cages) {
    const DecompositionPart& p = set.decomposition.part(c.part);
    EXPECT_TRUE(p.tileable);
    EXPECT_EQ(c.pose.apply(Box{{0, 0, 0}, p.size}), c.box) << c.label;
  }
  // Shelves of neighbouring columns butt plainly, on every shelf line: 2 x 3 of them.
  EXPECT_EQ(g.plain_contacts.size(), 6U);
  EXPECT_TRUE(check_decomposition(set.decomposition, set.cages, 0.0).empty());
}

TEST(CupboardSet, InstancesShareHalfJointsAtTheSamePlaceOfTheirPart) {
  const TiledCupboards set = make_cupboards(kUnit, {grid_layout("g", 4, 3), grid_layout("h", 2, 1)}, kRules);
  // Every joint location of a part serves several instances, and the locations of a part are
  // as many as one cell, one stacking and one side-by-side tiling need, not one per instance.
  for (const DecompositionPart& p : set.decomposition.parts) {
    EXPECT_LE(p.joints.size(), 8U) << p.name;
    std::set<std::pair<int, Box>> distinct;
    for (const JointLocation& j : p.joints) EXPECT_TRUE(distinct.insert({static_cast<int>(index(j.face)), j.region}).second);
  }
  // Two sides face to face meet at one half joint, on both instances.
  bool self = false;
  for (const DecompositionPart& p : set.decomposition.parts)
    for (const JointLocation& j : p.joints)
      for (const JointLocation::Use& u : j.uses)
        if (u.neighbour_part == p.id) self = true;
  EXPECT_TRUE(self);
}

TEST(CupboardSet, ExpandedCellsAddTheirOwnWiderOrTallerParts) {
  const CupboardLayout l = parsed({"AAA", "BCC", "DEF"});
  const TiledCupboards set = make_cupboards(kUnit, {l}, kRules);
  // Shelves 1, 2 and 3 wide, one side, backs 1, 2 and 3 wide.
  EXPECT_EQ(set.decomposition.parts.size(), 7U);
}

TEST(CupboardSet, CertificateWindowsComeAfterTheDesignsWithTheirTopShelvesAsKeys) {
  const std::vector<CupboardLayout> windows = certificate_windows(kRules);
  ASSERT_EQ(windows.size(), 4U);
  const TiledCupboards set = make_cupboards(kUnit, {grid_layout("g", 2, 2)}, kRules, windows);
  ASSERT_EQ(set.decomposition.designs.size(), 5U);
  ASSERT_EQ(set.windows.designs.size(), 4U);
  EXPECT_EQ(set.windows.designs.front().value, 1U);
  for (std::size_t w = 0; w < 4; ++w) {
    const DecomposedDesign& d = set.decomposition.designs[set.windows.designs[w].value];
    for (const CageId k : set.windows.expected_keys[w]) EXPECT_NE(d.cages[k.value].label.find(".top"), std::string::npos);
  }
  EXPECT_EQ(set.windows.expected_keys[3].size(), 2U);  // tile_2x2: two columns, two top shelves
  EXPECT_EQ(certificate_windows({stacked_rule()}).size(), 2U);
}

}  // namespace
}  // namespace rif
