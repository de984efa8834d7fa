// Steps 1 to 4 of the paper's iterative co-decomposition (section 4) for one randomized run.
//
// A run keeps every cage of every design as a Piece and every group of corresponded cages as a
// PartClass (at most one cage per design). Forming a correspondence merges two classes after
// resizing all their cages to one size; the dynamic bipartite graph of each pair of designs is
// then read off the classes (an edge per class holding a cage of both), which keeps the graphs
// of all pairs consistent with each other by construction (a clique over the designs).

#include "engine.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace rif::plugins::decomposers::engine {

namespace {

double volume(const Vec3i& s) { return static_cast<double>(s.x) * static_cast<double>(s.y) * static_cast<double>(s.z); }

// IoU of two extents compared axis by axis, centred (Eq. 1 for one fixed orientation).
double centred_iou(const Vec3i& a, const Vec3i& b) {
  double inter = 1.0;
  for (int ax = 0; ax < 3; ++ax) inter *= static_cast<double>(std::min(a[ax], b[ax]));
  const double uni = volume(a) + volume(b) - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

// The 2D version of Eq. 1 used for face-to-face similarity in step 4 (one orientation).
double face_iou(Length a0, Length a1, Length b0, Length b1) {
  const double inter = static_cast<double>(std::min(a0, b0)) * static_cast<double>(std::min(a1, b1));
  const double uni =
      static_cast<double>(a0) * static_cast<double>(a1) + static_cast<double>(b0) * static_cast<double>(b1) - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

std::array<double, 3> centroid(const Box& b) {
  return {0.5 * static_cast<double>(b.min.x + b.max.x), 0.5 * static_cast<double>(b.min.y + b.max.y),
          0.5 * static_cast<double>(b.min.z + b.max.z)};
}

// Quarter turns about z of a horizontal vector.
std::array<double, 3> turn(const std::array<double, 3>& v, int turns) {
  std::array<double, 3> r = v;
  for (int t = 0; t < ((turns % 4) + 4) % 4; ++t) r = {-r[1], r[0], r[2]};
  return r;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::uint64_t pair_key(int d1, int p1, int d2, int p2) {
  if (d1 > d2) {
    std::swap(d1, d2);
    std::swap(p1, p2);
  }
  return (static_cast<std::uint64_t>(d1) << 48) | (static_cast<std::uint64_t>(p1 & 0xFFFF) << 32) |
         (static_cast<std::uint64_t>(d2 & 0xFFFF) << 16) | static_cast<std::uint64_t>(p2 & 0xFFFF);
}

int priority(FailKind k) { return static_cast<int>(k); }

// `plane_design` and `plane` name the input plane group a BreaksAlignment failure would break.
void record(RunState& state, int d, int p, FailKind kind, int od, int op, double value, int plane_design = -1,
            int plane = -1) {
  Failure& f = state.failures[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)];
  if (priority(kind) > priority(f.kind)) f = Failure{kind, od, op, value, plane_design, plane};
}

// A candidate correspondence of steps 1 and 3.
struct Candidate {
  int d1 = 0;
  int p1 = 0;
  int d2 = 0;
  int p2 = 0;
  double score = 0.0;
};

// Maps design j's coordinates into design i's (i < j) by their step-1 alignment.
std::array<double, 3> into_first(const PairAlignment& a, const std::array<double, 3>& p) {
  std::array<double, 3> v{p[0] - a.cb[0], p[1] - a.cb[1], p[2] - a.cb[2]};
  v = turn(v, a.turns);
  return {v[0] + a.ca[0], v[1] + a.ca[1], v[2] + a.ca[2]};
}

// Step 1's alignment for a seed pair: design j laid over i with the seed centroids together,
// the quarter turn about z with the least summed nearest-centroid distance (paper step 1).
PairAlignment align_by_seed(const std::vector<std::array<double, 3>>& ci, const std::vector<std::array<double, 3>>& cj,
                            const std::array<double, 3>& seed_i, const std::array<double, 3>& seed_j, double* cost) {
  PairAlignment a;
  a.valid = true;
  a.ca = seed_i;
  a.cb = seed_j;
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::array<double, 3>> moved(cj.size());
  for (int t = 0; t < 4; ++t) {
    PairAlignment trial = a;
    trial.turns = t;
    for (std::size_t k = 0; k < cj.size(); ++k) moved[k] = into_first(trial, cj[k]);
    double sum = 0.0;
    for (const auto& cx : ci) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& cy : moved) nearest = std::min(nearest, distance(cx, cy));
      sum += nearest;
    }
    if (sum < best - 1e-9) {
      best = sum;
      a.turns = t;
    }
  }
  if (cost) *cost = best;
  return a;
}

class Runner {
 public:
  Runner(const Problem& problem, RunState& state, Random& random)
      : problem_(problem),
        params_(problem.params()),
        state_(state),
        random_(random),
        n_(problem.design_count()),
        alive_lists_(static_cast<std::size_t>(n_)) {}

  void run() {
    if (n_ < 2) return;
    // Step 1, for each pair of designs in a random order.
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < n_; ++i) {
      for (int j = i + 1; j < n_; ++j) pairs.emplace_back(i, j);
    }
    for (std::size_t k = pairs.size(); k > 1; --k) std::swap(pairs[k - 1], pairs[random_.below(k)]);
    for (const auto& [i, j] : pairs) align(i, j);
    // Steps 2 and 3 (the pool is rescored after every change, so the clique raise of step 2
    // follows the classes as they grow), then step 4, until neither changes anything.
    for (;;) {
      correspond();
      if (!params_.split || !split()) break;
    }
  }

 private:
  const DesignState& design(int d) const { return state_.designs[static_cast<std::size_t>(d)]; }
  const Piece& piece(int d, int p) const { return design(d).pieces[static_cast<std::size_t>(p)]; }
  const PartClass& cls(int d, int p) const { return state_.classes[static_cast<std::size_t>(piece(d, p).cls)]; }

  // The alive pieces of design d in index order, listed again only when the state has changed
  // since (candidate searches ask for them in their inner loops).
  const std::vector<int>& alive(int d) {
    AliveList& list = alive_lists_[static_cast<std::size_t>(d)];
    if (!list.listed || list.revision != design(d).revision) {
      list.pieces.clear();
      const std::vector<Piece>& pieces = design(d).pieces;
      for (std::size_t p = 0; p < pieces.size(); ++p) {
        if (pieces[p].alive) list.pieces.push_back(static_cast<int>(p));
      }
      list.listed = true;
      list.revision = design(d).revision;
    }
    return list.pieces;
  }

  bool failed(int d1, int p1, int d2, int p2) const {
    const std::uint64_t key = pair_key(d1, p1, d2, p2);
    return std::find(state_.failed_pairs.begin(), state_.failed_pairs.end(), key) != state_.failed_pairs.end();
  }

  bool nearby(int d1, int p1, int d2, int p2) const {
    const int i = std::min(d1, d2);
    const int j = std::max(d1, d2);
    const PairAlignment& a = state_.alignments[static_cast<std::size_t>(i * n_ + j)];
    if (!a.valid) return false;
    const int pi = d1 == i ? p1 : p2;
    const int pj = d1 == i ? p2 : p1;
    const double reach = params_.neighbourhood * static_cast<double>(std::max(problem_.extent(i), problem_.extent(j)));
    return distance(centroid(piece(i, pi).box), into_first(a, centroid(piece(j, pj).box))) <= reach;
  }

  // Every candidate pair (score above sigma, classes that can merge, not failed before), with
  // its raised score; restricted to one pair of designs when only_i >= 0.
  std::vector<Candidate> pool(int only_i = -1, int only_j = -1) {
    // Dense table of Eq. 1 scores between the alive pieces of different designs, for the
    // clique raise of step 2 (which looks at a third design's cages).
    offset_.assign(static_cast<std::size_t>(n_) + 1, 0);
    for (int d = 0; d < n_; ++d)
      offset_[static_cast<std::size_t>(d) + 1] = offset_[static_cast<std::size_t>(d)] + design(d).pieces.size();
    const std::size_t total = offset_.back();
    // Only sized, not cleared: every entry read below is written first (pairs of alive pieces
    // of different designs), and clearing the whole table was most of a rebuild's time with
    // many designs.
    sim_.resize(total * total);
    sorted_.resize(total);
    const auto g = [&](int d, int p) { return offset_[static_cast<std::size_t>(d)] + static_cast<std::size_t>(p); };
    alive_.resize(static_cast<std::size_t>(n_));
    for (int d = 0; d < n_; ++d) {
      alive_[static_cast<std::size_t>(d)].clear();
      for (std::size_t p = 0; p < design(d).pieces.size(); ++p) {
        const Piece& pc = design(d).pieces[p];
        if (!pc.alive || pc.extra) continue;
        alive_[static_cast<std::size_t>(d)].push_back(static_cast<int>(p));
        const Vec3i e = pc.box.size();
        std::array<double, 3> v{static_cast<double>(e.x), static_cast<double>(e.y), static_cast<double>(e.z)};
        std::sort(v.begin(), v.end());
        sorted_[g(d, static_cast<int>(p))] = v;
      }
    }
    // Eq. 1 through sorted extents: the orientation with the largest intersection pairs the
    // smallest side with the smallest, and so on (min is supermodular), so no search over the
    // six orientations is needed here.
    const auto eq1 = [&](std::size_t a, std::size_t b) {
      const auto& x = sorted_[a];
      const auto& y = sorted_[b];
      const double inter = std::min(x[0], y[0]) * std::min(x[1], y[1]) * std::min(x[2], y[2]);
      const double uni = x[0] * x[1] * x[2] + y[0] * y[1] * y[2] - inter;
      return uni > 0.0 ? inter / uni : 0.0;
    };
    for (int d1 = 0; d1 < n_; ++d1) {
      for (int d2 = d1 + 1; d2 < n_; ++d2) {
        // Restricted to one pair (step 1) only that pair's table is needed.
        if (only_i >= 0 && (d1 != only_i || d2 != only_j)) continue;
        for (int p1 : alive_[static_cast<std::size_t>(d1)]) {
          const std::size_t a = g(d1, p1);
          for (int p2 : alive_[static_cast<std::size_t>(d2)]) {
            const std::size_t b = g(d2, p2);
            const double s = eq1(a, b);
            sim_[a * total + b] = s;
            sim_[b * total + a] = s;
          }
        }
      }
    }
    std::vector<Candidate> out;
    for (int d1 = 0; d1 < n_; ++d1) {
      for (int d2 = d1 + 1; d2 < n_; ++d2) {
        if (only_i >= 0 && (d1 != only_i || d2 != only_j)) continue;
        for (int p1 : alive_[static_cast<std::size_t>(d1)]) {
          for (int p2 : alive_[static_cast<std::size_t>(d2)]) {
            const double s = sim_[g(d1, p1) * total + g(d2, p2)];
            if (s <= params_.sigma) continue;
            if (piece(d1, p1).cls == piece(d2, p2).cls) continue;
            if (failed(d1, p1, d2, p2)) continue;
            if (problem_.conflict(cls(d1, p1).designs, cls(d2, p2).designs)) {
              record(state_, d1, p1, FailKind::PartnersTaken, d2, p2, s);
              record(state_, d2, p2, FailKind::PartnersTaken, d1, p1, s);
              continue;
            }
            double score = s * (nearby(d1, p1, d2, p2) ? 1.0 + params_.beta : 1.0);
            if (n_ >= 3 && only_i < 0) {
              // Step 2: a common partner R in a third design (already corresponded, or a
              // candidate of both) raises the pair by gamma percent of the partner scores.
              double partners = 0.0;
              for (int k = 0; k < n_; ++k) {
                if (k == d1 || k == d2) continue;
                for (int r : alive_[static_cast<std::size_t>(k)]) {
                  const int rc = piece(k, r).cls;
                  const auto related = [&](int d, int p, double& sc) {
                    if (piece(d, p).cls == rc) {
                      sc = 1.0;
                      return true;
                    }
                    sc = sim_[g(d, p) * total + g(k, r)];
                    return sc > params_.sigma;
                  };
                  double sa = 0.0;
                  double sb = 0.0;
                  if (related(d1, p1, sa) && related(d2, p2, sb)) partners += sa + sb;
                }
              }
              score += params_.gamma / 100.0 * partners;
            }
            out.push_back(Candidate{d1, p1, d2, p2, score});
          }
        }
      }
    }
    return out;
  }

  double weight(double score) const {
    return params_.selection_power == 1.0 ? score : std::pow(score, params_.selection_power);
  }

  std::size_t draw(const std::vector<Candidate>& candidates) {
    weights_.resize(candidates.size());
    for (std::size_t k = 0; k < candidates.size(); ++k) weights_[k] = weight(candidates[k].score);
    return random_.weighted(weights_);
  }

  // Step 1 for designs i < j: a seed correspondence drawn by score (among the seeds that lay
  // the designs over each other well, while any is left), then the rotation about z (of four)
  // that lays j over i with the least summed nearest-centroid distance.
  void align(int i, int j) {
    std::vector<Candidate> candidates = pool(i, j);
    const auto& good = problem_.good_seeds(i, j);
    std::vector<Candidate> preferred;
    for (const Candidate& c : candidates) {
      if (std::find(good.begin(), good.end(), std::pair<int, int>(c.p1, c.p2)) != good.end()) preferred.push_back(c);
    }
    for (int round = 0; round < 2; ++round) {
      std::vector<Candidate>& list = round == 0 ? preferred : candidates;
      while (!list.empty()) {
        const std::size_t k = draw(list);
        const Candidate c = list[k];
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(k));
        if (failed(c.d1, c.p1, c.d2, c.p2)) continue;
        if (!form(problem_, state_, c.d1, c.p1, c.d2, c.p2, &memo_)) {
          state_.failed_pairs.push_back(pair_key(c.d1, c.p1, c.d2, c.p2));
          continue;
        }
        std::vector<std::array<double, 3>> ci;
        std::vector<std::array<double, 3>> cj;
        for (int x : alive(i)) ci.push_back(centroid(piece(i, x).box));
        for (int y : alive(j)) cj.push_back(centroid(piece(j, y).box));
        state_.alignments[static_cast<std::size_t>(i * n_ + j)] =
            align_by_seed(ci, cj, centroid(piece(i, c.p1).box), centroid(piece(j, c.p2).box), nullptr);
        return;
      }
    }
  }

  // Step 3: draw candidates by raised score and form them until none can be formed.
  void correspond() {
    for (;;) {
      std::vector<Candidate> candidates = pool();
      bool progress = false;
      while (!candidates.empty()) {
        const std::size_t k = draw(candidates);
        const Candidate c = candidates[k];
        candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(k));
        if (form(problem_, state_, c.d1, c.p1, c.d2, c.p2, &memo_)) {
          progress = true;
          break;
        }
        state_.failed_pairs.push_back(pair_key(c.d1, c.p1, c.d2, c.p2));
      }
      if (!progress) return;
    }
  }

  struct SplitCandidate {
    int d = 0;
    int q = 0;
    int ax = 0;
    // (design, piece) of each member, one piece of Q per member.
    std::vector<std::pair<int, int>> members;
    // A partial split leaves one more piece, the remainder, with a part of its own.
    bool partial = false;
    double score = 0.0;
    // The axis the members are stacked across in their design.
    int k = 0;
    // A guided split (beyond the paper): the members need not touch each other; axes[m] is the
    // axis of member m's design along which it lies over Q's `ax`. A remainder split is partial
    // with one member and its axis.
    std::vector<int> axes;
    bool guided() const { return !axes.empty() && !partial; }
    bool remainder() const { return !axes.empty() && partial; }
    std::vector<int> key() const {
      std::vector<int> k{d, q, ax, (partial ? 1 : 0) + (axes.empty() ? 0 : 2)};
      std::vector<std::pair<int, int>> m = members;
      std::sort(m.begin(), m.end());
      for (const auto& [e, p] : m) {
        k.push_back(e);
        k.push_back(p);
      }
      return k;
    }
  };

  // Step 4's candidates: an unmatched cage Q of design d and a stack of cages of another design
  // e that can be merged into a cage similar to Q (Fig. 7): cages touching face to face along
  // one axis of e, each contact between compatible faces (2D Eq. 1 of the two touching faces
  // above sigma), the stack's faces similar to Q's faces across one of Q's axes (2D Eq. 1, two
  // in-plane turns), and the merged box similar to Q (Eq. 1). Two cages is the paper's split;
  // up to max_split_pieces is the recursive one (a piece cut again). With partial_splits a
  // stack may also cover only part of Q, the rest staying a piece of its own.
  std::vector<SplitCandidate> split_candidates() {
    std::vector<SplitCandidate> out;
    const double sigma = params_.sigma;
    const int max_pieces = std::max(2, params_.max_split_pieces);
    // The stacks of every design, once: chains of alive cages, each touching the next across
    // +k with compatible contact faces.
    struct Stack {
      int design;
      int k;
      std::vector<int> pieces;
    };
    std::vector<Stack> stacks;
    for (int e = 0; e < n_; ++e) {
      const DesignState& de = design(e);
      std::vector<int> chain;
      const std::function<void(int)> extend = [&](int k) {
        if (chain.size() >= 1 && static_cast<int>(chain.size()) <= max_pieces) {
          if (chain.size() >= 2 || params_.partial_splits) stacks.push_back(Stack{e, k, chain});
        }
        if (static_cast<int>(chain.size()) >= max_pieces) return;
        const int last = chain.back();
        const Vec3i ls = piece(e, last).box.size();
        const auto [k1, k2] = cross_axes(k);
        for (const Touch& t : de.touches(last)) {
          if (t.normal != make_direction(k, 1)) continue;
          const Piece& next = piece(e, t.other);
          if (next.extra) continue;
          const Vec3i ns = next.box.size();
          if (face_iou(ls[k1], ls[k2], ns[k1], ns[k2]) <= sigma) continue;
          chain.push_back(t.other);
          extend(k);
          chain.pop_back();
        }
      };
      for (int p : alive(e)) {
        if (piece(e, p).extra) continue;
        for (int k = 0; k < 3; ++k) {
          chain.assign(1, p);
          extend(k);
        }
      }
    }
    for (int d = 0; d < n_; ++d) {
      for (int q : alive(d)) {
        const Piece& qp = piece(d, q);
        if (qp.extra || cls(d, q).members.size() != 1) continue;
        const Vec3i qs = qp.box.size();
        for (const Stack& st : stacks) {
          if (st.design == d) continue;
          bool usable = true;
          for (int p : st.pieces)
            usable = usable && !problem_.conflict(cls(st.design, p).designs, std::uint64_t{1} << d);
          if (!usable) continue;
          const auto [k1, k2] = cross_axes(st.k);
          Length f1 = 0;
          Length f2 = 0;
          Length sum = 0;
          for (int p : st.pieces) {
            const Vec3i ps = piece(st.design, p).box.size();
            f1 = std::max(f1, ps[k1]);
            f2 = std::max(f2, ps[k2]);
            sum += ps[st.k];
          }
          for (int ax = 0; ax < 3; ++ax) {
            const auto [u, v] = cross_axes(ax);
            if (sum >= qs[ax] && st.pieces.size() == 1) continue;
            for (int flip = 0; flip < 2; ++flip) {
              Vec3i merged;
              merged[u] = flip ? f2 : f1;
              merged[v] = flip ? f1 : f2;
              merged[ax] = sum;
              if (face_iou(qs[u], qs[v], merged[u], merged[v]) <= sigma) continue;
              const double s = centred_iou(merged, qs);
              SplitCandidate sc{d, q, ax, {}, false, s, st.k, {}};
              for (int p : st.pieces) sc.members.emplace_back(st.design, p);
              if (st.pieces.size() >= 2 && s > sigma) {
                out.push_back(std::move(sc));
              } else if (params_.partial_splits && static_cast<int>(st.pieces.size()) < max_pieces && sum < qs[ax] &&
                         static_cast<double>(qs[ax] - sum) >= (1.0 - sigma) * static_cast<double>(qs[ax])) {
                sc.partial = true;
                sc.score = static_cast<double>(sum) / static_cast<double>(qs[ax]);
                out.push_back(std::move(sc));
              }
            }
          }
        }
      }
    }
    guided_candidates(out);
    if (params_.remainder_splits) remainder_candidates(out);
    // max_split_pieces bounds the pieces of one input cage over all its cuts: a piece left
    // unmatched by a remainder split may be cut again by any kind of split.
    std::vector<std::vector<int>> pieces_of_origin(static_cast<std::size_t>(n_));
    for (int d = 0; d < n_; ++d) {
      auto& count = pieces_of_origin[static_cast<std::size_t>(d)];
      count.assign(problem_.cages().designs[static_cast<std::size_t>(d)].cages.size(), 0);
      for (int p : alive(d)) {
        if (piece(d, p).origin >= 0) ++count[static_cast<std::size_t>(piece(d, p).origin)];
      }
    }
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](const SplitCandidate& c) {
                               const int origin = piece(c.d, c.q).origin;
                               const int made = static_cast<int>(c.members.size()) + (c.partial ? 1 : 0);
                               if (origin >= 0 &&
                                   pieces_of_origin[static_cast<std::size_t>(c.d)][static_cast<std::size_t>(origin)] +
                                           made - 1 >
                                       max_pieces)
                                 return true;
                               const auto k = c.key();
                               return std::find(state_.failed_splits.begin(), state_.failed_splits.end(), k) !=
                                      state_.failed_splits.end();
                             }),
              out.end());
    return out;
  }

  // Guided splits (beyond the paper's step 4): an unmatched cage Q of design d and two or more
  // cages of another design e, not necessarily touching each other, each with Q's cross-section
  // across one of Q's axes (2D Eq. 1 above sigma, either in-plane turn) and shorter than Q
  // along it, whose lengths add up to Q's (ratio above sigma): Q is cut into one piece per
  // cage. This recovers boards the mesh union fused (a long rail that is two sticks of the
  // other design, a divider running through shelves). Per Q, axis and design only the best few
  // combinations are kept, cages without a partner first.
  void guided_candidates(std::vector<SplitCandidate>& out) {
    const double sigma = params_.sigma;
    const int max_pieces = std::max(2, params_.max_split_pieces);
    constexpr std::size_t kPerList = 24;
    constexpr std::size_t kKeep = 6;
    struct Option {
      int p;
      int k;
      Length len;
      double face;
      bool single;
    };
    for (int d = 0; d < n_; ++d) {
      for (int q : alive(d)) {
        const Piece& qp = piece(d, q);
        if (qp.extra) continue;
        // A cage already corresponded is cut together with its whole class (every member alike),
        // so that a fused board matched to a fused board of a third design is recovered too.
        const PartClass& qc = cls(d, q);
        const std::uint64_t mask = qc.designs;
        bool first = true;
        for (const Member& m : qc.members) {
          if (m.design < d || (m.design == d && m.piece < q)) first = false;
        }
        if (!first) continue;
        const Vec3i qs = qp.box.size();
        for (int ax = 0; ax < 3; ++ax) {
          const auto [u, v] = cross_axes(ax);
          for (int e = 0; e < n_; ++e) {
            if ((mask >> e) & 1u) continue;
            std::vector<Option> options;
            for (int p : alive(e)) {
              const Piece& pp = piece(e, p);
              if (pp.extra) continue;
              if (problem_.conflict(cls(e, p).designs, mask)) continue;
              const Vec3i ps = pp.box.size();
              Option best{p, -1, 0, 0.0, cls(e, p).members.size() == 1};
              for (int k = 0; k < 3; ++k) {
                if (ps[k] >= qs[ax]) continue;
                const auto [k1, k2] = cross_axes(k);
                const double f =
                    std::max(face_iou(qs[u], qs[v], ps[k1], ps[k2]), face_iou(qs[u], qs[v], ps[k2], ps[k1]));
                if (f > sigma && f > best.face) {
                  best.k = k;
                  best.len = ps[k];
                  best.face = f;
                }
              }
              if (best.k >= 0) options.push_back(best);
            }
            if (options.size() < 2) continue;
            std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) {
              if (a.single != b.single) return a.single;
              return a.face > b.face;
            });
            if (options.size() > kPerList) options.resize(kPerList);
            std::vector<SplitCandidate> found;
            std::vector<std::size_t> chosen;
            const std::function<void(std::size_t, Length, double)> pick = [&](std::size_t from, Length sum,
                                                                            double face) {
              if (chosen.size() >= 2) {
                const double ratio = static_cast<double>(std::min(sum, qs[ax])) /
                                     static_cast<double>(std::max(sum, qs[ax]));
                const double s = ratio * face;
                if (s > sigma) {
                  SplitCandidate sc{d, q, ax, {}, false, s, 0, {}};
                  for (std::size_t i : chosen) {
                    sc.members.emplace_back(e, options[i].p);
                    sc.axes.push_back(options[i].k);
                  }
                  found.push_back(std::move(sc));
                }
              }
              if (static_cast<int>(chosen.size()) >= max_pieces) return;
              for (std::size_t i = from; i < options.size(); ++i) {
                if (static_cast<double>(sum + options[i].len) * sigma > static_cast<double>(qs[ax])) continue;
                chosen.push_back(i);
                pick(i + 1, sum + options[i].len, std::min(face, options[i].face));
                chosen.pop_back();
              }
            };
            pick(0, 0, 1.0);
            std::stable_sort(found.begin(), found.end(),
                             [](const SplitCandidate& a, const SplitCandidate& b) { return a.score > b.score; });
            if (found.size() > kKeep) found.resize(kKeep);
            for (auto& f : found) out.push_back(std::move(f));
          }
        }
      }
    }
  }

  // Remainder splits (beyond the paper, whose BED needed its large panel cut in two by hand,
  // section 7): an unmatched cage Q and a cage R of another design with exactly Q's
  // cross-section across one of Q's axes and at most half Q's length along it: a length of
  // R's is cut off Q (at either end) and matched with R, the rest staying a piece of its own,
  // which later steps may match or cut again (recursively, up to max_split_pieces pieces of one
  // input cage: see split_candidates). Kept only when Eq. 2 improves without adding a common
  // part.
  //
  // Why this and not partial_splits made the default: a partial split accepts any stack of
  // cages covering part of Q within sigma, so its pieces are matched by resizing; as every
  // piece matched into a class that other designs share raises C1 by more than it raises C2,
  // Eq. 2 then rewards nibbling a board into strips resized to whatever they resemble (BED's
  // headboard cut into four pieces, 29% resize in total). Here a piece is cut to an exact
  // partner (no resize, so no neighbour moves and no alignment at stake), and only from a cage
  // at least twice as long, so the rest is no sliver but a board at least as large as the
  // piece: the "large cage" split of section 4, told by the sizes alone.
  void remainder_candidates(std::vector<SplitCandidate>& out) {
    for (int d = 0; d < n_; ++d) {
      for (int q : alive(d)) {
        const Piece& qp = piece(d, q);
        if (qp.extra || qp.origin < 0 || cls(d, q).members.size() != 1) continue;
        const Vec3i qs = qp.box.size();
        for (int ax = 0; ax < 3; ++ax) {
          const auto [u, v] = cross_axes(ax);
          for (int e = 0; e < n_; ++e) {
            if (e == d) continue;
            for (int r : alive(e)) {
              if (piece(e, r).extra) continue;
              const PartClass& rc = cls(e, r);
              if (problem_.conflict(rc.designs, std::uint64_t{1} << d)) continue;
              const Vec3i rs = piece(e, r).box.size();
              for (int k = 0; k < 3; ++k) {
                const auto [k1, k2] = cross_axes(k);
                const bool same_section =
                    (rs[k1] == qs[u] && rs[k2] == qs[v]) || (rs[k1] == qs[v] && rs[k2] == qs[u]);
                if (!same_section || 2 * rs[k] > qs[ax]) continue;
                // Drawn by how many designs the piece would join (what it adds to C1).
                const double score = static_cast<double>(std::popcount(rc.designs)) / static_cast<double>(n_ - 1);
                out.push_back(SplitCandidate{d, q, ax, {{e, r}}, true, score, k, {k}});
              }
            }
          }
        }
      }
    }
  }

  // A point of design e in design d's frame through their step-1 alignment (unchanged when the
  // pair was never aligned).
  std::array<double, 3> into_design(int d, int e, const std::array<double, 3>& p) const {
    const int i = std::min(d, e);
    const int j = std::max(d, e);
    const PairAlignment& a = state_.alignments[static_cast<std::size_t>(i * n_ + j)];
    if (!a.valid) return p;
    if (d == i) return into_first(a, p);
    std::array<double, 3> v{p[0] - a.ca[0], p[1] - a.ca[1], p[2] - a.ca[2]};
    v = turn(v, -a.turns);
    return {v[0] + a.cb[0], v[1] + a.cb[1], v[2] + a.cb[2]};
  }

  // Forms piece p of design d with the most similar cage of another design (Eq. 1 above sigma;
  // ties by design and piece index) that accepts it; false when none does.
  bool match_best(int d, int p) {
    if (cls(d, p).members.size() != 1) return true;
    const auto sorted_size = [](const Vec3i& e) {
      std::array<double, 3> v{static_cast<double>(e.x), static_cast<double>(e.y), static_cast<double>(e.z)};
      std::sort(v.begin(), v.end());
      return v;
    };
    const auto x = sorted_size(piece(d, p).box.size());
    std::vector<std::pair<double, std::pair<int, int>>> options;
    for (int e = 0; e < n_; ++e) {
      if (e == d) continue;
      for (int r : alive(e)) {
        if (piece(e, r).extra) continue;
        if (problem_.conflict(cls(e, r).designs, std::uint64_t{1} << d)) continue;
        const auto y = sorted_size(piece(e, r).box.size());
        const double inter = std::min(x[0], y[0]) * std::min(x[1], y[1]) * std::min(x[2], y[2]);
        const double uni = x[0] * x[1] * x[2] + y[0] * y[1] * y[2] - inter;
        const double sc = uni > 0.0 ? inter / uni : 0.0;
        if (sc > params_.sigma) options.push_back({-sc, {e, r}});
      }
    }
    std::stable_sort(options.begin(), options.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& o : options) {
      if (form(problem_, state_, d, p, o.second.first, o.second.second, &memo_)) return true;
    }
    return false;
  }

  // The axis of a member's design along which it lies over Q's cut axis.
  static int member_axis(const SplitCandidate& c, const std::pair<int, int>& m) {
    if (c.axes.empty()) return c.k;
    for (std::size_t i = 0; i < c.members.size(); ++i) {
      if (c.members[i] == m) return c.axes[i];
    }
    return c.k;
  }

  // Carries out one split candidate: Q cut across `ax` into one piece per member, each as thick
  // as its member across the stack (ordered as the members lie once laid over Q's design, or
  // the reverse; a partial split's remainder last, or first), each piece corresponded with its
  // member as in step 3. A split is kept when every piece is matched; with partial_splits also
  // when at least one piece is matched and Eq. 2 improves without more common parts. Otherwise
  // it is undone.
  bool try_split(const SplitCandidate& c) {
    std::vector<std::pair<int, int>> members = c.members;
    std::stable_sort(members.begin(), members.end(), [&](const auto& a, const auto& b) {
      const auto ca = into_design(c.d, a.first, centroid(piece(a.first, a.second).box));
      const auto cb = into_design(c.d, b.first, centroid(piece(b.first, b.second).box));
      return ca[static_cast<std::size_t>(c.ax)] < cb[static_cast<std::size_t>(c.ax)];
    });
    snapshot_ = state_;
    const Terms before = terms(problem_, state_);
    // Q's class (a guided split cuts every member alike).
    const PartClass qclass = state_.classes[static_cast<std::size_t>(piece(c.d, c.q).cls)];
    // A guided split cuts Q's unmatched symmetry partners alike (mirrored offsets), so that a
    // symmetric pair of fused boards stays symmetric and keeps its contacts; each of their
    // pieces is then matched with the most similar cage of another design that accepts it.
    std::vector<std::pair<int, bool>> partners;
    if (c.guided() && piece(c.d, c.q).group >= 0) {
      const Piece& qp = piece(c.d, c.q);
      for (int p : alive(c.d)) {
        const Piece& pp = piece(c.d, p);
        if (p == c.q || pp.extra || pp.group != qp.group || pp.cls == qp.cls) continue;
        if (pp.box.size()[c.ax] != qp.box.size()[c.ax]) continue;
        const std::uint8_t f = problem_.flip(c.d, qp.origin, pp.origin);
        if (f == 0xFF) continue;
        partners.emplace_back(p, ((f >> c.ax) & 1u) != 0);
      }
    }
    std::array<int, 3> qperm{0, 1, 2};
    for (const Member& m : qclass.members) {
      if (m.design == c.d && m.piece == c.q) qperm = m.perm;
    }
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (attempt == 1) std::reverse(members.begin(), members.end());
      for (const auto& [pp, reversed] : partners) {
        (void)reversed;
        // A partner already corresponded leaves its class first (the class keeps its others).
        const int pc = piece(c.d, pp).cls;
        if (state_.classes[static_cast<std::size_t>(pc)].members.size() > 1) {
          PartClass& old = state_.classes[static_cast<std::size_t>(pc)];
          old.members.erase(std::remove_if(old.members.begin(), old.members.end(),
                                           [&](const Member& m) { return m.design == c.d && m.piece == pp; }),
                            old.members.end());
          old.designs &= ~(std::uint64_t{1} << c.d);
          PartClass own;
          own.size = piece(c.d, pp).box.size();
          own.members.push_back(Member{c.d, pp, {0, 1, 2}});
          own.designs = std::uint64_t{1} << c.d;
          state_.designs[static_cast<std::size_t>(c.d)].pieces[static_cast<std::size_t>(pp)].cls =
              static_cast<int>(state_.classes.size());
          state_.classes.push_back(std::move(own));
          mark_members_changed(state_, pc);
          mark_changed(state_, c.d);
        }
      }
      // A guided split first brings Q (with its symmetry partners) to the members' summed
      // length when that is within alpha of its reference, so that the cuts are exact.
      if (c.guided() && qclass.members.size() == 1) {
        Length total = 0;
        for (const auto& m : members) total += piece(m.first, m.second).box.size()[member_axis(c, m)];
        Vec3i want = piece(c.d, c.q).box.size();
        if (want[c.ax] != total) {
          want[c.ax] = total;
          const Edit& e = memo_.resize(problem_, state_, c.d, c.q, want);
          if (e.fail == FailKind::None) commit(state_, c.d, e);
        }
      }
      const Box qb = piece(c.d, c.q).box;
      const Length tq = qb.size()[c.ax];
      // -1 marks the remainder of a partial split.
      std::vector<int> slot;
      std::vector<Length> t;
      for (std::size_t k = 0; k < members.size(); ++k) {
        slot.push_back(static_cast<int>(k));
        t.push_back(piece(members[k].first, members[k].second).box.size()[member_axis(c, members[k])]);
      }
      Length sum = std::accumulate(t.begin(), t.end(), Length{0});
      if (c.partial) {
        const Length rest = tq - sum;
        if (rest <= 0) continue;
        if (attempt == 0) {
          slot.push_back(-1);
          t.push_back(rest);
        } else {
          slot.insert(slot.begin(), -1);
          t.insert(t.begin(), rest);
        }
        sum = tq;
      }
      // When the members do not add up to Q exactly, cut in proportion and let step 3 resize.
      std::vector<Length> cut(t.size());
      Length used = 0;
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (k + 1 == t.size()) {
          cut[k] = tq - used;
        } else {
          cut[k] = sum == tq
                       ? t[k]
                       : std::max<Length>(
                             1, static_cast<Length>(std::llround(static_cast<double>(tq) * static_cast<double>(t[k]) /
                                                                 static_cast<double>(sum))));
        }
        used += cut[k];
      }
      if (cut.back() <= 0) continue;
      // Cuts a piece into consecutive lengths `lengths` along `axis`, from its low end: the pieces
      // in order.
      const auto cut_into = [this](int design, int first, int axis, const std::vector<Length>& lengths) {
        std::vector<int> out;
        int rest = first;
        Length at = piece(design, first).box.min[axis];
        for (std::size_t k = 0; k + 1 < lengths.size(); ++k) {
          at += lengths[k];
          const auto [lo, hi] = split_piece(state_, design, rest, axis, at);
          out.push_back(lo);
          rest = hi;
        }
        out.push_back(rest);
        return out;
      };
      const std::vector<int> pieces = cut_into(c.d, c.q, c.ax, cut);
      // The other members of Q's class, cut at the same offsets along the matching axis.
      std::vector<std::pair<int, std::vector<int>>> others;
      bool others_ok = true;
      for (const Member& m : qclass.members) {
        if (m.design == c.d && m.piece == c.q) continue;
        int a2 = -1;
        for (int a = 0; a < 3; ++a) {
          if (m.perm[static_cast<std::size_t>(a)] == qperm[static_cast<std::size_t>(c.ax)]) a2 = a;
        }
        const Box mb = piece(m.design, m.piece).box;
        if (a2 < 0 || mb.size()[a2] != tq) {
          others_ok = false;
          break;
        }
        others.emplace_back(m.design, cut_into(m.design, m.piece, a2, cut));
      }
      if (!others_ok) {
        restore(state_, snapshot_);
        continue;
      }
      std::vector<std::vector<int>> partner_pieces;
      for (const auto& [pp, reversed] : partners) {
        std::vector<Length> pcut = cut;
        if (reversed) std::reverse(pcut.begin(), pcut.end());
        partner_pieces.push_back(cut_into(c.d, pp, c.ax, pcut));
      }
      // Without partial splits a whole split is kept only when every piece is matched, so the
      // first piece left unmatched decides it: the rest are not tried (the attempt is undone
      // anyway, and they change nothing else).
      const bool all_or_nothing = !c.partial && !params_.partial_splits;
      bool missed = false;
      const auto decided = [&] { return all_or_nothing && missed; };
      std::size_t matched = 0;
      for (std::size_t k = 0; k < pieces.size() && !decided(); ++k) {
        if (slot[k] < 0) continue;
        const auto& m = members[static_cast<std::size_t>(slot[k])];
        if (form(problem_, state_, c.d, pieces[k], m.first, m.second, &memo_))
          ++matched;
        else
          missed = true;
      }
      std::size_t others_matched = 0;
      std::size_t others_total = 0;
      for (const auto& [od, op] : others) {
        for (std::size_t k = 0; k < op.size() && !decided(); ++k) {
          ++others_total;
          if (form(problem_, state_, c.d, pieces[k], od, op[k], &memo_))
            ++others_matched;
          else
            missed = true;
        }
      }
      bool partners_ok = true;
      for (const auto& mp : partner_pieces) {
        for (int x : mp) partners_ok = partners_ok && !decided() && match_best(c.d, x);
      }
      const bool full =
          !c.partial && matched == members.size() && others_matched == others_total && partners_ok;
      bool keep = full;
      if (!keep && (params_.partial_splits || c.remainder()) && matched > 0) {
        const Terms after = terms(problem_, state_);
        keep = after.objective > before.objective + 1e-9 && after.parts <= before.parts;
      }
      if (keep && within_alpha()) return true;
      restore(state_, snapshot_);
    }
    const auto& first = c.members.front();
    record(state_, c.d, c.q, FailKind::DifferentSubstructure, first.first, first.second, c.score);
    return false;
  }

  // Whether every cage is within alpha of its reference. Cutting a cage that was resized before
  // hands each piece the part of the reference on its side of the cut, so a piece at the grown
  // end may be changed by more than alpha although nothing resized it since (step 3 checks a
  // piece only when it resizes it).
  bool within_alpha() const {
    for (const DesignState& ds : state_.designs) {
      for (const Piece& p : ds.pieces) {
        if (p.alive && !p.extra && relative_change(p.box, p.ref) > params_.alpha + 1e-12) return false;
      }
    }
    return true;
  }

  // Step 4: draw split candidates by score until one succeeds, full splits before partial ones.
  bool split() {
    std::vector<SplitCandidate> all = split_candidates();
    for (int partial = 0; partial < 2; ++partial) {
      std::vector<SplitCandidate> candidates;
      for (const SplitCandidate& c : all) {
        if (c.partial == (partial == 1)) candidates.push_back(c);
      }
      while (!candidates.empty()) {
        weights_.resize(candidates.size());
        for (std::size_t k = 0; k < candidates.size(); ++k) weights_[k] = weight(candidates[k].score);
        const std::size_t k = random_.weighted(weights_);
        const SplitCandidate c = candidates[k];
        candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(k));
        if (try_split(c)) return true;
        state_.failed_splits.push_back(c.key());
      }
    }
    return false;
  }

  const Problem& problem_;
  const Params& params_;
  RunState& state_;
  Random& random_;
  int n_;
  // The state before a split attempt: one per thread (a run stays on its thread), kept across
  // attempts and runs so that taking it reuses its buffers.
  RunState& snapshot_ = thread_snapshot();
  static RunState& thread_snapshot() {
    thread_local RunState snapshot;
    return snapshot;
  }
  // The resizes worked out so far in the run.
  ResizeMemo memo_;
  // Per design, its alive pieces at a revision of it (see alive()).
  struct AliveList {
    bool listed = false;
    std::uint64_t revision = 0;
    std::vector<int> pieces;
  };
  std::vector<AliveList> alive_lists_;
  // Scratch reused across the run's many pool rebuilds.
  std::vector<double> sim_;
  std::vector<std::array<double, 3>> sorted_;
  std::vector<std::size_t> offset_;
  std::vector<std::vector<int>> alive_;
  std::vector<double> weights_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

Random::Random(std::uint64_t base, std::uint64_t run) {
  SeedSequence seq({static_cast<std::uint32_t>(base), static_cast<std::uint32_t>(base >> 32),
                    static_cast<std::uint32_t>(run), static_cast<std::uint32_t>(run >> 32)});
  engine_.seed(seq);
}

double Random::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

std::size_t Random::below(std::size_t n) {
  __extension__ typedef unsigned __int128 Wide;
  return static_cast<std::size_t>((static_cast<Wide>(engine_()) * static_cast<Wide>(n)) >> 64);
}

std::size_t Random::weighted(const std::vector<double>& weights) {
  double total = 0.0;
  for (double w : weights) total += w;
  if (!(total > 0.0)) return below(weights.size());
  const double u = uniform() * total;
  double acc = 0.0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0.0) continue;
    acc += weights[i];
    last = i;
    if (u < acc) return i;
  }
  return last;
}

Problem::Problem(const CageSet& cages, const SemanticsSet& semantics, Params params) : cages_(&cages), params_(params) {
  const std::size_t n = cages.designs.size();
  if (n > 64) throw std::invalid_argument("decomposers.bipartite: at most 64 designs can be co-decomposed");
  initial_.designs.resize(n);
  initial_.failures.resize(n);
  initial_.split_order.resize(n);
  initial_.proposals.resize(n);
  initial_.alignments.assign(n * n, PairAlignment{});
  flips_.resize(n);
  group_masks_.assign(n, 0);
  for (std::size_t d = 0; d < n; ++d) group_masks_[d] = std::uint64_t{1} << d;
  for (const std::vector<int>& group : params_.together) {
    std::uint64_t mask = 0;
    for (int d : group) {
      if (d >= 0 && static_cast<std::size_t>(d) < n) mask |= std::uint64_t{1} << d;
    }
    for (int d : group) {
      if (d >= 0 && static_cast<std::size_t>(d) < n) group_masks_[static_cast<std::size_t>(d)] |= mask;
    }
    grouped_ = grouped_ || group.size() > 1;
  }
  for (std::size_t d = 0; d < n; ++d) {
    const DesignCages& in = cages.designs[d];
    const DesignSemantics* sem = d < semantics.designs.size() ? &semantics.designs[d] : nullptr;
    DesignState& ds = initial_.designs[d];
    const std::size_t count = in.cages.size();
    input_counts_.push_back(count);
    for (std::size_t c = 0; c < count; ++c) {
      Piece p;
      p.box = in.cages[c].box;
      p.ref = p.box;
      p.origin = static_cast<int>(c);
      p.cls = static_cast<int>(initial_.classes.size());
      ds.pieces.push_back(p);
      PartClass cls;
      cls.size = p.box.size();
      cls.members.push_back(Member{static_cast<int>(d), static_cast<int>(c), {0, 1, 2}});
      cls.designs = std::uint64_t{1} << d;
      initial_.classes.push_back(std::move(cls));
    }
    for (const CageContact& c : in.contacts)
      ds.required.emplace_back(static_cast<int>(c.a.value), static_cast<int>(c.b.value));
    flips_[d].assign(count * count, 0xFF);
    if (sem) {
      for (std::size_t g = 0; g < sem->groups.size(); ++g) {
        const SymmetryGroup& group = sem->groups[g];
        for (CageId m : group.cages) {
          if (m.value < count) ds.pieces[m.value].group = static_cast<int>(g);
        }
        // The axes flipped between two members: a breadth-first walk over the symmetries
        // producing the group (a mirror flips its axis, the half-turn flips x and y).
        for (CageId start : group.cages) {
          std::vector<std::uint8_t>& row = flips_[d];
          std::vector<std::pair<std::uint32_t, std::uint8_t>> frontier{{start.value, 0}};
          row[start.value * count + start.value] = 0;
          for (std::size_t head = 0; head < frontier.size(); ++head) {
            const auto [cur, mask] = frontier[head];
            for (std::size_t s : group.symmetries) {
              const Symmetry& sym = sem->symmetries[s];
              const std::uint32_t next = sym.image[cur].value;
              const std::uint8_t flip =
                  sym.kind == SymmetryKind::Mirror ? static_cast<std::uint8_t>(1u << sym.axis) : std::uint8_t{3};
              const std::uint8_t nm = static_cast<std::uint8_t>(mask ^ flip);
              if (row[start.value * count + next] != 0xFF) continue;
              row[start.value * count + next] = nm;
              frontier.emplace_back(next, nm);
            }
          }
        }
      }
      for (const Alignment& a : sem->alignments) {
        PlaneGroup g{a.plane.normal, {}, true, false};
        for (CageId c : a.cages) g.pieces.push_back(static_cast<int>(c.value));
        ds.planes.push_back(std::move(g));
      }
      for (const FlushContact& f : sem->flush_contacts) {
        for (const FacePlane& plane : f.planes) {
          ds.planes.push_back(
              PlaneGroup{plane.normal, {static_cast<int>(f.a.value), static_cast<int>(f.b.value)}, true, true});
        }
      }
    }
    ds.refresh_touches();
    initial_.failures[d].assign(count, Failure{});
    const Box bounds = in.bounds();
    const Vec3i ext = bounds.size();
    floors_.push_back(bounds.min.z);
    const Length extent = std::max({ext.x, ext.y, ext.z, Length{1}});
    extents_.push_back(extent);
    max_moves_.push_back(static_cast<Length>(std::llround(params_.max_move * static_cast<double>(extent))));
  }
  good_seeds_.assign(n * n, {});
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& ai = cages.designs[i].cages;
      const auto& aj = cages.designs[j].cages;
      std::vector<std::array<double, 3>> ci;
      std::vector<std::array<double, 3>> cj;
      for (const Cage& c : ai) ci.push_back(centroid(c.box));
      for (const Cage& c : aj) cj.push_back(centroid(c.box));
      std::vector<std::pair<std::pair<int, int>, double>> seeds;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < ai.size(); ++a) {
        for (std::size_t b = 0; b < aj.size(); ++b) {
          if (cage_similarity(ai[a].box.size(), aj[b].box.size()) <= params_.sigma) continue;
          double cost = 0.0;
          align_by_seed(ci, cj, ci[a], cj[b], &cost);
          seeds.push_back({{static_cast<int>(a), static_cast<int>(b)}, cost});
          best = std::min(best, cost);
        }
      }
      const double scale = static_cast<double>(std::max(extents_[i], extents_[j]));
      for (const auto& [seed, cost] : seeds) {
        if (cost <= best * 1.1 + 1e-6 * scale) good_seeds_[i * n + j].push_back(seed);
      }
    }
  }
}

std::uint8_t Problem::flip(int design, int a, int b) const {
  const std::size_t count = input_counts_[static_cast<std::size_t>(design)];
  if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= count || static_cast<std::size_t>(b) >= count) return 0xFF;
  return flips_[static_cast<std::size_t>(design)][static_cast<std::size_t>(a) * count + static_cast<std::size_t>(b)];
}

bool form(const Problem& problem, RunState& state, int d1, int p1, int d2, int p2, ResizeMemo* memo) {
  const Params& params = problem.params();
  Piece& a = state.designs[static_cast<std::size_t>(d1)].pieces[static_cast<std::size_t>(p1)];
  Piece& b = state.designs[static_cast<std::size_t>(d2)].pieces[static_cast<std::size_t>(p2)];
  const int ia = a.cls;
  const int ib = b.cls;
  if (ia == ib) return true;
  if (problem.conflict(state.classes[static_cast<std::size_t>(ia)].designs,
                       state.classes[static_cast<std::size_t>(ib)].designs)) {
    record(state, d1, p1, FailKind::PartnersTaken, d2, p2, 0.0);
    record(state, d2, p2, FailKind::PartnersTaken, d1, p1, 0.0);
    return false;
  }
  const Vec3i sa = a.box.size();
  const Vec3i sb = b.box.size();
  std::array<int, 3> pi{0, 1, 2};
  cage_similarity(sa, sb, &pi);
  std::array<int, 3> pinv{};
  for (int ax = 0; ax < 3; ++ax) pinv[static_cast<std::size_t>(pi[static_cast<std::size_t>(ax)])] = ax;

  const auto member_of = [&](int cls, int d, int p) -> const Member& {
    for (const Member& m : state.classes[static_cast<std::size_t>(cls)].members) {
      if (m.design == d && m.piece == p) return m;
    }
    throw std::logic_error("decomposers.bipartite: a piece is not a member of its class");
  };
  const std::array<int, 3> perm_a = member_of(ia, d1, p1).perm;
  const std::array<int, 3> perm_b = member_of(ib, d2, p2).perm;

  // Targets: per axis, the size of one of the two (the least volume change keeps one of them on
  // every axis). Each is expressed as the new canonical sizes of both classes.
  struct Target {
    Vec3i new_a;
    Vec3i new_b;
    double cost = 0.0;
    double worst = 0.0;
    int mask = 0;
  };
  std::vector<Target> targets;
  int differing = 0;
  for (int ax = 0; ax < 3; ++ax) {
    if (sa[ax] != sb[pi[static_cast<std::size_t>(ax)]]) differing |= 1 << ax;
  }
  double least_worst = std::numeric_limits<double>::infinity();
  for (int mask = 0; mask < 8; ++mask) {
    if ((mask & ~differing) != 0) continue;
    Vec3i t;
    for (int ax = 0; ax < 3; ++ax) t[ax] = (mask >> ax) & 1 ? sb[pi[static_cast<std::size_t>(ax)]] : sa[ax];
    Target tg;
    tg.mask = mask;
    Vec3i nb;
    for (int ax = 0; ax < 3; ++ax) {
      tg.new_a[perm_a[static_cast<std::size_t>(ax)]] = t[ax];
      nb[pi[static_cast<std::size_t>(ax)]] = t[ax];
    }
    for (int k = 0; k < 3; ++k) tg.new_b[perm_b[static_cast<std::size_t>(k)]] = nb[k];
    // The change of every cage of both classes, measured centred against its reference size
    // (the placement is chosen later; anchored resizes nest, so this is what they will give).
    for (int side = 0; side < 2; ++side) {
      const PartClass& c = state.classes[static_cast<std::size_t>(side == 0 ? ia : ib)];
      const Vec3i& canon = side == 0 ? tg.new_a : tg.new_b;
      for (const Member& m : c.members) {
        Vec3i ws;
        for (int ax = 0; ax < 3; ++ax) ws[ax] = canon[m.perm[static_cast<std::size_t>(ax)]];
        const Piece& pc = state.designs[static_cast<std::size_t>(m.design)].pieces[static_cast<std::size_t>(m.piece)];
        const double change = 1.0 - centred_iou(ws, pc.ref.size());
        tg.cost += change;
        tg.worst = std::max(tg.worst, change);
      }
    }
    least_worst = std::min(least_worst, tg.worst);
    if (tg.worst <= params.alpha + 1e-12) targets.push_back(tg);
  }
  if (targets.empty()) {
    record(state, d1, p1, FailKind::ResizeTooLarge, d2, p2, least_worst);
    record(state, d2, p2, FailKind::ResizeTooLarge, d1, p1, least_worst);
    return false;
  }
  std::stable_sort(targets.begin(), targets.end(), [](const Target& x, const Target& y) { return x.cost < y.cost; });

  FailKind reason = FailKind::None;
  int reason_design = -1;
  int reason_plane = -1;
  for (const Target& tg : targets) {
    std::vector<std::pair<int, Edit>> edits;
    bool ok = true;
    for (int side = 0; side < 2 && ok; ++side) {
      const PartClass& c = state.classes[static_cast<std::size_t>(side == 0 ? ia : ib)];
      const Vec3i& canon = side == 0 ? tg.new_a : tg.new_b;
      for (const Member& m : c.members) {
        Vec3i ws;
        for (int ax = 0; ax < 3; ++ax) ws[ax] = canon[m.perm[static_cast<std::size_t>(ax)]];
        const Piece& pc = state.designs[static_cast<std::size_t>(m.design)].pieces[static_cast<std::size_t>(m.piece)];
        if (pc.box.size() == ws) continue;
        Edit e = memo ? memo->resize(problem, state, m.design, m.piece, ws)
                      : resize_edit(problem, state, m.design, m.piece, ws);
        if (e.fail != FailKind::None) {
          if (priority(e.fail) > priority(reason)) {
            reason = e.fail;
            reason_design = m.design;
            reason_plane = e.broken_plane;
          }
          ok = false;
          break;
        }
        edits.emplace_back(m.design, std::move(e));
      }
    }
    if (!ok) continue;
    for (const auto& [d, e] : edits) commit(state, d, e);
    // Merge b's class into a's: b's canonical axis perm_b[k] is a's canonical axis
    // perm_a[pinv[k]], so each member of b re-expresses its axes through that map.
    std::array<int, 3> to_a{};
    for (int k = 0; k < 3; ++k)
      to_a[static_cast<std::size_t>(perm_b[static_cast<std::size_t>(k)])] =
          perm_a[static_cast<std::size_t>(pinv[static_cast<std::size_t>(k)])];
    PartClass& ca = state.classes[static_cast<std::size_t>(ia)];
    PartClass& cb = state.classes[static_cast<std::size_t>(ib)];
    ca.size = tg.new_a;
    for (Member m : cb.members) {
      for (int k = 0; k < 3; ++k)
        m.perm[static_cast<std::size_t>(k)] = to_a[static_cast<std::size_t>(m.perm[static_cast<std::size_t>(k)])];
      state.designs[static_cast<std::size_t>(m.design)].pieces[static_cast<std::size_t>(m.piece)].cls = ia;
      ca.members.push_back(m);
    }
    ca.designs |= cb.designs;
    cb.members.clear();
    cb.designs = 0;
    cb.alive = false;
    mark_members_changed(state, ia);
    return true;
  }
  const FailKind kind = reason == FailKind::None ? FailKind::BreaksSemantics : reason;
  record(state, d1, p1, kind, d2, p2, least_worst, reason_design, reason_plane);
  record(state, d2, p2, kind, d1, p1, least_worst, reason_design, reason_plane);
  return false;
}

void mark_changed(RunState& state, int design) {
  state.designs[static_cast<std::size_t>(design)].revision = ++state.revisions_given;
}

void mark_members_changed(RunState& state, int cls) {
  for (const Member& m : state.classes[static_cast<std::size_t>(cls)].members) mark_changed(state, m.design);
}

void restore(RunState& state, const RunState& snapshot) {
  const std::uint64_t given = state.revisions_given;
  state = snapshot;
  state.revisions_given = given;
}

RunResult run(const Problem& problem, std::uint64_t base_seed, std::size_t run_index) {
  RunResult result;
  result.run = run_index;
  result.state = problem.initial();
  Random random(base_seed, run_index);
  Runner runner(problem, result.state, random);
  runner.run();
  evaluate(problem, result);
  return result;
}

double design_c3(const Problem& problem, const RunState& state, int d) {
  const DesignState& ds = state.designs[static_cast<std::size_t>(d)];
  const std::size_t inputs = problem.cages().designs[static_cast<std::size_t>(d)].cages.size();
  std::vector<double> inter(inputs, 0.0);
  std::vector<double> vp(inputs, 0.0);
  std::vector<double> vr(inputs, 0.0);
  for (const Piece& p : ds.pieces) {
    if (!p.alive || p.extra || p.origin < 0) continue;
    const std::size_t o = static_cast<std::size_t>(p.origin);
    vp[o] += volume(p.box.size());
    vr[o] += p.ref.is_proper() ? volume(p.ref.size()) : 0.0;
    Box i;
    for (int ax = 0; ax < 3; ++ax) {
      i.min[ax] = std::max(p.box.min[ax], p.ref.min[ax]);
      i.max[ax] = std::min(p.box.max[ax], p.ref.max[ax]);
    }
    inter[o] += i.is_proper() ? volume(i.size()) : 0.0;
  }
  double c3 = 0.0;
  for (std::size_t o = 0; o < inputs; ++o) {
    const double uni = vp[o] + vr[o] - inter[o];
    c3 += uni > 0.0 ? inter[o] / uni : 0.0;
  }
  return c3;
}

void evaluate(const Problem& problem, RunResult& result) {
  const Terms t = terms(problem, result.state);
  result.objective = t.objective;
  result.c1 = t.c1;
  result.c2 = t.c2;
  result.c3 = t.c3;
  result.spread = t.spread;
}

Terms terms(const Problem& problem, const RunState& s) {
  Terms result;
  const Params& params = problem.params();
  const int n = problem.design_count();
  std::vector<double> count(static_cast<std::size_t>(n), 0.0);
  result.c3 = 0.0;
  for (int d = 0; d < n; ++d) {
    for (const Piece& p : s.designs[static_cast<std::size_t>(d)].pieces) {
      if (p.alive && !p.extra) count[static_cast<std::size_t>(d)] += 1.0;
    }
    result.c3 += design_c3(problem, s, d);
  }
  result.c1 = 0.0;
  result.c2 = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const std::uint64_t both = (std::uint64_t{1} << i) | (std::uint64_t{1} << j);
      double edges = 0.0;
      for (const PartClass& c : s.classes) {
        if (c.alive && (c.designs & both) == both) edges += 1.0;
      }
      result.c1 += edges;
      result.c2 += count[static_cast<std::size_t>(i)] + count[static_cast<std::size_t>(j)] - edges;
    }
  }
  result.objective = params.w1 * result.c1 - params.w2 * result.c2 + params.w3 * result.c3;
  for (const PartClass& c : s.classes) {
    if (c.alive && !c.members.empty()) ++result.parts;
  }
  // The spread: per pair of designs, their input bounds' centres laid on each other and the
  // best of four quarter turns about z, the distances of the corresponded cages summed.
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const auto ci = centroid(problem.cages().designs[static_cast<std::size_t>(i)].bounds());
      const auto cj = centroid(problem.cages().designs[static_cast<std::size_t>(j)].bounds());
      std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>> pairs;
      for (const PartClass& c : s.classes) {
        if (!c.alive) continue;
        const Member* mi = nullptr;
        const Member* mj = nullptr;
        for (const Member& m : c.members) {
          if (m.design == i) mi = &m;
          if (m.design == j) mj = &m;
        }
        if (!mi || !mj) continue;
        auto a = centroid(s.designs[static_cast<std::size_t>(i)].pieces[static_cast<std::size_t>(mi->piece)].box);
        auto b = centroid(s.designs[static_cast<std::size_t>(j)].pieces[static_cast<std::size_t>(mj->piece)].box);
        for (int k = 0; k < 3; ++k) {
          a[static_cast<std::size_t>(k)] -= ci[static_cast<std::size_t>(k)];
          b[static_cast<std::size_t>(k)] -= cj[static_cast<std::size_t>(k)];
        }
        pairs.emplace_back(a, b);
      }
      if (pairs.empty()) continue;
      double best = std::numeric_limits<double>::infinity();
      for (int t = 0; t < 4; ++t) {
        double sum = 0.0;
        for (const auto& [a, b] : pairs) sum += distance(a, turn(b, t));
        best = std::min(best, sum);
      }
      result.spread += best / static_cast<double>(std::max(problem.extent(i), problem.extent(j)));
    }
  }
  return result;
}

std::vector<Length> signature(const RunState& state) {
  std::vector<std::vector<Length>> classes;
  for (const PartClass& c : state.classes) {
    if (!c.alive || c.members.empty()) continue;
    std::vector<std::vector<Length>> members;
    for (const Member& m : c.members) {
      const Box& b = state.designs[static_cast<std::size_t>(m.design)].pieces[static_cast<std::size_t>(m.piece)].box;
      members.push_back({m.design, b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z});
    }
    std::sort(members.begin(), members.end());
    std::vector<Length> flat;
    for (const auto& m : members) flat.insert(flat.end(), m.begin(), m.end());
    flat.push_back(-1);
    classes.push_back(std::move(flat));
  }
  std::sort(classes.begin(), classes.end());
  std::vector<Length> out;
  for (const auto& c : classes) out.insert(out.end(), c.begin(), c.end());
  return out;
}

}  // namespace rif::plugins::decomposers::engine
