// The output folder of rif run (rif/io/output_folder.hpp): which folders may be written, and
// that the old output or the new one exists whole at every instant, kills included.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "rif/io/output_folder.hpp"
#include "support/files.hpp"
#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;

// A folder as rif run leaves it, with a marker saying which run wrote it.
void write_rif_output(const fs::path& dir, const std::string& marker) {
  fs::create_directories(dir / "designs");
  std::ofstream(dir / "run.json") << R"({"format": "rif-run/1", "marker": ")" << marker << "\"}\n";
  std::ofstream(dir / "designs" / "marker.txt") << marker;
}

std::string marker_of(const fs::path& dir) { return test::read_text((dir / "designs" / "marker.txt").string()); }

std::string refusal(const std::string& out, const std::string& config) {
  config::Diagnostics diags;
  const auto resolved = io::resolve_output_folder(out, config, diags);
  if (resolved) return "";
  return diags.format();
}

// Runs `f` with the current folder set to `dir`.
template <class F>
void in_folder(const fs::path& dir, F&& f) {
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  f();
  fs::current_path(before);
}

// Folders beside `target` whose names start with its name and a dot (staging, aside).
std::vector<std::string> leftovers(const fs::path& target) {
  std::vector<std::string> out;
  const std::string prefix = target.filename().string() + ".";
  for (const auto& e : fs::directory_iterator(target.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(OutputFolder, RefusesFoldersWhoseLossWouldHurt) {
  const fs::path dir = test::scratch_dir("out-refuse");
  const fs::path config = dir / "cfg" / "x.yaml";
  fs::create_directories(config.parent_path());
  std::ofstream(config) << "name: x\n";
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "years of work";
  std::ofstream(dir / "file.txt") << "a file";
  in_folder(dir / "cfg", [&] {
    EXPECT_NE(refusal("", config.string()).find("-o: the output folder must not be empty"), std::string::npos);
    EXPECT_NE(refusal("/", config.string()).find("is the root folder"), std::string::npos);
    EXPECT_NE(refusal(".", config.string()).find("is the current folder"), std::string::npos);
    EXPECT_NE(refusal("./", config.string()).find("is the current folder"), std::string::npos);
    EXPECT_NE(refusal("..", config.string()).find("holds the current folder"), std::string::npos);
    EXPECT_NE(refusal("../..", config.string()).find("holds the current folder"), std::string::npos);
  });
  // The config's folder, or one above it, from elsewhere.
  EXPECT_NE(refusal((dir / "cfg").string(), config.string()).find("holds the config"), std::string::npos);
  EXPECT_NE(refusal((dir / "cfg" / "..").string(), config.string()).find("holds"), std::string::npos);
  // A folder rif did not write, with or without a trailing slash, and a file.
  for (const std::string& out : {(dir / "mine").string(), (dir / "mine").string() + "/", (dir / "mine").string() + "//"}) {
    EXPECT_NE(refusal(out, config.string()).find("rif did not write"), std::string::npos) << out;
  }
  EXPECT_NE(refusal((dir / "file.txt").string(), config.string()).find("exists and is not a folder"), std::string::npos);
  EXPECT_NE(refusal((dir / "file.txt" / "out").string(), config.string()).find("is not a folder"), std::string::npos);
  // OUT.failed is replaced when the check fails: it must be rif's too.
  fs::create_directories(dir / "x.failed");
  std::ofstream(dir / "x.failed" / "notes.txt") << "mine";
  EXPECT_NE(refusal((dir / "x").string(), config.string()).find("x.failed"), std::string::npos);
  // Nothing was touched.
  EXPECT_EQ(test::read_text((dir / "mine" / "thesis.tex").string()), "years of work");
}

TEST(OutputFolder, AcceptsNewEmptyAndRifFolders) {
  const fs::path dir = test::scratch_dir("out-accept");
  const std::string config = test::source_path("configs/experiments/cages_demo.yaml");
  config::Diagnostics diags;
  EXPECT_EQ(io::resolve_output_folder((dir / "new").string(), config, diags), dir / "new");
  EXPECT_EQ(io::resolve_output_folder((dir / "a" / "b" / "new").string() + "/", config, diags), dir / "a" / "b" / "new");
  fs::create_directories(dir / "empty");
  EXPECT_EQ(io::resolve_output_folder((dir / "empty").string() + "/", config, diags), dir / "empty");
  write_rif_output(dir / "old", "old");
  EXPECT_EQ(io::resolve_output_folder((dir / "old").string(), config, diags), dir / "old");
  // Through a symbolic link: the real folder.
  fs::create_directory_symlink(dir / "old", dir / "link");
  EXPECT_EQ(io::resolve_output_folder((dir / "link").string() + "/", config, diags), dir / "old");
  EXPECT_TRUE(diags.empty()) << diags.format();
  // A run.json that is not rif's does not count.
  fs::create_directories(dir / "other");
  std::ofstream(dir / "other" / "run.json") << R"({"format": "someone-else/1"})";
  EXPECT_FALSE(io::written_by_rif(dir / "other"));
  std::ofstream(dir / "other" / "run.json") << "not json";
  EXPECT_FALSE(io::written_by_rif(dir / "other"));
  EXPECT_TRUE(io::written_by_rif(dir / "old"));
}

TEST(OutputFolder, CommitReplacesTheOldOutputWhole) {
  const fs::path dir = test::scratch_dir("out-commit");
  const fs::path out = dir / "out";
  write_rif_output(out, "old");
  for (const bool exchange : {true, false}) {
    {
      io::OutputFolder folder(out);
      EXPECT_EQ(folder.staging().parent_path(), dir);
      write_rif_output(folder.staging(), exchange ? "new" : "newer");
      bool saw_old_aside = false;
      io::ReplaceOptions options;
      options.allow_exchange = exchange;
      options.between_renames = [&] {
        // The two-rename path: the old output is aside, whole, and OUT not yet there.
        saw_old_aside = !fs::exists(out) && leftovers(out).size() == 2;
      };
      folder.commit(options);
      EXPECT_EQ(saw_old_aside, !exchange);
    }
    EXPECT_EQ(marker_of(out), exchange ? "new" : "newer");
    EXPECT_EQ(leftovers(out), std::vector<std::string>{});
  }
}

TEST(OutputFolder, AnUncommittedStagingFolderIsRemoved) {
  const fs::path dir = test::scratch_dir("out-discard");
  const fs::path out = dir / "out";
  write_rif_output(out, "old");
  {
    io::OutputFolder folder(out);
    write_rif_output(folder.staging(), "half");
    EXPECT_EQ(leftovers(out).size(), 1u);
  }
  EXPECT_EQ(leftovers(out), std::vector<std::string>{});
  EXPECT_EQ(marker_of(out), "old");
  io::OutputFolder folder(out);
  folder.discard();
  EXPECT_FALSE(fs::exists(folder.staging()));
  EXPECT_THROW(folder.commit(), std::logic_error);
  EXPECT_EQ(marker_of(out), "old");
}

TEST(OutputFolder, FailedOutputsReplaceOnlyTheFailedFolder) {
  const fs::path dir = test::scratch_dir("out-failed");
  const fs::path out = dir / "out";
  write_rif_output(out, "good");
  for (const char* marker : {"bad1", "bad2"}) {
    io::OutputFolder folder(out);
    write_rif_output(folder.staging(), marker);
    fs::path failed = out;
    failed += ".failed";
    folder.commit_as(failed);
    EXPECT_EQ(marker_of(failed), marker);
  }
  EXPECT_EQ(marker_of(out), "good");
  EXPECT_EQ(leftovers(out), std::vector<std::string>{"out.failed"});
}

// A child process makes the new output and is killed by SIGKILL at `when`; returns its pid.
pid_t killed_run(const fs::path& out, const std::string& when) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    io::OutputFolder folder(out);
    write_rif_output(folder.staging(), "new");
    if (when == "while writing") ::raise(SIGKILL);
    io::ReplaceOptions options;
    options.allow_exchange = false;
    options.between_renames = [] { ::raise(SIGKILL); };
    folder.commit(options);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  return pid;
}

TEST(OutputFolder, AKillBetweenTheTwoRenamesLosesNothing) {
  const fs::path dir = test::scratch_dir("out-kill-renames");
  const fs::path out = dir / "out";
  write_rif_output(out, "old");
  const pid_t pid = killed_run(out, "between renames");
  // Both outputs exist whole: the old one aside, the new one in its staging folder.
  const std::string p = std::to_string(pid);
  ASSERT_EQ(leftovers(out), (std::vector<std::string>{"out.old-" + p, "out.partial-" + p}));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(marker_of(dir / ("out.old-" + p)), "old");
  EXPECT_EQ(marker_of(dir / ("out.partial-" + p)), "new");
  // The next run puts the old output back (the killed run never finished) and cleans up.
  const std::vector<std::string> cleaned = io::clean_stale_staging(out);
  EXPECT_EQ(cleaned.size(), 2u);
  EXPECT_EQ(marker_of(out), "old");
  EXPECT_EQ(leftovers(out), std::vector<std::string>{});
}

TEST(OutputFolder, TheNextRunCleansStagingAKilledRunLeft) {
  const fs::path dir = test::scratch_dir("out-kill-writing");
  const fs::path out = dir / "out";
  write_rif_output(out, "old");
  const pid_t pid = killed_run(out, "while writing");
  ASSERT_EQ(leftovers(out), std::vector<std::string>{"out.partial-" + std::to_string(pid)});
  io::OutputFolder next(out);
  ASSERT_EQ(next.cleaned().size(), 1u);
  EXPECT_NE(next.cleaned()[0].find("left by a run that was killed"), std::string::npos);
  EXPECT_EQ(leftovers(out), std::vector<std::string>{next.staging().filename().string()});
  EXPECT_EQ(marker_of(out), "old");
  // An old output aside whose run was killed after the new one took its place is removed.
  const fs::path stale_aside = dir / "out.old-999999999";
  write_rif_output(stale_aside, "older");
  write_rif_output(next.staging(), "new");
  next.commit();
  EXPECT_EQ(io::clean_stale_staging(out).size(), 1u);
  EXPECT_EQ(marker_of(out), "new");
  EXPECT_EQ(leftovers(out), std::vector<std::string>{});
}

TEST(OutputFolder, FoldersOfLiveRunsAndOtherNamesAreLeftAlone) {
  const fs::path dir = test::scratch_dir("out-live");
  const fs::path out = dir / "out";
  // This process is alive: its staging folder stays; so do names that only look similar.
  for (const std::string& name : {"out.partial-" + std::to_string(::getpid()), std::string("out.partial-x"),
                                 std::string("out.partial-12a"), std::string("outer.partial-1"), std::string("out.old-")}) {
    fs::create_directories(dir / name);
  }
  EXPECT_TRUE(io::clean_stale_staging(out).empty());
  EXPECT_EQ(leftovers(out).size(), 4u);
}

}  // namespace
}  // namespace rif
