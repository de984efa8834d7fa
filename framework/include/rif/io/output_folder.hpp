#pragma once
/// @file The output folder of `rif run`: which folders it may write, and how a new output takes
/// the place of an old one so that nothing the user had is lost or half-written.
///
/// Rules (README "Where rif run writes"):
/// - OUT is resolved to a real path first (symbolic links followed, `.` and `..` and trailing
///   slashes removed);
/// - refused (exit 2, before anything runs): an empty OUT, `/`, the current folder or a folder
///   above it, the config's folder or a folder above it, a path that exists and is not a folder,
///   a folder that is not empty and was not written by rif (rif's folders hold a `run.json`
///   whose "format" is "rif-run/..."), and a place where no folder can be created;
/// - the run writes into a staging folder beside OUT (`OUT.partial-PID`), which replaces OUT only
///   when everything is written: OUT is swapped with it in one step where the file system can
///   (Linux renameat2 RENAME_EXCHANGE), else the old OUT is first renamed aside (`OUT.old-PID`)
///   and the new one renamed into place; at every instant either the old or the new output
///   exists whole;
/// - folders a killed run left beside OUT (its process is gone) are cleaned by the next run:
///   staging folders are removed; an old output left aside is renamed back to OUT when OUT is
///   missing (the killed run never finished), and removed otherwise.

#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "rif/config/diagnostics.hpp"

namespace rif::io {

/// Resolves and checks `out` (as the user typed it) as the output folder of a run of the config
/// at `config_path`, without changing anything on disk. Returns the resolved path, or adds a
/// diagnostic (file: `out` as typed; path: "-o") saying why it is refused and returns nothing.
std::optional<std::filesystem::path> resolve_output_folder(const std::string& out, const std::string& config_path,
                                                           config::Diagnostics& diags);

/// Whether `dir` is a folder written by rif run: it holds a run.json whose "format" starts with
/// "rif-run/".
bool written_by_rif(const std::filesystem::path& dir);

/// Cleans what killed runs left beside `target` (see the file comment). Returns one sentence per
/// folder removed or restored, for the user.
std::vector<std::string> clean_stale_staging(const std::filesystem::path& target);

/// Test seams for OutputFolder::commit.
struct ReplaceOptions {
  /// Use the one-step exchange where the file system offers it (off: always two renames).
  bool allow_exchange = true;
  /// Called between the two renames (the old output aside, the new one not yet in place).
  std::function<void()> between_renames;
};

/// This run's staging folder beside a resolved OUT, and its replacement of OUT. Not copyable.
/// discard() may be called from another thread (a signal handler thread) while the run goes on.
class OutputFolder {
 public:
  /// Cleans stale staging beside `target` (clean_stale_staging), then creates this run's staging
  /// folder (and OUT's parent folders when missing). Throws config::ConfigError (exit 2) when it
  /// cannot be created.
  explicit OutputFolder(std::filesystem::path target);
  /// Removes the staging folder unless it was committed or kept.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The resolved OUT.
  const std::filesystem::path& target() const { return target_; }
  /// Where the run writes: `OUT.partial-PID`.
  const std::filesystem::path& staging() const { return staging_; }
  /// What clean_stale_staging did when this folder was made.
  const std::vector<std::string>& cleaned() const { return cleaned_; }

  /// Puts the staging folder in OUT's place (see the file comment). Throws std::runtime_error
  /// naming the folders when a rename fails; the old OUT is then back in place.
  void commit(const ReplaceOptions& options = {});
  /// Puts the staging folder in the place of `other` instead (e.g. OUT.failed), the same way.
  void commit_as(const std::filesystem::path& other, const ReplaceOptions& options = {});
  /// Removes the staging folder now, unless it was already committed (then does nothing).
  void discard() noexcept;

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::vector<std::string> cleaned_;
  std::mutex mutex_;
  bool done_ = false;
};

/// Replaces the folder `target` by the folder `fresh` (see the file comment): one exchange when
/// possible, else `target` renamed to `aside`, `fresh` renamed to `target`, `aside` removed.
/// Throws std::runtime_error when a rename fails (the old target is then back in place).
void replace_folder(const std::filesystem::path& fresh, const std::filesystem::path& target,
                    const std::filesystem::path& aside, const ReplaceOptions& options = {});

}  // namespace rif::io
