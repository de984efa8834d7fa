#pragma once
/// @file Located configuration errors. Every problem found in a config file (or a `--set`
/// override) becomes one Diagnostic with the file, 1-based line:column, a logical path such as
/// `pipeline[1] (cage_fitters.plane_grid)` and a message. Loaders collect all of them into a
/// Diagnostics list and only then stop (throw ConfigError), so one `rif validate` run reports
/// everything that is wrong at once.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace rif::config {

/// A place in a source file. Lines and columns are 1-based; 0 means unknown.
struct SourceMark {
  /// The file as the loader was given it (not made absolute); empty when there is no file
  /// (e.g. a command-line override).
  std::string file;
  /// 1-based line, 0 when unknown.
  int line = 0;
  /// 1-based column, 0 when unknown.
  int column = 0;

  /// True when the line is known.
  bool known() const { return line > 0; }
};

/// One problem, with where it is.
struct Diagnostic {
  /// Where the offending text is.
  SourceMark mark;
  /// The logical place in the config, e.g. `pipeline[1] (cage_fitters.plane_grid)`; may be empty.
  std::string path;
  /// What is wrong, e.g. `options.min_thickness = -1, must be >= 0`.
  std::string message;

  /// `file:line:col: path: message`. ":line:col" is left out when the line is unknown (":col"
  /// alone when only the column is unknown), "file:" when there is no file and "path: " when the
  /// path is empty.
  std::string format() const;
};

/// An ordered list of diagnostics, filled by loaders that never throw midway.
class Diagnostics {
 public:
  /// Adds an error.
  void error(SourceMark mark, std::string path, std::string message);
  /// Adds a ready-made diagnostic.
  void add(Diagnostic diagnostic);
  /// Appends all of `other`'s diagnostics, in order.
  void append(const Diagnostics& other);

  /// True when nothing was reported.
  bool empty() const { return items_.empty(); }
  /// How many diagnostics were reported.
  std::size_t size() const { return items_.size(); }
  /// All diagnostics in the order they were reported.
  const std::vector<Diagnostic>& all() const { return items_; }
  /// Mutable access, e.g. for a caller that fills in marks a nested loader could not know.
  std::vector<Diagnostic>& all_mutable() { return items_; }

  /// Every diagnostic formatted, one per line, joined by '\n' (no trailing newline).
  std::string format() const;
  /// Throws ConfigError carrying every diagnostic when there is at least one.
  void throw_if_any() const;

 private:
  std::vector<Diagnostic> items_;
};

/// A configuration that cannot be used. Carries every diagnostic found; `what()` is all of them
/// formatted, one per line. The command line maps it to exit code 2.
class ConfigError : public std::runtime_error {
 public:
  /// Makes the error from the collected diagnostics (normally non-empty).
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  /// The diagnostics, in the order they were found.
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Where `node` is in `file`. yaml-cpp marks are 0-based, this adds 1. A node that is undefined
/// (a missing key) or was built in code (no mark) gives line = column = 0 with the file kept.
SourceMark mark_of(const YAML::Node& node, const std::string& file);

}  // namespace rif::config
