#pragma once
/// @file `decomposers.bipartite`: co-decomposition of several designs on dynamic bipartite
/// graphs (paper section 4). Needs "cages", provides "decomposition" (rif::Decomposition).
///
/// The geometric semantics the method keeps (contacts, symmetry groups, alignments and flush
/// faces) are computed by the stage itself with rif::compute_semantics (tolerance
/// `semantics_tolerance`), so that no extra stage is needed; when an earlier stage has put a
/// "semantics" artifact (rif::SemanticsSet) in the context, that one is used instead.
///
/// The method, per randomized run (`runs` of them, in parallel with TBB, each seeded from
/// ctx.rng("decomposers.bipartite") and its index, so the result does not depend on the number
/// of threads):
/// 1. For each pair of designs, score every pair of cages with Eq. 1 (six orientations,
///    centroids aligned); draw a pair above `sigma` with probability proportional to its score
///    and form it; lay the designs over each other by the rotation about z (of four) that
///    minimises the summed nearest-centroid distances about the pair; raise by `beta`
///    (relatively: score x (1 + beta)) the score of the pairs whose centroids are then within
///    `neighbourhood` of the larger design size. The draw is made among the seed pairs whose
///    alignment is within 10% of the best seed's while any is left, so that a board is not
///    taken for its mirror image (which lays the designs over each other badly).
/// 2. With three or more designs, raise a pair by `gamma` percent of the scores it has with a
///    common partner in a third design (a clique).
/// 3. Draw candidates by raised score and form each by the least resize (per axis one of the
///    two sizes, every cage within `alpha` of its reference): a cage's symmetry group and its
///    whole class (cages already corresponded in other designs) are resized together;
///    neighbours are moved (pushed or pulled along, flush faces follow) to keep every contact;
///    a pair that would overlap, lose a contact, lift a cage off the floor (`keep_floor`) or
///    move a cage more than `max_move` is discarded. With `keep_alignments` (the default) so is
///    a pair that would take faces off a plane they share in the input (an alignment or a flush
///    contact of the semantics), after trying to keep it by stretching the cages left behind on
///    the plane alike (beyond the paper: a back as tall as the uprights beside it grows with
///    them, within alpha, when it is shared with no other design yet); such a cage is reported
///    as breaks_alignment. An edge of a pair's bipartite graph exists only for an exact match.
/// 4. Splits: an unmatched cage Q that a stack of two or more cages of another design
///    resembles (cages touching face to face along one axis, each contact between compatible
///    faces by a 2D Eq. 1; the stack's faces against Q's across each of Q's axes, two in-plane
///    turns: the 3 x 3 x 2 ways of Fig. 7; the merged box against Q by Eq. 1 above `sigma`) is
///    cut into one piece per stacked cage and each piece matched as in step 3; a cut whose
///    pieces cannot all be matched is undone. Beyond the paper: stacks of up to
///    `max_split_pieces` cages (a piece is cut again: recursive split), and with
///    `partial_splits` a stack covering only part of Q, the rest staying a piece of its own,
///    kept when that improves Eq. 2 without adding a common part. Also beyond the paper, guided
///    splits: Q is cut into pieces sized by two or more cages of another design that need not
///    touch (each with Q's cross-section, their lengths adding up to Q's), Q first resized to
///    their summed length when alpha allows; a Q already corresponded is cut with its whole
///    class alike, and Q's symmetry partners are cut alike (mirrored) and their pieces matched
///    with the most similar cages that accept them. This recovers boards the mesh union fused.
///    A shrinking cage lets the neighbours standing on the strip it gives up slide beside it
///    (giving up the flush planes of the contact it remakes). And with `remainder_splits` (the
///    default; beyond the paper, which cut BED's large panel by hand): an unmatched cage at
///    least twice as long as a cage of another design with exactly its cross-section has that
///    length cut off and matched, the rest staying a piece that later steps may match or cut
///    again (recursive splitting), kept when Eq. 2 improves without adding a common part.
///    Then back to step 3 until nothing changes.
/// The `keep` runs with the best Eq. 2 objective (weights `weights`), distinct from each other,
/// are kept (equal objectives: the run whose corresponded cages lie most alike in their designs
/// first, then the lower run index) and post-processed: poses chosen and nearby joint locations
/// merged by moving cages slightly (`merge_joints`), and a connector proposed for every
/// parts-graph edge in no 3- or 4-cycle (`extra_parts`; inserted with `insert_extra_parts`).
///
/// Every cage left with a part of its own is reported with its reason (rif::UnmatchedReason)
/// in the artifact and as a warning. Designs listed in one `together` group (assembled at the
/// same time) never share a part.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/semantics.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::decomposers {

/// The stage `decomposers.bipartite` (see the file comment). Needs "cages", provides
/// "decomposition".
class BipartiteDecomposer : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// Largest relative volume change of a cage, 1 - IoU with its reference (paper: 0.2).
    double alpha = 0.2;
    /// A pair of cages is a candidate when its Eq. 1 score exceeds this (paper: 0.8 to 0.95).
    double sigma = 0.85;
    /// Relative raise of the score of pairs near each other once their designs are aligned
    /// (step 1; paper: 50%).
    double beta = 0.5;
    /// Percent of the partner scores added to a pair for each common partner in a third design
    /// (step 2; paper: 5).
    double gamma = 5.0;
    /// The weights w1, w2, w3 of Eq. 2 (reuse, number of parts, resizing; paper: 1, 0.5, 0.3).
    std::vector<double> weights = {1.0, 0.5, 0.3};
    /// Number of randomized runs of steps 1 to 4.
    std::size_t runs = 32;
    /// Number of best (distinct) decompositions kept: the best, and the rest as alternatives
    /// (at most `runs`; fewer when fewer runs differ).
    std::size_t keep = 10;
    /// Pairs are "nearby" after step 1's alignment when their centroids are within this
    /// fraction of the larger design's largest extent (paper: 10%).
    double neighbourhood = 0.1;
    /// Largest translation of any cage, in total over the whole decomposition, as a fraction of
    /// its design's largest extent ("slightly translate adjacent cages").
    double max_move = 0.1;
    /// Step 4 (splits) on or off.
    bool split = true;
    /// Most pieces a cage may be cut into: 2 is the paper's single cut, more cuts pieces again.
    int max_split_pieces = 3;
    /// Also try splits that leave part of the cage as a piece of its own (beyond the paper);
    /// such a split is kept only when Eq. 2 improves without adding a common part.
    bool partial_splits = false;
    /// Also cut a length off an unmatched cage at least twice as long as a cage of another
    /// design whose cross-section it has exactly, matching the piece with that cage and leaving
    /// the rest a piece of its own, which may be cut again (recursive splitting of a large
    /// panel, which the paper did by hand for BED); kept only when Eq. 2 improves without adding
    /// a common part (beyond the paper).
    bool remainder_splits = true;
    /// Refuse any resize or move (of step 3, of a split, of post-processing) that takes faces off
    /// a plane they share in the input: an alignment of cages apart or the flush faces of a
    /// contact (paper Fig. 5 (c), step 3: "enforce the contact and alignment constraints"); a
    /// cage left unmatched for it is reported as breaks_alignment. False: alignments are kept
    /// only where the edit can, an edit losing one is merely dearer.
    bool keep_alignments = true;
    /// Candidates are drawn with probability proportional to score^selection_power (1: the
    /// paper's proportional draw; larger: greedier).
    double selection_power = 1.0;
    /// Cages standing on the floor (the design's lowest z) must stay on it.
    bool keep_floor = true;
    /// Post-processing: choose poses and move cages slightly to merge nearby joint locations.
    bool merge_joints = true;
    /// Two contact patches on one face of a part are one joint location when they overlap by
    /// at least this fraction of their union.
    double joint_merge_iou = 0.5;
    /// Patches whose centres are within this fraction of the part's largest side may be brought
    /// together by moving a cage.
    double joint_merge_distance = 0.1;
    /// Post-processing: propose a connector for every parts-graph edge in no 3- or 4-cycle.
    bool extra_parts = true;
    /// Insert the proposed connectors as extra parts.
    bool insert_extra_parts = false;
    /// In mm: mirrored boxes and co-planar faces this close count as symmetric / aligned when
    /// the stage computes the semantics itself. 0: exact.
    double semantics_tolerance = 0.0;
    /// Groups of designs assembled at the same time, which therefore cannot share a part: each
    /// entry names the designs of one group, separated by spaces or commas (e.g. the paper's
    /// "table chair_1 chair_2", whose parts the bookshelf reuses).
    std::vector<std::string> together;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit BipartiteDecomposer(Options options);

  /// Co-decomposes the designs of the "cages" artifact and puts the "decomposition". Warns
  /// (ctx.warn) for every unmatched cage of the best decomposition, and when there are fewer
  /// than two designs.
  void run(pipeline::Context& ctx) override;
  /// {"cages"}.
  std::vector<std::string> needs() const override;
  /// {"decomposition"}.
  std::vector<std::string> provides() const override;
  /// Checks what the schema cannot: `weights` has three entries, every name in `together` is a
  /// design of the experiment.
  void validate(const pipeline::ValidationContext& check) const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// The whole co-decomposition without a pipeline (what the stage runs; for tests and the
/// benchmark): `runs` randomized runs from `seed` on `threads` worker threads (0: all), the best
/// `keep` distinct ones post-processed. `semantics` must hold one entry per design of `cages`,
/// in order. Warnings (unmatched cages of the best result) are appended to `warnings` when given;
/// `on_run_done`, when given, is called (from the worker threads) as each run ends.
/// The result is the same for any number of threads. Throws std::invalid_argument for a name in
/// `together` that is not a design of `cages`, and std::logic_error (a bug) when a kept result
/// fails rif::check_decomposition.
Decomposition decompose(const CageSet& cages, const SemanticsSet& semantics,
                        const BipartiteDecomposer::Options& options, std::uint64_t seed, int threads,
                        std::vector<std::string>* warnings = nullptr,
                        const std::function<void()>& on_run_done = {});

/// The same, computing the semantics with the options' semantics_tolerance.
Decomposition decompose(const CageSet& cages, const BipartiteDecomposer::Options& options, std::uint64_t seed,
                        int threads, std::vector<std::string>* warnings = nullptr,
                        const std::function<void()>& on_run_done = {});

}  // namespace rif::plugins::decomposers
