#pragma once
/// @file Fast judgement of candidate joint plans on a co-decomposition: every interlocking
/// strategy (interlocking.*) and the baselines of the paper's section 7 call this in their inner
/// loop, millions of times per second for the baselines.
///
/// A candidate plan is one free direction d_{i,j} (part frame) per half joint of a
/// JointGraphModel, coded as a DirectionCode (index(d), or kUnassigned for a partial plan). For
/// each design the checker turns every connection into a joint whose free direction for cage a
/// is T_{k,a} d_{a,x} (world), and judges, in the order of the paper's baseline B1:
///
///  1. joint compatibility: Eq. 3 (T_{k,b} d_{b,y} = -T_{k,a} d_{a,x}) and the joint geometry
///     (the world direction is one the connection allows) on every connection;
///  2. assemblability: straight-line removal to infinity, swept paths included, takes every part
///     away, a group that slides out whole coming apart in turn (the furniture planner of
///     rif/analysis/disassembly.hpp, on bit rows);
///  3. interlocking: the keys (parts that can move alone) number 1 to max_keys and the design is
///     interlocking with them (DESIGN.md section 4);
///  4. functional stability: no joint leaves a part free along a direction its rules forbid,
///     and, with keys_stay_put, no key can move alone along -z.
///
/// The first failure is the verdict. Blocking graphs here come from the connections and the
/// plain contacts (every face contact of a decomposed design is one or the other); the general analyzer
/// (rif/analysis/assembly_analysis.hpp) gives the same keys and verdict on the same assembly,
/// which the tests check. Checks never allocate after the first call on a thread, and the
/// checker is safe to share between threads.
///
/// ```cpp
/// rif::PlanChecker checker(decomposition, model, {.max_keys = 3});
/// std::vector<rif::DirectionCode> plan = ...;          // one code per half joint
/// if (checker.check(plan) == rif::PlanVerdict::Valid) ...
/// ```

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "rif/geometry/direction.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"

namespace rif {

/// A half joint's free direction in a candidate plan: index(d) (0..5), or kUnassigned.
using DirectionCode = std::int8_t;
/// The code of a half joint whose direction is not chosen yet.
inline constexpr DirectionCode kUnassigned = -1;
/// The code of d.
inline DirectionCode code_of(Direction d) { return static_cast<DirectionCode>(index(d)); }

/// Writes solution `solution` (an index into sub.solutions) of subgraph `sub` into `plan`, one
/// code per half joint of the subgraph.
void assign_solution(const JointSubgraph& sub, std::size_t solution, std::span<DirectionCode> plan);

/// Sets the codes of `sub`'s half joints in `plan` back to kUnassigned.
void clear_solution(const JointSubgraph& sub, std::span<DirectionCode> plan);

/// The verdict on one plan (or one design of it), in the order the checks run.
enum class PlanVerdict : std::uint8_t {
  Valid,            ///< every check passed
  NonCompatible,    ///< Eq. 3 or the joint geometry fails on some connection
  NonAssemblable,   ///< straight-line removal gets stuck (deadlocking)
  NonInterlocking,  ///< no key, more than max_keys keys, or not interlocking with its keys
  Unstable,         ///< a functional-stability rule is broken
};

/// "valid", "non_compatible", "non_assemblable", "non_interlocking", "unstable".
std::string_view to_string(PlanVerdict verdict);

/// What the checker enforces besides compatibility, assemblability and interlocking.
struct PlanCheckOptions {
  /// Most keys a design may have (the paper's baselines: 3).
  std::size_t max_keys = 3;
  /// Per design (DesignId order), per cage (CageId order): a bit mask, bit index(d) set when the
  /// cage's part must not be free to move along world direction d (functional stability). Empty,
  /// or an empty entry for a design, means no rule.
  std::vector<std::vector<std::uint8_t>> forbidden;
  /// Keys must not be able to move alone along -z (against gravity).
  bool keys_stay_put = false;
  /// Corrections of the joint model (e.g. learned from part solids that do not block where
  /// the model says they do): per design, per connection (JointGraphModel::connections order),
  /// per world direction wa that cage a takes there (index(wa)), a bit mask of further world
  /// directions along which a is free of b (and b of a the opposite way) when the joint takes
  /// wa. Empty, or an empty entry for a design, means none.
  std::vector<std::vector<std::array<std::uint8_t, 6>>> extra_free;
};

/// One design's result.
struct DesignCheck {
  /// The verdict.
  PlanVerdict verdict = PlanVerdict::Valid;
  /// The keys (cage ids) when the check got as far as the interlocking test.
  std::vector<CageId> keys;
};

/// The keys and verdict of a group of cages of one design, judged with only the connections
/// among them (a local interlocking group when it interlocks with exactly one key).
struct GroupCheck {
  /// Every connection among the group has both directions assigned and is compatible.
  bool complete = false;
  /// Bit i set: the group's i-th cage (in the order given) can move alone.
  std::uint64_t keys = 0;
  /// The group is interlocking with those keys (and has at least one).
  bool interlocking = false;
};

/// The checker of one decomposition and its half-joint model (see the file comment). Keeps
/// references to neither; everything it needs is copied into flat tables.
class PlanChecker {
 public:
  /// Builds the tables. Throws std::invalid_argument when `options.forbidden` does not match
  /// the designs' cage counts.
  PlanChecker(const Decomposition& d, const JointGraphModel& model, PlanCheckOptions options = {});

  /// Number of designs.
  std::size_t design_count() const { return designs_.size(); }
  /// Number of half joints a plan must give a code for.
  std::size_t half_joint_count() const { return half_joints_; }
  /// The options.
  const PlanCheckOptions& options() const { return options_; }

  /// The verdict on a complete plan over all designs: the first failing design's verdict, or
  /// Valid. `plan.size()` must be half_joint_count().
  PlanVerdict check(std::span<const DirectionCode> plan) const;

  /// The verdict on one design, with its keys.
  DesignCheck check_design(std::size_t design, std::span<const DirectionCode> plan) const;

  /// The group of `cages` (at most 64, no repeats) of `design`, judged with only the
  /// connections among them.
  GroupCheck check_group(std::size_t design, std::span<const CageId> cages,
                         std::span<const DirectionCode> plan) const;

  /// For a partial plan: false when no completion of it can pass check_design(design). Two
  /// bounds bracket every completion: the most-blocking graphs (an unassigned joint blocks both
  /// ways in every direction) and the least-blocking ones (it blocks only in the directions no
  /// solution of its subgraph leaves free). False when an assigned connection is incompatible
  /// or breaks a stability rule; when the parts that are keys in every completion (all their
  /// connections assigned, able to move alone) exceed max_keys, or a sure key can fall along -z
  /// under keys_stay_put; when no part can move alone even in the least-blocking graphs; when a
  /// move possible in the most-blocking graphs splits two parts that cannot move alone even in
  /// the least-blocking ones; or when straight-line removal is stuck even in the least-blocking
  /// graphs. True means "maybe". Sound: never false for a plan that has a valid completion.
  bool may_complete(std::size_t design, std::span<const DirectionCode> plan) const;

  /// may_complete with the reason of a "no": on false, `why` holds the connections (indices
  /// into JointGraphModel::connections[design], perhaps repeated) whose codes the failure rests
  /// on. Every partial plan that gives their half joints the same codes fails too, whatever it
  /// gives or leaves unassigned elsewhere (each bound only gains blocking as joints get
  /// assigned, and the failure is read off a part of the design that only these connections
  /// touch). A search blames its failure on the choices that set them (conflict-directed
  /// backjumping, rif/analysis/plan_search.hpp). On true, `why` is left empty.
  bool may_complete(std::size_t design, std::span<const DirectionCode> plan, std::vector<std::uint32_t>& why) const;

  /// The world free direction of cage_a at connection `c` of `design` (index into
  /// JointGraphModel::connections[design]) under `plan`, or kUnassigned when either end is
  /// unassigned or the two ends are not compatible.
  DirectionCode joint_direction(std::size_t design, std::size_t c, std::span<const DirectionCode> plan) const;

 private:
  struct Connection {
    std::uint32_t a = 0, b = 0;          // cage indices
    std::uint32_t half_a = 0, half_b = 0;
    std::int8_t rot_a[6]{}, rot_b[6]{};  // part-frame code -> world code
    std::uint8_t allowed = 0;            // world directions cage a may take
    std::uint8_t possible = 0;           // world directions of a over its subgraph's solutions
    std::uint8_t extra[6]{};             // PlanCheckOptions::extra_free, per wa
    std::uint8_t freed = 0;              // possible, and the extra directions any of them frees
  };
  struct DesignTables {
    std::size_t n = 0;      // cages
    std::size_t words = 0;  // 64-bit words per bit row
    std::vector<Connection> connections;
    std::vector<std::vector<std::uint32_t>> incident;  // cage -> connection indices
    std::vector<std::uint64_t> swept;  // [d][cage][word]: the swept-path rows
    std::vector<std::uint8_t> forbidden;
    bool transposed = true;  // swept[-d] is the transpose of swept[d] (always, for boxes)
    std::vector<std::uint64_t> joined;  // [d][cage][word]: every connection partner, and plain contacts
    bool simple = true;                 // no two connections join the same two cages
    struct Plain {
      std::uint32_t a = 0, b = 0;  // cages
      std::int8_t normal = 0;      // world code, from a to b
    };
    std::vector<Plain> plain;  // JointGraphModel::plain: a blocks b along the normal only
  };

  const DesignTables& tables(std::size_t design) const;
  // One design's verdict; appends its keys to `keys` when given (check() passes none, so that
  // it never allocates).
  PlanVerdict judge(const DesignTables& t, std::span<const DirectionCode> plan, std::vector<CageId>* keys) const;
  // judge() and may_complete() on rows of kWords words (0: t.words, known at run time only).
  template <std::size_t kWords>
  PlanVerdict judge_rows(const DesignTables& t, std::span<const DirectionCode> plan, std::vector<CageId>* keys) const;
  template <std::size_t kWords>
  bool may_complete_rows(const DesignTables& t, std::span<const DirectionCode> plan,
                         std::vector<std::uint32_t>* why) const;
  // Appends to `why` the connections that keep cage `i` from moving alone in every direction
  // in the least-blocking graphs: per direction, one connection that blocks it there, one left
  // unassigned (blocking whatever its subgraph picks) when there is one, so as to blame least.
  void explain_held(const DesignTables& t, std::size_t i, std::span<const DirectionCode> plan,
                    std::vector<std::uint32_t>& why) const;

  std::vector<DesignTables> designs_;
  std::size_t half_joints_ = 0;
  PlanCheckOptions options_;
};

}  // namespace rif
