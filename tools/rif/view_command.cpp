#include "view_command.hpp"

#include <httplib.h>
#include <pthread.h>
#include <signal.h>

#include <filesystem>
#include <thread>

namespace rif::cli {

namespace {
namespace fs = std::filesystem;

// Serves `root` until SIGINT or SIGTERM: the signals are blocked in every thread and taken by
// one that stops the server, so the server's threads are never interrupted mid-answer.
int serve(const fs::path& root, int port, std::ostream& out, std::ostream& err) {
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  httplib::Server server;
  if (!server.set_mount_point("/", root.string())) {
    err << "rif view: cannot serve " << root.string() << "\n";
    return 2;
  }
  server.set_file_extension_and_mimetype_mapping("glb", "model/gltf-binary");
  server.set_file_extension_and_mimetype_mapping("3mf", "model/3mf");
  const int bound = port == 0 ? server.bind_to_any_port("127.0.0.1") : (server.bind_to_port("127.0.0.1", port) ? port : -1);
  if (bound <= 0) {
    err << "rif view: cannot listen on 127.0.0.1:" << port << " (in use?)\n";
    return 2;
  }
  out << "http://127.0.0.1:" << bound << "/viewer/index.html" << std::endl;
  std::thread stopper([&] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    server.stop();
  });
  server.listen_after_bind();
  // listen_after_bind returns once stop() was called; wake the stopper if it returned by itself.
  pthread_kill(stopper.native_handle(), SIGTERM);
  stopper.join();
  return 0;
}
}  // namespace

int run_view_command(const std::string& out_dir, bool do_serve, int port, std::ostream& out, std::ostream& err) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(out_dir), ec);
  const fs::path page = root / "viewer" / "index.html";
  if (ec || !fs::is_regular_file(page)) {
    err << out_dir << ": no viewer here (viewer/index.html): run an experiment whose pipeline has exporters.viewer\n";
    return 2;
  }
  if (!do_serve) {
    out << "file://" << page.string() << "\n";
    return 0;
  }
  return serve(root, port, out, err);
}

}  // namespace rif::cli
