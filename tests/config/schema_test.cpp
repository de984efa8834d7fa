// Schema: every supported type, every constraint, and the exact wording and location of every
// kind of diagnostic.

#include "rif/config/schema.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace rif::config {
namespace {

struct AllTypes {
  bool flag = false;
  int count = 3;
  std::int64_t big = -5;
  std::uint64_t seed = 1;
  double alpha = 0.25;
  std::string mode = "grid";
  std::vector<std::string> tags;
  std::vector<int> sizes = {1, 2};
  std::vector<double> weights = {0.5};
  Direction up = Direction::PosZ;
  std::vector<Direction> forbid = {Direction::NegZ, Direction::PosY};
  YAML::Node extra;
};

const Schema<AllTypes>& all_types_schema() {
  static const Schema<AllTypes> s = [] {
    Schema<AllTypes> s("test.all_types options");
    s.field("flag", &AllTypes::flag, "a flag");
    s.field("count", &AllTypes::count, "a count").ge(0).le(100);
    s.field("big", &AllTypes::big, "a big signed number");
    s.field("seed", &AllTypes::seed, "a seed");
    s.field("alpha", &AllTypes::alpha, "a fraction").gt(0).lt(1);
    s.field("mode", &AllTypes::mode, "how").one_of({"grid", "planes"});
    s.field("tags", &AllTypes::tags, "labels").one_of({"a", "b", "c"});
    s.field("sizes", &AllTypes::sizes, "sizes").ge(1);
    s.field("weights", &AllTypes::weights, "weights").ge(0.0);
    s.field("up", &AllTypes::up, "the up direction");
    s.field("forbid", &AllTypes::forbid, "forbidden directions");
    s.field("extra", &AllTypes::extra, "anything");
    return s;
  }();
  return s;
}

// Loads `yaml` (a document holding the options map) and returns the formatted diagnostics.
std::vector<std::string> load(const std::string& yaml, AllTypes& out) {
  Diagnostics diags;
  all_types_schema().load(YAML::Load(yaml), out, "x.yaml", "pipeline[1] (test.all_types)", diags);
  std::vector<std::string> lines;
  for (const auto& d : diags.all()) lines.push_back(d.format());
  return lines;
}

std::vector<std::string> load(const std::string& yaml) {
  AllTypes out;
  return load(yaml, out);
}

const std::string P = "pipeline[1] (test.all_types): ";

TEST(Schema, AbsentOrNullOptionsGiveDefaults) {
  Diagnostics diags;
  AllTypes out;
  all_types_schema().load(YAML::Node(), out, "x.yaml", "p", diags);
  all_types_schema().load(YAML::Load("~"), out, "x.yaml", "p", diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  EXPECT_EQ(out.count, 3);
  EXPECT_EQ(out.mode, "grid");
}

TEST(Schema, ParsesEveryType) {
  AllTypes out;
  const auto errors = load(
      "flag: true\n"
      "count: 42\n"
      "big: -9000000000\n"
      "seed: 18446744073709551615\n"
      "alpha: 0.5\n"
      "mode: planes\n"
      "tags: [a, c]\n"
      "sizes: [3, 4, 5]\n"
      "weights: [0, 1.5, 2e3]\n"
      "up: -x\n"
      "forbid: [+y, z]\n"
      "extra: { any: [thing, 1] }\n",
      out);
  EXPECT_TRUE(errors.empty()) << errors.front();
  EXPECT_TRUE(out.flag);
  EXPECT_EQ(out.count, 42);
  EXPECT_EQ(out.big, -9000000000LL);
  EXPECT_EQ(out.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_DOUBLE_EQ(out.alpha, 0.5);
  EXPECT_EQ(out.mode, "planes");
  EXPECT_EQ(out.tags, (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(out.sizes, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(out.weights, (std::vector<double>{0, 1.5, 2000}));
  EXPECT_EQ(out.up, Direction::NegX);
  EXPECT_EQ(out.forbid, (std::vector<Direction>{Direction::PosY, Direction::PosZ}));
  ASSERT_TRUE(out.extra.IsMap());
  EXPECT_EQ(out.extra["any"][0].as<std::string>(), "thing");
}

TEST(Schema, NotAMap) {
  EXPECT_EQ(load("[1, 2]"),
            std::vector<std::string>{"x.yaml:1:1: " + P + "options = [1, 2], expected a map of test.all_types options"});
  EXPECT_EQ(load("3"), std::vector<std::string>{"x.yaml:1:1: " + P + "options = 3, expected a map of test.all_types options"});
}

TEST(Schema, UnknownKeyWithSuggestion) {
  EXPECT_EQ(load("count: 1\ncuont: 2\n"),
            std::vector<std::string>{"x.yaml:2:1: " + P +
                                     "options.cuont: unknown option (did you mean 'count'?); known options: flag, "
                                     "count, big, seed, alpha, mode, tags, sizes, weights, up, forbid, extra"});
}

TEST(Schema, UnknownKeyWithoutSuggestion) {
  EXPECT_EQ(load("  zebra_crossing: 1\n"),
            std::vector<std::string>{"x.yaml:1:3: " + P +
                                     "options.zebra_crossing: unknown option; known options: flag, count, big, seed, "
                                     "alpha, mode, tags, sizes, weights, up, forbid, extra"});
}

TEST(Schema, EveryUnknownKeyIsReported) {
  const auto errors = load("flga: true\nmdoe: grid\nalpha: 0.5\n");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("x.yaml:1:1: " + P + "options.flga: unknown option (did you mean 'flag'?)"), std::string::npos);
  EXPECT_NE(errors[1].find("x.yaml:2:1: " + P + "options.mdoe: unknown option (did you mean 'mode'?)"), std::string::npos);
}

TEST(Schema, NoFieldsMeansNoneKnown) {
  struct Empty {};
  Schema<Empty> s("test.empty options");
  Diagnostics diags;
  Empty e;
  s.load(YAML::Load("x: 1"), e, "f.yaml", "p", diags);
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags.all()[0].format(), "f.yaml:1:1: p: options.x: unknown option; known options: (none)");
}

TEST(Schema, DuplicateKey) {
  EXPECT_EQ(load("count: 1\ncount: 2\n"), std::vector<std::string>{"x.yaml:2:1: " + P + "options.count: duplicate key"});
}

TEST(Schema, WrongTypeNumber) {
  EXPECT_EQ(load("alpha: abc"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.alpha = \"abc\", expected a number"});
  EXPECT_EQ(load("alpha: \"0.5\""),
            std::vector<std::string>{"x.yaml:1:8: " + P + "options.alpha = \"0.5\", expected a number"});
  EXPECT_EQ(load("alpha: [1]"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.alpha = [1], expected a number"});
  EXPECT_EQ(load("alpha: nan"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.alpha = \"nan\", expected a number"});
}

TEST(Schema, WrongTypeInteger) {
  EXPECT_EQ(load("count: 1.5"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.count = 1.5, expected an integer"});
  EXPECT_EQ(load("count: ten"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.count = \"ten\", expected an integer"});
  EXPECT_EQ(load("count: \"5\""), std::vector<std::string>{"x.yaml:1:8: " + P + "options.count = \"5\", expected an integer"});
  EXPECT_EQ(load("count: 1e2"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.count = 1e2, expected an integer"});
  EXPECT_EQ(load("count: 3000000000"),
            std::vector<std::string>{"x.yaml:1:8: " + P +
                                     "options.count = 3000000000, expected an integer in [-2147483648, 2147483647]"});
  EXPECT_EQ(load("big: 99999999999999999999"),
            std::vector<std::string>{"x.yaml:1:6: " + P +
                                     "options.big = 99999999999999999999, expected an integer in "
                                     "[-9223372036854775808, 9223372036854775807]"});
  EXPECT_EQ(load("seed: -1"), std::vector<std::string>{"x.yaml:1:7: " + P + "options.seed = -1, expected a non-negative integer"});
  EXPECT_EQ(load("seed: 18446744073709551616"),
            std::vector<std::string>{"x.yaml:1:7: " + P +
                                     "options.seed = 18446744073709551616, expected an integer in [0, 18446744073709551615]"});
}

TEST(Schema, IntegersAcceptSigns) {
  AllTypes out;
  EXPECT_TRUE(load("count: +7\nbig: -12\n", out).empty());
  EXPECT_EQ(out.count, 7);
  EXPECT_EQ(out.big, -12);
}

TEST(Schema, WrongTypeBool) {
  EXPECT_EQ(load("flag: yes"), std::vector<std::string>{"x.yaml:1:7: " + P + "options.flag = \"yes\", expected true or false"});
  EXPECT_EQ(load("flag: 1"), std::vector<std::string>{"x.yaml:1:7: " + P + "options.flag = 1, expected true or false"});
  EXPECT_EQ(load("flag: \"true\""),
            std::vector<std::string>{"x.yaml:1:7: " + P + "options.flag = \"true\", expected true or false"});
}

TEST(Schema, WrongTypeStringAndNull) {
  EXPECT_EQ(load("mode: [grid]"), std::vector<std::string>{"x.yaml:1:7: " + P + "options.mode = [grid], expected a string"});
  // An empty value is reported at its key: yaml-cpp would point at the next line.
  EXPECT_EQ(load("mode:\ncount: 1\n"), std::vector<std::string>{"x.yaml:1:1: " + P + "options.mode = null, expected a string"});
}

TEST(Schema, WrongTypeDirection) {
  EXPECT_EQ(load("up: north"),
            std::vector<std::string>{"x.yaml:1:5: " + P +
                                     "options.up = \"north\", expected a direction (+x, -x, +y, -y, +z, -z)"});
}

TEST(Schema, WrongTypeList) {
  EXPECT_EQ(load("sizes: 3"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.sizes = 3, expected a list of integers"});
  EXPECT_EQ(load("sizes: [1, x, 2.5]"),
            (std::vector<std::string>{"x.yaml:1:12: " + P + "options.sizes[1] = \"x\", expected an integer",
                                      "x.yaml:1:15: " + P + "options.sizes[2] = 2.5, expected an integer"}));
  EXPECT_EQ(load("forbid:\n  - +x\n  - sideways\n"),
            std::vector<std::string>{"x.yaml:3:5: " + P +
                                     "options.forbid[1] = \"sideways\", expected a direction (+x, -x, +y, -y, +z, -z)"});
}

TEST(Schema, OutOfRange) {
  EXPECT_EQ(load("count: -1"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.count = -1, must be >= 0"});
  EXPECT_EQ(load("count: 101"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.count = 101, must be <= 100"});
  EXPECT_EQ(load("alpha: 0"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.alpha = 0, must be > 0"});
  EXPECT_EQ(load("alpha: 1.0"), std::vector<std::string>{"x.yaml:1:8: " + P + "options.alpha = 1.0, must be < 1"});
  EXPECT_EQ(load("weights: [1, -0.5]"), std::vector<std::string>{"x.yaml:1:14: " + P + "options.weights[1] = -0.5, must be >= 0"});
  EXPECT_EQ(load("sizes: [0]"), std::vector<std::string>{"x.yaml:1:9: " + P + "options.sizes[0] = 0, must be >= 1"});
}

TEST(Schema, BoundsAreInclusiveOrExclusiveAsDeclared) {
  AllTypes out;
  EXPECT_TRUE(load("count: 0\nalpha: 0.999\n", out).empty());
  EXPECT_TRUE(load("count: 100\nalpha: 1e-9\n", out).empty());
}

TEST(Schema, OneOf) {
  EXPECT_EQ(load("mode: mesh"), std::vector<std::string>{"x.yaml:1:7: " + P + "options.mode = \"mesh\", must be one of: grid, planes"});
  EXPECT_EQ(load("tags: [a, d]"), std::vector<std::string>{"x.yaml:1:11: " + P + "options.tags[1] = \"d\", must be one of: a, b, c"});
}

struct WithRequired {
  std::string file;
  int runs = 1;
  std::vector<std::string> joints;
};

const Schema<WithRequired>& required_schema() {
  static const Schema<WithRequired> s = [] {
    Schema<WithRequired> s("test.required options");
    s.field("file", &WithRequired::file, "where").required().non_empty();
    s.field("runs", &WithRequired::runs, "how many").required().gt(0);
    s.field("joints", &WithRequired::joints, "joint types").non_empty();
    return s;
  }();
  return s;
}

TEST(Schema, MissingRequiredIsReportedAtTheMap) {
  Diagnostics diags;
  WithRequired out;
  required_schema().load(YAML::Load("# comment\n  joints: [a]\n"), out, "x.yaml", "p", diags);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags.all()[0].format(), "x.yaml:2:3: p: options.file: missing required option");
  EXPECT_EQ(diags.all()[1].format(), "x.yaml:2:3: p: options.runs: missing required option");
}

TEST(Schema, MissingRequiredWithoutAnyMap) {
  Diagnostics diags;
  WithRequired out;
  required_schema().load(YAML::Node(), out, "x.yaml", "p", diags);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags.all()[0].format(), "x.yaml: p: options.file: missing required option");
}

TEST(Schema, NonEmpty) {
  Diagnostics diags;
  WithRequired out;
  required_schema().load(YAML::Load("file: \"\"\nruns: 2\njoints: []\n"), out, "x.yaml", "p", diags);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags.all()[0].format(), "x.yaml:1:7: p: options.file = \"\", must not be empty");
  EXPECT_EQ(diags.all()[1].format(), "x.yaml:3:9: p: options.joints = [], must not be empty");
}

TEST(Schema, AllDiagnosticsCollectedTogether) {
  AllTypes out;
  const auto errors = load(
      "flag: maybe\n"
      "count: -4\n"
      "alpah: 0.5\n"
      "mode: grid\n"
      "sizes: [1, 0, 2]\n"
      "up: +z\n",
      out);
  EXPECT_EQ(errors, (std::vector<std::string>{
                        "x.yaml:1:7: " + P + "options.flag = \"maybe\", expected true or false",
                        "x.yaml:2:8: " + P + "options.count = -4, must be >= 0",
                        "x.yaml:3:1: " + P +
                            "options.alpah: unknown option (did you mean 'alpha'?); known options: flag, count, big, "
                            "seed, alpha, mode, tags, sizes, weights, up, forbid, extra",
                        "x.yaml:5:12: " + P + "options.sizes[1] = 0, must be >= 1",
                    }));
  // Rejected values leave the defaults in place; accepted ones are stored.
  EXPECT_FALSE(out.flag);
  EXPECT_EQ(out.count, 3);
  EXPECT_EQ(out.sizes, (std::vector<int>{1, 2}));
  EXPECT_EQ(out.mode, "grid");
  EXPECT_EQ(out.up, Direction::PosZ);
}

TEST(Schema, LoadNeverThrows) {
  AllTypes out;
  for (const char* doc : {"{[1]: 2}", "? [a, b]\n: c\n", "!!binary abc", "[[[]]]", "''"}) {
    EXPECT_NO_THROW(load(doc, out)) << doc;
  }
}

TEST(Schema, KeyStyleForOtherMaps) {
  struct Top {
    std::string name;
  };
  Schema<Top> s("experiment settings");
  s.key_style("", "key");
  s.field("name", &Top::name, "the name").required();
  Diagnostics diags;
  Top out;
  s.load(YAML::Load("nmae: x\n"), out, "e.yaml", "", diags);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags.all()[0].format(), "e.yaml:1:1: nmae: unknown key (did you mean 'name'?); known keys: name");
  EXPECT_EQ(diags.all()[1].format(), "e.yaml:1:1: name: missing required key");
  diags = Diagnostics();
  s.load(YAML::Load("[x]"), out, "e.yaml", "", diags);
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags.all()[0].format(), "e.yaml:1:1: expected a map of experiment settings, got [x]");
}

TEST(Schema, DescribeListsDefaultsTypesAndConstraints) {
  const auto docs = all_types_schema().describe();
  ASSERT_EQ(docs.size(), 12u);
  const auto find = [&](const std::string& name) {
    for (const auto& d : docs) {
      if (d.name == name) return d;
    }
    ADD_FAILURE() << "no option " << name;
    return OptionDoc{};
  };
  EXPECT_EQ(docs[0].name, "flag");  // declaration order
  EXPECT_EQ(find("flag").type, "bool");
  EXPECT_EQ(find("flag").default_value, "false");
  EXPECT_EQ(find("count").type, "int");
  EXPECT_EQ(find("count").default_value, "3");
  EXPECT_EQ(find("count").constraints, ">= 0, <= 100");
  EXPECT_EQ(find("count").doc, "a count");
  EXPECT_EQ(find("big").type, "int64");
  EXPECT_EQ(find("big").default_value, "-5");
  EXPECT_EQ(find("seed").type, "uint64");
  EXPECT_EQ(find("alpha").type, "double");
  EXPECT_EQ(find("alpha").default_value, "0.25");
  EXPECT_EQ(find("alpha").constraints, "> 0, < 1");
  EXPECT_EQ(find("mode").type, "string");
  EXPECT_EQ(find("mode").default_value, "\"grid\"");
  EXPECT_EQ(find("mode").constraints, "one of: grid, planes");
  EXPECT_EQ(find("tags").type, "list<string>");
  EXPECT_EQ(find("tags").default_value, "[]");
  EXPECT_EQ(find("tags").constraints, "each one of: a, b, c");
  EXPECT_EQ(find("sizes").type, "list<int>");
  EXPECT_EQ(find("sizes").default_value, "[1, 2]");
  EXPECT_EQ(find("sizes").constraints, "each >= 1");
  EXPECT_EQ(find("weights").type, "list<double>");
  EXPECT_EQ(find("weights").default_value, "[0.5]");
  EXPECT_EQ(find("up").type, "direction");
  EXPECT_EQ(find("up").default_value, "+z");
  EXPECT_EQ(find("forbid").type, "list<direction>");
  EXPECT_EQ(find("forbid").default_value, "[-z, +y]");
  EXPECT_EQ(find("extra").type, "yaml");
  EXPECT_EQ(find("extra").default_value, "");
  EXPECT_FALSE(find("count").required);

  AllTypes other;
  other.count = 9;
  EXPECT_EQ(all_types_schema().describe(other)[1].default_value, "9");

  const auto req = required_schema().describe();
  EXPECT_TRUE(req[0].required);
  EXPECT_EQ(req[0].default_value, "");
  EXPECT_EQ(req[0].constraints, "non-empty");
  EXPECT_EQ(req[1].constraints, "> 0");
}

TEST(Schema, MisdeclaredConstraintsThrow) {
  struct O {
    std::string s;
    int i = 0;
    bool b = false;
  };
  Schema<O> s("test.o options");
  EXPECT_THROW(s.field("s", &O::s, "").ge(0), std::logic_error);
  EXPECT_THROW(s.field("i", &O::i, "").one_of({"a"}), std::logic_error);
  EXPECT_THROW(s.field("b", &O::b, "").non_empty(), std::logic_error);
  EXPECT_THROW(s.field("i", &O::i, ""), std::logic_error);  // duplicate name
}

TEST(Schema, ClosestMatch) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(closest_match("runz", {"alpha", "runs", "keep"}), "runs");
  EXPECT_EQ(closest_match("xyz", {"alpha", "runs"}), "");
}

}  // namespace
}  // namespace rif::config
