// Where `rif run` writes, as a user and an unlucky user see it: refused output folders leave
// everything as it was (exit 2, before anything runs), trailing slashes work, and runs ended by
// SIGINT, SIGTERM or SIGKILL lose nothing and leave nothing behind (after the next run).

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;

std::string cli() {
  const char* env = std::getenv("RIF_CLI");
  return fs::absolute(env ? env : test::binary_dir() + "/tools/rif/rif").string();
}

// Starts rif with `args` in the folder `cwd`, stdout and stderr to `log`, the signals at their
// defaults (a test runner may have them ignored). Returns the pid.
pid_t start_rif(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& log) {
  std::vector<std::string> all{cli()};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_status(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

int run_rif_in(const std::vector<std::string>& args, const fs::path& cwd, std::string* err = nullptr) {
  const fs::path log = fs::path(test::scratch_dir("cli-output-log")) / "log.txt";
  const int status = wait_status(start_rif(args, cwd, log));
  if (err) *err = test::read_text(log.string());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kQuickConfig = test::source_path("configs/experiments/cages_demo.yaml");

// A config whose last stage runs until it is stopped (a baseline with an endless trial count).
std::string write_slow_config(const fs::path& dir) {
  const fs::path path = dir / "slow.yaml";
  std::ofstream(path) << "name: slow\nseed: 1\ndesigns:\n"
                      << "  - { name: step_ladder, mesh: " << test::source_path("configs/designs/step_ladder.obj") << " }\n"
                      << "  - { name: chair, mesh: " << test::source_path("configs/designs/chair.obj") << " }\n"
                      << "pipeline:\n"
                         "  - { id: cages, type: cage_fitters.plane_grid }\n"
                         "  - { id: export_cages, type: exporters.cages }\n"
                         "  - { id: decomp, type: decomposers.bipartite }\n"
                         "  - { id: plan, type: interlocking.random_b1, options: { trials: 1000000000000, "
                         "stop_at_first_valid: false, time_budget: 0 } }\n";
  return path.string();
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Waits until the run's staging folder has the cages it writes early on.
bool wait_for_staging(const fs::path& dir, const std::string& out_name) {
  for (int i = 0; i < 600; ++i) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind(out_name + ".partial-", 0) == 0 && fs::exists(e.path() / "designs" / "chair" / "cages.yaml")) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(CliOutput, RefusedFoldersAreLeftAsTheyWere) {
  const fs::path dir = test::scratch_dir("cli-output-refused");
  std::ofstream(dir / "notes.txt") << "mine";
  fs::create_directories(dir / "photos");
  std::ofstream(dir / "photos" / "a.jpg") << "jpeg";
  std::string err;
  for (const std::string& out : std::vector<std::string>{".", "./", "..", "/", "photos", "photos/", "notes.txt", ""}) {
    EXPECT_EQ(run_rif_in({"run", kQuickConfig, "-o", out, "--quiet"}, dir, &err), 2) << "-o '" << out << "'\n" << err;
    EXPECT_NE(err.find("-o: "), std::string::npos) << err;
    EXPECT_NE(err.find("nothing was run"), std::string::npos) << err;
  }
  // A place where no folder can be made (an unwritable -o is bad input, not an internal error).
  EXPECT_EQ(run_rif_in({"run", kQuickConfig, "-o", "/proc/rif-out", "--quiet"}, dir, &err), 2) << err;
  EXPECT_EQ(run_rif_in({"run", kQuickConfig, "-o", "notes.txt/out", "--quiet"}, dir, &err), 2) << err;
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"notes.txt", "photos"}));
  EXPECT_EQ(test::read_text((dir / "photos" / "a.jpg").string()), "jpeg");
}

TEST(CliOutput, TrailingSlashesNameTheFolder) {
  const fs::path dir = test::scratch_dir("cli-output-slash");
  std::string err;
  ASSERT_EQ(run_rif_in({"run", kQuickConfig, "-o", "out/", "--quiet"}, dir, &err), 0) << err;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "run.json"));
  fs::remove(dir / "out" / "designs" / "chair" / "cages.obj");
  ASSERT_EQ(run_rif_in({"run", kQuickConfig, "-o", "out//", "--quiet"}, dir, &err), 0) << err;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "designs" / "chair" / "cages.obj"));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});
}

class CliOutputSignal : public ::testing::TestWithParam<int> {};

TEST_P(CliOutputSignal, RemovesTheStagingFolderAndKeepsTheOldOutput) {
  const int signal = GetParam();
  const fs::path dir = test::scratch_dir("cli-output-signal");
  std::string err;
  ASSERT_EQ(run_rif_in({"run", kQuickConfig, "-o", "out", "--quiet"}, dir, &err), 0) << err;
  const std::string before = test::read_text((dir / "out" / "designs" / "chair" / "cages.yaml").string());
  const pid_t pid = start_rif({"run", write_slow_config(dir), "-o", "out", "--quiet"}, dir, dir / "log.txt");
  ASSERT_TRUE(wait_for_staging(dir, "out"));
  ::kill(pid, signal);
  const int status = wait_status(pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"log.txt", "out", "slow.yaml"}));
  EXPECT_EQ(test::read_text((dir / "out" / "designs" / "chair" / "cages.yaml").string()), before);
}

INSTANTIATE_TEST_SUITE_P(Signals, CliOutputSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return info.param == SIGINT ? "SIGINT" : "SIGTERM"; });

TEST(CliOutput, TheRunAfterASigkillCleansUp) {
  const fs::path dir = test::scratch_dir("cli-output-kill");
  std::string err;
  ASSERT_EQ(run_rif_in({"run", kQuickConfig, "-o", "out", "--quiet"}, dir, &err), 0) << err;
  const pid_t pid = start_rif({"run", write_slow_config(dir), "-o", "out", "--quiet"}, dir, dir / "log.txt");
  ASSERT_TRUE(wait_for_staging(dir, "out"));
  ::kill(pid, SIGKILL);
  wait_status(pid);
  const std::string staging = "out.partial-" + std::to_string(pid);
  ASSERT_EQ(entries(dir), (std::vector<std::string>{"log.txt", "out", staging, "slow.yaml"}));
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "run.json"));
  ASSERT_EQ(run_rif_in({"run", kQuickConfig, "-o", "out"}, dir, &err), 0) << err;
  EXPECT_NE(err.find("rif: removed " + (dir / staging).string() + ", left by a run that was killed"), std::string::npos) << err;
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"log.txt", "out", "slow.yaml"}));
}

}  // namespace
}  // namespace rif
