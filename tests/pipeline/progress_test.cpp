// Progress counters: what they report, how often, from many threads, and through a Context
// with the stage's id; the stages that count (runs, search nodes, plans judged, parts built,
// files written) report totals that match their work.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "rif/pipeline/context.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/pipeline/progress.hpp"
#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif::pipeline {
namespace {

struct Recorder {
  std::mutex mutex;
  std::vector<ProgressUpdate> updates;
  ProgressCallback sink() {
    return [this](const ProgressUpdate& u) {
      std::lock_guard<std::mutex> lock(mutex);
      updates.push_back(u);
    };
  }
};

TEST(Progress, ReportsAtStartThrottledAndOnceFinished) {
  Recorder r;
  {
    Progress p(r.sink(), "decomp", "runs", 1000);
    for (int i = 0; i < 1000; ++i) p.advance();
    EXPECT_EQ(p.done(), 1000u);
  }
  ASSERT_GE(r.updates.size(), 2u);
  // A million-fast loop sends the first report and the last, not one per step.
  EXPECT_LE(r.updates.size(), 3u);
  EXPECT_EQ(r.updates.front().done, 0u);
  EXPECT_FALSE(r.updates.front().finished);
  const ProgressUpdate& last = r.updates.back();
  EXPECT_TRUE(last.finished);
  EXPECT_EQ(last.done, 1000u);
  EXPECT_EQ(last.total, std::optional<std::size_t>(1000));
  EXPECT_EQ(last.stage, "decomp");
  EXPECT_EQ(last.task, "runs");
  EXPECT_EQ(std::count_if(r.updates.begin(), r.updates.end(), [](const ProgressUpdate& u) { return u.finished; }), 1);
}

TEST(Progress, SlowWorkIsReportedAsItGoes) {
  Recorder r;
  Progress p(r.sink(), "meshes", "parts built");
  for (int i = 0; i < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(kProgressInterval * 1000) + 20));
    p.advance();
  }
  p.finish();
  p.finish();  // a second finish sends nothing
  ASSERT_EQ(r.updates.size(), 5u);  // start, three steps, finish
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(r.updates[i].done, i);
    EXPECT_GT(r.updates[i].seconds, r.updates[i - 1].seconds);
  }
  EXPECT_FALSE(r.updates[1].total.has_value());
}

TEST(Progress, CountsEveryStepFromManyThreads) {
  Recorder r;
  Progress p(r.sink(), "s", "t", 8 * 20000);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&p] {
      for (int i = 0; i < 20000; ++i) p.advance();
    });
  for (auto& t : threads) t.join();
  p.finish();
  EXPECT_EQ(r.updates.back().done, 8u * 20000u);
  // Reports never go backwards.
  for (std::size_t i = 1; i < r.updates.size(); ++i) EXPECT_GE(r.updates[i].done, r.updates[i - 1].done);
}

TEST(Progress, SetDoneNeverLowersAndSetterReaches) {
  Recorder r;
  Progress p(r.sink(), "s", "t");
  auto set = p.setter();
  set(5);
  p.set_done(3);
  EXPECT_EQ(p.done(), 5u);
  p.set_total(9);
  p.finish();
  EXPECT_EQ(r.updates.back().total, std::optional<std::size_t>(9));
  Progress silent;  // reports nowhere, costs nothing
  silent.advance();
  EXPECT_EQ(silent.done(), 0u);
}

TEST(Progress, ContextCountersCarryTheRunningStage) {
  Recorder r;
  RunOptions options;
  options.on_progress = r.sink();
  Context ctx(config::ExperimentConfig{}, options);
  ctx.set_stage("plan");
  { Progress p = ctx.progress("search nodes"); }
  ASSERT_FALSE(r.updates.empty());
  EXPECT_EQ(r.updates.back().stage, "plan");
  EXPECT_EQ(r.updates.back().task, "search nodes");
}

// The main job's stages count their real work: every run, every part built, every file written.
TEST(Progress, StagesCountTheirWork) {
  Recorder r;
  RunOptions options;
  options.output_dir = test::scratch_dir("progress-stages");
  options.on_progress = r.sink();
  options.threads = 2;
  static const Registry registry = test::builtin_registry();
  const ExperimentRun run =
      run_experiment(test::source_path("configs/step_ladder_chair.yaml"), {}, registry, options, "meshes");
  std::map<std::string, ProgressUpdate> last;  // by "stage:task"
  for (const ProgressUpdate& u : r.updates)
    if (u.finished) last[u.stage + ":" + u.task] = u;
  ASSERT_TRUE(last.count("decomp:runs"));
  EXPECT_EQ(last["decomp:runs"].done, 32u);  // the default number of runs
  EXPECT_EQ(last["decomp:runs"].total, std::optional<std::size_t>(32));
  ASSERT_TRUE(last.count("plan:search nodes"));
  EXPECT_GT(last["plan:search nodes"].done, 0u);
  ASSERT_TRUE(last.count("plan:plans judged"));
  EXPECT_GE(last["plan:plans judged"].done, 1u);
  ASSERT_TRUE(last.count("meshes:parts built"));
  EXPECT_EQ(last["meshes:parts built"].done, 9u);
  ASSERT_TRUE(last.count("meshes:files written"));
  // 9 parts, 9 + 8 placed parts, an OBJ and an MTL per design.
  EXPECT_EQ(last["meshes:files written"].done, 9u + 17u + 4u);
  EXPECT_EQ(last["meshes:files written"].total, last["meshes:files written"].done);
}

}  // namespace
}  // namespace rif::pipeline
