#pragma once
/// @file The pipeline context: the artifacts flowing between stages (DESIGN.md section 1: one
/// typed artifact per arrow), the experiment config, reproducible randomness, and run settings.

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeindex>
#include <typeinfo>
#include <unordered_map>
#include <utility>
#include <vector>

#include "rif/config/experiment.hpp"
#include "rif/pipeline/progress.hpp"

namespace rif {
class Registry;
}

namespace rif::pipeline {

/// Settings of one run that do not come from the config file (the command line's flags).
struct RunOptions {
  /// Where outputs go (`rif run -o OUT`). Stages create what they need below it.
  std::string output_dir = "out";
  /// Worker threads stages may use (`--threads N`); 0 or less means the hardware's count.
  int threads = 0;
  /// Replaces the config's seed when set (`--seed N`).
  std::optional<std::uint64_t> seed;
  /// The plugin registry, for stages that look up catalog plugins (joints, connections) at run
  /// time; may be null when no stage needs it.
  const Registry* registry = nullptr;
  /// Called with each warning as it is added (e.g. to print it at once); may be empty.
  std::function<void(std::string_view)> on_warning;
  /// Called with each progress/info message a stage reports; may be empty (e.g. `--quiet`).
  std::function<void(std::string_view)> on_info;
  /// Receives the stages' progress counters (Context::progress); may be empty.
  ProgressCallback on_progress;
};

/// What the stages of one run share. Artifacts are keyed by their C++ type: there is one
/// artifact of each type, and a later put replaces it. Artifacts are immutable once put
/// (shared_ptr<const T>), so a stage may keep a reference while later stages add their own.
///
/// Thread safety: put/get/has are meant for the thread running the stage; warn and info may be
/// called from a stage's worker threads.
class Context {
 public:
  /// A context for running `config` with the given run settings.
  explicit Context(config::ExperimentConfig config, RunOptions options = {});
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// Stores (or replaces) the artifact of type T. A null pointer removes it.
  template <class T>
  void put(std::shared_ptr<const T> artifact) {
    if (artifact) {
      artifacts_[std::type_index(typeid(T))] = std::shared_ptr<const void>(std::move(artifact));
    } else {
      artifacts_.erase(std::type_index(typeid(T)));
    }
  }
  /// Convenience: stores a copy of `value` as the artifact of type T and returns it.
  template <class T>
  const T& put_value(T value) {
    auto p = std::make_shared<const T>(std::move(value));
    const T& ref = *p;
    put<T>(std::move(p));
    return ref;
  }
  /// The artifact of type T; throws std::logic_error naming the type when there is none.
  template <class T>
  const T& get() const {
    return *get_shared<T>();
  }
  /// The artifact of type T as a shared pointer (to keep it alive); throws like get().
  template <class T>
  std::shared_ptr<const T> get_shared() const {
    const auto it = artifacts_.find(std::type_index(typeid(T)));
    if (it == artifacts_.end()) throw_missing(typeid(T));
    return std::static_pointer_cast<const T>(it->second);
  }
  /// Whether an artifact of type T is present.
  template <class T>
  bool has() const {
    return artifacts_.count(std::type_index(typeid(T))) != 0;
  }

  /// The experiment being run.
  const config::ExperimentConfig& config() const { return config_; }
  /// The run's root seed: RunOptions::seed if set, else the config's.
  std::uint64_t seed() const { return seed_; }
  /// A seed derived from the root seed and a stream name ("decomp", "decomp/run3", ...): the
  /// same pair always gives the same value, different names give unrelated values.
  std::uint64_t derive_seed(std::string_view stream) const;
  /// A random engine seeded by (seed(), stream) through std::seed_seq, whose algorithm the C++
  /// standard fixes, so the numbers are the same on every platform and in every run. Give each
  /// stage (and each parallel task) its own stream so that adding randomness in one place does
  /// not change the numbers drawn in another.
  std::mt19937_64 rng(std::string_view stream) const;

  /// RunOptions::output_dir.
  const std::string& output_dir() const { return options_.output_dir; }
  /// The number of worker threads stages may use (at least 1).
  int threads() const { return threads_; }
  /// The registry given in RunOptions; throws std::logic_error when none was given.
  const Registry& registry() const;

  /// Records a warning (something the user should know that does not stop the run).
  void warn(std::string message);
  /// All warnings so far, in order. Not to be called while stages may still warn concurrently.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Reports a progress or info message through RunOptions::on_info (dropped when it is empty).
  void info(std::string_view message) const;
  /// A counter of the running stage's work, `task` saying what is counted ("runs"), reporting
  /// to RunOptions::on_progress (see rif/pipeline/progress.hpp).
  Progress progress(std::string task, std::optional<std::size_t> total = {}) const;
  /// The id of the stage being run (set by the pipeline before each stage; empty outside one).
  const std::string& stage() const { return stage_; }
  /// Sets stage(): called by Pipeline::run and run_experiment.
  void set_stage(std::string id) { stage_ = std::move(id); }

 private:
  [[noreturn]] static void throw_missing(const std::type_info& type);

  config::ExperimentConfig config_;
  RunOptions options_;
  std::uint64_t seed_;
  int threads_;
  std::unordered_map<std::type_index, std::shared_ptr<const void>> artifacts_;
  std::vector<std::string> warnings_;
  std::string stage_;
  mutable std::mutex mutex_;
};

/// A readable name of a C++ type (demangled where the compiler allows), for messages.
std::string type_name(const std::type_info& type);

}  // namespace rif::pipeline
