#pragma once
/// @file A pipeline stage: a plugin of kind cage_fitters, decomposers, interlocking or exporters
/// that reads artifacts from the Context and adds its own. (Plugins of kind joints and
/// connections are catalog entries used by interlocking stages, not stages.)

#include <stdexcept>
#include <string>
#include <vector>

#include "rif/config/diagnostics.hpp"
#include "rif/config/experiment.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::pipeline {

/// The name of the artifact that the config itself provides when it lists at least one design.
inline constexpr const char* kDesignsArtifact = "designs";

/// What Stage::validate may look at and report to, when the pipeline is built.
struct ValidationContext {
  /// The registry the pipeline is built from (e.g. to check that named joint types exist).
  const Registry& registry;
  /// The whole experiment.
  const config::ExperimentConfig& config;
  /// This stage's entry, with its options node and marks.
  const config::StageSpec& spec;
  /// The path for this stage's diagnostics, `pipeline[i] (kind.name)`.
  const std::string& path;
  /// Where to report problems (with marks in config.file).
  config::Diagnostics& diags;
};

/// A pipeline stage. Made by its PluginInfo::create from checked options; run once per run.
class Stage : public Plugin {
 public:
  /// Does the stage's work: reads the artifacts it needs from `ctx`, puts the ones it provides.
  /// Throws NoSolutionError when the problem has no solution under the given constraints; any
  /// other exception is an internal error.
  virtual void run(Context& ctx) = 0;
  /// Names of the artifacts this stage reads ("designs", "cages", ...). The pipeline checks
  /// before running anything that an earlier stage provides each (or, for "designs", that the
  /// config lists designs).
  virtual std::vector<std::string> needs() const { return {}; }
  /// Names of the artifacts this stage adds.
  virtual std::vector<std::string> provides() const { return {}; }
  /// Checks that need more than the option schema (e.g. that every name in a `joints:` list is
  /// a registered joint type), reporting to `check.diags`. Called by Pipeline::build after the
  /// stage was created; the default checks nothing.
  virtual void validate(const ValidationContext& check) const { (void)check; }
};

/// Thrown by a stage when the problem has no solution under the constraints given; the message
/// says which constraint could not be met. The command line maps it to exit code 1.
class NoSolutionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rif::pipeline
