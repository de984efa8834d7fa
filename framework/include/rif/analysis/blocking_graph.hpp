#pragma once
/// @file The six directional blocking graphs G(d) of an assembly (DESIGN.md section 4).
///
/// G(d) has a node per part and an edge a -> b when a, moving along d, is blocked by b. Every
/// construction rule adds a -> b to G(d) together with b -> a to G(-d), so G(-d) is always the
/// transpose of G(d); the algorithms rely on that invariant, which the class enforces.
/// Rows are bitsets: one machine word per row up to 64 parts, more words beyond.

#include <array>
#include <cstddef>
#include <vector>

#include "rif/analysis/part_set.hpp"
#include "rif/geometry/direction.hpp"

namespace rif {

class BlockingGraphs {
 public:
  using Word = PartSet::Word;

  BlockingGraphs() = default;
  /// n parts, no edges.
  explicit BlockingGraphs(std::size_t parts);

  std::size_t part_count() const { return n_; }
  std::size_t words_per_row() const { return words_; }

  /// Records that a, moving along d, is blocked by b: a -> b in G(d) and b -> a in G(-d).
  void add_block(std::size_t a, std::size_t b, Direction d);
  /// a -> b in every G(d) except d == free_of_a (and so b -> a in every G(d) except -free_of_a):
  /// a joint that lets a slide away from b only along free_of_a.
  void add_joint(std::size_t a, std::size_t b, Direction free_of_a);
  /// Whether a -> b is an edge of G(d).
  bool blocks(std::size_t a, std::size_t b, Direction d) const {
    return (row(d, a)[b >> 6] >> (b & 63)) & 1U;
  }
  /// The out-neighbours of a in G(d) as words_per_row() words.
  const Word* row(Direction d, std::size_t a) const {
    return rows_[index(d)].data() + a * words_;
  }
  /// The out-neighbours of a in G(d) as a PartSet.
  PartSet successors(Direction d, std::size_t a) const;
  /// Number of edges of G(d).
  std::size_t edge_count(Direction d) const;

 private:
  Word* mutable_row(Direction d, std::size_t a) { return rows_[index(d)].data() + a * words_; }

  std::size_t n_ = 0;
  std::size_t words_ = 0;
  std::array<std::vector<Word>, 6> rows_;
};

}  // namespace rif
