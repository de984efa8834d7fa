#pragma once
/// @file SIGINT, SIGTERM and SIGHUP during `rif run`: the staging folder goes, then the process
/// ends by the signal as it would have (exit status 128 + signal number in a shell).

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <thread>

#include "rif/io/output_folder.hpp"

namespace rif::cli {

/// While it lives, the signals are taken by a thread of its own, which removes the staging
/// folder of `folder` (waiting for a commit under way to finish) and then ends the process by
/// the same signal. Make it before any other thread starts: threads inherit the signal mask,
/// so that every thread started later leaves these signals to it.
class RemoveStagingOnSignal {
 public:
  explicit RemoveStagingOnSignal(io::OutputFolder& folder);
  /// Stops the thread and restores the signal mask (a signal that came meanwhile is then
  /// delivered as usual).
  ~RemoveStagingOnSignal();
  RemoveStagingOnSignal(const RemoveStagingOnSignal&) = delete;
  RemoveStagingOnSignal& operator=(const RemoveStagingOnSignal&) = delete;

 private:
  void wait_for_signals();

  io::OutputFolder& folder_;
  sigset_t signals_{};
  sigset_t previous_{};
  std::atomic<bool> stopping_{false};
  std::thread waiter_;
};

}  // namespace rif::cli
