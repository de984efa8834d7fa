#pragma once
/// @file Keys and the multi-key interlocking test (DESIGN.md section 4), on blocking graphs.
///
/// - A split (S, rest) can happen along d when no edge of G(d) leaves S.
/// - A key is a part k whose split ({k}, rest) can happen along some d.
/// - The assembly is interlocking with keys K when every split that can happen, along every
///   direction, has one side made of keys only; equivalently, in every G(d) all non-key parts are
///   mutually reachable (they lie in one strongly connected component).

#include <array>
#include <vector>

#include "rif/analysis/blocking_graph.hpp"
#include "rif/analysis/part_set.hpp"

namespace rif {

/// Parts k such that ({k}, rest) can happen along some direction (needs at least two parts).
PartSet find_keys(const BlockingGraphs& graphs);

/// The parts reachable from `start` in G(d) (start included).
PartSet reachable(const BlockingGraphs& graphs, Direction d, std::size_t start);

/// True when every split that can happen has one side made of members of `keys` only.
/// Cost: six bitset searches, O(6 n^2 / 64) word operations, no allocation up to 64 parts.
bool is_interlocking(const BlockingGraphs& graphs, const PartSet& keys);

/// The full verdict on an assembly, with its movable groups.
struct InterlockingReport {
  /// Parts that can move alone (find_keys).
  PartSet keys;
  /// is_interlocking(graphs, keys).
  bool interlocking = false;
  /// Per direction (index(d)), the minimal splits that can happen, each given by its smaller side
  /// and listed under the direction in which that side moves: a group that moves along d is a
  /// sink strongly connected component of G(d); the rest moving along d leaves a source
  /// component, which moves along -d. Sorted, without repeats. Empty in every direction when the
  /// parts are all locked together.
  std::array<std::vector<PartSet>, 6> movable;
};

/// Keys, verdict and minimal movable groups. Uses strongly connected components (Boost.Graph).
InterlockingReport analyze_interlocking(const BlockingGraphs& graphs);

}  // namespace rif
