#pragma once
/// @file `generators.cupboard`: cupboards built from tileable boards (paper section 7, Figs. 14
/// and 15; rif/model/cupboard.hpp has the boards and how they meet). Each design is a layout: a
/// grid of cells drawn as rows of characters, top row first, a cell being a filled rectangle of
/// one character (it may span several unit cells: the hierarchical, expanded parts), '+' a unit
/// cell of its own and '.' an empty unit; or `grid: [columns, rows]`, a rectangle of unit cells. Several layouts in one stage are several designs of one reconfigurable set: the
/// same parts build all of them. Provides "cages" (the boards of each layout), "decomposition"
/// (the common parts, tileable, with every joint location their tilings need) and
/// "tiling_windows". With `certify` (the default) and when the layouts use unit cells, the set
/// also holds the certificate windows as designs ("tile_1x1", "tile_2x1", "tile_1x2",
/// "tile_2x2"): the unit cell and its tilings by two, which the interlocking stage must plan with
/// their top shelves as their only keys; when they interlock so, every rectangular grid of unit
/// cells does (README, "Extensible cupboards"). They are written out like the other designs, so
/// that the claim can be checked from the output alone.
///
/// ```yaml
/// pipeline:
///   - id: cupboards
///     type: generators.cupboard
///     options:
///       unit: [400, 400]        # width and height of a unit cell, in the experiment's units
///       depth: 300
///       thickness: 18
///       designs:
///         - { name: wide, layout: ["AAB", "CDE"] }
///         - name: tower
///           layout: |
///             A
///             B
/// ```
///
/// Bad layouts (unknown characters, rows of different lengths, a cell that is not a rectangle,
/// a cell over empty space, cells not joined, unit sizes that cannot hold a joint, tilings no
/// listed connection allows) are reported with their place when the pipeline is built.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rif/config/schema.hpp"
#include "rif/model/cupboard.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::generators {

/// The stage `generators.cupboard` (see the file comment).
class Cupboard : public pipeline::Stage {
 public:
  /// The stage's options.
  struct Options {
    /// Width and height of a unit cell (its pitch along x and z), in the experiment's units.
    std::vector<double> unit = {400, 400};
    /// Depth of shelves and sides, in the experiment's units.
    double depth = 300;
    /// Thickness of every board, in the experiment's units.
    double thickness = 18;
    /// The faces left open: "front" (always), and "back" for cells without a back panel.
    std::vector<std::string> open = {"front"};
    /// The recursive connections allowed (connections.* plugins, by name, or maps
    /// {type: ..., options: {...}}).
    YAML::Node connections;
    /// The designs: a list of {name, layout} (the layout a list of rows or one block of text) or
    /// {name, grid: [columns, rows]}.
    YAML::Node designs;
    /// Also certify every rectangular grid of unit cells (tiling_windows), when the layouts use
    /// unit cells.
    bool certify = true;
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A stage with these options.
  explicit Cupboard(Options options) : options_(std::move(options)) {}
  /// {} (it makes its designs).
  std::vector<std::string> needs() const override { return {}; }
  /// {"cages", "decomposition", "tiling_windows"}.
  std::vector<std::string> provides() const override;
  /// Reads and checks the layouts and connections (located diagnostics).
  void validate(const pipeline::ValidationContext& check) const override;
  /// Builds the cupboards.
  void run(pipeline::Context& ctx) override;

 private:
  Options options_;
};

/// What the stage reads from its options: the unit, the layouts and the connection rules.
struct CupboardInput {
  /// The unit, in micrometres.
  CupboardUnit unit;
  /// The layouts, in order.
  std::vector<CupboardLayout> layouts;
  /// The rules of the connections named.
  std::vector<ConnectionRule> rules;
};

/// Reads `options` (lengths in `units`), reporting every problem to `diags` with its place
/// (the node's, or `at`, the stage's options, for plain values) and `path` ("pipeline[0]
/// (generators.cupboard)"); connection plugins come from `registry`. The result is meaningful
/// only when no diagnostic was added.
CupboardInput read_cupboard_input(const Cupboard::Options& options, const std::string& units, const Registry& registry,
                                  const config::SourceMark& at, const std::string& path, config::Diagnostics& diags);

}  // namespace rif::plugins::generators
