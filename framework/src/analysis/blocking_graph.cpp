#include "rif/analysis/blocking_graph.hpp"

#include <bit>
#include <stdexcept>

namespace rif {

BlockingGraphs::BlockingGraphs(std::size_t parts) : n_(parts), words_(words_for(parts)) {
  if (words_ == 0) words_ = 1;
  for (auto& rows : rows_) rows.assign(n_ * words_, 0);
}

void BlockingGraphs::add_block(std::size_t a, std::size_t b, Direction d) {
  if (a >= n_ || b >= n_) throw std::out_of_range("BlockingGraphs::add_block: part index out of range");
  if (a == b) return;  // a part never blocks itself
  mutable_row(d, a)[b >> 6] |= Word{1} << (b & 63);
  mutable_row(opposite(d), b)[a >> 6] |= Word{1} << (a & 63);
}

void BlockingGraphs::add_joint(std::size_t a, std::size_t b, Direction free_of_a) {
  for (Direction d : kAllDirections) {
    if (d != free_of_a) add_block(a, b, d);  // also adds b -> a in G(-d), i.e. all but -free_of_a
  }
}

PartSet BlockingGraphs::successors(Direction d, std::size_t a) const {
  PartSet s(n_);
  const Word* r = row(d, a);
  for (std::size_t i = 0; i < s.word_count(); ++i) s.words()[i] = r[i];
  return s;
}

std::size_t BlockingGraphs::edge_count(Direction d) const {
  std::size_t c = 0;
  for (Word w : rows_[index(d)]) c += static_cast<std::size_t>(std::popcount(w));
  return c;
}

}  // namespace rif
