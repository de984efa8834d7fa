// exporters.viewer's data (window.RIF_DATA): by placement (a part placed twice is there twice),
// the disassembly as motion step by step, keys, where each part is used, and the cut-list row
// read from whatever cut list the run wrote (a part named alone or among others in its cell).

#include <gtest/gtest.h>

#include <filesystem>

#include "export_fixtures.hpp"
#include "plugins/exporters/viewer/viewer.hpp"
#include "plugins/exporters/viewer/viewer_data.hpp"

namespace rif::export_test {
namespace {

using plugins::exporters::parse_csv;
using plugins::exporters::viewer_data;

TEST(ViewerData, PlacementsStepsKeysAndUses) {
  const PlanWithSolids& p = bench_and_table();
  const auto d = viewer_data(p.plan, &p.solids, "bench_and_table", "");
  EXPECT_EQ(d["format"], "rif-viewer/1");
  ASSERT_EQ(d["parts"].size(), 2u);
  ASSERT_EQ(d["designs"].size(), 2u);
  const auto& bench = d["designs"][0];
  ASSERT_EQ(bench["placements"].size(), 3u);
  EXPECT_EQ(bench["placements"][0]["name"], "P1");
  EXPECT_EQ(bench["placements"][1]["name"], "P1#2");
  EXPECT_EQ(bench["placements"][1]["part"], 0);
  EXPECT_EQ(bench["placements"][1]["translation"], nlohmann::ordered_json({360.0, 0.0, 0.0}));
  EXPECT_EQ(bench["steps"].size(), p.plan.designs[0].disassembly.moves.size());
  EXPECT_EQ(bench["complete"], true);
  for (const auto& s : bench["steps"]) EXPECT_GT(s["distance"].get<double>(), 0);
  // P1 is used three times: twice in the bench, once in the table.
  const auto& used = d["parts"][0]["used"];
  ASSERT_EQ(used.size(), 3u);
  EXPECT_EQ(used[1]["placement"], "P1#2");
  EXPECT_EQ(used[2]["design"], "table");
  EXPECT_EQ(d["parts"][0]["qty"], 2);
  EXPECT_TRUE(d["parts"][0]["cutlist"].is_null());
  // The mesh: with its joints (more than a box's 8 corners), in mm.
  EXPECT_GT(d["parts"][0]["vertices"].size(), 24u);
  EXPECT_EQ(d["parts"][0]["triangles"].size() % 3, 0u);
  // Keys are marked per placement.
  std::size_t keys = 0;
  for (const auto& pl : bench["placements"]) keys += pl["key"].get<bool>();
  EXPECT_EQ(keys, p.plan.designs[0].keys.size());
}

TEST(ViewerData, CutListRowsFoundByPart) {
  const PlanWithSolids& p = bench_and_table();
  const std::string csv = "name,parts,qty\r\n\"leg, square\",P1,2\r\nboard,\"P2;P9\",1\r\n";
  const auto d = viewer_data(p.plan, nullptr, "x", csv);
  EXPECT_EQ(d["parts"][0]["cutlist"]["row"], nlohmann::ordered_json({"leg, square", "P1", "2"}));
  EXPECT_EQ(d["parts"][1]["cutlist"]["row"][0], "board");
  EXPECT_EQ(d["parts"][1]["cutlist"]["columns"], nlohmann::ordered_json({"name", "parts", "qty"}));
  EXPECT_EQ(parse_csv("a,\"b \"\"c\"\"\"\n\nd\n"),
            (std::vector<std::vector<std::string>>{{"a", "b \"c\""}, {"d"}}));
}

TEST(ViewerExporter, WritesAPageThatNeedsNothingElse) {
  plugins::exporters::ViewerExporter stage({"Bench & table"});
  const std::string dir = run_stage(stage, bench_and_table(), "viewer-files");
  const std::string html = test::read_text(dir + "/viewer/index.html");
  EXPECT_NE(html.find("<title>Bench &amp; table - rif viewer</title>"), std::string::npos);
  EXPECT_NE(html.find("<script src=\"data.js\"></script>"), std::string::npos);
  // No address outside the folder: the page works offline.
  for (const char* file : {"/viewer/index.html", "/viewer/viewer.js"}) {
    const std::string text = test::read_text(dir + file);
    EXPECT_EQ(text.find("https://"), std::string::npos) << file;
    EXPECT_EQ(text.find("type=\"module\""), std::string::npos) << file;
  }
  const std::string data = test::read_text(dir + "/viewer/data.js");
  EXPECT_EQ(data.rfind("window.RIF_DATA = {", 0), 0u);
  EXPECT_GT(test::read_text(dir + "/viewer/viewer.js").size(), 100000u);  // three.js is in it
}

}  // namespace
}  // namespace rif::export_test
