#pragma once
/// @file Writing scratch files and running the command line from tests.

#include <string>

namespace rif::test {

/// Writes `text` to `dir/name` and returns the full path.
std::string write_file(const std::string& dir, const std::string& name, const std::string& text);

/// The result of running a command: exit code and what it printed.
struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs the rif command line (the binary named by $RIF_CLI, else build/tools/rif/rif) with the
/// given argument string (already shell-quoted), capturing stdout and stderr.
CommandResult run_rif(const std::string& args);

}  // namespace rif::test
