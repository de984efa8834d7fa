#pragma once
/// @file Progress of the counted work inside a stage (runs of the co-decomposition, nodes of a
/// search, plans judged, parts built and written), for the command line's progress bar and its
/// `--progress=json` lines. A stage asks its Context for a counter and advances it; the counter
/// reports to RunOptions::on_progress, at most every `kProgressInterval` and once when finished,
/// so that counting costs next to nothing in a hot loop.
///
/// ```cpp
/// rif::pipeline::Progress runs = ctx.progress("runs", options.runs);   // total known: an ETA
/// for (...) { ...; runs.advance(); }                                    // any thread
/// // the destructor (or runs.finish()) sends the last report
/// ```
///
/// Code below the pipeline (model, analysis) takes plain callbacks; a stage passes
/// `counter.setter()` to them.

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace rif::pipeline {

/// One report of a counter.
struct ProgressUpdate {
  /// The id of the stage that counts ("decomp").
  std::string stage;
  /// What is counted, in words ("runs", "search nodes", "plans judged", "parts built").
  std::string task;
  /// How many are done.
  std::size_t done = 0;
  /// How many there are in all, when known.
  std::optional<std::size_t> total;
  /// Seconds since the counter was made.
  double seconds = 0;
  /// The last report of this counter.
  bool finished = false;
};

/// Receives reports; called from whichever thread advanced the counter, one call at a time per
/// counter.
using ProgressCallback = std::function<void(const ProgressUpdate&)>;

/// Reports are sent at most this often (plus the last one), in seconds.
inline constexpr double kProgressInterval = 0.1;

/// A counter of one task (see the file comment). Thread-safe: advance() may be called from any
/// number of threads. Movable, not copyable; a default-made counter reports nowhere.
class Progress {
 public:
  Progress();
  /// A counter reporting to `sink` (may be empty: then it reports nowhere).
  Progress(ProgressCallback sink, std::string stage, std::string task, std::optional<std::size_t> total = {});
  Progress(Progress&&) noexcept;
  Progress& operator=(Progress&&) noexcept;
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Sends the last report unless finish() did.
  ~Progress();

  /// Counts `n` more done.
  void advance(std::size_t n = 1);
  /// Sets how many are done (for work that knows its count; never lowers it).
  void set_done(std::size_t done);
  /// Sets (or corrects) the total.
  void set_total(std::size_t total);
  /// Sends the last report (done as counted); later calls do nothing.
  void finish();
  /// How many are done so far.
  std::size_t done() const;
  /// A function that sets how many are done (set_done), for code that takes a plain callback.
  /// It refers to this counter, which must outlive its calls.
  std::function<void(std::size_t)> setter();

 private:
  struct State;
  void report(bool finished);
  std::unique_ptr<State> state_;
};

}  // namespace rif::pipeline
