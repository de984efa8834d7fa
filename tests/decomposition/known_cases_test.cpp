// Co-decomposition cases whose optimum is known: a design and a rigid copy of it, a panel that
// needs exactly one split (or two, recursively), a large panel cut into lengths of smaller boards
// (remainder splits), a resize within alpha, a resize beyond it, a resize that would break a
// contact or an alignment, a symmetry group resized together, designs that stand at once, and
// connectors for edges in no short cycle.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/fixtures.hpp"
#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/semantics.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using test::mm;
using test::box;
using test::design;

using Options = plugins::decomposers::BipartiteDecomposer::Options;

DesignCages load(const std::string& name) {
  config::Diagnostics diags;
  DesignCages d = plugins::cage_fitters::read_cage_file(test::source_path("tests/data/decomposition/" + name + ".yaml"),
                                                        name, {}, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  return d;
}

Decomposition run(const CageSet& set, const Options& options = {}, std::vector<std::string>* warnings = nullptr) {
  Decomposition d = plugins::decomposers::decompose(set, options, 7, 2, warnings);
  for (const std::string& p : check_decomposition(d, set, options.alpha)) ADD_FAILURE() << p;
  return d;
}

const UnmatchedCage* unmatched(const Decomposition& d, const std::string& design, const std::string& label) {
  for (const UnmatchedCage& u : d.unmatched) {
    if (d.designs[u.design.value].design == design && u.label == label) return &u;
  }
  return nullptr;
}

// Design B is design A turned a quarter about z and moved: every cage has an exact partner.
TEST(KnownCases, RigidCopySharesEveryPartWithoutResizing) {
  const DesignCages a = load("step_ladder");
  std::vector<std::pair<std::string, Box>> turned;
  const Transform t{Rotation::about_axis(2, 1), {mm(2000), mm(-300), mm(0)}};
  for (const Cage& c : a.cages) turned.emplace_back(c.label, t.apply(c.box));
  CageSet set;
  set.designs = {a, design("copy", turned)};
  const Decomposition d = run(set);
  EXPECT_EQ(d.stats.common_parts, a.cages.size());
  EXPECT_EQ(d.stats.correspondences, a.cages.size());
  EXPECT_TRUE(d.unmatched.empty());
  EXPECT_EQ(d.stats.max_resize, 0.0);
  EXPECT_EQ(d.stats.splits, 0u);
  for (const DecomposedDesign& dd : d.designs) {
    for (const DecomposedCage& c : dd.cages) EXPECT_EQ(c.moved, Vec3i{}) << dd.design << " " << c.label;
  }
  ASSERT_EQ(d.pairs.size(), 1u);
  EXPECT_EQ(d.pairs[0].graph.edge_count(), a.cages.size());
  // Eq. 2 at its optimum: 9 edges, 9 parts, nothing resized.
  const double n = static_cast<double>(a.cages.size());
  EXPECT_NEAR(d.stats.objective, 1.0 * n - 0.5 * n + 0.3 * 2.0 * n, 1e-9);
}

// A back panel in one piece against the same back in two halves: exactly one split.
TEST(KnownCases, OnePanelAgainstTwoHalvesNeedsExactlyOneSplit) {
  CageSet set;
  set.designs = {design("whole", {{"base", box(0, 0, 0, 400, 300, 20)}, {"back", box(0, 280, 20, 400, 300, 420)}}),
                 design("halves", {{"base", box(0, 0, 0, 400, 300, 20)},
                                   {"back_lower", box(0, 280, 20, 400, 300, 220)},
                                   {"back_upper", box(0, 280, 220, 400, 300, 420)}})};
  const Decomposition d = run(set);
  EXPECT_EQ(d.stats.splits, 1u);
  EXPECT_EQ(d.stats.common_parts, 3u);
  EXPECT_TRUE(d.unmatched.empty());
  EXPECT_EQ(d.stats.max_resize, 0.0);
  const DecomposedDesign& whole = d.designs[0];
  ASSERT_EQ(whole.cages.size(), 3u);
  ASSERT_EQ(whole.splits.size(), 1u);
  EXPECT_EQ(whole.splits[0].cage, "back");
  EXPECT_EQ(whole.splits[0].axis, 2);
  EXPECT_EQ(whole.splits[0].at, mm(220));
  ASSERT_NE(whole.find("back.a"), nullptr);
  ASSERT_NE(whole.find("back.b"), nullptr);
  EXPECT_EQ(whole.find("back.a")->box, box(0, 280, 20, 400, 300, 220));
  EXPECT_EQ(whole.find("back.a")->origin, CageId(1));
  // The pair graph keeps the split as history: 2 + 3 input nodes and 2 children.
  ASSERT_EQ(d.pairs.size(), 1u);
  EXPECT_EQ(d.pairs[0].graph.node_count(), 7u);
  EXPECT_EQ(d.pairs[0].graph.edge_count(), 3u);
  EXPECT_FALSE(d.pairs[0].graph.is_leaf(CorrespondenceNodeId(1)));
}

// Beyond the paper: one panel against three stacked boards is cut twice (a piece cut again).
TEST(KnownCases, RecursiveSplitCutsAPanelIntoThree) {
  CageSet set;
  set.designs = {design("whole", {{"base", box(0, 0, 0, 400, 300, 20)}, {"back", box(0, 280, 20, 400, 300, 620)}}),
                 design("thirds", {{"base", box(0, 0, 0, 400, 300, 20)},
                                   {"low", box(0, 280, 20, 400, 300, 220)},
                                   {"mid", box(0, 280, 220, 400, 300, 420)},
                                   {"top", box(0, 280, 420, 400, 300, 620)}})};
  const Decomposition d = run(set);
  EXPECT_EQ(d.stats.splits, 2u);
  EXPECT_EQ(d.stats.common_parts, 4u);
  EXPECT_TRUE(d.unmatched.empty());
  EXPECT_NE(d.designs[0].find("back.b.a"), nullptr);

  // The paper's single cut cannot do it: two boards make 400 mm against 600 (Eq. 1 = 0.67).
  // (Remainder splits, also beyond the paper, are off: they would cut one board's length off.)
  Options paper;
  paper.max_split_pieces = 2;
  paper.remainder_splits = false;
  const Decomposition p = run(set, paper);
  EXPECT_EQ(p.stats.splits, 0u);
  const UnmatchedCage* u = unmatched(p, "whole", "back");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->reason, UnmatchedReason::SizeTooDifferent);
}

// Beyond the paper (the paper cut BED's large panel in two by hand): a 1950 x 900 platform
// against two separate 900 x 650 tops of another design with its cross-section (900 x 25).
// Neither Eq. 1 (650 / 1950) nor a stack or guided split fits (the tops add up to 1300), so a
// remainder split cuts 650 off the platform for one top, and again off the rest for the other
// (recursively): three 650 x 900 pieces, two shared, the third left with a part of its own.
// Eq. 2 goes from -0.6 to 1.4 and #C stays 3. A 1300 platform needs one cut; a 1000 platform
// none (the rest would be shorter than the piece: no nibbling).
TEST(KnownCases, RemainderSplitsCutALargePanelIntoPiecesOfSmallerBoards) {
  const auto tables = design("tables", {{"top_a", box(0, 0, 0, 900, 650, 25)}, {"top_b", box(1000, 0, 0, 1900, 650, 25)}});
  const auto platform = [](double length) { return design("bed", {{"platform", box(0, 0, 0, length, 900, 25)}}); };
  CageSet set;
  set.designs = {platform(1950), tables};
  const Decomposition d = run(set);
  EXPECT_EQ(d.stats.splits, 2u);
  EXPECT_EQ(d.stats.common_parts, 3u);
  EXPECT_EQ(d.stats.correspondences, 2u);
  EXPECT_EQ(d.stats.max_resize, 0.0);
  EXPECT_NEAR(d.stats.objective, 2.0 - 0.5 * 3.0 + 0.3 * 3.0, 1e-9);
  const DecomposedDesign& bed = d.designs[0];
  ASSERT_EQ(bed.cages.size(), 3u);
  std::vector<Box> pieces;
  for (const DecomposedCage& c : bed.cages) pieces.push_back(c.box);
  std::sort(pieces.begin(), pieces.end(), [](const Box& a, const Box& b) { return a.min.x < b.min.x; });
  EXPECT_EQ(pieces[0], box(0, 0, 0, 650, 900, 25));
  EXPECT_EQ(pieces[1], box(650, 0, 0, 1300, 900, 25));
  EXPECT_EQ(pieces[2], box(1300, 0, 0, 1950, 900, 25));
  ASSERT_EQ(d.unmatched.size(), 1u);
  EXPECT_EQ(d.designs[d.unmatched[0].design.value].design, "bed");
  EXPECT_EQ(d.unmatched[0].reason, UnmatchedReason::PartnersTaken) << d.unmatched[0].message;
  for (const char* top : {"top_a", "top_b"}) EXPECT_EQ(unmatched(d, "tables", top), nullptr) << top;

  set.designs = {platform(1300), tables};
  const Decomposition two = run(set);
  EXPECT_EQ(two.stats.splits, 1u);
  EXPECT_EQ(two.stats.common_parts, 2u);
  EXPECT_TRUE(two.unmatched.empty());

  set.designs = {platform(1000), tables};
  EXPECT_EQ(run(set).stats.splits, 0u);

  Options off;
  off.remainder_splits = false;
  set.designs = {platform(1950), tables};
  const Decomposition none = run(set, off);
  EXPECT_EQ(none.stats.splits, 0u);
  EXPECT_EQ(none.stats.common_parts, 3u);
  EXPECT_EQ(none.unmatched.size(), 3u);
}

// Step 3 keeps alignments (keep_alignments, the default): a post 400 high whose top is in the
// plane of a cap's top (the cap, 100 high, stands on a block) against the same with a 440 post
// and a 140 cap. The posts (Eq. 1: 400 / 440) can only be matched by taking one post's top off
// its design's plane: the cap cannot follow (it would change by 29% > alpha), nor can the post
// grow downwards (it stands on the floor). So the pair is discarded and reported as
// breaks_alignment; #C 5 (posts and caps alone, the blocks shared). With keep_alignments false
// the posts are matched (#C 4) and one alignment is lost.
TEST(KnownCases, PairThatWouldBreakAnAlignmentIsDiscarded) {
  const auto stand = [](const std::string& name, double high, double cap) {
    return design(name, {{"post", box(0, 0, 0, 20, 300, high)},
                         {"block", box(200, 0, 0, 220, 100, 300)},
                         {"cap", box(200, 0, 300, 220, 100, 300 + cap)}});
  };
  CageSet set;
  set.designs = {stand("low", 400, 100), stand("high", 440, 140)};
  const SemanticsSet semantics = compute_semantics(set);
  const Decomposition d = run(set);
  EXPECT_EQ(d.stats.common_parts, 5u);
  EXPECT_EQ(d.stats.max_resize, 0.0);
  for (const char* name : {"low", "high"}) {
    const UnmatchedCage* u = unmatched(d, name, "post");
    ASSERT_NE(u, nullptr) << name;
    EXPECT_EQ(u->reason, UnmatchedReason::BreaksAlignment) << u->message;
    EXPECT_NE(u->message.find("would break the alignment of the +z faces of post, cap"), std::string::npos)
        << u->message;
    EXPECT_EQ(unmatched(d, name, "block"), nullptr) << name;
  }
  for (const DecomposedDesign& dd : d.designs) EXPECT_EQ(dd.alignments_kept, dd.alignments_total) << dd.design;
  EXPECT_TRUE(lost_alignments(d, set, semantics).empty());

  Options loose;
  loose.keep_alignments = false;
  const Decomposition l = run(set, loose);
  EXPECT_EQ(l.stats.common_parts, 4u);
  for (const char* name : {"low", "high"}) EXPECT_EQ(unmatched(l, name, "post"), nullptr) << name;
  std::size_t lost = 0;
  for (const DecomposedDesign& dd : l.designs) lost += dd.alignments_total - dd.alignments_kept;
  EXPECT_EQ(lost, 1u);
  const std::vector<std::string> problems = lost_alignments(l, set, semantics);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("alignment of 'post', 'cap'"), std::string::npos) << problems[0];
}

// Two boards 100 and 110 mm high on a base: matched by resizing one of them by 9%.
TEST(KnownCases, SimilarBoardsAreMatchedByAResizeWithinAlpha) {
  CageSet set;
  set.designs = {design("a", {{"base", box(0, 0, 0, 400, 300, 20)}, {"board", box(0, 280, 20, 400, 300, 120)}}),
                 design("b", {{"base", box(0, 0, 0, 400, 300, 20)}, {"board", box(0, 280, 20, 400, 300, 130)}})};
  const Decomposition d = run(set);
  EXPECT_EQ(d.stats.common_parts, 2u);
  EXPECT_TRUE(d.unmatched.empty());
  EXPECT_GT(d.stats.max_resize, 0.05);
  EXPECT_LE(d.stats.max_resize, 0.2);
  // The resized board still stands on its base, and the base stays on the floor.
  for (const DecomposedDesign& dd : d.designs) {
    EXPECT_EQ(dd.find("board")->box.min.z, mm(20));
    EXPECT_EQ(dd.find("base")->box.min.z, 0);
  }
}

// 100 against 140 mm: a 29% change. Not a candidate at sigma 0.85 (sizes too different); a
// candidate at sigma 0.6, refused by alpha (resize too large). Reported, never silently.
TEST(KnownCases, PairBeyondAlphaIsReportedUnmatched) {
  CageSet set;
  set.designs = {design("a", {{"base", box(0, 0, 0, 400, 300, 20)}, {"board", box(0, 280, 20, 400, 300, 120)}}),
                 design("b", {{"base", box(0, 0, 0, 400, 300, 20)}, {"board", box(0, 280, 20, 400, 300, 160)}})};
  std::vector<std::string> warnings;
  const Decomposition d = run(set, {}, &warnings);
  EXPECT_EQ(d.stats.common_parts, 3u);
  EXPECT_EQ(d.stats.max_resize, 0.0);
  for (const char* name : {"a", "b"}) {
    const UnmatchedCage* u = unmatched(d, name, "board");
    ASSERT_NE(u, nullptr) << name;
    EXPECT_EQ(u->reason, UnmatchedReason::SizeTooDifferent);
    EXPECT_EQ(u->closest_cage, "board");
    EXPECT_NEAR(u->closest_similarity, 100.0 / 140.0, 1e-9);
    EXPECT_NE(u->message.find("sizes too different"), std::string::npos) << u->message;
  }
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("'board'"), std::string::npos) << warnings[0];

  Options loose;
  loose.sigma = 0.6;
  const Decomposition l = run(set, loose);
  EXPECT_EQ(l.stats.common_parts, 3u);
  for (const char* name : {"a", "b"}) {
    const UnmatchedCage* u = unmatched(l, name, "board");
    ASSERT_NE(u, nullptr) << name;
    EXPECT_EQ(u->reason, UnmatchedReason::ResizeTooLarge);
    EXPECT_NE(u->message.find("more than alpha"), std::string::npos) << u->message;
  }
}

// Two rails between two posts under a top: lengthening (or shortening) one rail moves a post,
// which drags the other rail off the far post (or into it), so no rail can be matched (breaks
// semantics). The top's ends are flush with the posts' outer faces: resizing it would take an
// end off that plane, which no post can follow (a 20 mm post stretched by 40 mm), so with
// keep_alignments (the default) it is refused too (breaks alignment); without, the top, free at
// its end, is resized and matched.
TEST(KnownCases, ResizeThatWouldLoseAContactIsRefused) {
  const auto frame = [](const std::string& name, double w) {
    return design(name, {{"post_l", box(0, 0, 0, 20, 20, 380)},
                         {"post_r", box(w - 20, 0, 0, w, 20, 380)},
                         {"rail", box(20, 0, 100, w - 20, 20, 140)},
                         {"stretcher", box(20, 0, 300, w - 20, 20, 330)},
                         {"top", box(0, 0, 380, w, 40, 405)}});
  };
  CageSet set;
  set.designs = {frame("narrow", 400), frame("wide", 440)};
  Options loose;
  loose.keep_alignments = false;
  for (const Options& options : {Options{}, loose}) {
    const Decomposition d = run(set, options);
    EXPECT_EQ(d.stats.common_parts, options.keep_alignments ? 8u : 7u);
    for (const char* name : {"narrow", "wide"}) {
      for (const char* cage : {"rail", "stretcher"}) {
        const UnmatchedCage* u = unmatched(d, name, cage);
        ASSERT_NE(u, nullptr) << name << " " << cage;
        EXPECT_EQ(u->reason, UnmatchedReason::BreaksSemantics) << u->message;
        EXPECT_NE(u->message.find("would break a contact"), std::string::npos) << u->message;
      }
      const UnmatchedCage* top = unmatched(d, name, "top");
      if (options.keep_alignments) {
        ASSERT_NE(top, nullptr) << name;
        EXPECT_EQ(top->reason, UnmatchedReason::BreaksAlignment) << top->message;
        EXPECT_NE(top->message.find("would break the flush plane"), std::string::npos) << top->message;
      } else {
        EXPECT_EQ(top, nullptr) << name;
      }
    }
  }
}

// Two mirrored legs under a top: resizing one leg resizes its mirror image with it, so the
// top stays on both and the second pair then matches exactly.
TEST(KnownCases, SymmetryGroupIsResizedTogether) {
  CageSet set;
  set.designs = {design("low", {{"leg_l", box(0, 0, 0, 20, 300, 100)},
                                {"leg_r", box(380, 0, 0, 400, 300, 100)},
                                {"top", box(0, 0, 100, 400, 300, 120)}}),
                 design("high", {{"leg_l", box(0, 0, 0, 20, 300, 110)},
                                 {"leg_r", box(380, 0, 0, 400, 300, 110)},
                                 {"top", box(0, 0, 110, 400, 300, 130)}})};
  const Decomposition d = run(set);
  EXPECT_EQ(d.stats.common_parts, 3u);
  EXPECT_TRUE(d.unmatched.empty());
  for (const DecomposedDesign& dd : d.designs) {
    EXPECT_EQ(dd.find("leg_l")->box.size(), dd.find("leg_r")->box.size()) << dd.design;
    EXPECT_EQ(dd.find("leg_l")->box.max.z, dd.find("top")->box.min.z) << dd.design;
  }
  // One design's legs were resized, the other's not.
  const double low = d.designs[0].find("leg_l")->resize;
  const double high = d.designs[1].find("leg_l")->resize;
  EXPECT_TRUE((low > 0.0) != (high > 0.0)) << low << " " << high;
}

// A part may serve two designs only if they are not assembled at the same time.
TEST(KnownCases, DesignsStandingTogetherShareNoPart) {
  const DesignCages board = design("x", {{"base", box(0, 0, 0, 400, 300, 20)}});
  CageSet set;
  for (const char* name : {"big", "small_1", "small_2"}) {
    DesignCages d = board;
    d.design = name;
    set.designs.push_back(d);
  }
  EXPECT_EQ(run(set).stats.common_parts, 1u);
  Options options;
  options.together = {"small_1, small_2"};
  const Decomposition d = run(set, options);
  EXPECT_EQ(d.stats.common_parts, 2u);
  for (const DecompositionPart& p : d.parts) {
    const bool both = std::count(p.designs.begin(), p.designs.end(), DesignId(1)) +
                          std::count(p.designs.begin(), p.designs.end(), DesignId(2)) ==
                      2;
    EXPECT_FALSE(both) << p.name;
  }
  options.together = {"small_1 nowhere"};
  EXPECT_THROW(plugins::decomposers::decompose(set, options, 1, 1), std::invalid_argument);
}

// A board standing on another is an edge in no 3- or 4-cycle: a connector is proposed, and
// inserted on request (one part for both designs, as the connectors have one size).
TEST(KnownCases, ConnectorsAreProposedAndInsertedForEdgesInNoShortCycle) {
  CageSet set;
  for (const char* name : {"a", "b"}) {
    set.designs.push_back(
        design(name, {{"base", box(0, 0, 0, 400, 300, 20)}, {"back", box(0, 280, 20, 400, 300, 420)}}));
  }
  const Decomposition proposed = run(set);
  for (const DecomposedDesign& dd : proposed.designs) {
    ASSERT_EQ(dd.extra_parts.size(), 1u) << dd.design;
    EXPECT_FALSE(dd.extra_parts[0].inserted);
    EXPECT_TRUE(dd.extra_parts[0].box.is_proper()) << dd.extra_parts[0].message;
    EXPECT_EQ(dd.weak_edges.size(), 1u);
    EXPECT_EQ(dd.cages.size(), 2u);
  }
  Options options;
  options.insert_extra_parts = true;
  const Decomposition d = run(set, options);
  EXPECT_EQ(d.stats.common_parts, 3u);
  for (const DecomposedDesign& dd : d.designs) {
    ASSERT_EQ(dd.cages.size(), 3u) << dd.design;
    const DecomposedCage& x = dd.cages[2];
    EXPECT_TRUE(x.extra);
    EXPECT_EQ(x.label, "extra.base.back");
    EXPECT_TRUE(face_contact(x.box, dd.find("base")->box).has_value());
    EXPECT_TRUE(face_contact(x.box, dd.find("back")->box).has_value());
    EXPECT_TRUE(dd.weak_edges.empty()) << dd.design;
    ASSERT_EQ(dd.extra_parts.size(), 1u);
    EXPECT_TRUE(dd.extra_parts[0].inserted);
    EXPECT_EQ(dd.extra_parts[0].cage, x.id);
  }
  ASSERT_EQ(d.parts.size(), 3u);
  EXPECT_TRUE(d.parts[2].extra);
  EXPECT_EQ(d.parts[2].designs.size(), 2u);
}

// With a single design nothing is shared; every cage is reported as having no other design.
TEST(KnownCases, SingleDesignKeepsItsCagesAndSaysWhy) {
  CageSet set;
  set.designs = {load("chair")};
  std::vector<std::string> warnings;
  const Decomposition d = run(set, {}, &warnings);
  EXPECT_EQ(d.stats.common_parts, set.designs[0].cages.size());
  EXPECT_EQ(d.unmatched.size(), set.designs[0].cages.size());
  for (const UnmatchedCage& u : d.unmatched) EXPECT_EQ(u.reason, UnmatchedReason::NoOtherDesign);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("nothing to co-decompose"), std::string::npos);
}

// Fig. 8 (b, c): the same shelf 20 mm higher in one design. Its joints on the two sides do
// not coincide, so post-processing moves one shelf (keeping every contact) and the sides get
// one joint location for it that both designs use.
TEST(KnownCases, NearbyJointsAreMergedByMovingACage) {
  const auto unit = [](const std::string& name, double shelf) {
    return design(name, {{"side_l", box(0, 0, 0, 20, 300, 600)},
                         {"side_r", box(380, 0, 0, 400, 300, 600)},
                         {"bottom", box(20, 0, 0, 380, 300, 20)},
                         {"shelf", box(20, 0, shelf, 380, 300, shelf + 20)}});
  };
  CageSet set;
  set.designs = {unit("a", 300), unit("b", 320)};
  Options options;
  options.extra_parts = false;
  const Decomposition d = run(set, options);
  EXPECT_EQ(d.stats.common_parts, 4u);
  const Vec3i moved_a = d.designs[0].find("shelf")->moved;
  const Vec3i moved_b = d.designs[1].find("shelf")->moved;
  EXPECT_TRUE((moved_a == Vec3i{0, 0, mm(20)} && moved_b == Vec3i{}) ||
              (moved_b == Vec3i{0, 0, mm(-20)} && moved_a == Vec3i{}))
      << to_string(moved_a) << " " << to_string(moved_b);
  EXPECT_EQ(d.designs[0].find("shelf")->box.min.z, d.designs[1].find("shelf")->box.min.z);
  // Each side: one location for the bottom and one for the shelf, both used by both designs.
  for (const DecompositionPart& p : d.parts) {
    if (p.size.x != mm(20)) continue;
    EXPECT_EQ(p.joints.size(), 2u) << p.name;
    for (const JointLocation& j : p.joints) EXPECT_EQ(j.uses.size(), 2u) << p.name;
  }

  options.merge_joints = false;
  const Decomposition plain = run(set, options);
  EXPECT_EQ(plain.designs[0].find("shelf")->moved, Vec3i{});
  EXPECT_EQ(plain.designs[1].find("shelf")->moved, Vec3i{});
}

// No design at all, or fewer runs than `keep`: still a (trivial) decomposition.
TEST(KnownCases, EmptyInputAndFewRunsAreFine) {
  const Decomposition none = run(CageSet{});
  EXPECT_TRUE(none.parts.empty());
  EXPECT_TRUE(none.designs.empty());
  Options few;
  few.runs = 3;
  CageSet set;
  set.designs = {load("step_ladder"), load("chair")};
  const Decomposition d = run(set, few);
  EXPECT_LE(d.alternatives.size(), 2u);
  EXPECT_EQ(d.stats.runs, 3u);
}

}  // namespace
}  // namespace rif
