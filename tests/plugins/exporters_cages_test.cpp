// exporters.cages: the YAML parses and reads back as the same cages, the OBJ has one object of
// 8 vertices per cage, semantics.yaml parses and says what the cages' semantics are, odd labels
// survive, and files are replaced atomically.

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/fixtures.hpp"
#include "plugins/cage_fitters/yaml/yaml.hpp"
#include "plugins/exporters/cages/cages.hpp"
#include "rif/io/files.hpp"
#include "rif/config/experiment.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/semantics.hpp"
#include "rif/pipeline/context.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;
using plugins::cage_fitters::read_cage_file;
using plugins::cage_fitters::YamlCageFitter;
using plugins::exporters::cages_obj;
using plugins::exporters::cages_yaml;
using plugins::exporters::semantics_yaml;
using plugins::exporters::CagesExporter;
using io::write_file_atomically;

DesignCages tiny() {
  config::Diagnostics diags;
  DesignCages d = read_cage_file(test::source_path("tests/data/cages/tiny.yaml"), "tiny", {}, diags);
  EXPECT_TRUE(diags.empty()) << diags.format();
  return d;
}

struct ObjCounts {
  int objects = 0;
  int vertices = 0;
  int faces = 0;
  int face_corners = 0;
};

ObjCounts count_obj(const std::string& text) {
  ObjCounts c;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "o") ++c.objects;
    if (tag == "v") ++c.vertices;
    if (tag == "f") {
      ++c.faces;
      std::string corner;
      while (words >> corner) ++c.face_corners;
    }
  }
  return c;
}

// Runs the exporter alone on `set`, writing below a fresh scratch folder.
std::string export_set(const CageSet& set, CagesExporter::Options options, const std::string& tag) {
  const std::string out = test::scratch_dir(tag);
  config::ExperimentConfig config;
  config.name = tag;
  pipeline::RunOptions run;
  run.output_dir = out;
  pipeline::Context ctx(config, run);
  ctx.put_value(set);
  CagesExporter(options).run(ctx);
  return out;
}

TEST(CagesExporter, WritesParseableYamlWithContacts) {
  const std::string out = export_set(CageSet{{tiny()}}, {}, "export-yaml");
  const YAML::Node doc = YAML::LoadFile(out + "/designs/tiny/cages.yaml");
  EXPECT_EQ(doc["format"].as<std::string>(), "rif-cages/1");
  EXPECT_EQ(doc["design"].as<std::string>(), "tiny");
  EXPECT_EQ(doc["units"].as<std::string>(), "mm");
  ASSERT_EQ(doc["cages"].size(), 3u);
  EXPECT_EQ(doc["cages"][0]["name"].as<std::string>(), "base");
  EXPECT_EQ(doc["cages"][1]["box"][1][2].as<double>(), 60.0);  // 6 cm, written in mm
  ASSERT_EQ(doc["contacts"].size(), 2u);
  const YAML::Node c = doc["contacts"][1];
  EXPECT_EQ(c["a"].as<std::string>(), "post");
  EXPECT_EQ(c["b"].as<std::string>(), "arm");
  EXPECT_EQ(c["normal"].as<std::string>(), "+x");
  EXPECT_EQ(c["rectangle"][0][0].as<double>(), 10.0);
  EXPECT_EQ(c["rectangle"][1][0].as<double>(), 10.0);  // flat along x
  EXPECT_EQ(c["rectangle"][0][2].as<double>(), 50.0);
  EXPECT_EQ(c["rectangle"][1][2].as<double>(), 60.0);
  // Nothing half-written or temporary is left beside the files.
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.is_regular_file()) ++files;
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 3u);  // cages.yaml, cages.obj, semantics.yaml
}

TEST(CagesExporter, YamlReadsBackAsTheSameCages) {
  for (const char* file : {"configs/cages/chair.yaml", "configs/cages/step_ladder.yaml", "tests/data/cages/tiny.yaml"}) {
    config::Diagnostics diags;
    const DesignCages original = read_cage_file(test::source_path(file), "d", {}, diags);
    ASSERT_TRUE(diags.empty()) << diags.format();
    const std::string out = export_set(CageSet{{original}}, {}, "export-roundtrip");
    // The written contacts are checked against the boxes on reading, so this also proves that
    // they are exactly the computed ones.
    const DesignCages back = read_cage_file(out + "/designs/d/cages.yaml", "d", {}, diags);
    EXPECT_TRUE(diags.empty()) << diags.format();
    EXPECT_EQ(back.cages, original.cages) << file;
    EXPECT_EQ(back.contacts, original.contacts) << file;
  }
}

TEST(CagesExporter, ObjHasOneObjectOfEightVerticesPerCage) {
  const DesignCages d = tiny();
  const ObjCounts quads = count_obj(cages_obj(d, false));
  EXPECT_EQ(quads.objects, 3);
  EXPECT_EQ(quads.vertices, 24);
  EXPECT_EQ(quads.faces, 18);
  EXPECT_EQ(quads.face_corners, 72);
  const ObjCounts triangles = count_obj(cages_obj(d, true));
  EXPECT_EQ(triangles.objects, 3);
  EXPECT_EQ(triangles.vertices, 24);
  EXPECT_EQ(triangles.faces, 36);
  EXPECT_EQ(triangles.face_corners, 108);

  const std::string text = cages_obj(d, false);
  EXPECT_NE(text.find("o base\n"), std::string::npos);
  EXPECT_NE(text.find("o arm\nv 10 0 50\nv 60 0 50\n"), std::string::npos);
  // Face indices refer to the object's own vertices (1-based, counted across objects): the
  // third object's faces use 17..24 only.
  const std::string arm = text.substr(text.find("o arm"));
  EXPECT_NE(arm.find("f 17 19 20 18\n"), std::string::npos);
  EXPECT_EQ(arm.find("f 1 "), std::string::npos);
}

TEST(CagesExporter, ObjFacesPointOutwards) {
  // For a unit box, the sum over faces of (centroid - box centre) . normal is positive for each
  // face when every face is wound counter-clockwise seen from outside.
  const DesignCages d = make_design_cages("one", {{CageId{}, "b", {{0, 0, 0}, {2000, 2000, 2000}}}});
  std::istringstream in(cages_obj(d, false));
  std::vector<std::array<double, 3>> v;
  std::string line;
  int outward = 0;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string tag;
    w >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      w >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if (tag == "f") {
      int i0, i1, i2;
      w >> i0 >> i1 >> i2;
      const auto& a = v[i0 - 1];
      const auto& b = v[i1 - 1];
      const auto& c = v[i2 - 1];
      const std::array<double, 3> e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const std::array<double, 3> e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const std::array<double, 3> n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                    e1[0] * e2[1] - e1[1] * e2[0]};
      const std::array<double, 3> out{a[0] - 1, a[1] - 1, a[2] - 1};  // from the centre (1, 1, 1) mm
      if (n[0] * out[0] + n[1] * out[1] + n[2] * out[2] > 0) ++outward;
    }
  }
  EXPECT_EQ(outward, 6);
}

TEST(CagesExporter, OddLabelsSurviveBothFormats) {
  const DesignCages d = make_design_cages(
      "odd", {{CageId{}, "on", {{0, 0, 0}, {1000, 1000, 1000}}},
              {CageId{}, "a b", {{1000, 0, 0}, {2000, 1000, 1000}}},
              {CageId{}, "12", {{2000, 0, 0}, {3000, 1000, 1000}}},
              {CageId{}, "say \"hi\"", {{3000, 0, 0}, {4000, 1000, 1000}}}});
  const YAML::Node doc = YAML::Load(cages_yaml(d, true));
  ASSERT_EQ(doc["cages"].size(), 4u);
  EXPECT_EQ(doc["cages"][0]["name"].as<std::string>(), "on");
  EXPECT_EQ(doc["cages"][0]["name"].Tag(), "!");  // quoted, so no YAML 1.1 reader sees a boolean
  EXPECT_EQ(doc["cages"][1]["name"].as<std::string>(), "a b");
  EXPECT_EQ(doc["cages"][2]["name"].as<std::string>(), "12");
  EXPECT_EQ(doc["cages"][3]["name"].as<std::string>(), "say \"hi\"");
  EXPECT_EQ(doc["contacts"][0]["a"].as<std::string>(), "on");
  EXPECT_EQ(doc["contacts"][0]["b"].as<std::string>(), "a b");
  EXPECT_NE(cages_obj(d, false).find("o a_b\n"), std::string::npos);
}

TEST(CagesExporter, OptionsLeaveOutObjAndContacts) {
  CagesExporter::Options options;
  options.obj = false;
  options.contacts = false;
  const std::string out = export_set(CageSet{{tiny()}}, options, "export-options");
  EXPECT_TRUE(fs::exists(out + "/designs/tiny/cages.yaml"));
  EXPECT_FALSE(fs::exists(out + "/designs/tiny/cages.obj"));
  EXPECT_FALSE(YAML::LoadFile(out + "/designs/tiny/cages.yaml")["contacts"]);
}

std::vector<std::string> strings(const YAML::Node& list) {
  std::vector<std::string> out;
  for (const auto& n : list) out.push_back(n.as<std::string>());
  return out;
}

TEST(CagesExporter, WritesTheChairsSemantics) {
  config::Diagnostics diags;
  const DesignCages chair = read_cage_file(test::source_path("configs/cages/chair.yaml"), "chair", {}, diags);
  ASSERT_TRUE(diags.empty()) << diags.format();
  const std::string out = export_set(CageSet{{chair}}, {}, "export-semantics");
  const YAML::Node doc = YAML::LoadFile(out + "/designs/chair/semantics.yaml");
  EXPECT_EQ(doc["format"].as<std::string>(), "rif-semantics/1");
  EXPECT_EQ(doc["design"].as<std::string>(), "chair");
  EXPECT_EQ(doc["units"].as<std::string>(), "mm");
  EXPECT_EQ(doc["tolerance"].as<double>(), 0.0);

  // Contacts as in cages.yaml, each with the planes on which its two cages are flush.
  ASSERT_EQ(doc["contacts"].size(), 12u);
  const YAML::Node first = doc["contacts"][0];
  EXPECT_EQ(first["a"].as<std::string>(), "side_left");
  EXPECT_EQ(first["b"].as<std::string>(), "seat");
  EXPECT_EQ(first["normal"].as<std::string>(), "+z");
  EXPECT_EQ(first["rectangle"][1][1].as<double>(), 400.0);
  ASSERT_EQ(first["flush"].size(), 3u);
  EXPECT_EQ(first["flush"][0]["normal"].as<std::string>(), "-x");
  EXPECT_EQ(first["flush"][0]["at"].as<double>(), 0.0);
  EXPECT_EQ(first["flush"][2]["normal"].as<std::string>(), "+y");
  EXPECT_EQ(first["flush"][2]["at"].as<double>(), 400.0);

  // The left-right mirror, swapping the side panels, and the group it makes.
  ASSERT_EQ(doc["symmetries"].size(), 1u);
  const YAML::Node mirror = doc["symmetries"][0];
  EXPECT_EQ(mirror["kind"].as<std::string>(), "mirror");
  EXPECT_EQ(mirror["axis"].as<std::string>(), "x");
  EXPECT_EQ(mirror["at"].as<double>(), 200.0);
  ASSERT_EQ(mirror["swaps"].size(), 1u);
  EXPECT_EQ(strings(mirror["swaps"][0]), (std::vector<std::string>{"side_left", "side_right"}));
  ASSERT_EQ(doc["symmetry_groups"].size(), 1u);
  const YAML::Node group = doc["symmetry_groups"][0];
  EXPECT_EQ(strings(group["cages"]), (std::vector<std::string>{"side_left", "side_right"}));
  ASSERT_EQ(group["by"].size(), 1u);
  EXPECT_EQ(group["by"][0]["kind"].as<std::string>(), "mirror");
  EXPECT_EQ(group["by"][0]["axis"].as<std::string>(), "x");
  EXPECT_EQ(group["by"][0]["at"].as<double>(), 200.0);

  // The alignments, in plane order: the first is the chair's left outer plane.
  ASSERT_EQ(doc["alignments"].size(), 10u);
  EXPECT_EQ(doc["alignments"][0]["normal"].as<std::string>(), "-x");
  EXPECT_EQ(doc["alignments"][0]["at"].as<double>(), 0.0);
  EXPECT_EQ(strings(doc["alignments"][0]["cages"]),
            (std::vector<std::string>{"side_left", "seat", "back_lower", "back_upper"}));

  // The file is exactly what the functions give for these cages.
  EXPECT_EQ(test::read_text(out + "/designs/chair/semantics.yaml"), semantics_yaml(chair, compute_semantics(chair), 0));
}

TEST(CagesExporter, SemanticsFileHandlesEmptyListsHalfPlanesAndTurns) {
  // Two 1 um boards: the mirror x = 0.0015 mm sits between micrometres; nothing aligns.
  const DesignCages thin = make_design_cages(
      "thin", {{CageId{}, "a", {{0, 0, 0}, {1, 10, 10}}}, {CageId{}, "b", {{2, 0, 0}, {3, 10, 10}}}});
  const YAML::Node t = YAML::Load(semantics_yaml(thin, compute_semantics(thin), 0));
  EXPECT_EQ(t["contacts"].size(), 0u);
  EXPECT_TRUE(t["contacts"].IsSequence());
  EXPECT_EQ(t["symmetries"][0]["at"].as<std::string>(), "0.0015");
  EXPECT_EQ(strings(t["symmetry_groups"][0]["cages"]), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(t["alignments"].IsSequence());

  // A pinwheel has the half-turn only (z mirror aside), written with the line it turns about.
  const DesignCages pinwheel = make_design_cages(
      "pinwheel", {{CageId{}, "p", {{0, 0, 0}, {30'000, 10'000, 10'000}}},
                   {CageId{}, "q", {{30'000, 0, 0}, {40'000, 30'000, 10'000}}},
                   {CageId{}, "r", {{10'000, 30'000, 0}, {40'000, 40'000, 10'000}}},
                   {CageId{}, "s", {{0, 10'000, 0}, {10'000, 40'000, 10'000}}}});
  const YAML::Node p = YAML::Load(semantics_yaml(pinwheel, compute_semantics(pinwheel), 0));
  ASSERT_EQ(p["symmetries"].size(), 2u);
  EXPECT_EQ(p["symmetries"][0]["axis"].as<std::string>(), "z");
  EXPECT_EQ(p["symmetries"][1]["kind"].as<std::string>(), "half_turn");
  EXPECT_EQ(p["symmetries"][1]["through"][0].as<double>(), 20.0);
  EXPECT_EQ(p["symmetries"][1]["through"][1].as<double>(), 20.0);
  ASSERT_EQ(p["symmetries"][1]["swaps"].size(), 2u);
  EXPECT_EQ(strings(p["symmetries"][1]["swaps"][0]), (std::vector<std::string>{"p", "r"}));
  ASSERT_EQ(p["symmetry_groups"].size(), 2u);
  EXPECT_EQ(p["symmetry_groups"][1]["by"][0]["kind"].as<std::string>(), "half_turn");
}

TEST(CagesExporter, SemanticsOptionAndTolerance) {
  CagesExporter::Options off;
  off.semantics = false;
  const std::string out = export_set(CageSet{{tiny()}}, off, "export-no-semantics");
  EXPECT_TRUE(fs::exists(out + "/designs/tiny/cages.yaml"));
  EXPECT_FALSE(fs::exists(out + "/designs/tiny/semantics.yaml"));

  // Two boards 0.5 mm from mirror images of each other: a pair only within the tolerance.
  const DesignCages nearly = make_design_cages(
      "nearly", {{CageId{}, "l", {{0, 0, 0}, {20'000, 100'000, 100'000}}},
                 {CageId{}, "m", {{20'000, 0, 0}, {80'000, 100'000, 20'000}}},
                 {CageId{}, "r", {{80'000, 0, 0}, {100'000, 100'000, 99'500}}}});
  const std::string exact = export_set(CageSet{{nearly}}, {}, "export-semantics-exact");
  EXPECT_EQ(YAML::LoadFile(exact + "/designs/nearly/semantics.yaml")["symmetry_groups"].size(), 0u);
  CagesExporter::Options loose;
  loose.semantics_tolerance = 0.5;
  const std::string near = export_set(CageSet{{nearly}}, loose, "export-semantics-loose");
  const YAML::Node doc = YAML::LoadFile(near + "/designs/nearly/semantics.yaml");
  EXPECT_EQ(doc["tolerance"].as<double>(), 0.5);
  ASSERT_EQ(doc["symmetry_groups"].size(), 1u);
  EXPECT_EQ(strings(doc["symmetry_groups"][0]["cages"]), (std::vector<std::string>{"l", "r"}));

  // The tolerance is range-checked like every option.
  const YAML::Node bad = YAML::Load("{ semantics: false, semantics_tolerance: -1 }");
  config::Diagnostics diags;
  CagesExporter::Options parsed;
  CagesExporter::schema().load(bad, parsed, "x.yaml", "options", diags);
  EXPECT_EQ(diags.size(), 1u) << diags.format();
  EXPECT_NE(diags.format().find("semantics_tolerance"), std::string::npos) << diags.format();
}

TEST(CagesExporter, AtomicWriteReplacesAndCleansUp) {
  const std::string dir = test::scratch_dir("export-atomic");
  const std::string path = dir + "/sub/file.txt";
  write_file_atomically(path, "first\n");
  write_file_atomically(path, "second\n");
  EXPECT_EQ(test::read_text(path), "second\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  // A parent that is a file cannot hold the output: a clear error, and no temporary left.
  const std::string blocked = dir + "/sub/file.txt/inner.txt";
  EXPECT_THROW(write_file_atomically(blocked, "x"), std::runtime_error);
  EXPECT_EQ(test::read_text(path), "second\n");
}

}  // namespace
}  // namespace rif
