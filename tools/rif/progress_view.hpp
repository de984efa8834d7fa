#pragma once
/// @file What `rif run` shows while it works, on stderr: one place that writes every line
/// (stage lines, infos, warnings) and the progress of the stage running.
///
/// - `Bar` (stderr is a terminal): a progress bar on the last line, redrawn about ten times a
///   second once a stage has run for `kBarDelay` seconds, so quick stages show nothing. It
///   names the stage and what it counts, with done / total, the share, the seconds so far and an
///   ETA when the total is known (`[2/8] decomp: runs [######......] 12/32 38% 0.8 s, ETA 1.3 s`);
///   lines printed meanwhile go above it.
/// - `Json` (`--progress=json`): one JSON object a line, for programs: `stage_started`,
///   `stage_finished`, `progress` (stage, task, done, total or null, seconds, finished),
///   `warning`; infos are not printed.
/// - `Plain` (not a terminal): the stage lines, infos and warnings; no progress.
/// - `Quiet` (`--quiet`): warnings only.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <thread>

#include "rif/pipeline/pipeline.hpp"
#include "rif/pipeline/progress.hpp"

namespace rif::cli {

/// A stage shows a bar once it has run this many seconds.
inline constexpr double kBarDelay = 0.5;

/// How `rif run` reports (see the file comment).
enum class ProgressMode { Bar, Json, Plain, Quiet };

/// The mode for the flags: `--quiet` wins, then `--progress=json`, `--progress=bar` and
/// `--progress=none`; `--progress=auto` (or empty) is Bar on a terminal, else Plain.
ProgressMode progress_mode(bool quiet, std::string_view progress_flag, bool stderr_is_terminal);

/// One line of the bar for a stage that has run `seconds`, at most `width` columns (see the
/// file comment). `task` is the counter shown, when there is one.
std::string progress_line(const pipeline::StageEvent& stage, double seconds,
                          const std::optional<pipeline::ProgressUpdate>& task, std::size_t width);

/// "1.2 s", "2 min 05 s", "1 h 02 min".
std::string format_seconds(double seconds);

/// The writer of `rif run`'s stderr (see the file comment). Thread-safe. In Bar mode a thread
/// redraws the bar while a stage runs; it ends with the stage.
class ProgressView {
 public:
  /// Writes to `out`; `width` is the terminal's width (Bar mode), 0: ask the terminal.
  ProgressView(ProgressMode mode, std::ostream& out, std::size_t width = 0);
  ~ProgressView();
  ProgressView(const ProgressView&) = delete;
  ProgressView& operator=(const ProgressView&) = delete;

  /// A stage started or finished (Pipeline::run's observer).
  void stage(const pipeline::StageEvent& event);
  /// A counter's report (RunOptions::on_progress).
  void progress(const pipeline::ProgressUpdate& update);
  /// An info line (RunOptions::on_info).
  void info(std::string_view message);
  /// A warning (RunOptions::on_warning).
  void warning(std::string_view message);
  /// A line of text that is shown unless the mode is Json or Quiet (e.g. the stats table).
  void text(std::string_view text);

  /// Draws the bar now (Bar mode, when a stage has run long enough); the redraw thread calls it.
  void redraw();

 private:
  void clear_bar();                    // mutex held
  void draw_bar();                     // mutex held
  void write_line(std::string_view s); // mutex held: clears the bar, writes, redraws
  void stop_ticker();

  ProgressMode mode_;
  std::ostream& out_;
  std::size_t width_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool shown_ = false;  // a bar is on the last line
  std::optional<pipeline::StageEvent> running_;
  std::chrono::steady_clock::time_point started_;
  std::map<std::string, pipeline::ProgressUpdate> tasks_;  // of the running stage, by task
  std::string last_task_;
  std::thread ticker_;
  bool stop_ = false;
};

}  // namespace rif::cli
