#pragma once
/// @file The artifact "decomposition": the result of co-decomposing several designs (paper
/// section 4; DESIGN.md section 1, the arrow from co-decomposition to the half-joint graph).
///
/// After co-decomposition every design is a set of (possibly resized, moved or split) cages, and
/// every cage is filled by one *common part*: a box of fixed size that is reused, in some pose,
/// by the designs that share it. Two cages of different designs filled by the same part are a
/// correspondence (an edge of the dynamic bipartite graph of their pair of designs, Fig. 6); a
/// part filled by one cage only is the cage's own part and the cage is *unmatched* (the report
/// says why: Fig. 19's failure cases).
///
/// ```cpp
/// const rif::Decomposition& d = ctx.get<rif::Decomposition>();
/// std::cout << d.parts.size() << " common parts, objective " << d.stats.objective << "\n";
/// for (const rif::DecomposedDesign& design : d.designs)
///   for (const rif::DecomposedCage& c : design.cages)
///     std::cout << design.design << " " << c.label << " -> " << d.part(c.part).name << "\n";
/// // every problem with the invariants (exact parts, resize <= alpha, contacts kept, no overlap)
/// for (const std::string& p : rif::check_decomposition(d, ctx.get<rif::CageSet>(), 0.2)) ...
/// ```
///
/// Lengths are integer micrometres, boxes in each design's world frame unless a field says
/// "local" (a part's own frame, in which the part occupies [0, size]).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/direction.hpp"
#include "rif/geometry/rotation.hpp"
#include "rif/geometry/vec.hpp"
#include "rif/graph/correspondence_graph.hpp"
#include "rif/graph/parts_graph.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/ids.hpp"
#include "rif/model/semantics.hpp"

namespace rif {

/// One place on a common part where a joint connects it to a neighbour, in one or several
/// designs (the post-processing step "simplify connections" merges connections that fall on the
/// same place of the part, paper section 4 and Fig. 8(b, c)): the future half joint.
struct JointLocation {
  /// One connection that uses this place.
  struct Use {
    /// The design (index into Decomposition::designs).
    DesignId design;
    /// The cage of that design filled by the part.
    CageId cage;
    /// The neighbouring cage it touches there.
    CageId neighbour;
    /// The part that fills the neighbouring cage.
    PartId neighbour_part;
    /// The contact patch in the part's local frame (flat along the face's axis).
    Box region;
  };
  /// The face of the part (local frame) the connections are on: the outward normal.
  Direction face = Direction::PosX;
  /// The smallest local box holding every use's patch (flat along the face's axis).
  Box region;
  /// The connections, ordered by design, then cage.
  std::vector<Use> uses;
};

/// A common part: one physical board, reused by the designs listed.
struct DecompositionPart {
  /// Its id: its index in Decomposition::parts.
  PartId id;
  /// "P1", "P2", ...: numbered in the order of first use (design order, then cage order).
  std::string name;
  /// Its extent in its own frame (it occupies [0, size]): the extent of its cage in the first
  /// design that uses it, so that its pose there is a pure translation.
  Vec3i size;
  /// The designs that use it (indices into Decomposition::designs), increasing; each uses it
  /// exactly once.
  std::vector<DesignId> designs;
  /// True for a connector part added by post-processing (option insert_extra_parts) to put an
  /// edge of a parts-graph into a 3-cycle.
  bool extra = false;
  /// True for a tileable part (rif/model/cupboard.hpp): a design may place it several times,
  /// and its instances may touch each other (recursive connections). `designs` then lists each
  /// design once, however many instances it has.
  bool tileable = false;
  /// The merged joint locations on the part (post-processing), ordered by face then region.
  std::vector<JointLocation> joints;
};

/// One cage of a decomposed design and the part that fills it.
struct DecomposedCage {
  /// Its index in DecomposedDesign::cages.
  CageId id;
  /// Its name: the input cage's label; a piece of a split gets ".a" (lower piece) or ".b" (upper
  /// piece) appended per split ("back.b.a"); an extra part is named "extra.<a>.<b>".
  std::string label;
  /// The final box (world frame of the design).
  Box box;
  /// The input cage it is, or was split from (an id of the CageSet's design); invalid for an
  /// extra part.
  CageId origin;
  /// What the cage is measured against for resizing: the input box, or for a piece of a split
  /// the part of its parent's reference on its side of the cut; moved along with every
  /// translation of the cage, so that only resizing counts. Empty (min == max) when the piece
  /// lies outside its parent's reference.
  Box reference;
  /// The common part that fills it.
  PartId part;
  /// The chosen pose T_{k,i} of the part in this design: pose.apply({{0,0,0}, part size}) == box.
  Transform pose;
  /// Every rotation R of the 24 that maps the part's size onto the cage's extent (the candidate
  /// poses of the paper's section 5; 4 for a board with three different sides, 8 with two equal
  /// sides, 24 for a cube), in Rotation::all() order. `pose.rotation` is one of them.
  std::vector<Rotation> candidate_poses;
  /// The relative volume change against the reference: 1 - vol(box ∩ ref) / vol(box ∪ ref)
  /// (0: not resized). At most the decomposer's alpha.
  double resize = 0.0;
  /// The total translation applied to the cage (moving neighbours to keep contacts, merging
  /// joint locations).
  Vec3i moved;
  /// True for an extra connector part added by post-processing.
  bool extra = false;
};

/// One cut made by a split (paper step 4; recursive when a piece is cut again).
struct CageSplit {
  /// The label of the cage that was cut (an input label or a piece's label).
  std::string cage;
  /// The axis (0 x, 1 y, 2 z) the cut is across.
  int axis = 0;
  /// Where the cut plane was, on that axis, when it was made (world frame).
  Length at = 0;
  /// The labels of the two pieces (lower first); they may have been cut again.
  std::string lower;
  /// See lower.
  std::string upper;
};

/// An edge of a parts-graph that lies in no 3- or 4-cycle and the extra part proposed for it
/// (paper section 4, "Facilitate interlocking", Fig. 8(d, e)).
struct ExtraPartProposal {
  /// One cage of the edge (an id of DecomposedDesign::cages).
  CageId a;
  /// The other cage of the edge.
  CageId b;
  /// The proposed connector box, touching both a and b and overlapping nothing; empty
  /// (min == max) when no place was found.
  Box box;
  /// Whether it was inserted (option insert_extra_parts); it is then the cage `cage`.
  bool inserted = false;
  /// The inserted cage; invalid when not inserted.
  CageId cage;
  /// A sentence for the user, e.g. "edge seat - leg is in no 3- or 4-cycle: insert a 20 x 20 x
  /// 20 mm connector at [[...]] mm".
  std::string message;
};

/// One design after co-decomposition.
struct DecomposedDesign {
  /// The design's name (as in the CageSet).
  std::string design;
  /// Its cages: first every piece that came from an input cage, ordered by input cage and then
  /// by split order, then extra parts.
  std::vector<DecomposedCage> cages;
  /// The splits made, in the order they were made.
  std::vector<CageSplit> splits;
  /// The parts-graph (paper Fig. 9(b)): a node per cage (same ids as `cages`, with its part
  /// set), an edge per face contact.
  PartsGraph parts_graph;
  /// The parts-graph edges in no 3- or 4-cycle after post-processing (with inserted extra
  /// parts), sorted by (a, b).
  std::vector<PartsGraphEdge> weak_edges;
  /// Contacts made without a joint (a board butting against another), as cage pairs (a, b)
  /// with a < b, sorted: no half joint serves them, and each of the two cages blocks the other
  /// only from pushing into it. Every other face contact is a joint. Empty for decompositions
  /// made by decomposers.* (a tiling rule may ask for them, rif/model/cupboard.hpp).
  std::vector<std::pair<CageId, CageId>> plain_contacts;
  /// True for a design made to certify a tiling (a certificate window of rif/model/cupboard.hpp)
  /// rather than asked for: planned and written out like the others, so that the claim can be
  /// checked, but no part is made for it (copies_needed leaves it out).
  bool certificate = false;
  /// The extra parts proposed (inserted or not), one per weak edge found before insertion.
  std::vector<ExtraPartProposal> extra_parts;
  /// The design's C3 of Eq. 2: per input cage, vol(pieces ∩ references) / vol(pieces ∪
  /// references), summed (the number of input cages when nothing was resized).
  double c3 = 0.0;
  /// The number of input cages.
  std::size_t input_cages = 0;
  /// Alignments and flush faces (paper Fig. 5(c)) of the input that are still co-planar.
  std::size_t alignments_kept = 0;
  /// Alignments and flush faces of the input, in total.
  std::size_t alignments_total = 0;

  /// The cage with this label, or nullptr.
  const DecomposedCage* find(std::string_view label) const;
  /// Makes `parts_graph` and `weak_edges` again from the cages as they are.
  void refresh_parts_graph();
  /// The number of distinct parts the design uses (= cages.size()).
  std::size_t parts_used() const { return cages.size(); }
};

/// Why a cage found no partner in any other design (paper Fig. 19 and the brief's failure
/// cases); every unmatched cage has one.
enum class UnmatchedReason {
  /// No cage of another design is similar enough (Eq. 1 score at most sigma), and no split
  /// fits: the local shapes have very different dimensions (Fig. 19 (a) vs (b)).
  SizeTooDifferent,
  /// A similar cage exists but making them equal would change a cage by more than alpha.
  ResizeTooLarge,
  /// Making them equal would break a contact, overlap a neighbour, lift a cage off the floor or
  /// move a neighbour too far: the surroundings differ (Fig. 19 (b) vs (c), different
  /// substructure).
  BreaksSemantics,
  /// A split into cages of another design was found but could not be carried out (the pieces
  /// could not all be matched): different substructure.
  DifferentSubstructure,
  /// Similar cages exist, but every one is already used by a correspondence this design (or
  /// the partner's part) cannot share.
  PartnersTaken,
  /// Making them equal would take faces off a plane they share in the input (an alignment or
  /// a flush contact, paper Fig. 5 (c)), and the decomposer keeps alignments.
  BreaksAlignment,
  /// There is no other design to match against.
  NoOtherDesign,
};

/// "size_too_different", "resize_too_large", "breaks_semantics", "different_substructure",
/// "partners_taken", "breaks_alignment", "no_other_design" (as written in decomposition.yaml).
std::string_view to_string(UnmatchedReason reason);

/// A cage that ended with a part of its own, and why.
struct UnmatchedCage {
  /// The design (index into Decomposition::designs).
  DesignId design;
  /// The cage (index into that design's cages).
  CageId cage;
  /// Its label.
  std::string label;
  /// Why.
  UnmatchedReason reason = UnmatchedReason::SizeTooDifferent;
  /// The most similar cage of another design (by Eq. 1), "" when there is none.
  std::string closest_design;
  /// Its label.
  std::string closest_cage;
  /// Its Eq. 1 similarity (0 when there is none).
  double closest_similarity = 0.0;
  /// A sentence for the user, naming the cage, the closest cage and the numbers.
  std::string message;
};

/// The dynamic bipartite graph of one pair of designs (paper Fig. 6): the input cages, the
/// history of their splits, and an edge (score 1) per correspondence between final cages.
///
/// Node boxes are the cages when they entered the graph: a split node's box is its cage when it
/// was cut, its children the two halves; later resizing and moves are not replayed (the final
/// boxes are in DecomposedDesign::cages, and the edges' rotations map the final left size onto
/// the final right size).
struct DesignPairGraph {
  /// The left design (index into Decomposition::designs); left < right.
  DesignId left;
  /// The right design.
  DesignId right;
  /// The graph.
  CorrespondenceGraph graph;
  /// The node of each final cage of the left design (indexed like its `cages`; extra parts
  /// have no node and get an invalid id).
  std::vector<CorrespondenceNodeId> left_nodes;
  /// The node of each final cage of the right design.
  std::vector<CorrespondenceNodeId> right_nodes;
};

/// The report numbers of a decomposition.
struct DecompositionStats {
  /// Eq. 2: sum over pairs i < j of [w1 C1 - w2 C2] + sum over designs of w3 C3, computed
  /// before extra parts are inserted.
  double objective = 0.0;
  /// The sum over pairs of C1 = |E_ij| (correspondences).
  double c1 = 0.0;
  /// The sum over pairs of C2 = |S_i| + |S_j| - |E_ij|.
  double c2 = 0.0;
  /// The sum over designs of C3.
  double c3 = 0.0;
  /// The number of common parts (#C of Table 1), extra parts included.
  std::size_t common_parts = 0;
  /// The number of correspondences: pairs of cages (of different designs) filled by one part.
  std::size_t correspondences = 0;
  /// The sum over all cages of DecomposedCage::resize.
  double total_resize = 0.0;
  /// The largest DecomposedCage::resize.
  double max_resize = 0.0;
  /// The number of splits made (over all designs).
  std::size_t splits = 0;
  /// The number of randomized runs made (option runs).
  std::size_t runs = 0;
  /// Which run (0-based) gave this decomposition.
  std::size_t run = 0;
  /// This decomposition's rank among the kept ones (0: the best).
  std::size_t rank = 0;
  /// The seed the runs were derived from (the run's root seed).
  std::uint64_t seed = 0;
  /// The wall-clock seconds the whole co-decomposition took (all runs and post-processing).
  double seconds = 0.0;
};

/// The artifact "decomposition": the best co-decomposition found, with the next best ones
/// (paper: "pick the best K decomposition results"). Provided by decomposers.*, read by the
/// half-joint graph, interlocking planners and exporters.decomposition.
struct Decomposition {
  /// The artifact name stages list in needs()/provides().
  static constexpr const char* kArtifact = "decomposition";

  /// The common parts, PartId i at index i.
  std::vector<DecompositionPart> parts;
  /// One entry per design, in the order of the CageSet (DesignId i at index i).
  std::vector<DecomposedDesign> designs;
  /// One graph per pair of designs (i < j), ordered by (i, j).
  std::vector<DesignPairGraph> pairs;
  /// The cages with a part of their own, ordered by design then cage.
  std::vector<UnmatchedCage> unmatched;
  /// The numbers.
  DecompositionStats stats;
  /// The next best decompositions (ranks 1 to K - 1), each complete; their own `alternatives`
  /// are empty.
  std::vector<Decomposition> alternatives;

  /// The design with this name, or nullptr.
  const DecomposedDesign* find(std::string_view design) const;
  /// The part with this id; throws std::out_of_range for an unknown id.
  const DecompositionPart& part(PartId id) const;
  /// The graph of designs (a, b) in either order, or nullptr.
  const DesignPairGraph* pair(DesignId a, DesignId b) const;
};

/// Eq. 1 of the paper for two box extents with centroids aligned: the largest
/// vol(B1 ∩ R(B2)) / vol(B1 ∪ R(B2)) over the six axis-to-axis orientations R. In (0, 1] for
/// proper extents; exactly 1 only for equal extents up to an axis permutation. When `perm` is
/// given it receives the best orientation: axis `ax` of `a` is compared with axis (*perm)[ax]
/// of `b` (the first best in lexicographic permutation order).
double cage_similarity(const Vec3i& a, const Vec3i& b, std::array<int, 3>* perm = nullptr);

/// 1 - vol(a ∩ b) / vol(a ∪ b) for two boxes as they are (not centred): the relative volume
/// change of DecomposedCage::resize. 1 when either is empty.
double relative_change(const Box& box, const Box& reference);

/// Everything wrong with `d` as a co-decomposition of `input`, empty when sound:
/// - each part's cages match it exactly: pose.apply(part box) equals the cage box, the pose's
///   rotation is among candidate_poses, and each design uses each part at most once (any
///   number of times for a tileable part);
/// - every cage is within `alpha` of its reference (resize recomputed from box and reference);
/// - no two cages of a design overlap;
/// - every contact of the input is kept: for each input contact (a, b) some piece of a touches
///   some piece of b face to face;
/// - ids, part lists and pair graphs are consistent (edges exactly between cages of one part).
/// Each problem is a sentence naming the design and cages.
std::vector<std::string> check_decomposition(const Decomposition& d, const CageSet& input, double alpha);

/// The alignments and flush planes of the input (paper Fig. 5 (c); `semantics` computed from
/// `input`, one entry per design in order) that `d` does not keep, one sentence each (empty
/// when every one is kept). A plane is kept when the input cages on it still have their faces
/// on one plane, a cut cage's face being the extreme face of the union of its pieces on the
/// plane's side. Planes whose input faces were not exactly co-planar (semantics computed with a
/// tolerance) are not judged; extra parts do not count. Independent of how the decomposer kept
/// them: for tests and checks of any decomposer.
std::vector<std::string> lost_alignments(const Decomposition& d, const CageSet& input, const SemanticsSet& semantics);

/// How many pieces of `part` must be made: the most cages any one design fills with it (a
/// design standing alone uses that many at once); certificate designs do not count.
std::size_t copies_needed(const Decomposition& d, PartId part);

/// The merged joint locations of every part given the cages' poses (the "simplify connections"
/// post-processing step): each face contact of a cage becomes a connection on its part's face
/// (local frame); connections of different designs on the same face whose patches overlap by at
/// least `merge_iou` of their union (in area) share a location. Connections of one design never
/// merge with each other. Indexed by part; each list ordered by face then region.
std::vector<std::vector<JointLocation>> joint_locations(const Decomposition& d, double merge_iou = 0.5);

/// `d` with the extra parts it proposes but did not insert (every ExtraPartProposal with a
/// proper box and `inserted` false): one cage per proposal, labelled "extra.<a>.<b>" after the
/// edge's cages, filled by a new part of the connector's size; connectors of one size (up to
/// axis order) in different designs share a part, as the decomposer's insert_extra_parts does.
/// The proposals become inserted; parts graphs, weak edges, joint locations, the part count and
/// correspondences are recomputed; alternatives and pair graphs are dropped (the result is one
/// decomposition to plan on). What a planner asks for when no plan exists without them (paper
/// section 4, "Facilitate interlocking"). `added`, when given, receives the number of cages
/// inserted (0: `d` had nothing to insert, and the result equals it but for the dropped lists).
Decomposition with_extra_parts(const Decomposition& d, std::size_t* added = nullptr);

/// The merged joint locations of one part, as joint_locations(d, merge_iou)[part] (computed from
/// that part's cages alone, so turning one part costs only its own contacts).
std::vector<JointLocation> joint_locations_of(const Decomposition& d, PartId part, double merge_iou = 0.5);

}  // namespace rif
