#include "rif/pipeline/progress.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <utility>

namespace rif::pipeline {

namespace {
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
}  // namespace

struct Progress::State {
  ProgressCallback sink;
  std::string stage;
  std::string task;
  std::atomic<std::size_t> done{0};
  std::atomic<std::size_t> total{0};
  std::atomic<bool> has_total{false};
  Clock::time_point start = Clock::now();
  // Seconds (since start) of the last report: read without the lock to skip the lock in hot
  // loops, written under it.
  std::atomic<double> last_report{-1.0};
  std::mutex mutex;
  bool finished = false;
};

Progress::Progress() = default;

Progress::Progress(ProgressCallback sink, std::string stage, std::string task, std::optional<std::size_t> total)
    : state_(std::make_unique<State>()) {
  state_->sink = std::move(sink);
  state_->stage = std::move(stage);
  state_->task = std::move(task);
  if (total) {
    state_->total = *total;
    state_->has_total = true;
  }
  report(false);
}

Progress::Progress(Progress&&) noexcept = default;

Progress& Progress::operator=(Progress&& other) noexcept {
  if (this != &other) {
    finish();
    state_ = std::move(other.state_);
  }
  return *this;
}

Progress::~Progress() { finish(); }

void Progress::advance(std::size_t n) {
  if (!state_) return;
  state_->done.fetch_add(n, std::memory_order_relaxed);
  report(false);
}

void Progress::set_done(std::size_t done) {
  if (!state_) return;
  std::size_t now = state_->done.load(std::memory_order_relaxed);
  while (done > now && !state_->done.compare_exchange_weak(now, done, std::memory_order_relaxed)) {
  }
  report(false);
}

void Progress::set_total(std::size_t total) {
  if (!state_) return;
  state_->total = total;
  state_->has_total = true;
}

void Progress::finish() {
  if (state_) report(true);
}

std::size_t Progress::done() const { return state_ ? state_->done.load(std::memory_order_relaxed) : 0; }

std::function<void(std::size_t)> Progress::setter() {
  return [this](std::size_t done) { set_done(done); };
}

void Progress::report(bool finished) {
  State& s = *state_;
  if (!s.sink) return;
  const double seconds = since(s.start);
  if (!finished && seconds - s.last_report.load(std::memory_order_relaxed) < kProgressInterval) return;
  // A worker that finds the lock taken skips this report: another one is being sent.
  std::unique_lock<std::mutex> lock(s.mutex, std::defer_lock);
  if (finished) {
    lock.lock();
  } else if (!lock.try_lock()) {
    return;
  }
  if (s.finished) return;
  if (!finished && seconds - s.last_report.load(std::memory_order_relaxed) < kProgressInterval) return;
  s.last_report = seconds;
  s.finished = finished;
  ProgressUpdate u;
  u.stage = s.stage;
  u.task = s.task;
  u.done = s.done.load(std::memory_order_relaxed);
  if (s.has_total) u.total = s.total.load();
  u.seconds = seconds;
  u.finished = finished;
  s.sink(u);
}

}  // namespace rif::pipeline
