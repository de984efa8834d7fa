#include "interrupts.hpp"

#include <csignal>

namespace rif::cli {

namespace {
// Sent by the destructor to wake the waiting thread; never a request to stop the run.
constexpr int kWake = SIGUSR2;
}  // namespace

RemoveStagingOnSignal::RemoveStagingOnSignal(io::OutputFolder& folder) : folder_(folder) {
  sigemptyset(&signals_);
  for (int s : {SIGINT, SIGTERM, SIGHUP, kWake}) sigaddset(&signals_, s);
  pthread_sigmask(SIG_BLOCK, &signals_, &previous_);
  waiter_ = std::thread([this] { wait_for_signals(); });
}

RemoveStagingOnSignal::~RemoveStagingOnSignal() {
  stopping_ = true;
  pthread_kill(waiter_.native_handle(), kWake);
  waiter_.join();
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

void RemoveStagingOnSignal::wait_for_signals() {
  int signal = 0;
  while (sigwait(&signals_, &signal) == 0) {
    if (signal == kWake) {
      if (stopping_) return;
      continue;
    }
    folder_.discard();
    // End as the signal would have: default action, delivered to this thread.
    std::signal(signal, SIG_DFL);
    sigset_t only;
    sigemptyset(&only);
    sigaddset(&only, signal);
    pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
    ::raise(signal);
  }
}

}  // namespace rif::cli
