// `rif view`: the page's path, a clear error for an OUT without a viewer, and --serve: OUT over
// HTTP on 127.0.0.1 (the page, its script, a .glb with its type) until SIGTERM, then exit 0.

#include <gtest/gtest.h>

#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace rif {
namespace {

// A small OUT with a viewer: the page and a .glb are all --serve needs to show.
std::string viewer_out(const std::string& tag) {
  const std::string dir = test::scratch_dir(tag);
  std::filesystem::create_directories(dir + "/viewer");
  std::filesystem::create_directories(dir + "/designs/chair");
  test::write_file(dir + "/viewer", "index.html", "<!doctype html><title>t</title><script src=\"viewer.js\"></script>");
  test::write_file(dir + "/viewer", "viewer.js", "window.ok = 1;");
  test::write_file(dir + "/designs/chair", "chair.glb", "glTF");
  return dir;
}

std::string rif_cli() {
  const char* cli = std::getenv("RIF_CLI");
  return cli ? cli : test::binary_dir() + "/tools/rif/rif";
}

TEST(ViewCommand, PrintsThePageOrSaysThereIsNone) {
  const std::string out = viewer_out("view-print");
  const auto r = test::run_rif("view " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "file://" + std::filesystem::canonical(out).string() + "/viewer/index.html\n");
  const auto none = test::run_rif("view " + test::scratch_dir("view-none"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no viewer here"), std::string::npos) << none.err;
}

TEST(ViewCommand, ServesOutOnLocalhostUntilTerminated) {
  const std::string out = viewer_out("view-serve");
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    close(pipe_fds[0]);
    const std::string cli = rif_cli();
    execl(cli.c_str(), cli.c_str(), "view", out.c_str(), "--serve", "--port", "0", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipe_fds[1]);
  FILE* from = fdopen(pipe_fds[0], "r");
  char line[256] = "";
  ASSERT_NE(fgets(line, sizeof(line), from), nullptr);
  const std::string url = line;
  ASSERT_EQ(url.rfind("http://127.0.0.1:", 0), 0u) << url;
  const int port = std::stoi(url.substr(17));
  httplib::Client client("127.0.0.1", port);
  const auto page = client.Get("/viewer/index.html");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("viewer.js"), std::string::npos);
  const auto script = client.Get("/viewer/viewer.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->body, "window.ok = 1;");
  const auto glb = client.Get("/designs/chair/chair.glb");
  ASSERT_TRUE(glb);
  EXPECT_EQ(glb->get_header_value("Content-Type"), "model/gltf-binary");
  const auto missing = client.Get("/nothing.txt");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
  fclose(from);
}

}  // namespace
}  // namespace rif
