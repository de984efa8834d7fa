#pragma once
/// @file A built pipeline: the config's stages resolved to plugin instances with checked options,
/// ready to run in order. Building checks everything that can be checked without running
/// (`rif validate`), collecting all problems before it throws.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rif/config/experiment.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::pipeline {

/// How long one stage took.
struct StageTiming {
  /// The stage's id.
  std::string id;
  /// Its plugin, "kind.name".
  std::string type;
  /// Wall-clock seconds spent in Stage::run.
  double seconds = 0;
};

/// Reported to a run observer before and after each stage (e.g. for `--progress=json`).
struct StageEvent {
  /// Before Stage::run, or after it returned.
  enum class Phase { Started, Finished };
  /// Which of the two.
  Phase phase = Phase::Started;
  /// 0-based position of the stage.
  std::size_t index = 0;
  /// Number of stages in the pipeline.
  std::size_t count = 0;
  /// The stage's id.
  std::string id;
  /// The stage's plugin, "kind.name".
  std::string type;
  /// Seconds the stage took (Finished only; 0 for Started).
  double seconds = 0;
};

/// Called with each StageEvent.
using StageObserver = std::function<void(const StageEvent&)>;

/// The stages of an experiment, in order.
class Pipeline {
 public:
  /// Resolves and checks every stage of `config`:
  /// - the type must be a registered plugin (else the registry's unknown_message, at the
  ///   `type:` value's mark);
  /// - it must be a stage kind (joints and connections are not: listing one is an error saying
  ///   to name it in an interlocking stage's options);
  /// - its options must pass the plugin's schema (diagnostics that have no mark of their own,
  ///   such as values set by `--set`, are pointed at the stage's `options:`, or the stage);
  /// - Stage::validate must report nothing;
  /// - every artifact a stage needs must be provided by an earlier stage, or be "designs" with
  ///   designs in the config (error at the stage's mark: `needs 'cages', which no earlier stage
  ///   provides`). A stage whose options failed is asked with default options for what it
  ///   provides; when even that fails, later stages' needs are not checked (they cannot be
  ///   judged).
  /// Throws config::ConfigError with all diagnostics, in stage order, when anything failed.
  /// Throws std::logic_error when a stage-kind plugin does not make a Stage (a plugin bug).
  static Pipeline build(const config::ExperimentConfig& config, const Registry& registry);
  /// The same, adding the diagnostics to `diags` instead of throwing; the result holds only the
  /// stages that were made without error and is for use only when `diags` stayed empty.
  static Pipeline build(const config::ExperimentConfig& config, const Registry& registry,
                        config::Diagnostics& diags);

  /// Runs the stages in order on `ctx`, timing each. Exceptions from a stage propagate (the
  /// remaining stages do not run).
  std::vector<StageTiming> run(Context& ctx);
  /// Same, reporting each stage's start and end to `observer`.
  std::vector<StageTiming> run(Context& ctx, const StageObserver& observer);

  /// Number of stages.
  std::size_t size() const { return stages_.size(); }
  /// The i-th stage's entry from the config.
  const config::StageSpec& spec(std::size_t i) const { return stages_.at(i).spec; }
  /// The i-th stage's plugin.
  const PluginInfo& info(std::size_t i) const { return *stages_.at(i).info; }
  /// The i-th stage.
  Stage& stage(std::size_t i) { return *stages_.at(i).stage; }
  /// The i-th stage.
  const Stage& stage(std::size_t i) const { return *stages_.at(i).stage; }

 private:
  struct Entry {
    config::StageSpec spec;
    const PluginInfo* info = nullptr;
    std::unique_ptr<Stage> stage;
  };
  std::vector<Entry> stages_;
};

/// Whether plugins of `kind` can be pipeline stages (all but joints and connections).
bool is_stage_kind(PluginKind kind);

/// A loaded config with its built pipeline.
struct Prepared {
  /// The experiment.
  config::ExperimentConfig config;
  /// Its stages, ready to run.
  Pipeline pipeline;
};

/// load_experiment + Pipeline::build in one step, for `rif validate` and `rif run`: collects the
/// diagnostics of both (file problems first, then plugin problems) and throws one ConfigError
/// with all of them, so one call reports everything that is wrong.
Prepared prepare(const std::string& config_path, const std::vector<std::string>& overrides,
                 const Registry& registry);
/// The same, reporting `earlier` (problems the caller found, e.g. with the output folder) first
/// in the one ConfigError.
Prepared prepare(const std::string& config_path, const std::vector<std::string>& overrides,
                 const Registry& registry, config::Diagnostics earlier);

/// An experiment run into a fresh context, for tests, benchmarks and tools.
struct ExperimentRun {
  /// The loaded experiment.
  config::ExperimentConfig config;
  /// The artifacts the stages made.
  std::unique_ptr<Context> context;
  /// Seconds per stage run.
  std::vector<StageTiming> timings;
};

/// prepare(), then runs the stages in order, stopping after the stage whose id is `stop_after`
/// (all of them when empty). `options.registry` is set to `registry` when null. Throws like
/// prepare() and like the stages.
ExperimentRun run_experiment(const std::string& config_path, const std::vector<std::string>& overrides,
                             const Registry& registry, RunOptions options, const std::string& stop_after = "");

}  // namespace rif::pipeline
