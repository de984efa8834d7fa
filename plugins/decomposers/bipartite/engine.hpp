#pragma once
/// @file The inside of decomposers.bipartite (internal to the plugin, exposed for its tests and
/// the benchmark): the state of one randomized co-decomposition run, the cage editing that keeps
/// contacts (resize with neighbours moved), steps 1 to 4 of the paper's iterative method, and
/// the post-processing. bipartite.hpp is the public face; this header may change freely.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/vec.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/semantics.hpp"

namespace rif::plugins::decomposers::engine {

/// The two axes across axis `ax` (0, 1, 2), in increasing order: a cage's cross-section there.
constexpr std::pair<int, int> cross_axes(int ax) { return {ax == 0 ? 1 : 0, ax == 2 ? 1 : 2}; }

/// The tuning of one co-decomposition (the stage's options, resolved).
struct Params {
  /// Largest relative volume change of a cage (paper: alpha = 0.2).
  double alpha = 0.2;
  /// Eq. 1 score a pair must exceed to be a candidate (paper: 0.8 to 0.95).
  double sigma = 0.85;
  /// Relative score raise of pairs near each other once two designs are aligned (step 1).
  double beta = 0.5;
  /// Percent of the partner scores added for a common partner in a third design (step 2).
  double gamma = 5.0;
  /// Eq. 2 weights.
  double w1 = 1.0;
  /// See w1.
  double w2 = 0.5;
  /// See w1.
  double w3 = 0.3;
  /// "Nearby" after alignment: centroids within this fraction of the larger design size.
  double neighbourhood = 0.1;
  /// Largest translation of a cage, as a fraction of its design's largest extent.
  double max_move = 0.1;
  /// Step 4 on or off.
  bool split = true;
  /// Most pieces one cage may be cut into (2: the paper's single cut; more: recursive cuts).
  int max_split_pieces = 3;
  /// Splits that leave part of the cage as a piece of its own (kept when Eq. 2 improves).
  bool partial_splits = false;
  /// Remainder splits: a length cut off an unmatched cage at least twice as long as a cage of
  /// another design with exactly its cross-section, the rest a piece of its own (kept when Eq. 2
  /// improves without adding a common part).
  bool remainder_splits = true;
  /// An edit that takes faces off a plane they share in the input (an alignment or a flush
  /// contact) is refused; when false it is only dearer than one that keeps them.
  bool keep_alignments = true;
  /// Candidates are drawn with probability proportional to score^selection_power.
  double selection_power = 1.0;
  /// Cages standing on the floor (lowest z of the design) must stay on it.
  bool keep_floor = true;
  /// Post-processing: merge joint locations by moving cages, choose poses.
  bool merge_joints = true;
  /// Patches overlapping by at least this IoU are one joint location.
  double joint_merge_iou = 0.5;
  /// Patches whose centres are within this fraction of the part's largest side may be brought
  /// together by moving a cage.
  double joint_merge_distance = 0.1;
  /// Propose a connector for every parts-graph edge in no 3- or 4-cycle.
  bool propose_extra_parts = true;
  /// And insert the proposed connectors.
  bool insert_extra_parts = false;
  /// Groups of designs (indices) assembled at the same time: no part may serve two designs of
  /// one group.
  std::vector<std::vector<int>> together;
};

/// Why an attempt failed (for the report of unmatched cages), weakest first: a piece keeps the
/// strongest failure it met.
enum class FailKind : std::uint8_t {
  /// Nothing failed.
  None,
  /// The partner's class already has a cage of this design (or of one assembled with it).
  PartnersTaken,
  /// A split into a stack of another design's cages could not be matched piece by piece.
  DifferentSubstructure,
  /// Every common size would change some cage by more than alpha.
  ResizeTooLarge,
  /// Every resize would overlap, lose a contact, leave the floor or move a cage too far.
  BreaksSemantics,
  /// A resize would keep the contacts but take faces off a plane they share in the input
  /// (Params::keep_alignments).
  BreaksAlignment,
};

/// One cage of a design during a run: an input cage, a piece of a split, or an extra part.
struct Piece {
  /// The current box.
  Box box;
  /// What resizing is measured against (moves along with the piece).
  Box ref;
  /// The box when it was split (for the pair graphs).
  Box at_split;
  /// The input cage it comes from; -1 for an extra part.
  int origin = -1;
  /// The piece it was cut from; -1 for an input cage.
  int parent = -1;
  /// The lower piece after a cut; -1 while whole.
  int lower = -1;
  /// The upper piece after a cut.
  int upper = -1;
  /// The cut's axis (-1 while whole).
  int split_axis = -1;
  /// The cut plane's coordinate.
  Length split_at = 0;
  /// Its correspondence class (index into RunState::classes); always valid for alive pieces.
  int cls = -1;
  /// Its symmetry group (index into the design's semantics groups); -1 when in none or after a
  /// cut of it.
  int group = -1;
  /// False once split.
  bool alive = true;
  /// An extra connector part.
  bool extra = false;
  /// Total translation.
  Vec3i moved;
};

/// A face of a piece: the piece and the face's outward normal.
struct PieceFace {
  /// The piece.
  int piece = -1;
  /// The face's outward normal.
  Direction normal = Direction::PosX;
};

/// Faces that should stay on one plane: an alignment or a flush contact of the input (kept
/// when Params::keep_alignments), or the faces of two pieces cut from one board (kept where
/// an edit can).
struct PlaneGroup {
  /// The faces' outward normal.
  Direction normal = Direction::PosX;
  /// The pieces (alive ones are checked).
  std::vector<int> pieces;
  /// From the input's semantics (an alignment or a flush contact), not from a cut.
  bool input = false;
  /// The flush plane of one contact (two pieces touching), not an alignment of cages apart.
  bool flush = false;

  /// The coordinate of the group's face of `piece` (its box, or `box` in its place); nullopt
  /// for a dead piece.
  std::optional<Length> face_at(const Piece& piece, const Box* box = nullptr) const;
  /// Whether the alive members of `all` in the group have their faces on one plane (with
  /// `boxes`, indexed like `all`, in place of the pieces' own boxes), not counting the faces in
  /// `ignored` when given.
  bool coplanar(const std::vector<Piece>& all, const std::vector<Box>* boxes = nullptr,
                const std::vector<PieceFace>* ignored = nullptr) const;
};

/// A face contact of a piece, as seen from it.
struct Touch {
  /// The other piece.
  int other = -1;
  /// The contact normal from this piece to the other.
  Direction normal = Direction::PosX;
};

/// A design during a run.
struct DesignState {
  /// The pieces; indices 0 .. input-1 are the input cages, later ones pieces and extra parts.
  std::vector<Piece> pieces;
  /// Piece pairs that must stay in face contact.
  std::vector<std::pair<int, int>> required;
  /// Faces that should stay co-planar.
  std::vector<PlaneGroup> planes;
  /// The current face contacts of every piece, piece after piece (see touches()): one flat list,
  /// so that copying a design (a snapshot per split attempt) allocates once for all of them.
  std::vector<Touch> touch_list;
  /// Piece p's contacts are touch_list[touch_start[p] .. touch_start[p + 1]).
  std::vector<std::size_t> touch_start;
  /// Names everything an edit of the design reads as it stands: the members above, and how
  /// many members the classes of its pieces have. Every change of them gives a revision never
  /// given before in the run (mark_changed), and undoing changes brings back the revision before
  /// them (restore), so that what was worked out for a revision holds whenever the design has
  /// it (ResizeMemo).
  std::uint64_t revision = 0;

  /// Piece p's current face contacts (none for a dead piece), in the order of the other pieces.
  std::span<const Touch> touches(int p) const {
    const std::size_t i = static_cast<std::size_t>(p);
    return {touch_list.data() + touch_start[i], touch_list.data() + touch_start[i + 1]};
  }
  /// Recomputes the contacts from the boxes.
  void refresh_touches();
  /// The alive pieces, in index order.
  std::vector<int> alive() const;
};

/// A member of a correspondence class: axis ax of the piece's world extent is axis perm[ax] of
/// the class's canonical size.
struct Member {
  /// The design.
  int design = -1;
  /// The piece.
  int piece = -1;
  /// See the struct comment.
  std::array<int, 3> perm{0, 1, 2};
};

/// Cages of different designs that are, or will be, the same common part.
struct PartClass {
  /// The canonical size.
  Vec3i size;
  /// One member per design at most.
  std::vector<Member> members;
  /// Bit d set when design d has a member.
  std::uint64_t designs = 0;
  /// False once merged into another class or its only piece was split.
  bool alive = true;
};

/// The strongest failure seen for a piece.
struct Failure {
  /// What.
  FailKind kind = FailKind::None;
  /// The partner design (-1 when none).
  int design = -1;
  /// The partner piece.
  int piece = -1;
  /// A number for the message: the resize needed, or a split's score.
  double value = 0.0;
  /// For BreaksAlignment: the design whose plane group would break, and the group (index into
  /// its DesignState::planes); -1 otherwise.
  int plane_design = -1;
  /// See plane_design.
  int plane = -1;
};

/// How design j is laid over design i after step 1: p_i = Rz^turns (p_j - cb) + ca.
struct PairAlignment {
  /// Whether step 1 found a seed pair.
  bool valid = false;
  /// Quarter turns about z.
  int turns = 0;
  /// Centroid of the seed cage in design i.
  std::array<double, 3> ca{0, 0, 0};
  /// Centroid of the seed cage in design j.
  std::array<double, 3> cb{0, 0, 0};
};

/// The connector proposed for a weak parts-graph edge (piece indices of the run state).
struct Proposal {
  /// One piece of the edge.
  int a = -1;
  /// The other.
  int b = -1;
  /// The connector box (empty when there was no room).
  Box box;
  /// Whether it was inserted, as piece `piece`.
  bool inserted = false;
  /// See inserted.
  int piece = -1;
};

/// Everything one run changes.
struct RunState {
  /// One per design.
  std::vector<DesignState> designs;
  /// The correspondence classes.
  std::vector<PartClass> classes;
  /// failures[d][p]: the strongest failure of piece p of design d.
  std::vector<std::vector<Failure>> failures;
  /// Pairs whose correspondence failed (never tried again in the run).
  std::vector<std::uint64_t> failed_pairs;
  /// Split candidates that failed.
  std::vector<std::vector<int>> failed_splits;
  /// alignments[i * N + j] for i < j.
  std::vector<PairAlignment> alignments;
  /// Per design, the split records in order (parent piece, in order of cutting).
  std::vector<std::vector<int>> split_order;
  /// Per design, the connectors proposed by post-processing.
  std::vector<std::vector<Proposal>> proposals;
  /// The last design revision given in the run (DesignState::revision).
  std::uint64_t revisions_given = 0;
};

/// Gives design `design` of `state` a fresh revision: to be called on every change of what an
/// edit of it reads (DesignState::revision).
void mark_changed(RunState& state, int design);

/// mark_changed for every design with a member in class `cls` (whose membership changes).
void mark_members_changed(RunState& state, int cls);

/// Sets `state` back to `snapshot`, a copy of it taken earlier in the same run (the design
/// revisions with it), keeping the count of revisions given so that later changes still get
/// fresh ones. Assigning into the existing state reuses its buffers.
void restore(RunState& state, const RunState& snapshot);

/// The read-only description of a co-decomposition problem, shared by all runs.
class Problem {
 public:
  /// Builds it; `semantics` must be computed from `cages` (one per design, same order).
  Problem(const CageSet& cages, const SemanticsSet& semantics, Params params);

  /// The parameters.
  const Params& params() const { return params_; }
  /// The input.
  const CageSet& cages() const { return *cages_; }
  /// The number of designs.
  int design_count() const { return static_cast<int>(cages_->designs.size()); }
  /// The state every run starts from.
  const RunState& initial() const { return initial_; }
  /// The axes (bit mask) the symmetry mapping input cage a onto b flips; 0xFF when none does.
  std::uint8_t flip(int design, int a, int b) const;
  /// The design's floor (lowest z of its input).
  Length floor(int design) const { return floors_[static_cast<std::size_t>(design)]; }
  /// Largest translation allowed in the design (micrometres).
  Length max_move(int design) const { return max_moves_[static_cast<std::size_t>(design)]; }
  /// The design's largest input extent.
  Length extent(int design) const { return extents_[static_cast<std::size_t>(design)]; }
  /// The step-1 seed pairs (input cage of i, input cage of j; i < j) whose alignment of the two
  /// designs is within 10% of the best seed's (nearest-centroid cost), for draws that avoid
  /// seeds laying the designs over each other badly (a left board taken for a right one).
  const std::vector<std::pair<int, int>>& good_seeds(int i, int j) const {
    return good_seeds_[static_cast<std::size_t>(i * design_count() + j)];
  }
  /// Whether classes used by the designs in masks `a` and `b` may not merge: they share a
  /// design, or two of their designs are assembled together (Params::together).
  bool conflict(std::uint64_t a, std::uint64_t b) const {
    if (!grouped_) return (a & b) != 0;
    std::uint64_t wide = 0;
    for (std::size_t d = 0; d < group_masks_.size(); ++d) {
      if ((a >> d) & 1u) wide |= group_masks_[d];
    }
    return (wide & b) != 0;
  }

 private:
  const CageSet* cages_;
  Params params_;
  RunState initial_;
  std::vector<std::vector<std::uint8_t>> flips_;
  std::vector<std::size_t> input_counts_;
  std::vector<Length> floors_;
  std::vector<Length> max_moves_;
  std::vector<Length> extents_;
  std::vector<std::uint64_t> group_masks_;
  std::vector<std::vector<std::pair<int, int>>> good_seeds_;
  bool grouped_ = false;
};

/// The outcome of a run.
struct RunResult {
  /// The final state.
  RunState state;
  /// Eq. 2 and its terms.
  double objective = 0.0;
  /// See objective.
  double c1 = 0.0;
  /// See objective.
  double c2 = 0.0;
  /// See objective.
  double c3 = 0.0;
  /// See Terms::spread.
  double spread = 0.0;
  /// The run's index.
  std::size_t run = 0;
};

/// Four seed words generating exactly what std::seed_seq built from them generates (the
/// standard fixes the algorithm), with the indices kept by wrapping around instead of by the
/// divisions of the usual implementation, which are most of the time of seeding std::mt19937_64.
/// Usable wherever the standard engines take a seed sequence.
class SeedSequence {
 public:
  /// What generate() writes.
  using result_type = std::uint32_t;
  /// From the words, in the order std::seed_seq would take them.
  explicit SeedSequence(const std::array<std::uint32_t, 4>& words) : words_(words) {}
  /// Fills [begin, end) as std::seed_seq::generate does.
  template <class It>
  void generate(It begin, It end) const {
    const std::size_t n = static_cast<std::size_t>(end - begin);
    if (n == 0) return;
    std::fill(begin, end, result_type{0x8b8b8b8bu});
    const std::size_t s = words_.size();
    const std::size_t t = n >= 623 ? 11 : n >= 68 ? 7 : n >= 39 ? 5 : n >= 7 ? 3 : (n - 1) / 2;
    const std::size_t p = (n - t) / 2;
    const std::size_t q = p + t;
    const std::size_t m = std::max(s + 1, n);
    const auto mix = [](result_type x) { return static_cast<result_type>(x ^ (x >> 27)); };
    // k mod n, (k + p) mod n, (k + q) mod n and (k - 1) mod n, stepped along with k.
    std::size_t kn = 0;
    std::size_t kp = p % n;
    std::size_t kq = q % n;
    std::size_t before = n - 1;
    const auto step = [n](std::size_t& i) { i = i + 1 == n ? 0 : i + 1; };
    for (std::size_t k = 0; k < m; ++k) {
      const result_type r1 =
          static_cast<result_type>(1664525u * mix(static_cast<result_type>(begin[kn] ^ begin[kp] ^ begin[before])));
      const result_type add = k == 0 ? static_cast<result_type>(s)
                                     : static_cast<result_type>(kn + (k <= s ? words_[k - 1] : 0u));
      const result_type r2 = static_cast<result_type>(r1 + add);
      begin[kp] = static_cast<result_type>(begin[kp] + r1);
      begin[kq] = static_cast<result_type>(begin[kq] + r2);
      begin[kn] = r2;
      before = kn;
      step(kn);
      step(kp);
      step(kq);
    }
    for (std::size_t k = m; k < m + n; ++k) {
      const result_type r3 = static_cast<result_type>(
          1566083941u * mix(static_cast<result_type>(begin[kn] + begin[kp] + begin[before])));
      const result_type r4 = static_cast<result_type>(r3 - kn);
      begin[kp] = static_cast<result_type>(begin[kp] ^ r3);
      begin[kq] = static_cast<result_type>(begin[kq] ^ r4);
      begin[kn] = r4;
      before = kn;
      step(kn);
      step(kp);
      step(kq);
    }
  }
  /// The number of words.
  std::size_t size() const { return words_.size(); }
  /// Copies the words to `out`.
  template <class Out>
  void param(Out out) const {
    std::copy(words_.begin(), words_.end(), out);
  }

 private:
  std::array<std::uint32_t, 4> words_;
};

/// A deterministic random source: std::mt19937_64 plus draws whose algorithm is fixed here
/// (the standard's distributions are not the same across libraries).
class Random {
 public:
  /// Seeded from two words (the stage's base seed and the run index) as through std::seed_seq
  /// (by SeedSequence, which generates the same).
  Random(std::uint64_t base, std::uint64_t run);
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [0, n) (n > 0).
  std::size_t below(std::size_t n);
  /// An index drawn with probability proportional to weights[i] (all >= 0, some > 0).
  std::size_t weighted(const std::vector<double>& weights);

 private:
  std::mt19937_64 engine_;
};

/// One complete randomized run (steps 1 to 4 until nothing changes). Deterministic given the
/// seeds.
RunResult run(const Problem& problem, std::uint64_t base_seed, std::size_t run_index);

/// Eq. 2 and its terms.
struct Terms {
  /// Eq. 2.
  double objective = 0.0;
  /// Sum over pairs of |E_ij|.
  double c1 = 0.0;
  /// Sum over pairs of |S_i| + |S_j| - |E_ij|.
  double c2 = 0.0;
  /// Sum over designs of C3.
  double c3 = 0.0;
  /// The number of common parts (alive classes).
  std::size_t parts = 0;
  /// Not part of Eq. 2: per pair of designs, the summed distance between corresponded cages
  /// with the designs' centres laid on each other (best of four quarter turns about z), over
  /// the pair's larger extent. Breaks ties between runs of equal objective in favour of the
  /// geometrically consistent one.
  double spread = 0.0;
};

/// Eq. 2 and its terms for a state (extra parts do not count in the cage numbers).
Terms terms(const Problem& problem, const RunState& state);

/// Sets the result's objective and terms from its state.
void evaluate(const Problem& problem, RunResult& result);

/// C3 of Eq. 2 for one design: per input cage, vol(pieces ∩ references) / vol(pieces ∪
/// references), summed over the input cages (extra parts do not count).
double design_c3(const Problem& problem, const RunState& state, int design);

/// A canonical signature of a state's decomposition (for keeping distinct results only).
std::vector<Length> signature(const RunState& state);

/// Post-processing on a final state: moves cages to merge nearby joint locations (when
/// merge_joints), and proposes (and inserts, when insert_extra_parts) connectors for parts-graph
/// edges in no 3- or 4-cycle.
void postprocess(const Problem& problem, RunState& state);

/// The artifact for a post-processed state (poses chosen to merge joint locations, pair graphs,
/// parts-graphs, unmatched cages with reasons, numbers).
Decomposition build(const Problem& problem, const RunResult& result);

/// One edit of a design: resized or moved pieces with their new boxes.
struct Edit {
  /// Every piece whose box changes, with its new box.
  std::vector<std::pair<int, Box>> boxes;
  /// L1 length of all translations plus a penalty per alignment broken.
  double cost = 0.0;
  /// Why it is impossible (None when possible).
  FailKind fail = FailKind::None;
  /// For BreaksAlignment: the first input plane group (index into DesignState::planes) the edit
  /// would break; -1 otherwise.
  int broken_plane = -1;
};

/// The pieces `changes` given new boxes (a piece keeping its size is moved, one changing size
/// is resized), with every other piece moved as needed to keep the required contacts: a piece
/// touching a moving face is pushed or pulled with it, and (when `follow_flush`) a piece flush
/// with a moving face follows it. Checks: no overlap, required contacts kept, cages on the floor
/// stay there, translations within max_move, resized pieces within alpha of their reference,
/// and (when keep_alignments) every input plane group that is co-planar before stays so.
/// With `remade` (the caller is remaking the contacts between the pieces it gives), two pieces
/// both in `changes` may move apart (a contact between them is then only checked when it is a
/// required one), the flush planes of a contact between two of them are not kept, and neither
/// are the input planes of the faces listed in `remade`.
Edit propose_edit(const Problem& problem, const DesignState& design, int design_index,
                  const std::vector<std::pair<int, Box>>& changes, bool follow_flush,
                  const std::vector<PieceFace>* remade = nullptr);

/// Resizes `piece` to `size` (and its symmetry partners with it, mirrored, and with
/// keep_alignments its aligned twins alike: see the .cpp), trying every anchoring of the
/// changed sides and keeping the cheapest valid edit.
Edit resize_edit(const Problem& problem, const RunState& state, int design_index, int piece, const Vec3i& size);

/// resize_edit's outcomes for the states of one run, by design revision (DesignState::revision):
/// the same resize asked again of a design with the same revision (another candidate pair
/// wanting it, a change made elsewhere in between, a split undone) is answered without working
/// it out again.
class ResizeMemo {
 public:
  /// resize_edit(problem, state, design_index, piece, size), remembered.
  const Edit& resize(const Problem& problem, const RunState& state, int design_index, int piece, const Vec3i& size);

 private:
  struct Key {
    std::uint64_t revision;
    int design;
    int piece;
    Vec3i size;
    auto operator<=>(const Key&) const = default;
  };
  std::map<Key, Edit> edits_;
};

/// Applies an edit (boxes, references of moved pieces, moves, singleton class sizes, touches).
void commit(RunState& state, int design_index, const Edit& edit);

/// Splits piece `p` of design `d` at world coordinate `at` across `axis`; returns the pieces.
std::pair<int, int> split_piece(RunState& state, int d, int p, int axis, Length at);

/// Forms the correspondence (d1, p1) - (d2, p2) as step 3 does (resizing with the least change,
/// the classes of both together). Records failures. True on success. With `memo`, the resizes
/// are looked up there first.
bool form(const Problem& problem, RunState& state, int d1, int p1, int d2, int p2, ResizeMemo* memo = nullptr);

}  // namespace rif::plugins::decomposers::engine
