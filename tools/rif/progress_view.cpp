#include "progress_view.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace rif::cli {

namespace {

using Clock = std::chrono::steady_clock;

std::size_t terminal_width() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

std::string bar(double share, std::size_t cells) {
  const std::size_t full = static_cast<std::size_t>(std::clamp(share, 0.0, 1.0) * static_cast<double>(cells));
  return "[" + std::string(full, '#') + std::string(cells - full, '.') + "]";
}

}  // namespace

ProgressMode progress_mode(bool quiet, std::string_view flag, bool stderr_is_terminal) {
  if (quiet) return ProgressMode::Quiet;
  if (flag == "none") return ProgressMode::Plain;
  if (flag == "json") return ProgressMode::Json;
  if (flag == "bar") return ProgressMode::Bar;
  return stderr_is_terminal ? ProgressMode::Bar : ProgressMode::Plain;
}

std::string format_seconds(double seconds) {
  char buffer[48];
  seconds = std::max(0.0, seconds);
  if (seconds < 60) {
    std::snprintf(buffer, sizeof(buffer), "%.1f s", seconds);
  } else if (seconds < 3600) {
    const long s = std::lround(seconds);
    std::snprintf(buffer, sizeof(buffer), "%ld min %02ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60);
    std::snprintf(buffer, sizeof(buffer), "%ld h %02ld min", m / 60, m % 60);
  }
  return buffer;
}

std::string progress_line(const pipeline::StageEvent& stage, double seconds,
                          const std::optional<pipeline::ProgressUpdate>& task, std::size_t width) {
  std::string head = "[" + std::to_string(stage.index + 1) + "/" + std::to_string(stage.count) + "] " + stage.id;
  std::string tail = " " + format_seconds(seconds);
  std::string middle;
  if (task) {
    middle = ": " + task->task + " ";
    if (task->total && *task->total > 0) {
      const double share = static_cast<double>(task->done) / static_cast<double>(*task->total);
      const std::string count = " " + std::to_string(task->done) + "/" + std::to_string(*task->total) + " " +
                                std::to_string(static_cast<int>(std::floor(std::min(share, 1.0) * 100))) + "%";
      if (task->done > 0 && task->done < *task->total) {
        const double eta = task->seconds * static_cast<double>(*task->total - task->done) / static_cast<double>(task->done);
        tail += ", ETA " + format_seconds(eta);
      }
      // The bar takes what the words leave, between 10 and 30 cells.
      const std::size_t used = head.size() + middle.size() + count.size() + tail.size() + 2;
      const std::size_t cells = width > used + 10 ? std::min<std::size_t>(30, width - used) : 0;
      middle += (cells >= 10 ? bar(share, cells) : std::string()) + count;
    } else {
      middle += std::to_string(task->done);
    }
  } else {
    middle = " (" + stage.type + ")";
  }
  std::string line = head + middle + tail;
  if (width > 1 && line.size() > width - 1) line.resize(width - 1);
  return line;
}

ProgressView::ProgressView(ProgressMode mode, std::ostream& out, std::size_t width)
    : mode_(mode), out_(out), width_(width) {
  if (mode_ == ProgressMode::Bar) {
    if (width_ == 0) width_ = terminal_width();
    ticker_ = std::thread([this] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!stop_) {
        wake_.wait_for(lock, std::chrono::milliseconds(100));
        if (stop_) break;
        lock.unlock();
        redraw();
        lock.lock();
      }
    });
  }
}

ProgressView::~ProgressView() {
  stop_ticker();
  std::lock_guard<std::mutex> lock(mutex_);
  clear_bar();
  out_.flush();
}

void ProgressView::stop_ticker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

void ProgressView::stage(const pipeline::StageEvent& e) {
  const bool started = e.phase == pipeline::StageEvent::Phase::Started;
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == ProgressMode::Json) {
    nlohmann::json j{{"event", started ? "stage_started" : "stage_finished"}, {"index", e.index}, {"count", e.count},
                     {"id", e.id}, {"type", e.type}};
    if (!started) j["seconds"] = e.seconds;
    out_ << j.dump() << "\n" << std::flush;
    return;
  }
  if (started) {
    running_ = e;
    started_ = Clock::now();
    tasks_.clear();
    last_task_.clear();
    return;
  }
  running_.reset();
  clear_bar();
  if (mode_ == ProgressMode::Quiet) return;
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), ": %.3f s", e.seconds);
  write_line("[" + std::to_string(e.index + 1) + "/" + std::to_string(e.count) + "] " + e.id + " (" + e.type + ")" +
             buffer);
}

void ProgressView::progress(const pipeline::ProgressUpdate& u) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == ProgressMode::Json) {
    nlohmann::json j{{"event", "progress"}, {"stage", u.stage}, {"task", u.task}, {"done", u.done},
                     {"total", u.total ? nlohmann::json(*u.total) : nlohmann::json(nullptr)},
                     {"seconds", std::round(u.seconds * 1000) / 1000}, {"finished", u.finished}};
    out_ << j.dump() << "\n" << std::flush;
    return;
  }
  if (mode_ != ProgressMode::Bar) return;
  tasks_[u.task] = u;
  // The bar follows the counter that moved last; a finished one gives way to those still going.
  if (!u.finished) last_task_ = u.task;
  else if (last_task_ == u.task) last_task_.clear();
}

void ProgressView::info(std::string_view message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == ProgressMode::Json || mode_ == ProgressMode::Quiet) return;
  write_line(message);
}

void ProgressView::warning(std::string_view message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == ProgressMode::Json) {
    out_ << nlohmann::json{{"event", "warning"}, {"message", std::string(message)}}.dump() << "\n" << std::flush;
    return;
  }
  write_line("warning: " + std::string(message));
}

void ProgressView::text(std::string_view text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == ProgressMode::Json || mode_ == ProgressMode::Quiet) return;
  clear_bar();
  out_ << text << std::flush;
  draw_bar();
}

void ProgressView::redraw() {
  std::lock_guard<std::mutex> lock(mutex_);
  draw_bar();
}

void ProgressView::clear_bar() {
  if (!shown_) return;
  out_ << "\r\x1b[K";
  shown_ = false;
}

void ProgressView::draw_bar() {
  if (mode_ != ProgressMode::Bar || !running_) return;
  const double seconds = std::chrono::duration<double>(Clock::now() - started_).count();
  if (seconds < kBarDelay) return;
  std::optional<pipeline::ProgressUpdate> task;
  const auto it = tasks_.find(last_task_);
  if (it != tasks_.end()) task = it->second;
  out_ << "\r\x1b[K" << progress_line(*running_, seconds, task, width_) << std::flush;
  shown_ = true;
}

void ProgressView::write_line(std::string_view s) {
  clear_bar();
  out_ << s << "\n";
  draw_bar();
  out_.flush();
}

}  // namespace rif::cli
