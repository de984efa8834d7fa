// The half-joint model of section 5 on hand-made decompositions whose half joints, connections,
// subgraphs and search space are counted by hand (in the comments), on a part joined to another
// instance of itself, and on the step-ladder + chair co-decomposition (consistency only).

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "support/decomposition_fixtures.hpp"
#include "support/experiments.hpp"
#include "support/fixtures.hpp"
#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "plugins/joints/mortise_tenon/mortise_tenon.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/joint_graph.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using test::mm;
using test::add_cage;
using test::add_design;
using test::add_part;
using test::box;
using test::fill_joint_locations;
// A part of extent `size` (mm).
// A cage of `design` filled by `part` with rotation `r`; the translation puts the part on `b`.
// Merged joint locations as the decomposer computes them.
void expect_consistent(const JointGraphModel& m, const Decomposition& d) {
  for (const std::string& p : check_joint_graph(m, d)) ADD_FAILURE() << p;
  EXPECT_TRUE(m.unresolved.empty());
}

// Two designs, three parts (mm):
//   P1 leg 20 x 20 x 100, P2 board 200 x 20 x 20, P3 foot 100 x 20 x 20.
//   "tee":  leg [0,0,0]-[20,20,100], board on top [0,0,100]-[200,20,120], foot at the leg's
//           +x side [20,0,0]-[120,20,20].
//   "cross": leg as before, board centred over it [-90,0,100]-[110,20,120]; no foot.
// Half joints: the leg's top patch is the same in both designs (merged, 1), its +x side is used
// by "tee" only (1); the board's bottom patches are x [0,20] (tee) and x [90,110] (cross), which
// do not overlap (2); the foot's -x end (1). 5 half joints. Connections: tee 2, cross 1 = 3.
// Subgraphs: {leg top, board tee, board cross} and {leg side, foot}: g = 2. Every pose is a
// translation, so Eq. 3 reads d_b = -d_a and the only restriction is the leg's world direction
// != the contact normal: m = 5 for both. Each part has two equal sides: l = 8 for all 3 parts.
// log10 m^g l^n = 2 log10 5 + 3 log10 8.
Decomposition two_design_fixture() {
  Decomposition d;
  add_part(d, 20, 20, 100);
  add_part(d, 200, 20, 20);
  add_part(d, 100, 20, 20);
  add_design(d, "tee");
  add_cage(d, 0, "leg", box(0, 0, 0, 20, 20, 100), 0);
  add_cage(d, 0, "board", box(0, 0, 100, 200, 20, 120), 1);
  add_cage(d, 0, "foot", box(20, 0, 0, 120, 20, 20), 2);
  add_design(d, "cross");
  add_cage(d, 1, "leg", box(0, 0, 0, 20, 20, 100), 0);
  add_cage(d, 1, "board", box(-90, 0, 100, 110, 20, 120), 1);
  fill_joint_locations(d);
  return d;
}

TEST(JointGraph, TwoDesignFixtureHandCounts) {
  const Decomposition d = two_design_fixture();
  const JointGraphModel m = build_joint_graph(d);
  expect_consistent(m, d);

  ASSERT_EQ(m.graph.half_joint_count(), 5u);
  EXPECT_EQ(m.graph.half_joints_of(PartId(0)).size(), 2u);
  EXPECT_EQ(m.graph.half_joints_of(PartId(1)).size(), 2u);
  EXPECT_EQ(m.graph.half_joints_of(PartId(2)).size(), 1u);
  EXPECT_EQ(m.connection_count(), 3u);
  ASSERT_EQ(m.connections.size(), 2u);
  EXPECT_EQ(m.connections[0].size(), 2u);
  EXPECT_EQ(m.connections[1].size(), 1u);

  // The leg's half joints: +x side (tee only) first, then the merged top (both designs).
  const auto leg = m.graph.half_joints_of(PartId(0));
  const HalfJointInfo& side = m.half_joints[leg[0].value];
  const HalfJointInfo& top = m.half_joints[leg[1].value];
  EXPECT_EQ(side.face, Direction::PosX);
  EXPECT_EQ(side.designs, (std::vector<DesignId>{DesignId(0)}));
  EXPECT_EQ(top.face, Direction::PosZ);
  EXPECT_EQ(top.designs, (std::vector<DesignId>{DesignId(0), DesignId(1)}));
  EXPECT_EQ(top.location, box(0, 0, 100, 20, 20, 100));
  EXPECT_EQ(top.part, PartId(0));

  // The cross design's one connection: leg (cage 0) and board (cage 1), normal +z.
  const DesignConnection& c = m.connections[1][0];
  EXPECT_EQ(c.cage_a, CageId(0));
  EXPECT_EQ(c.cage_b, CageId(1));
  EXPECT_EQ(c.half_a, leg[1]);
  EXPECT_EQ(c.normal, Direction::PosZ);
  EXPECT_EQ(c.allowed.size(), 5u);

  ASSERT_EQ(m.subgraphs.size(), 2u);
  EXPECT_EQ(m.subgraphs[0].half_joints.size(), 2u);  // leg side + foot (smallest id: leg side)
  EXPECT_EQ(m.subgraphs[1].half_joints.size(), 3u);  // leg top + the two board patches
  EXPECT_EQ(m.subgraphs[0].directions(), 5u);
  EXPECT_EQ(m.subgraphs[1].directions(), 5u);

  ASSERT_EQ(m.parts.size(), 3u);
  for (const PartPoses& p : m.parts) {
    EXPECT_EQ(p.pose_choices(), 8u);
    EXPECT_TRUE(p.association_holds);
  }
  EXPECT_EQ(m.parts[0].cages.size(), 2u);  // the leg in both designs
  EXPECT_EQ(m.parts[2].cages.size(), 1u);  // the foot in tee only

  const SearchSpace& s = m.search;
  EXPECT_EQ(s.g, 2u);
  EXPECT_EQ(s.n, 3u);
  EXPECT_EQ(s.m, (std::vector<std::size_t>{5, 5}));
  EXPECT_EQ(s.l, (std::vector<std::size_t>{8, 8, 8}));
  EXPECT_EQ(s.infeasible_subgraphs, 0u);
  EXPECT_NEAR(s.log10_space, 2 * std::log10(5.0) + 3 * std::log10(8.0), 1e-12);  // 4.10721
  EXPECT_NEAR(s.log10_paper, 2 * std::log10(4.0) + 3 * std::log10(8.0), 1e-12);
  // Without association: leg 8 * 8, board 8 * 8, foot 8.
  EXPECT_NEAR(s.log10_unassociated, 2 * std::log10(5.0) + 5 * std::log10(8.0), 1e-12);
}

// Every stored solution satisfies Eq. 3: T_a d_a = -T_b d_b on each connection.
TEST(JointGraph, SolutionsSatisfyEquation3) {
  const Decomposition d = two_design_fixture();
  const JointGraphModel m = build_joint_graph(d);
  for (const JointSubgraph& sub : m.subgraphs) {
    for (const auto& sol : sub.solutions) {
      for (const auto& list : m.connections) {
        for (const DesignConnection& c : list) {
          std::optional<Direction> da, db;
          for (std::size_t t = 0; t < sub.half_joints.size(); ++t) {
            if (sub.half_joints[t] == c.half_a) da = sol[t];
            if (sub.half_joints[t] == c.half_b) db = sol[t];
          }
          if (!da) continue;
          ASSERT_TRUE(db);
          const auto& cages = d.designs[c.design.value].cages;
          const Direction wa = cages[c.cage_a.value].pose.rotation.apply(*da);
          EXPECT_EQ(wa, opposite(cages[c.cage_b.value].pose.rotation.apply(*db)));
          EXPECT_NE(wa, c.normal);
        }
      }
    }
  }
}

// One part (100 x 20 x 20) used twice end to end in one design, both as translations: its +x
// end on instance 0 meets its -x end on instance 1. Two half joints, one recursive connection
// between two instances of the same part, one subgraph; d_1 = -d_0 and d_0 != +x: m = 5, l = 8.
TEST(JointGraph, PartJoinedToAnotherInstanceOfItself) {
  Decomposition d;
  add_part(d, 100, 20, 20);
  add_design(d, "rail");
  add_cage(d, 0, "left", box(0, 0, 0, 100, 20, 20), 0);
  add_cage(d, 0, "right", box(100, 0, 0, 200, 20, 20), 0);
  fill_joint_locations(d);
  const JointGraphModel m = build_joint_graph(d);
  expect_consistent(m, d);
  EXPECT_EQ(m.graph.half_joint_count(), 2u);
  ASSERT_EQ(m.connection_count(), 1u);
  const HalfJointConnection c = m.graph.connections()[0];
  EXPECT_EQ(m.graph.part_of(c.a), PartId(0));
  EXPECT_EQ(m.graph.part_of(c.b), PartId(0));
  EXPECT_NE(c.instance_a, c.instance_b);
  EXPECT_EQ(m.search.g, 1u);
  EXPECT_EQ(m.search.m, (std::vector<std::size_t>{5}));
  EXPECT_EQ(m.parts[0].cages.size(), 2u);
  EXPECT_NEAR(m.search.log10_space, std::log10(5.0) + std::log10(8.0), 1e-12);
}

// The same rail with the right instance turned half a turn about z: both instances now touch
// with their local +x end, so one location (one half joint) serves both instances and the
// connection joins that half joint to itself. Eq. 3: d = -R d with R the half turn, which holds
// for d in {+x, -x, +y, -y}; d != +x (instance 0 pushes into instance 1): m = 3.
// log10 = log10 3 + log10 8.
TEST(JointGraph, HalfJointJoinedToItselfOnTwoInstances) {
  Decomposition d;
  add_part(d, 100, 20, 20);
  add_design(d, "rail");
  add_cage(d, 0, "left", box(0, 0, 0, 100, 20, 20), 0);
  add_cage(d, 0, "right", box(100, 0, 0, 200, 20, 20), 0, Rotation::about_axis(2, 2));
  // joint_locations never merges two uses of one design; the tileable location is hand-made.
  JointLocation loc;
  loc.face = Direction::PosX;
  loc.region = box(100, 0, 0, 100, 20, 20);
  loc.uses.push_back({DesignId(0), CageId(0), CageId(1), PartId(0), loc.region});
  loc.uses.push_back({DesignId(0), CageId(1), CageId(0), PartId(0), loc.region});
  d.parts[0].joints = {loc};
  const JointGraphModel m = build_joint_graph(d);
  expect_consistent(m, d);
  EXPECT_EQ(m.graph.half_joint_count(), 1u);
  ASSERT_EQ(m.connection_count(), 1u);
  const HalfJointConnection c = m.graph.connections()[0];
  EXPECT_EQ(c.a, c.b);
  EXPECT_NE(c.instance_a, c.instance_b);
  ASSERT_EQ(m.subgraphs.size(), 1u);
  ASSERT_EQ(m.subgraphs[0].directions(), 3u);
  std::vector<Direction> got;
  for (const auto& s : m.subgraphs[0].solutions) got.push_back(s[0]);
  EXPECT_EQ(got, (std::vector<Direction>{Direction::NegX, Direction::PosY, Direction::NegY}));
  EXPECT_NEAR(m.search.log10_space, std::log10(3.0) + std::log10(8.0), 1e-12);
  EXPECT_TRUE(m.parts[0].association_holds);
}

// With mortise-and-tenon joints (a single free direction, -normal, where a part ends) on the
// two-design fixture: the leg ends on the board in both designs, so the leg may only leave
// downwards (-z); the foot ends on the leg's side, so the leg may only leave along -x. Both
// subgraphs keep exactly one choice: m = 1, log10 = 3 log10 8.
TEST(JointGraph, JointTypeRestrictsDirections) {
  const Decomposition d = two_design_fixture();
  const plugins::joints::MortiseTenon type(plugins::joints::MortiseTenon::Options{});
  const JointGraphModel m = build_joint_graph(d, &type);
  expect_consistent(m, d);
  EXPECT_EQ(m.search.m, (std::vector<std::size_t>{1, 1}));
  EXPECT_EQ(m.subgraphs[0].solutions[0][0], Direction::NegX);  // the leg's side half joint
  EXPECT_EQ(m.subgraphs[1].solutions[0][0], Direction::NegZ);  // the leg's top half joint
  EXPECT_NEAR(m.search.log10_space, 3 * std::log10(8.0), 1e-12);
}

// A contact that no joint location covers is reported, not connected.
TEST(JointGraph, MissingJointLocationIsUnresolved) {
  Decomposition d = two_design_fixture();
  d.parts[2].joints.clear();  // the foot
  const JointGraphModel m = build_joint_graph(d);
  EXPECT_EQ(m.unresolved.size(), 1u);
  EXPECT_EQ(m.connection_count(), 2u);
  EXPECT_FALSE(check_joint_graph(m, d).empty());
}

DesignCages load(const std::string& name) {
  config::Diagnostics diags;
  DesignCages d = plugins::cage_fitters::read_cage_file(
      test::source_path("tests/data/decomposition/" + name + ".yaml"), name, {}, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  return d;
}

// The step ladder and chair of the paper (Figs. 3, 9): every design contact is a connection,
// every half joint is on exactly one part, the subgraphs partition the half joints.
TEST(JointGraph, StepLadderAndChairAreConsistent) {
  CageSet set;
  set.designs = {load("step_ladder"), load("chair")};
  const Decomposition d = plugins::decomposers::decompose(set, {}, 7, 2, nullptr);
  const JointGraphModel m = build_joint_graph(d);
  expect_consistent(m, d);
  std::size_t contacts = 0, uses = 0;
  for (const DecomposedDesign& dd : d.designs)
    for (std::size_t a = 0; a < dd.cages.size(); ++a)
      for (std::size_t b = a + 1; b < dd.cages.size(); ++b)
        if (face_contact(dd.cages[a].box, dd.cages[b].box)) ++contacts;
  for (const DecompositionPart& p : d.parts)
    for (const JointLocation& l : p.joints) uses += l.uses.size();
  EXPECT_EQ(m.connection_count(), contacts);
  EXPECT_EQ(uses, 2 * contacts);  // each contact has a half joint at each end
  std::size_t listed = 0;
  for (const auto& sub : m.subgraphs) listed += sub.half_joints.size();
  EXPECT_EQ(listed, m.graph.half_joint_count());
  EXPECT_EQ(m.search.g, m.graph.subgraph_count());
  EXPECT_EQ(m.search.n, d.parts.size());
  EXPECT_GT(m.search.log10_space, 0.0);
  const plugins::joints::MortiseTenon type(plugins::joints::MortiseTenon::Options{});
  const JointGraphModel mt = build_joint_graph(d, &type);
  expect_consistent(mt, d);
  EXPECT_EQ(mt.search.g, m.search.g);
  for (std::size_t i = 0; i < mt.search.m.size(); ++i) EXPECT_LE(mt.search.m[i], m.search.m[i]);
  std::cout << "step_ladder+chair with mortise_tenon: log10 space " << mt.search.log10_space << ", infeasible subgraphs "
            << mt.search.infeasible_subgraphs << ", mean m " << mt.search.mean_m << "\n";
  std::cout << "step_ladder+chair: parts " << d.parts.size() << ", half joints " << m.graph.half_joint_count()
            << ", connections " << m.connection_count() << " (step_ladder " << m.connections[0].size() << ", chair "
            << m.connections[1].size() << "), subgraphs " << m.search.g << ", infeasible "
            << m.search.infeasible_subgraphs << ", mean m " << m.search.mean_m << ", mean l " << m.search.mean_l
            << ", log10 space " << m.search.log10_space << ", paper (m=4) " << m.search.log10_paper
            << ", unassociated " << m.search.log10_unassociated << "\n";
}

// Every instance of every part of `d` turned by every symmetry of its box: the scorer's figures
// equal those of the turned decomposition's model built from scratch. Returns how many turns
// were compared.
std::size_t expect_scorer_matches_rebuilds(const Decomposition& d, const std::vector<JointCatalogEntry>& catalog) {
  const JointGraphModel model = build_joint_graph(d, catalog);
  const PoseChangeScorer scorer(model);
  EXPECT_EQ(scorer.unchanged().infeasible_subgraphs, model.search.infeasible_subgraphs);
  std::size_t compared = 0;
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    for (const DecomposedCage& cage : d.designs[di].cages) {
      for (const Rotation& s : model.parts[cage.part.value].symmetries) {
        Decomposition turned = d;
        DecomposedCage& c = turned.designs[di].cages[cage.id.value];
        const Rotation r = c.pose.rotation * s;
        const Box rotated = r.apply(Box{{0, 0, 0}, turned.parts[c.part.value].size});
        c.pose = Transform{r, c.box.min - rotated.min};
        const PoseChangeScore got = scorer.score(turned, c.part);
        turned.parts[c.part.value].joints = joint_locations_of(turned, c.part);
        const JointGraphModel want = build_joint_graph(turned, catalog);
        EXPECT_EQ(got.infeasible_subgraphs, want.search.infeasible_subgraphs) << d.designs[di].design << " " << c.label;
        EXPECT_NEAR(got.log10_space, want.search.log10_space, 1e-9) << d.designs[di].design << " " << c.label;
        EXPECT_EQ(got.half_joints, want.half_joints.size()) << d.designs[di].design << " " << c.label;
        ++compared;
      }
    }
  }
  return compared;
}

TEST(JointGraph, PoseChangeScorerMatchesRebuildsOnHandMadeFixtures) {
  EXPECT_EQ(expect_scorer_matches_rebuilds(two_design_fixture(), {}), 8u + 8u + 8u + 8u + 8u);
  const plugins::joints::MortiseTenon type(plugins::joints::MortiseTenon::Options{});
  expect_scorer_matches_rebuilds(two_design_fixture(), {{"joints.mortise_tenon", &type}});
  Decomposition rail;
  add_part(rail, 100, 20, 20);
  add_design(rail, "rail");
  add_cage(rail, 0, "left", box(0, 0, 0, 100, 20, 20), 0);
  add_cage(rail, 0, "right", box(100, 0, 0, 200, 20, 20), 0);
  fill_joint_locations(rail);
  EXPECT_EQ(expect_scorer_matches_rebuilds(rail, {{"joints.mortise_tenon", &type}}), 16u);
}

// A part whose contact has no location yet: turning it gives it one, and the connection the
// model listed as unresolved joins the graph.
TEST(JointGraph, PoseChangeScorerResolvesTheTurnedPartsContacts) {
  Decomposition d = two_design_fixture();
  d.parts[2].joints.clear();  // the foot
  const JointGraphModel model = build_joint_graph(d);
  ASSERT_EQ(model.unresolved.size(), 1u);
  const PoseChangeScore got = PoseChangeScorer(model).score(d, PartId(2));
  Decomposition fixed = d;
  fill_joint_locations(fixed);
  const JointGraphModel want = build_joint_graph(fixed);
  EXPECT_EQ(got.half_joints, want.half_joints.size());
  EXPECT_EQ(got.infeasible_subgraphs, want.search.infeasible_subgraphs);
  EXPECT_NEAR(got.log10_space, want.search.log10_space, 1e-9);
}

// The paper's experiments with the default catalog, where association breaks are scored: each
// co-decomposition and its alternatives.
TEST(JointGraph, PoseChangeScorerMatchesRebuildsOnPaperExperiments) {
  for (const std::string& name : test::paper_experiments()) {
    SCOPED_TRACE(name);
    const test::PlannedExperiment& e = test::experiment_problem(name);
    EXPECT_GT(expect_scorer_matches_rebuilds(e.decomposition, test::default_catalog().entries), 0u);
    for (const Decomposition& alternative : e.decomposition.alternatives)
      expect_scorer_matches_rebuilds(alternative, test::default_catalog().entries);
  }
}

}  // namespace
}  // namespace rif
