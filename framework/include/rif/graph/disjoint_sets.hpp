#pragma once
/// @file Disjoint sets (union-find) over indices 0..n-1, for the small connected-components
/// passes that do not need a graph.

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace rif {

/// Union-find with path halving. The smaller index always stays the root, so that the sets come
/// out ordered by their first member without another sort.
class DisjointSets {
 public:
  /// n singletons.
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }
  /// The representative (smallest member) of i's set.
  std::size_t root(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  /// Merges the sets of a and b.
  void join(std::size_t a, std::size_t b) {
    a = root(a);
    b = root(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace rif
