#include "plane_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

#include "rif/config/diagnostics.hpp"
#include "rif/io/mesh.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::cage_fitters {

namespace {

namespace fs = std::filesystem;

constexpr const char* kStage = "cage_fitters.plane_grid";

// Volumes of boxes in cubic micrometres overflow 64 bits beyond about 2 m a side, so the box
// search compares them exactly in 128 bits.
__extension__ typedef __int128 Volume;

// One triangle's vote for a plane.
struct Vote {
  double offset = 0;
  double area = 0;
};

// A candidate grid plane on one axis.
struct Plane {
  double offset = 0;  // mm
  double weight = 0;  // mm^2 of triangles that voted for it; 0 for a bounding-box side
};

// The area-weighted median offset of votes[begin, end), which are sorted by offset.
double weighted_median(const std::vector<Vote>& votes, std::size_t begin, std::size_t end, double total) {
  double sum = 0;
  for (std::size_t i = begin; i < end; ++i) {
    sum += votes[i].area;
    if (sum * 2 >= total) return votes[i].offset;
  }
  return votes[end - 1].offset;
}

// Steps 1 and 2 of the file comment for one axis: votes -> clusters -> filtered planes.
std::vector<Plane> axis_planes(std::vector<Vote> votes, double lo, double hi, const PlaneGridCageFitter::Options& o) {
  std::sort(votes.begin(), votes.end(), [](const Vote& a, const Vote& b) {
    return a.offset != b.offset ? a.offset < b.offset : a.area < b.area;
  });
  std::vector<Plane> planes;
  for (std::size_t i = 0; i < votes.size();) {
    std::size_t j = i;
    double area = 0;
    while (j < votes.size() && votes[j].offset - votes[i].offset <= o.plane_tolerance) area += votes[j++].area;
    if (area >= o.min_plane_area) planes.push_back({weighted_median(votes, i, j, area), area});
    i = j;
  }
  planes.push_back({lo, 0});
  planes.push_back({hi, 0});
  std::sort(planes.begin(), planes.end(), [](const Plane& a, const Plane& b) { return a.offset < b.offset; });

  // Merge planes closer than min_thickness, closest pair first, into the heavier one. Quadratic,
  // but an axis has tens of planes.
  while (planes.size() > 2) {
    std::size_t best = planes.size();
    double gap = o.min_thickness;
    for (std::size_t k = 0; k + 1 < planes.size(); ++k) {
      const double g = planes[k + 1].offset - planes[k].offset;
      if (g < gap) {
        gap = g;
        best = k;
      }
    }
    if (best == planes.size()) break;
    // On equal weight (two bounding-box sides) the outer one stays, so the grid spans the mesh.
    const bool keep_lower = planes[best].weight > planes[best + 1].weight ||
                            (planes[best].weight == planes[best + 1].weight && best == 0);
    planes.erase(planes.begin() + static_cast<std::ptrdiff_t>(keep_lower ? best + 1 : best));
  }
  return planes;
}

// The index range [first, last) of grid cells along one axis whose open interval meets the
// closed interval [lo, hi] (mm).
std::pair<std::size_t, std::size_t> cell_range(const std::vector<double>& planes_mm, double lo, double hi) {
  // Cell c spans (planes[c], planes[c + 1]).
  const auto first = static_cast<std::size_t>(std::upper_bound(planes_mm.begin(), planes_mm.end(), lo) - planes_mm.begin());
  const auto end = static_cast<std::size_t>(std::lower_bound(planes_mm.begin(), planes_mm.end(), hi) - planes_mm.begin());
  const std::size_t cells = planes_mm.size() - 1;
  const std::size_t a = first == 0 ? 0 : first - 1;
  return {std::min(a, cells), std::min(end, cells)};
}

// A box of cells, half-open index ranges.
struct CellBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};
  Volume volume = 0;
};

// The tie rule of the file comment: larger volume, then smaller min corner (z, y, x), then
// smaller max corner.
bool better(const CellBox& a, const CellBox& b) {
  if (a.volume != b.volume) return a.volume > b.volume;
  const auto ka = std::tie(a.lo[2], a.lo[1], a.lo[0], a.hi[2], a.hi[1], a.hi[0]);
  const auto kb = std::tie(b.lo[2], b.lo[1], b.lo[0], b.hi[2], b.hi[1], b.hi[0]);
  return ka < kb;
}

// Step 4. A greedy cover: the free cells, and per pair of cell layers along one "layer" axis the
// best box spanning exactly those layers. Taking a box only invalidates the pairs that include
// one of its layers, so most pairs are not recomputed. Which axis serves as the layer axis does
// not change the best box (the tie rule is on world coordinates), only which other boxes are
// seen on the way (the candidates of the pilot search below).
class Greedy {
 public:
  Greedy(const std::array<std::vector<Length>, 3>& planes, std::vector<std::uint8_t> free, int layer_axis)
      : p_(&planes), free_(std::move(free)), l_(layer_axis), a_((layer_axis + 1) % 3), b_((layer_axis + 2) % 3) {
    for (int axis = 0; axis < 3; ++axis) n_[static_cast<std::size_t>(axis)] = static_cast<int>(planes[static_cast<std::size_t>(axis)].size()) - 1;
    const auto pairs = static_cast<std::size_t>(n(l_) * n(l_));
    cache_.assign(pairs, std::nullopt);
    valid_.assign(pairs, false);
  }

  // The best box of free cells, or nothing when no cell is free.
  std::optional<CellBox> best() {
    refresh();
    std::optional<CellBox> out;
    for (const auto& c : cache_) {
      if (c && (!out || better(*c, *out))) out = c;
    }
    return out;
  }

  // Every layer pair's best box (after refreshing), for the pilot search.
  std::vector<CellBox> candidates() {
    refresh();
    std::vector<CellBox> out;
    for (const auto& c : cache_) {
      if (c) out.push_back(*c);
    }
    return out;
  }

  void take(const CellBox& box) {
    for (int k = box.lo[2]; k < box.hi[2]; ++k) {
      for (int j = box.lo[1]; j < box.hi[1]; ++j) {
        for (int i = box.lo[0]; i < box.hi[0]; ++i) free_[cell(i, j, k)] = 0;
      }
    }
    const int lo = box.lo[static_cast<std::size_t>(l_)], hi = box.hi[static_cast<std::size_t>(l_)];
    for (int l0 = 0; l0 < hi; ++l0) {
      for (int l1 = std::max(l0, lo); l1 < n(l_); ++l1) valid_[pair(l0, l1)] = false;
    }
  }

  // Takes best boxes until none is left, or `limit` were taken; returns how many.
  std::size_t finish(std::vector<CellBox>* boxes = nullptr, std::size_t limit = SIZE_MAX) {
    std::size_t count = 0;
    while (count < limit) {
      const std::optional<CellBox> b = best();
      if (!b) break;
      take(*b);
      ++count;
      if (boxes) boxes->push_back(*b);
    }
    return count;
  }

  const std::vector<std::uint8_t>& free() const { return free_; }

  // Whether no face of `box` can be pushed out by one layer of free cells. The best box of a
  // layer pair along one axis need not be maximal along that axis; such boxes are dominated by
  // the maximal box that contains them and make poor candidates.
  bool maximal(const CellBox& box) const {
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        std::array<int, 3> lo = box.lo, hi = box.hi;
        const auto ax = static_cast<std::size_t>(axis);
        if (side == 0) {
          if (lo[ax] == 0) continue;
          hi[ax] = lo[ax];
          lo[ax] -= 1;
        } else {
          if (hi[ax] == n(axis)) continue;
          lo[ax] = hi[ax];
          hi[ax] += 1;
        }
        bool all = true;
        for (int k = lo[2]; k < hi[2] && all; ++k) {
          for (int j = lo[1]; j < hi[1] && all; ++j) {
            for (int i = lo[0]; i < hi[0] && all; ++i) all = free_[cell(i, j, k)] != 0;
          }
        }
        if (all) return false;
      }
    }
    return true;
  }

  // Cells visited so far: a deterministic measure of the work done.
  std::uint64_t work() const { return work_; }

 private:
  int n(int axis) const { return n_[static_cast<std::size_t>(axis)]; }
  std::size_t cell(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n_[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(k));
  }
  std::size_t cell_at(int l, int a, int b) const {
    std::array<int, 3> c{};
    c[static_cast<std::size_t>(l_)] = l;
    c[static_cast<std::size_t>(a_)] = a;
    c[static_cast<std::size_t>(b_)] = b;
    return cell(c[0], c[1], c[2]);
  }
  Length width(int axis, int from, int to) const {
    const auto& q = (*p_)[static_cast<std::size_t>(axis)];
    return q[static_cast<std::size_t>(to)] - q[static_cast<std::size_t>(from)];
  }
  std::size_t pair(int l0, int l1) const { return static_cast<std::size_t>(l0 * n(l_) + l1); }

  void refresh() {
    const int na = n(a_), nb = n(b_), nl = n(l_);
    mask_.resize(static_cast<std::size_t>(na * nb));
    for (int l0 = 0; l0 < nl; ++l0) {
      int last_invalid = -1;
      for (int l1 = l0; l1 < nl; ++l1) {
        if (!valid_[pair(l0, l1)]) last_invalid = l1;
      }
      if (last_invalid < 0) continue;
      std::fill(mask_.begin(), mask_.end(), std::uint8_t{1});
      bool empty = false;
      for (int l1 = l0; l1 <= last_invalid; ++l1) {
        if (!empty) {
          bool any = false;
          for (int b = 0; b < nb; ++b) {
            for (int a = 0; a < na; ++a) {
              std::uint8_t& m = mask_[static_cast<std::size_t>(a + na * b)];
              m = static_cast<std::uint8_t>(m & free_[cell_at(l1, a, b)]);
              any = any || m;
            }
          }
          work_ += static_cast<std::uint64_t>(na * nb);
          empty = !any;
        }
        if (!valid_[pair(l0, l1)]) {
          cache_[pair(l0, l1)] = empty ? std::nullopt : best_rectangle(l0, l1 + 1);
          valid_[pair(l0, l1)] = true;
        }
      }
    }
  }

  // The best rectangle of ones in the mask (na by nb) under the tie rule, as a box spanning the
  // layers [l0, l1): per row b, the largest rectangle in the histogram of runs of ones ending
  // at the row, whose bars have unequal widths.
  std::optional<CellBox> best_rectangle(int l0, int l1) {
    const int na = n(a_), nb = n(b_);
    const Length dl = width(l_, l0, l1);
    start_.assign(static_cast<std::size_t>(na), -1);  // first row of the run ending here; -1: none
    std::optional<CellBox> out;
    work_ += static_cast<std::uint64_t>(na * nb);
    for (int b = 0; b < nb; ++b) {
      for (int a = 0; a < na; ++a) {
        int& s = start_[static_cast<std::size_t>(a)];
        if (!mask_[static_cast<std::size_t>(a + na * b)]) {
          s = -1;
        } else if (s < 0) {
          s = b;
        }
      }
      // A bar's height is the width of rows [start, b]: a later start is a lower bar.
      auto height = [&](int a) -> Length {
        if (a >= na) return 0;
        const int s = start_[static_cast<std::size_t>(a)];
        return s < 0 ? 0 : width(b_, s, b + 1);
      };
      stack_.clear();
      for (int a = 0; a <= na; ++a) {
        const Length h = height(a);
        while (!stack_.empty() && height(stack_.back()) >= h) {
          const int t = stack_.back();
          stack_.pop_back();
          const Length ht = height(t);
          if (ht == 0) continue;
          const int left = stack_.empty() ? 0 : stack_.back() + 1;
          CellBox c;
          c.lo[static_cast<std::size_t>(l_)] = l0;
          c.hi[static_cast<std::size_t>(l_)] = l1;
          c.lo[static_cast<std::size_t>(a_)] = left;
          c.hi[static_cast<std::size_t>(a_)] = a;
          c.lo[static_cast<std::size_t>(b_)] = start_[static_cast<std::size_t>(t)];
          c.hi[static_cast<std::size_t>(b_)] = b + 1;
          c.volume = static_cast<Volume>(width(a_, left, a)) * static_cast<Volume>(ht) * static_cast<Volume>(dl);
          if (!out || better(c, *out)) out = c;
        }
        stack_.push_back(a);
      }
    }
    return out;
  }

  const std::array<std::vector<Length>, 3>* p_;
  std::vector<std::uint8_t> free_;
  int l_, a_, b_;
  std::array<int, 3> n_{};
  std::vector<std::optional<CellBox>> cache_;
  std::vector<bool> valid_;
  std::uint64_t work_ = 0;
  // Scratch space, kept to avoid reallocation.
  std::vector<std::uint8_t> mask_;
  std::vector<int> start_;
  std::vector<int> stack_;
};

bool same_box(const CellBox& a, const CellBox& b) { return a.lo == b.lo && a.hi == b.hi; }

// How many candidates the pilot search rolls out per step, at most, and how much work (cells
// visited) it may spend in all; beyond that it rolls out fewer, down to the plain greedy.
constexpr std::size_t kPilotCandidates = 6;
constexpr std::uint64_t kPilotWork = 20'000'000;

// The cover of step 4. Plain largest-first greedy can pierce a board with a larger one that
// happens to reach through it (a bed platform running through the headboard splits the
// headboard in two), so each step is decided by a pilot search: the few largest candidate boxes
// (each layer pair's best box along each of the three axes, if it is maximal) are each taken tentatively and the
// rest is finished greedily; the candidate whose completion needs the fewest boxes is taken
// (ties: the larger box, by the tie rule). The first candidate is the greedy choice itself, so
// the result never has more boxes than the plain greedy cover.
std::vector<CellBox> cover(const std::array<std::vector<Length>, 3>& planes, const std::vector<std::uint8_t>& inside) {
  std::vector<CellBox> plain;
  Greedy probe(planes, inside, 2);
  const std::size_t plain_count = probe.finish(&plain);
  if (plain_count <= 1) return plain;
  const std::uint64_t rollout = std::max<std::uint64_t>(probe.work(), 1);
  const std::uint64_t affordable = kPilotWork / (rollout * plain_count);
  const std::size_t k = static_cast<std::size_t>(std::min<std::uint64_t>(kPilotCandidates, affordable));
  if (k < 2) return plain;

  std::vector<CellBox> out;
  Greedy state(planes, inside, 2);
  for (;;) {
    std::vector<CellBox> candidates = state.candidates();
    for (int axis = 0; axis < 2; ++axis) {
      Greedy other(planes, state.free(), axis);
      for (const CellBox& c : other.candidates()) candidates.push_back(c);
    }
    if (candidates.empty()) break;
    // The greedy choice (the best of all) is always maximal, so this never empties the list.
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const CellBox& c) { return !state.maximal(c); }),
                     candidates.end());
    std::sort(candidates.begin(), candidates.end(), better);
    candidates.erase(std::unique(candidates.begin(), candidates.end(), same_box), candidates.end());
    if (candidates.size() > k) candidates.resize(k);
    std::size_t chosen = 0, fewest = SIZE_MAX;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      Greedy trial = state;
      trial.take(candidates[c]);
      // A completion that reaches the best count so far cannot win: stop it there.
      const std::size_t count = trial.finish(nullptr, fewest);
      if (count < fewest) {
        fewest = count;
        chosen = c;
      }
    }
    state.take(candidates[chosen]);
    out.push_back(candidates[chosen]);
  }
  return out.size() <= plain.size() ? out : plain;
}

std::string mm_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

PlaneGridFit fit_plane_grid(const TriangleMesh& mesh, const PlaneGridCageFitter::Options& o) {
  PlaneGridFit fit;
  if (mesh.triangles.empty()) return fit;
  const BoundsD bounds = mesh_bounds(mesh);
  const double cos_tol = std::cos(o.normal_tolerance_deg * std::numbers::pi / 180.0);

  // Step 1: votes. Remember each triangle's axis (or -1) and offset for the cut-cell test.
  std::array<std::vector<Vote>, 3> votes;
  std::vector<int> tri_axis(mesh.triangles.size(), -1);
  std::vector<double> tri_offset(mesh.triangles.size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& a = mesh.vertices[mesh.triangles[t][0]];
    const auto& b = mesh.vertices[mesh.triangles[t][1]];
    const auto& c = mesh.vertices[mesh.triangles[t][2]];
    const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const std::array<double, 3> v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len == 0) continue;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (std::abs(n[axis]) / len >= cos_tol) {
        tri_axis[t] = static_cast<int>(axis);
        tri_offset[t] = (a[axis] + b[axis] + c[axis]) / 3.0;
        votes[axis].push_back({tri_offset[t], len / 2});
        break;
      }
    }
  }

  // Step 2: planes per axis, snapped to the snap unit in micrometres.
  const Length snap_um = std::max<Length>(1, std::llround(o.snap * 1000.0));
  std::array<std::vector<double>, 3> planes_mm;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const std::vector<Plane> planes = axis_planes(std::move(votes[axis]), bounds.min[axis], bounds.max[axis], o);
    std::vector<Length>& out = fit.planes[axis];
    for (const Plane& p : planes) out.push_back(std::llround(p.offset * 1000.0 / static_cast<double>(snap_um)) * snap_um);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    if (out.size() < 2) return fit;  // thinner than the snap: nothing to fit
    for (Length p : out) planes_mm[axis].push_back(static_cast<double>(p) / 1000.0);
  }

  // Step 3: cell centres inside.
  std::array<std::vector<double>, 3> centres;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    for (std::size_t i = 0; i + 1 < planes_mm[axis].size(); ++i) {
      centres[axis].push_back((planes_mm[axis][i] + planes_mm[axis][i + 1]) / 2);
    }
  }
  const MeshQuery query(mesh);
  std::vector<std::uint8_t> inside = query.inside_grid(centres[0], centres[1], centres[2]);
  const std::size_t nx = centres[0].size(), ny = centres[1].size(), nz = centres[2].size();

  if (o.fill_samples > 0) {
    // Cells that a triangle off the grid planes passes through, by the triangle's bounding box.
    std::vector<std::uint8_t> cut(inside.size(), 0);
    const double on_plane = o.plane_tolerance + static_cast<double>(snap_um) / 2000.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (tri_axis[t] >= 0) {
        const auto& q = planes_mm[static_cast<std::size_t>(tri_axis[t])];
        const auto it = std::lower_bound(q.begin(), q.end(), tri_offset[t]);
        double d = std::numeric_limits<double>::infinity();
        if (it != q.end()) d = std::min(d, *it - tri_offset[t]);
        if (it != q.begin()) d = std::min(d, tri_offset[t] - *(it - 1));
        if (d <= on_plane) continue;
      }
      std::array<std::pair<std::size_t, std::size_t>, 3> range;
      bool any = true;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::uint32_t vi : mesh.triangles[t]) {
          lo = std::min(lo, mesh.vertices[vi][axis]);
          hi = std::max(hi, mesh.vertices[vi][axis]);
        }
        range[axis] = cell_range(planes_mm[axis], lo, hi);
        any = any && range[axis].first < range[axis].second;
      }
      if (!any) continue;
      for (std::size_t k = range[2].first; k < range[2].second; ++k) {
        for (std::size_t j = range[1].first; j < range[1].second; ++j) {
          for (std::size_t i = range[0].first; i < range[0].second; ++i) cut[i + nx * (j + ny * k)] = 1;
        }
      }
    }
    for (std::size_t k = 0; k < nz; ++k) {
      for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
          const std::size_t c = i + nx * (j + ny * k);
          if (!cut[c]) continue;
          ++fit.sampled_cells;
          const double ratio = query.fill_ratio({planes_mm[0][i], planes_mm[1][j], planes_mm[2][k]},
                                                {planes_mm[0][i + 1], planes_mm[1][j + 1], planes_mm[2][k + 1]},
                                                o.fill_samples);
          inside[c] = ratio >= o.min_fill ? 1 : 0;
        }
      }
    }
  }
  for (std::uint8_t b : inside) fit.inside_cells += b;

  // Steps 4 and 5.
  for (const CellBox& c : cover(fit.planes, inside)) {
    Box b;
    for (int axis = 0; axis < 3; ++axis) {
      const auto& p = fit.planes[static_cast<std::size_t>(axis)];
      b.min[axis] = p[static_cast<std::size_t>(c.lo[static_cast<std::size_t>(axis)])];
      b.max[axis] = p[static_cast<std::size_t>(c.hi[static_cast<std::size_t>(axis)])];
    }
    fit.boxes.push_back(b);
  }
  std::sort(fit.boxes.begin(), fit.boxes.end(), [](const Box& a, const Box& b) {
    return std::tie(a.min.z, a.min.y, a.min.x, a.max.z, a.max.y, a.max.x) <
           std::tie(b.min.z, b.min.y, b.min.x, b.max.z, b.max.y, b.max.x);
  });
  return fit;
}

DesignCages plane_grid_cages(const std::string& design, const TriangleMesh& mesh,
                             const PlaneGridCageFitter::Options& options) {
  const PlaneGridFit fit = fit_plane_grid(mesh, options);
  std::vector<Cage> cages;
  for (std::size_t i = 0; i < fit.boxes.size(); ++i) {
    cages.push_back(Cage{CageId{}, "cage_" + std::to_string(i + 1), fit.boxes[i]});
  }
  return make_design_cages(design, std::move(cages));
}

const config::Schema<PlaneGridCageFitter::Options>& PlaneGridCageFitter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("cage_fitters.plane_grid options");
    s.field("normal_tolerance_deg", &Options::normal_tolerance_deg,
            "degrees: a triangle votes for a plane when its normal is this close to an axis")
        .ge(0)
        .lt(45);
    s.field("plane_tolerance", &Options::plane_tolerance,
            "mm: votes this close to a cluster's first vote join the cluster")
        .ge(0);
    s.field("min_plane_area", &Options::min_plane_area,
            "mm^2: clusters of less area make no plane (tiny facets, scan noise)")
        .ge(0);
    s.field("min_thickness", &Options::min_thickness,
            "mm: planes on one axis closer than this merge into the heavier one")
        .ge(0);
    s.field("fill_samples", &Options::fill_samples,
            "lines per axis for measuring cells that non-grid geometry passes through (0: centre test only)")
        .ge(0)
        .le(16);
    s.field("min_fill", &Options::min_fill, "fraction of a measured cell's volume that must be inside").gt(0).le(1);
    s.field("snap", &Options::snap, "mm: plane offsets are rounded to multiples of this (0.001: whole micrometres)")
        .ge(0.001);
    return s;
  }();
  return schema;
}

PlaneGridCageFitter::PlaneGridCageFitter(Options options) : options_(options) {}

std::string_view PlaneGridCageFitter::stage_name() const { return kStage; }

DesignCages PlaneGridCageFitter::fit(const std::string& design, const TriangleMesh& mesh) const {
  return plane_grid_cages(design, mesh, options_);
}

std::string PlaneGridCageFitter::no_cages_message() const {
  return "no grid cell is inside the mesh (is it thinner than min_thickness = " + mm_text(options_.min_thickness) +
         " mm everywhere?)";
}

}  // namespace rif::plugins::cage_fitters

namespace rif::plugins {

void register_cage_fitters_plane_grid(Registry& registry) {
  registry.add_plugin<cage_fitters::PlaneGridCageFitter>(
      PluginKind::CageFitter, "plane_grid",
      "fits axis-aligned boxes to meshes: planes from the faces, a grid, the largest boxes first (the paper's method)");
}

}  // namespace rif::plugins
