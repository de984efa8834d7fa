#pragma once
/// @file `exporters.decomposition`: writes the co-decomposition (the "decomposition" artifact,
/// rif::Decomposition) below the run's output folder:
///
/// - `decomposition.yaml` (lengths in mm):
///   ```yaml
///   format: rif-decomposition/1
///   units: mm
///   summary:       # the report numbers
///     common_parts: 9          # #C of the paper's Table 1
///     correspondences: 8       # pairs of cages of different designs filled by one part
///     objective: 7.1           # Eq. 2, with its terms
///     c1: 7
///     c2: 10
///     c3: 17
///     total_resize: 0.05       # sum of the cages' relative volume changes
///     max_resize: 0.05
///     splits: 1
///     unmatched: 3
///     runs: 32                 # randomized runs, kept decompositions, the run that won
///     kept: 10
///     run: 4
///     seed: 123456789
///     seconds: 0.004
///     parts_used: { step_ladder: 9, chair: 8 }
///   parts:
///     - { id: P1, size: [20, 220, 400], designs: [step_ladder, chair], joint_locations: 5 }
///   designs:
///     - name: chair
///       parts_used: 8
///       c3: 7.9
///       alignments: { kept: 12, total: 12 }
///       cages:     # the cage -> part table; rotation and translation: world = R * local + t
///         - { name: seat_rear, part: P6, box: [[20, 220, 400], [380, 420, 420]], origin: seat_rear,
///             resize: 0.1, moved: [0, 0, 0], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
///             translation: [20, 220, 400], candidate_poses: 4 }
///       splits: [ { cage: back, axis: z, at: 650, lower: back.a, upper: back.b } ]
///       weak_edges: [ [seat, apron] ]       # parts-graph edges in no 3- or 4-cycle
///       extra_parts: [ { a: seat, b: apron, box: [[...]], inserted: false, message: "..." } ]
///   unmatched:   # every cage with a part of its own, and why (rif::UnmatchedReason)
///     - { design: step_ladder, cage: riser_top, reason: size_too_different,
///         closest: { design: chair, cage: apron_front, similarity: 0.5 }, message: "..." }
///   joints:      # option joints: the merged joint locations on each part (local frame)
///     - { part: P1, face: +x, region: [[...]], uses: [ { design: chair, cage: seat, neighbour: leg } ] }
///   alternatives:  # the other kept decompositions
///     - { rank: 1, run: 7, objective: 6.8, common_parts: 10, unmatched: 4 }
///   ```
/// - `decomposition.md` (option `markdown`): the same as a readable summary, with one
///   cage -> part table per design.
///
/// Each file is written under a temporary name beside its final one and then renamed.

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.decomposition` (see the file comment). Needs "decomposition".
class DecompositionExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// Also write `decomposition.md`.
    bool markdown = true;
    /// List the merged joint locations of every part in `decomposition.yaml`.
    bool joints = true;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit DecompositionExporter(Options options);

  /// Writes the files below ctx.output_dir(); throws std::runtime_error when one cannot be
  /// written.
  void run(pipeline::Context& ctx) override;
  /// {"decomposition"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// The text of `decomposition.yaml` (joint locations listed when `with_joints`). With `input`
/// (the CageSet decomposed) each cage's origin is written as its input label, else as its index.
std::string decomposition_yaml(const Decomposition& d, bool with_joints, const CageSet* input = nullptr);

/// The text of `decomposition.md`; `title` heads it (the experiment's name).
std::string decomposition_markdown(const Decomposition& d, const std::string& title);

}  // namespace rif::plugins::exporters
