#pragma once
/// @file The experiment file: which designs to process and which plugin stages to run on them.
///
/// Schema (every key listed; anything else is an error):
///
/// ```yaml
/// name: step_ladder_chair    # string, required: names the experiment (and its result)
/// description: "..."         # string, optional: free text, ignored by the program
/// seed: 1                    # non-negative integer, default 1: the root of all randomness
/// units: mm                  # one of mm, cm, m, in; default mm: the unit of lengths in designs
///                            #   and options
/// designs:                   # list; may be absent or empty only if no stage needs 'designs'
///   - name: chair            #   string, required, unique; letters, digits, '_', '-', '.',
///                            #   not starting with '.' (it names output folders)
///     mesh: designs/chair.obj    # exactly one of mesh: (a triangle mesh, .obj/.stl) or
///   - name: shelf                #   cages: (boxes in YAML); a path relative to this file's
///     cages: designs/shelf.yaml  #   folder (or absolute); the file must exist
/// pipeline:                  # list, required, non-empty: the stages, run in order
///   - id: cages              #   string, optional, default = type; unique; letters, digits,
///                            #   '_', '-' (it is how `--set pipeline.<id>...` names the stage)
///     type: cage_fitters.plane_grid   # "kind.name", required: the plugin to run
///     options: { plane_tolerance: 0.5 }  # map, optional (absent or null = all defaults):
///                            #   checked later against the plugin's schema (rif::pipeline)
/// constraints:               # map, optional: kept as YAML for the stages that read it
///   functional_stability:
///     - { design: chair, region: [[0, 0, 300], [600, 500, 320]], forbid: [-z, +y] }
/// ```
///
/// Overrides (`rif run x.yaml --set KEY=VALUE`, applied before anything is checked, so an
/// overridden value is checked like a written one):
/// - KEY is a dot-separated path. Map keys are matched by name. In a list, a segment matches
///   the element whose `id` (pipeline) or `name` (designs) equals it, a stage without an id by
///   its type (which spans two segments, `pipeline.cage_fitters.plane_grid.options.x`), or else
///   a 0-based index: `pipeline.decomp.options.runs=64`, `pipeline.0.type=...`, `seed=7`.
/// - VALUE is parsed as YAML (a scalar or a flow node: `[1, 2]`, `{a: 1}`); an empty VALUE is null.
/// - Every segment but the last must exist; the last may add a new map key. The one exception is
///   a stage's `options`, created when the stage has none. A malformed override, or one whose
///   parent does not exist, is a diagnostic with path `--set KEY=VALUE` and no file.
/// - Diagnostics about an overridden value have no line:column of their own (the value is not in
///   the file); rif::pipeline points them at the stage they belong to.
///
/// Errors are collected (syntax errors stop the reading of the file, since nothing after them can
/// be trusted) and thrown together as one ConfigError.

#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rif/config/diagnostics.hpp"

namespace rif::config {

/// One input design.
struct DesignInput {
  /// The design's unique name (as in the file).
  std::string name;
  /// The path from `mesh:` or `cages:`, resolved relative to the config file's folder (kept
  /// relative when the config path was relative; absolute paths are kept as they are).
  std::string source;
  /// "mesh" or "cages": which key gave the path.
  std::string source_key;
  /// Where the design's entry is.
  SourceMark mark;
  /// Where the path value is (for messages about the file's contents).
  SourceMark source_mark;
};

/// One pipeline stage as written, before its plugin is resolved.
struct StageSpec {
  /// The stage's unique id (its type when not given).
  std::string id;
  /// The plugin, "kind.name".
  std::string type;
  /// The stage's options, as written (undefined or null when absent); checked by the plugin's
  /// schema when the pipeline is built.
  YAML::Node options;
  /// Where the stage's entry is.
  SourceMark mark;
  /// 0-based position in the pipeline.
  int index = 0;
  /// Where the `type:` value is (unknown-plugin errors point here).
  SourceMark type_mark;
  /// Where the `options:` value is (the stage's mark when absent).
  SourceMark options_mark;
  /// Set only by the non-throwing load_experiment, for an entry too malformed to resolve (not a
  /// map, or no valid type); already reported. Pipeline::build skips it silently and does not
  /// judge the needs of the stages after it.
  bool broken = false;

  /// "pipeline[<index>] (<type>)": the path used in this stage's diagnostics.
  std::string path() const;
};

/// A loaded and checked experiment file.
struct ExperimentConfig {
  /// The config file as given to load_experiment.
  std::string file;
  /// The experiment's name.
  std::string name;
  /// The root seed (`--seed` on the command line may replace it).
  std::uint64_t seed = 1;
  /// mm, cm, m or in.
  std::string units = "mm";
  /// The input designs, in file order.
  std::vector<DesignInput> designs;
  /// The stages, in run order.
  std::vector<StageSpec> pipeline;
  /// The `constraints:` map (undefined when absent), for the stages that read it.
  YAML::Node constraints;
  /// The whole document after overrides.
  YAML::Node root;
  /// The optional free-text description.
  std::string description;

  /// The design with this name, or nullptr.
  const DesignInput* find_design(const std::string& name) const;
  /// The stage with this id, or nullptr.
  const StageSpec* find_stage(const std::string& id) const;
};

/// Reads and checks the experiment file at `path`, after applying `overrides` ("key=value").
/// Throws ConfigError carrying every problem found: a missing file (`<path>: cannot open config
/// file`), a YAML syntax error (`<path>:L:C: YAML syntax error: ...`), unknown keys, wrong types,
/// missing required keys, duplicate names and ids, missing design files, bad overrides. Plugin
/// types are only checked for their "kind.name" shape here; rif::pipeline::Pipeline::build
/// resolves them and checks their options.
ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same, but adds every problem to `diags` instead of throwing, and returns what could be
/// read (entries with errors included where their shape allows, so that a following
/// Pipeline::build with the same `diags` reports the plugins' problems too without false
/// alarms). Only for collecting diagnostics: use the result only when `diags` stayed empty.
ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides,
                                 Diagnostics& diags);

/// Applies one `key=value` override to `root` (see the file comment); problems go to `diags`
/// with path `--set <text>`. Exposed for tests and for tools that edit configs.
void apply_override(YAML::Node& root, const std::string& text, Diagnostics& diags);

/// The units accepted by `units:`.
const std::vector<std::string>& known_units();

}  // namespace rif::config
