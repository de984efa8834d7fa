// The cage artifact types the fitters share (rif/model/cages.hpp): contacts, validation,
// contact-connected pieces and mm formatting.

#include <gtest/gtest.h>

#include <limits>

#include "rif/model/cages.hpp"

namespace rif {
namespace {

Cage cage(const char* label, Vec3i min, Vec3i max) { return Cage{CageId{}, label, Box{min, max}}; }

bool has_kind(const std::vector<CageProblem>& problems, CageProblem::Kind kind) {
  for (const auto& p : problems) {
    if (p.kind == kind) return true;
  }
  return false;
}

TEST(CagesModel, ContactsComeFromTheBoxesInPairOrder) {
  // c is put first in x but last in the list: contacts are ordered by (a, b) positions anyway.
  const DesignCages d = make_design_cages(
      "t", {cage("a", {10, 0, 0}, {20, 10, 10}), cage("b", {20, 0, 0}, {30, 10, 10}), cage("c", {0, 0, 0}, {10, 10, 10}),
            cage("edge_only", {30, 10, 0}, {40, 20, 10})});
  ASSERT_EQ(d.cages.size(), 4u);
  for (std::size_t i = 0; i < d.cages.size(); ++i) EXPECT_EQ(d.cages[i].id, CageId(static_cast<std::uint32_t>(i)));
  ASSERT_EQ(d.contacts.size(), 2u);
  EXPECT_EQ(d.contacts[0], (CageContact{CageId(0), CageId(1), Direction::PosX, {{20, 0, 0}, {20, 10, 10}}}));
  EXPECT_EQ(d.contacts[1], (CageContact{CageId(0), CageId(2), Direction::NegX, {{10, 0, 0}, {10, 10, 10}}}));
  EXPECT_TRUE(validate_cages(d).empty());
  // b and edge_only share only an edge: no contact, so edge_only is a piece of its own.
  const auto pieces = contact_pieces(d);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0], (std::vector<CageId>{CageId(0), CageId(1), CageId(2)}));
  EXPECT_EQ(pieces[1], (std::vector<CageId>{CageId(3)}));
  EXPECT_EQ(d.find("b")->id, CageId(1));
  EXPECT_EQ(d.find("zzz"), nullptr);
  EXPECT_THROW(d.cage(CageId(9)), std::out_of_range);
  EXPECT_EQ(d.bounds(), (Box{{0, 0, 0}, {40, 20, 10}}));
}

TEST(CagesModel, ValidationFindsEveryKindOfProblem) {
  DesignCages d = make_design_cages("t", {cage("a", {0, 0, 0}, {10'000, 10'000, 10'000}),
                                          cage("a", {5'000, 0, 0}, {15'000, 10'000, 10'000}),
                                          cage("", {0, 0, 20'000}, {10'000, 0, 30'000})});
  const auto problems = validate_cages(d);
  EXPECT_TRUE(has_kind(problems, CageProblem::Kind::DuplicateLabel));
  EXPECT_TRUE(has_kind(problems, CageProblem::Kind::EmptyLabel));
  EXPECT_TRUE(has_kind(problems, CageProblem::Kind::ImproperBox));
  EXPECT_TRUE(has_kind(problems, CageProblem::Kind::Overlap));
  for (const auto& p : problems) {
    if (p.kind == CageProblem::Kind::Overlap) {
      EXPECT_EQ(p.cage, CageId(1));
      EXPECT_EQ(p.other, CageId(0));
      EXPECT_EQ(p.region, (Box{{5'000, 0, 0}, {10'000, 10'000, 10'000}}));
      EXPECT_EQ(p.message, "cage 'a' overlaps cage 'a' in [[5, 0, 0], [10, 10, 10]] mm; cages may touch but not overlap");
    }
    if (p.kind == CageProblem::Kind::ImproperBox) {
      EXPECT_EQ(p.message,
                "cage #2 has an empty or inverted box [[0, 0, 20], [10, 0, 30]] mm; min must be below max on every axis");
    }
  }

  DesignCages stale = make_design_cages("s", {cage("a", {0, 0, 0}, {1, 1, 1}), cage("b", {1, 0, 0}, {2, 1, 1})});
  stale.contacts.clear();
  ASSERT_EQ(validate_cages(stale).size(), 1u);
  EXPECT_EQ(validate_cages(stale)[0].kind, CageProblem::Kind::StaleContacts);
  stale.cages[1].id = CageId(7);
  EXPECT_TRUE(has_kind(validate_cages(stale), CageProblem::Kind::BadId));
}

TEST(CagesModel, MillimetresAreWrittenExactly) {
  EXPECT_EQ(format_mm(0), "0");
  EXPECT_EQ(format_mm(18'000), "18");
  EXPECT_EQ(format_mm(12'500), "12.5");
  EXPECT_EQ(format_mm(-1), "-0.001");
  EXPECT_EQ(format_mm(-12'340), "-12.34");
  EXPECT_EQ(format_mm(std::numeric_limits<Length>::min()), "-9223372036854775.808");
  EXPECT_EQ(format_mm(Vec3i{1'000, 2'500, 3}), "[1, 2.5, 0.003]");
  EXPECT_EQ(format_mm(Box{{0, 0, 0}, {1'000, 1'000, 1'000}}), "[[0, 0, 0], [1, 1, 1]]");
}

TEST(CagesModel, CageSetFindsDesignsByName) {
  CageSet set;
  set.designs.push_back(make_design_cages("chair", {cage("seat", {0, 0, 0}, {1, 1, 1})}));
  set.designs.push_back(make_design_cages("ladder", {}));
  EXPECT_EQ(set.find("ladder"), &set.designs[1]);
  EXPECT_EQ(set.find("table"), nullptr);
  EXPECT_STREQ(CageSet::kArtifact, "cages");
  EXPECT_EQ(set.designs[1].bounds(), Box{});
}

}  // namespace
}  // namespace rif
