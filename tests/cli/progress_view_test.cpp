// The progress view of `rif run`: which mode the flags give, the bar's line (share, ETA, width),
// the JSON lines, lines printed above a bar, and what --quiet leaves out. The view's source is
// compiled into this test (tools/ is not a library the tests link).

#include "tools/rif/progress_view.cpp"

#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif::cli {
namespace {

pipeline::StageEvent stage_event(pipeline::StageEvent::Phase phase, double seconds = 0) {
  return {phase, 1, 8, "decomp", "decomposers.bipartite", seconds};
}

pipeline::ProgressUpdate update(std::size_t done, std::optional<std::size_t> total, double seconds, bool finished = false) {
  return {"decomp", "runs", done, total, seconds, finished};
}

TEST(ProgressView, ModeFromTheFlags) {
  EXPECT_EQ(progress_mode(false, "", true), ProgressMode::Bar);
  EXPECT_EQ(progress_mode(false, "auto", false), ProgressMode::Plain);
  EXPECT_EQ(progress_mode(false, "json", true), ProgressMode::Json);
  EXPECT_EQ(progress_mode(false, "bar", false), ProgressMode::Bar);
  EXPECT_EQ(progress_mode(false, "none", true), ProgressMode::Plain);
  EXPECT_EQ(progress_mode(true, "json", true), ProgressMode::Quiet);
}

TEST(ProgressView, LineWithTotalShowsShareAndEta) {
  const auto e = stage_event(pipeline::StageEvent::Phase::Started);
  const std::string line = progress_line(e, 2.0, update(8, 32, 2.0), 100);
  EXPECT_NE(line.find("[2/8] decomp: runs ["), std::string::npos) << line;
  EXPECT_NE(line.find("8/32 25%"), std::string::npos) << line;
  // 8 of 32 in 2 s: 24 more take 6 s.
  EXPECT_NE(line.find("2.0 s, ETA 6.0 s"), std::string::npos) << line;
  EXPECT_LT(line.size(), 100u);
  const std::size_t open = line.find(" ["), close = line.find(']', open);
  const std::string cells = line.substr(open + 2, close - open - 2);
  EXPECT_EQ(static_cast<std::size_t>(std::count(cells.begin(), cells.end(), '#')), cells.size() / 4) << cells;
}

TEST(ProgressView, LineWithoutTotalCountsAndFitsNarrowTerminals) {
  const auto e = stage_event(pipeline::StageEvent::Phase::Started);
  pipeline::ProgressUpdate u = update(123456, std::nullopt, 75.0);
  u.task = "search nodes";
  const std::string line = progress_line(e, 75.0, u, 100);
  EXPECT_NE(line.find("decomp: search nodes 123456 1 min 15 s"), std::string::npos) << line;
  EXPECT_EQ(line.find("ETA"), std::string::npos);
  EXPECT_LE(progress_line(e, 1.0, update(1, 4, 1.0), 30).size(), 29u);
  // Without a counter, the stage and its plugin.
  EXPECT_NE(progress_line(e, 0.7, std::nullopt, 100).find("decomp (decomposers.bipartite) 0.7 s"), std::string::npos);
  EXPECT_EQ(format_seconds(7300), "2 h 02 min");
}

TEST(ProgressView, JsonLinesCarryStageDoneTotalSeconds) {
  std::ostringstream out;
  {
    ProgressView view(ProgressMode::Json, out);
    view.stage(stage_event(pipeline::StageEvent::Phase::Started));
    view.progress(update(3, 32, 0.25));
    pipeline::ProgressUpdate nodes = update(77, std::nullopt, 0.5, true);
    nodes.task = "search nodes";
    view.progress(nodes);
    view.info("not for programs");
    view.warning("careful");
    view.stage(stage_event(pipeline::StageEvent::Phase::Finished, 0.6));
  }
  std::istringstream lines(out.str());
  std::vector<nlohmann::json> events;
  for (std::string line; std::getline(lines, line);) events.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(events.size(), 5u) << out.str();
  EXPECT_EQ(events[0]["event"], "stage_started");
  EXPECT_EQ(events[1], nlohmann::json({{"event", "progress"}, {"stage", "decomp"}, {"task", "runs"}, {"done", 3},
                                       {"total", 32}, {"seconds", 0.25}, {"finished", false}}));
  EXPECT_TRUE(events[2]["total"].is_null());
  EXPECT_EQ(events[2]["finished"], true);
  EXPECT_EQ(events[3], nlohmann::json({{"event", "warning"}, {"message", "careful"}}));
  EXPECT_EQ(events[4]["event"], "stage_finished");
  EXPECT_EQ(events[4]["seconds"], 0.6);
}

TEST(ProgressView, BarAppearsAfterTheDelayAndLinesGoAboveIt) {
  std::ostringstream out;
  {
    ProgressView view(ProgressMode::Bar, out, 100);
    view.stage(stage_event(pipeline::StageEvent::Phase::Started));
    view.progress(update(1, 4, 0.1));
    view.redraw();
    EXPECT_EQ(out.str(), "") << "no bar before " << kBarDelay << " s";
    std::this_thread::sleep_for(std::chrono::duration<double>(kBarDelay + 0.15));
    view.progress(update(2, 4, 0.6));
    view.redraw();
    EXPECT_NE(out.str().find("\r\x1b[K[2/8] decomp: runs ["), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("2/4 50%"), std::string::npos);
    view.info("an info line");
    // The bar is cleared, the line printed, the bar drawn again below it.
    const std::string s = out.str();
    const std::size_t info = s.find("\r\x1b[Kan info line\n");
    ASSERT_NE(info, std::string::npos) << s;
    EXPECT_NE(s.find("[2/8] decomp: runs", info), std::string::npos);
    view.stage(stage_event(pipeline::StageEvent::Phase::Finished, 0.7));
  }
  const std::string s = out.str();
  EXPECT_NE(s.find("\r\x1b[K[2/8] decomp (decomposers.bipartite): 0.700 s\n"), std::string::npos) << s;
  // Nothing after the stage's line: the bar went with the stage.
  EXPECT_EQ(s.substr(s.size() - 1), "\n");
}

TEST(ProgressView, QuietKeepsWarningsOnlyAndPlainShowsNoBar) {
  std::ostringstream quiet, plain;
  for (auto [mode, out] : {std::pair{ProgressMode::Quiet, &quiet}, std::pair{ProgressMode::Plain, &plain}}) {
    ProgressView view(mode, *out);
    view.stage(stage_event(pipeline::StageEvent::Phase::Started));
    view.progress(update(2, 4, 0.6));
    view.info("info");
    view.text("table\n");
    view.warning("w");
    view.stage(stage_event(pipeline::StageEvent::Phase::Finished, 0.7));
  }
  EXPECT_EQ(quiet.str(), "warning: w\n");
  EXPECT_EQ(plain.str(), "info\ntable\nwarning: w\n[2/8] decomp (decomposers.bipartite): 0.700 s\n");
}

// The command line: --progress=json gives one JSON object a line with the counters; --quiet
// prints nothing on a successful run; a bad --progress value is a usage error.
TEST(ProgressView, RifRunProgressFlags) {
  const std::string config = test::source_path("configs/step_ladder_chair.yaml");
  const auto json = test::run_rif("run " + config + " -o " + test::scratch_dir("progress-json") + "/out --progress=json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  std::istringstream lines(json.err);
  std::set<std::string> counted;
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const auto j = nlohmann::json::parse(line);  // every line is JSON
    if (j["event"] == "progress") {
      for (const char* key : {"stage", "task", "done", "total", "seconds"}) EXPECT_TRUE(j.contains(key)) << line;
      if (j["finished"] == true) counted.insert(j["stage"].get<std::string>() + ":" + j["task"].get<std::string>());
    }
  }
  EXPECT_GT(n, 10u);
  for (const char* c : {"decomp:runs", "plan:search nodes", "plan:plans judged", "meshes:parts built"})
    EXPECT_TRUE(counted.count(c)) << c << "\n" << json.err;

  const auto quiet = test::run_rif("run " + config + " -o " + test::scratch_dir("progress-quiet") + "/out --quiet");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("[1/"), std::string::npos) << quiet.err;
  EXPECT_EQ(quiet.err.find("\x1b["), std::string::npos);
  EXPECT_EQ(test::run_rif("run " + config + " --progress=fancy").exit_code, 2);
}

}  // namespace
}  // namespace rif::cli
