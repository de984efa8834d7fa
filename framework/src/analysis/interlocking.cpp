#include "rif/analysis/interlocking.hpp"

#include <algorithm>
#include <bit>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace rif {
namespace {

using Word = PartSet::Word;

// Up to 64 parts a reachability search is a handful of word operations on registers; this path
// is what makes the interlocking test take nanoseconds rather than microseconds.
Word reach_small(const BlockingGraphs& g, Direction d, std::size_t start) {
  Word visited = Word{1} << start;
  Word frontier = visited;
  while (frontier != 0) {
    const std::size_t u = static_cast<std::size_t>(std::countr_zero(frontier));
    frontier &= frontier - 1;
    const Word fresh = g.row(d, u)[0] & ~visited;
    visited |= fresh;
    frontier |= fresh;
  }
  return visited;
}

// Wide version: same search, rows of several words. `visited` and `frontier` are caller-owned
// scratch of g.words_per_row() words.
void reach_wide(const BlockingGraphs& g, Direction d, std::size_t start, Word* visited, Word* frontier) {
  const std::size_t wc = g.words_per_row();
  std::fill(visited, visited + wc, Word{0});
  std::fill(frontier, frontier + wc, Word{0});
  visited[start >> 6] |= Word{1} << (start & 63);
  frontier[start >> 6] |= Word{1} << (start & 63);
  std::size_t lowest_word = start >> 6;
  while (true) {
    while (lowest_word < wc && frontier[lowest_word] == 0) ++lowest_word;
    if (lowest_word == wc) break;
    const std::size_t u = lowest_word * 64 + static_cast<std::size_t>(std::countr_zero(frontier[lowest_word]));
    frontier[lowest_word] &= frontier[lowest_word] - 1;
    const Word* row = g.row(d, u);
    for (std::size_t w = 0; w < wc; ++w) {
      const Word fresh = row[w] & ~visited[w];
      if (fresh != 0) {
        visited[w] |= fresh;
        frontier[w] |= fresh;
        lowest_word = std::min(lowest_word, w);
      }
    }
  }
}

}  // namespace

PartSet reachable(const BlockingGraphs& graphs, Direction d, std::size_t start) {
  PartSet out(graphs.part_count());
  if (graphs.part_count() <= 64) {
    out.words()[0] = reach_small(graphs, d, start);
  } else {
    std::vector<Word> frontier(graphs.words_per_row());
    reach_wide(graphs, d, start, out.words(), frontier.data());
  }
  return out;
}

PartSet find_keys(const BlockingGraphs& graphs) {
  const std::size_t n = graphs.part_count();
  PartSet keys(n);
  if (n < 2) return keys;
  const std::size_t wc = graphs.words_per_row();
  for (std::size_t k = 0; k < n; ++k) {
    for (Direction d : kAllDirections) {
      const Word* row = graphs.row(d, k);
      if (std::all_of(row, row + wc, [](Word w) { return w == 0; })) {
        keys.insert(k);
        break;
      }
    }
  }
  return keys;
}

bool is_interlocking(const BlockingGraphs& graphs, const PartSet& keys) {
  const std::size_t n = graphs.part_count();
  // All non-key parts must lie in one strongly connected component of every G(d). Because G(-d)
  // is the transpose of G(d), "r reaches every non-key in G(-d)" is "every non-key reaches r in
  // G(d)"; so forward searches from one non-key r in all six graphs decide mutual reachability.
  if (n <= 64) {
    const Word all = n == 64 ? ~Word{0} : (Word{1} << n) - 1;
    const Word non_keys = all & ~keys.words()[0];
    if (non_keys == 0) return true;
    const std::size_t r = static_cast<std::size_t>(std::countr_zero(non_keys));
    for (Direction d : kAllDirections) {
      if ((reach_small(graphs, d, r) & non_keys) != non_keys) return false;
    }
    return true;
  }
  const PartSet non_keys = keys.complement();
  if (non_keys.empty()) return true;
  const std::size_t wc = graphs.words_per_row();
  std::vector<Word> scratch(2 * wc);
  const std::size_t r = non_keys.first();
  for (Direction d : kAllDirections) {
    reach_wide(graphs, d, r, scratch.data(), scratch.data() + wc);
    const Word* nk = non_keys.words();
    for (std::size_t w = 0; w < wc; ++w) {
      if ((scratch[w] & nk[w]) != nk[w]) return false;
    }
  }
  return true;
}

InterlockingReport analyze_interlocking(const BlockingGraphs& graphs) {
  InterlockingReport report;
  const std::size_t n = graphs.part_count();
  report.keys = find_keys(graphs);
  report.interlocking = is_interlocking(graphs, report.keys);
  if (n < 2) return report;

  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  std::array<std::vector<PartSet>, 6> found;
  for (Direction d : kAllDirections) {
    Graph g(n);
    for (std::size_t a = 0; a < n; ++a) {
      const PartSet succ = graphs.successors(d, a);
      for (std::size_t b = succ.first(); b < n; b = succ.next(b)) boost::add_edge(a, b, g);
    }
    std::vector<int> component(n);
    const int count = boost::strong_components(g, component.data());
    if (count < 2) continue;
    std::vector<PartSet> members(static_cast<std::size_t>(count), PartSet(n));
    for (std::size_t v = 0; v < n; ++v) members[static_cast<std::size_t>(component[v])].insert(v);
    std::vector<bool> is_sink(static_cast<std::size_t>(count), true);
    for (std::size_t a = 0; a < n; ++a) {
      if (graphs.successors(d, a).intersects(members[static_cast<std::size_t>(component[a])].complement())) {
        is_sink[static_cast<std::size_t>(component[a])] = false;
      }
    }
    for (std::size_t c = 0; c < members.size(); ++c) {
      if (!is_sink[c]) continue;
      // The sink component moves along d; equivalently the rest moves along -d. Report the
      // smaller side under the direction it moves in (ties: the side holding the lowest part).
      const PartSet& side = members[c];
      const PartSet rest = side.complement();
      const bool keep = side.count() < rest.count() || (side.count() == rest.count() && side.first() < rest.first());
      if (keep) {
        found[index(d)].push_back(side);
      } else {
        found[index(opposite(d))].push_back(rest);
      }
    }
  }
  for (int i = 0; i < 6; ++i) {
    auto& list = found[i];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    report.movable[i] = std::move(list);
  }
  return report;
}

}  // namespace rif
