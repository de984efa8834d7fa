// cage_fitters.yaml: reading cage files (the demo designs, a hand-checked fixture, exact
// lengths) and rejecting every bad fixture with its exact located message.

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/model/cages.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

using plugins::cage_fitters::read_cage_file;
using plugins::cage_fitters::YamlCageFitter;

constexpr Length mm = kUnitsPerMm;

DesignCages read_ok(const std::string& path, const std::string& design = "d") {
  config::Diagnostics diags;
  DesignCages cages = read_cage_file(path, design, YamlCageFitter::Options{}, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  return cages;
}

std::string read_errors(const std::string& path, YamlCageFitter::Options options = {}) {
  config::Diagnostics diags;
  read_cage_file(path, "d", options, diags);
  return diags.format();
}

// Writes `text` to a fresh file in a scratch folder and returns its path.
std::string scratch_file(const std::string& tag, const std::string& text) {
  const std::string path = test::scratch_dir(tag) + "/cages.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(YamlCageFitter, TinyFixtureHasHandCheckedContacts) {
  const DesignCages d = read_ok(test::source_path("tests/data/cages/tiny.yaml"), "tiny");
  EXPECT_EQ(d.design, "tiny");
  ASSERT_EQ(d.cages.size(), 3u);
  // units: cm, so 1 = 10 mm = 10000 micrometres; `min`/`size` and block-style entries too.
  EXPECT_EQ(d.cages[0], (Cage{CageId(0), "base", {{0, 0, 0}, {100 * mm, 40 * mm, 10 * mm}}}));
  EXPECT_EQ(d.cages[1], (Cage{CageId(1), "post", {{0, 0, 10 * mm}, {10 * mm, 40 * mm, 60 * mm}}}));
  EXPECT_EQ(d.cages[2], (Cage{CageId(2), "arm", {{10 * mm, 0, 50 * mm}, {60 * mm, 40 * mm, 60 * mm}}}));
  // base-post: the post stands on the base (z = 10 mm, normal +z from base to post), on the
  // post's whole foot. post-arm: the arm leans on the post's +x face over the arm's height.
  // base and arm are 40 mm apart in z.
  ASSERT_EQ(d.contacts.size(), 2u);
  EXPECT_EQ(d.contacts[0], (CageContact{CageId(0), CageId(1), Direction::PosZ,
                                        {{0, 0, 10 * mm}, {10 * mm, 40 * mm, 10 * mm}}}));
  EXPECT_EQ(d.contacts[1], (CageContact{CageId(1), CageId(2), Direction::PosX,
                                        {{10 * mm, 0, 50 * mm}, {10 * mm, 40 * mm, 60 * mm}}}));
  EXPECT_EQ(d.contacts[0].area(), 10 * mm * 40 * mm);
  EXPECT_EQ(d.contacts[1].area(), 40 * mm * 10 * mm);
  EXPECT_TRUE(validate_cages(d).empty());
  EXPECT_EQ(contact_pieces(d).size(), 1u);
}

TEST(YamlCageFitter, DemoDesignsAreSoundAndConnected) {
  const DesignCages ladder = read_ok(test::source_path("configs/cages/step_ladder.yaml"), "step_ladder");
  const DesignCages chair = read_ok(test::source_path("configs/cages/chair.yaml"), "chair");
  EXPECT_EQ(ladder.cages.size(), 9u);
  EXPECT_EQ(ladder.contacts.size(), 18u);
  EXPECT_EQ(chair.cages.size(), 8u);
  EXPECT_EQ(chair.contacts.size(), 12u);
  for (const DesignCages* d : {&ladder, &chair}) {
    EXPECT_TRUE(validate_cages(*d).empty()) << d->design;
    EXPECT_EQ(contact_pieces(*d).size(), 1u) << d->design;
    for (const CageContact& c : d->contacts) EXPECT_GT(c.area(), 0) << d->design;
  }
  // Spot checks: the seat rests on the side panels, the back stands on the seat.
  const Cage* seat = chair.find("seat");
  const Cage* side = chair.find("side_left");
  const Cage* back = chair.find("back_lower");
  ASSERT_TRUE(seat && side && back);
  EXPECT_EQ(chair.bounds(), (Box{{0, 0, 0}, {400 * mm, 400 * mm, 850 * mm}}));
  const auto has = [&](CageId a, CageId b, Direction n) {
    for (const CageContact& c : chair.contacts) {
      if (c.a == a && c.b == b && c.normal == n) return true;
    }
    return false;
  };
  EXPECT_TRUE(has(side->id, seat->id, Direction::PosZ));
  EXPECT_TRUE(has(seat->id, back->id, Direction::PosZ));
  EXPECT_FALSE(has(side->id, back->id, Direction::PosZ));
}

struct BadFixture {
  const char* file;
  // Each expected line after "<path>"; the reader must report exactly these, in this order.
  std::vector<std::string> lines;
};

TEST(YamlCageFitter, BadFixturesGiveExactLocatedMessages) {
  const std::vector<BadFixture> fixtures = {
      {"bad_unknown_key.yaml",
       {":4:33: cages[1] (b): sise: unknown key (did you mean 'size'?); known keys: name, box, min, size"}},
      {"bad_wrong_type.yaml", {":2:38: cages[0] (a): box[1][1] = \"10\", expected a number"}},
      {"bad_fraction.yaml", {":3:34: cages[0] (a): box[1][0] = 10.0005, must be a whole number of micrometres (units: mm)"}},
      {"bad_overlap.yaml",
       {":4:5: cages[2] (c): overlaps cages[1] (b) in [[15, 5, 5], [20, 10, 10]] mm; cages may touch but not overlap"}},
      {"bad_duplicate.yaml", {":3:13: cages[1] (a): name = \"a\", already used by cages[0]"}},
      {"bad_disconnected.yaml",
       {":1:1: cages: the boxes form 3 separate pieces, [a, b], [c] and [d]; every cage must be joined to the "
        "others by face contacts (option require_connected)"}},
      {"bad_units.yaml", {":1:8: units = \"ft\", must be one of: mm, cm, m, in"}},
      {"bad_inverted.yaml",
       {":2:21: cages[0] (a): box = [[0, 0, 0], [10, 0, 10]], must have min < max on every axis (not on y)",
        ":3:39: cages[1] (b): size = [10, 10, -1], must be > 0 on every axis (not on z)"}},
      {"bad_syntax.yaml", {":3:1: YAML syntax error: end of map flow not found"}},
      {"bad_contacts.yaml",
       {":12:33: contacts[0]: normal = -z, but the boxes give +z (from 'base' to 'post')",
        ":13:47: contacts[1]: rectangle = [[10, 0, 50], [10, 40, 60]], but the boxes touch on "
        "[[10, 0, 60], [10, 40, 70]] mm",
        ":14:5: contacts[2]: 'base' and 'arm' do not touch",
        ":11:1: contacts: lists 2 of the 3 contacts the boxes make; missing base-foot (delete contacts: to have "
        "them computed)"}},
  };
  for (const BadFixture& f : fixtures) {
    const std::string path = test::source_path(std::string("tests/data/cages/") + f.file);
    std::string expected;
    for (const std::string& line : f.lines) expected += (expected.empty() ? "" : "\n") + path + line;
    EXPECT_EQ(read_errors(path), expected) << f.file;
  }
}

TEST(YamlCageFitter, PiecesAreAllowedWhenNotRequired) {
  YamlCageFitter::Options options;
  options.require_connected = false;
  config::Diagnostics diags;
  const DesignCages d =
      read_cage_file(test::source_path("tests/data/cages/bad_disconnected.yaml"), "d", options, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  ASSERT_EQ(contact_pieces(d).size(), 3u);
  EXPECT_EQ(contact_pieces(d)[0], (std::vector<CageId>{CageId(0), CageId(1)}));
}

TEST(YamlCageFitter, MissingAndEmptyFiles) {
  const std::string missing = test::source_path("tests/data/cages/no_such_file.yaml");
  EXPECT_EQ(read_errors(missing), missing + ": cannot open cage file");
  const std::string empty = scratch_file("cages-empty", "# nothing\n");
  EXPECT_EQ(read_errors(empty), empty + ": cage file is empty; expected a map with units and cages");
  const std::string no_cages = scratch_file("cages-none", "units: mm\ncages: []\n");
  EXPECT_EQ(read_errors(no_cages), no_cages + ":2:8: cages = [], expected at least one cage");
  const std::string absent = scratch_file("cages-absent", "units: mm\n");
  EXPECT_EQ(read_errors(absent), absent + ":1:1: cages: missing required key");
}

TEST(YamlCageFitter, LengthsAreExactDecimals) {
  // 0.5 in = 12.7 mm and 0.005 in = 127 um are whole numbers of micrometres; 0.001 in is not.
  const std::string inches = scratch_file("cages-in", "units: in\ncages:\n  - { name: a, box: [[0, 0, 0], [1, 0.5, 0.005]] }\n");
  const DesignCages d = read_ok(inches);
  ASSERT_EQ(d.cages.size(), 1u);
  EXPECT_EQ(d.cages[0].box.max, (Vec3i{25'400, 12'700, 127}));

  // Decimals that binary floating point cannot hold exactly still give exact micrometres.
  const std::string decimals =
      scratch_file("cages-dec", "cages:\n  - { name: a, box: [[0.1, -0.3, .5], [1.25e1, 0.7, 1E3]] }\n");
  const DesignCages e = read_ok(decimals);
  ASSERT_EQ(e.cages.size(), 1u);
  EXPECT_EQ(e.cages[0].box, (Box{{100, -300, 500}, {12'500, 700, 1'000'000}}));

  const std::string bad = scratch_file(
      "cages-bad-len",
      "units: in\ncages:\n  - { name: a, box: [[0, 0, 0], [0.001, .inf, 1e30]] }\n  - { name: b, min: [0, 0, 1], size: [1, 1, abc] }\n");
  EXPECT_EQ(read_errors(bad),
            bad + ":3:34: cages[0] (a): box[1][0] = 0.001, must be a whole number of micrometres (units: in)\n" +
                bad + ":3:41: cages[0] (a): box[1][1] = .inf, expected a number\n" + bad +
                ":3:47: cages[0] (a): box[1][2] = 1e30, out of range (lengths are at most 1000 km)\n" + bad +
                ":4:45: cages[1] (b): size[2] = \"abc\", expected a number");
}

TEST(YamlCageFitter, EntryShapeErrors) {
  const std::string path = scratch_file("cages-shape",
                                        "cages:\n"
                                        "  - { name: a, box: [[0, 0, 0], [1, 1, 1]], min: [0, 0, 0] }\n"
                                        "  - { name: b, min: [0, 0, 0] }\n"
                                        "  - { name: c }\n"
                                        "  - { name: 'd e', box: [[0, 0, 0], [1, 1]] }\n"
                                        "  - 7\n");
  EXPECT_EQ(read_errors(path),
            path + ":2:5: cages[0] (a): give box, or min and size, not both\n" + path +
                ":3:5: cages[1] (b): size: missing required key (min needs it)\n" + path +
                ":4:5: cages[2] (c): box: missing required key (or give min and size)\n" + path +
                ":5:13: cages[3] (d e): name = \"d e\", must contain only letters, digits, '_', '-' and '.' (it "
                "names OBJ objects)\n" +
                path + ":5:37: cages[3] (d e): box[1] = [1, 1], expected [x, y, z]\n" + path +
                ":6:5: cages[4]: expected a map of cage settings (name, and box or min and size), got 7");
}

}  // namespace
}  // namespace rif
