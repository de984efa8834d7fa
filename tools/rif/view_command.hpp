#pragma once
/// @file `rif view OUT [--serve] [--port N]`: the run's viewer (exporters.viewer).
///
/// Without `--serve` it prints the page's address, `file:///.../OUT/viewer/index.html`, which a
/// browser opens as it is (the page needs no server). With `--serve` it serves OUT over HTTP on
/// 127.0.0.1 (only this machine can connect) at `port` (0: a free one), prints
/// `http://127.0.0.1:PORT/viewer/index.html`, and serves until it is interrupted (Ctrl-C or
/// SIGTERM), then exits 0. Exit 2 when OUT has no viewer (a run without exporters.viewer) or the
/// port cannot be had.

#include <ostream>
#include <string>

namespace rif::cli {

/// Runs the command (see the file comment); returns the exit code.
int run_view_command(const std::string& out_dir, bool serve, int port, std::ostream& out, std::ostream& err);

}  // namespace rif::cli
