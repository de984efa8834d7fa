#pragma once
/// @file Typed functional-stability constraints (paper section 6: "we may set a constraint to
/// forbid a specific part to move in a certain direction"), read from an experiment's
/// `constraints:` map.
///
/// Schema (every key listed; anything else is an error):
///
/// ```yaml
/// constraints:
///   functional_stability:      # list, optional (absent or null = no rules)
///     # Parts are picked by where they are, since parts do not exist when the config is written.
///     - design: step_ladder              # string, required: one of the experiment's designs
///       region: [[0, 0, 300], [600, 500, 320]]   # required: [[x0, y0, z0], [x1, y1, z1]] in the
///                                        #   experiment's `units:`, world frame of that design;
///                                        #   each length a whole number of micrometres; x0 < x1,
///                                        #   y0 < y1 and z0 < z1 (a flat or inverted box is an error)
///       forbid: [-z, +y]                 # required, non-empty list of +x -x +y -y +z -z (x = +x),
///                                        #   no direction twice: the directions in which a part
///                                        #   of that design whose box overlaps the region's
///                                        #   interior must not be free to move
///   keys_stay_put: true        # plain true / false, default true: every key part (the one part
///                              #   that is mobile in its local interlocking group) of every
///                              #   design gets -z (the direction of gravity) added to its
///                              #   forbidden directions, so that no key can fall out of its
///                              #   assembly under its own weight. Non-key parts are unaffected.
/// ```
///
/// Problems are located `file:line:col` and collected, never thrown midway: an unknown key (with
/// a "did you mean" and the list of known keys), a duplicate key, a value of the wrong shape, an
/// unknown design name (listing the known ones), a region that is not two points of three
/// lengths or is empty / inverted, a length that is not a number or not a whole number of
/// micrometres (or beyond io::kMaxLength), a forbid entry that is not a direction or is repeated,
/// and a rule with the same design and region as an earlier one (merge their forbid lists).
/// The diagnostics' path is `constraints` for the map itself and
/// `constraints.functional_stability[<i>]` for a rule.

#include <string>
#include <vector>

#include "rif/config/diagnostics.hpp"
#include "rif/config/experiment.hpp"
#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"

namespace rif::config {

/// The functional-stability constraints of one experiment.
struct FunctionalStability {
  /// One `functional_stability:` entry.
  struct Rule {
    /// The design the rule applies to (a name from the experiment's `designs:`).
    std::string design;
    /// The region, in integer micrometres (the experiment's units converted exactly), world frame
    /// of the design; always proper (min < max on every axis).
    Box region;
    /// The forbidden directions, in file order, each once; never empty.
    std::vector<Direction> forbid;
    /// Where the rule's entry is.
    SourceMark mark;
  };
  /// The rules, in file order (only the valid ones when diagnostics were reported).
  std::vector<Rule> rules;
  /// `keys_stay_put:` (default true): key parts must not be free to move along -z.
  bool keys_stay_put = true;
};

/// Reads `cfg.constraints` (an undefined or null node gives no rules and keys_stay_put = true;
/// a non-map node, already reported by load_experiment, is skipped without a second message).
/// Lengths are in `cfg.units` (mm when the units are unknown; the experiment loader already
/// reported that). Every problem goes to `diags`; the result holds what could be read, and is
/// only to be trusted when `diags` gained nothing. Never throws on bad input.
FunctionalStability load_functional_stability(const ExperimentConfig& cfg, Diagnostics& diags);

/// The directions in which a part must not be free to move: the union of the forbid lists of the
/// rules for `design` whose region's open interior meets the open interior of `part_box_world`
/// (a part that only touches a region, face, edge or corner, is not affected), plus -z when
/// `is_key` and `fs.keys_stay_put`. `part_box_world` is in micrometres, in the design's world
/// frame, like the regions. Returned in direction index order (+x -x +y -y +z -z), each once.
std::vector<Direction> forbidden_directions(const FunctionalStability& fs, const std::string& design,
                                            const Box& part_box_world, bool is_key);

/// The keys accepted in `constraints:`: functional_stability, keys_stay_put.
const std::vector<std::string>& known_constraint_keys();

}  // namespace rif::config
