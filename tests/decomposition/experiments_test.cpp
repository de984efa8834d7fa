// Every paper experiment of Table 1 as cage files (tests/data/decomposition/): the invariants
// on the best decomposition and on every kept alternative, the number of common parts against
// the paper's, and determinism over thread counts and repeated runs.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "plugins/decomposers/bipartite/bipartite.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/decomposition.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using Options = plugins::decomposers::BipartiteDecomposer::Options;

struct Experiment {
  std::string name;
  std::vector<std::string> designs;
  // The most common parts allowed: Table 1's #C, except where the fixture cannot reach it (see
  // the comment at STEP LADDER - CHAIR).
  std::size_t most_parts;
  std::vector<std::string> together;
};

std::vector<Experiment> experiments() {
  return {
      // Table 1 says 9; the spec's tread_2 (on top of the rear uprights) and seat_rear (between
      // them) differ by 10% in width, and no resize with neighbours only moved keeps both
      // contacts, so they stay apart: 10.
      {"step_ladder_chair", {"step_ladder", "chair"}, 10, {}},
      {"bookshelves", {"bookshelf_1", "bookshelf_2", "bookshelf_3", "bookshelf_4"}, 8, {}},
      {"bed_cot_desk", {"bed", "cot", "desk"}, 11, {}},
      {"ladder_stool_truck", {"ladder", "stool", "hand_truck"}, 11, {}},
      {"bookshelf_table_chairs", {"bookshelf", "table", "chair_1", "chair_2"}, 16, {"table chair_1 chair_2"}},
      {"office_boxes", {"office_box_1", "office_box_2", "office_box_3"}, 11, {}},
      {"shoe_rack_laundry_box", {"shoe_rack", "laundry_box"}, 10, {}},
  };
}

// Test names print the experiment's name, not its bytes.
void PrintTo(const Experiment& e, std::ostream* os) { *os << e.name; }

CageSet load(const Experiment& e) {
  CageSet set;
  for (const std::string& name : e.designs) {
    config::Diagnostics diags;
    set.designs.push_back(plugins::cage_fitters::read_cage_file(
        test::source_path("tests/data/decomposition/" + name + ".yaml"), name, {}, diags));
    EXPECT_TRUE(diags.empty()) << diags.format();
  }
  return set;
}

// Everything a decomposition decides, as text (not the timing).
std::string dump(const Decomposition& d) {
  std::ostringstream o;
  o.precision(17);
  o << d.stats.objective << " " << d.stats.run << " " << d.parts.size() << "\n";
  for (const DecompositionPart& p : d.parts) o << p.name << " " << to_string(p.size) << " " << p.joints.size() << "\n";
  for (const DecomposedDesign& dd : d.designs) {
    for (const DecomposedCage& c : dd.cages) {
      o << dd.design << " " << c.label << " " << to_string(c.box) << " " << c.part.value << " "
        << to_string(c.pose.translation) << " " << c.pose.rotation.at(0, 0) << c.pose.rotation.at(0, 1)
        << c.pose.rotation.at(1, 0) << "\n";
    }
  }
  for (const UnmatchedCage& u : d.unmatched) o << u.message << "\n";
  for (const Decomposition& a : d.alternatives) o << "alt " << a.stats.run << " " << a.stats.objective << "\n";
  return o.str();
}

class PaperExperiment : public ::testing::TestWithParam<Experiment> {};

TEST_P(PaperExperiment, InvariantsHoldOnEveryKeptDecomposition) {
  const Experiment& e = GetParam();
  const CageSet set = load(e);
  Options options;
  options.together = e.together;
  const Decomposition d = plugins::decomposers::decompose(set, options, 1, 2);
  EXPECT_LE(d.stats.common_parts, e.most_parts);
  EXPECT_LE(d.alternatives.size() + 1, options.keep);
  std::vector<const Decomposition*> all{&d};
  for (const Decomposition& a : d.alternatives) all.push_back(&a);
  double previous = d.stats.objective;
  for (const Decomposition* x : all) {
    const std::string which = e.name + " rank " + std::to_string(x->stats.rank);
    // Exact parts, resize within alpha, no overlap, every input contact kept, graphs consistent.
    for (const std::string& p : check_decomposition(*x, set, options.alpha)) ADD_FAILURE() << which << ": " << p;
    EXPECT_LE(x->stats.max_resize, options.alpha + 1e-12) << which;
    EXPECT_LE(x->stats.objective, previous + 1e-12) << which;
    previous = x->stats.objective;
    // Every unmatched cage says why.
    std::size_t single = 0;
    for (const DecompositionPart& p : x->parts) single += p.designs.size() == 1 && !p.extra;
    EXPECT_EQ(x->unmatched.size(), single) << which;
    for (const UnmatchedCage& u : x->unmatched) EXPECT_FALSE(u.message.empty()) << which;
    // Each part's cages have exactly its size, up to rotation, in each design.
    for (const DecomposedDesign& dd : x->designs) {
      for (const DecomposedCage& c : dd.cages) {
        EXPECT_DOUBLE_EQ(cage_similarity(x->part(c.part).size, c.box.size()), 1.0) << which << " " << c.label;
      }
    }
    for (const DesignPairGraph& g : x->pairs) {
      std::size_t shared = 0;
      for (const DecompositionPart& p : x->parts) {
        bool l = false;
        bool r = false;
        for (DesignId id : p.designs) {
          l = l || id == g.left;
          r = r || id == g.right;
        }
        shared += l && r;
      }
      EXPECT_EQ(g.graph.edge_count(), shared) << which;
      for (const CorrespondenceEdge& edge : g.graph.edges()) EXPECT_EQ(edge.score, 1.0) << which;
    }
  }
}

TEST_P(PaperExperiment, SameSeedGivesTheSameResultOnAnyNumberOfThreads) {
  const Experiment& e = GetParam();
  const CageSet set = load(e);
  Options options;
  options.together = e.together;
  options.runs = 12;
  options.keep = 4;
  const std::string one = dump(plugins::decomposers::decompose(set, options, 5, 1));
  EXPECT_EQ(one, dump(plugins::decomposers::decompose(set, options, 5, 2))) << e.name;
  EXPECT_EQ(one, dump(plugins::decomposers::decompose(set, options, 5, 4))) << e.name;
  EXPECT_EQ(one, dump(plugins::decomposers::decompose(set, options, 5, 4))) << e.name;
}

INSTANTIATE_TEST_SUITE_P(Table1, PaperExperiment, ::testing::ValuesIn(experiments()),
                         [](const ::testing::TestParamInfo<Experiment>& info) { return info.param.name; });

// The paper's numbers where the fixtures reach them exactly.
TEST(PaperExperiments, CommonPartsMatchTable1) {
  const std::vector<std::pair<std::string, std::size_t>> expected = {
      {"bookshelves", 8},   {"bed_cot_desk", 11},         {"ladder_stool_truck", 11}, {"bookshelf_table_chairs", 16},
      {"office_boxes", 11}, {"shoe_rack_laundry_box", 10}};
  for (const Experiment& e : experiments()) {
    for (const auto& [name, parts] : expected) {
      if (name != e.name) continue;
      Options options;
      options.together = e.together;
      EXPECT_EQ(plugins::decomposers::decompose(load(e), options, 1, 2).stats.common_parts, parts) << name;
    }
  }
}

}  // namespace
}  // namespace rif
