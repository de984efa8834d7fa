#include "rif/graph/disjoint_sets.hpp"
#include "rif/model/semantics.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <numeric>
#include <set>
#include <utility>

namespace rif {

namespace {

using Index = CageId::value_type;

CageId id_at(std::size_t i) { return CageId(static_cast<Index>(i)); }

const char* axis_name(int axis) { return axis == 0 ? "x" : (axis == 1 ? "y" : "z"); }

// The largest difference between corresponding corner coordinates: the distance in which the
// tolerance is stated ("corners differ by at most").
Length corner_distance(const Box& a, const Box& b) {
  Length d = 0;
  for (int ax = 0; ax < 3; ++ax) {
    d = std::max({d, a.min[ax] > b.min[ax] ? a.min[ax] - b.min[ax] : b.min[ax] - a.min[ax],
                  a.max[ax] > b.max[ax] ? a.max[ax] - b.max[ax] : b.max[ax] - a.max[ax]});
  }
  return d;
}

// Finds the permutation a candidate symmetry induces on the cages, or leaves `image` empty when
// the boxes are not mapped onto one another. With a tolerance an image box may be near several
// cages, and taking the nearest for each one need not give a permutation; a bipartite matching
// (augmenting paths, candidates tried nearest first) finds one whenever one exists. Exact matching
// takes the same path: each image then has at most one candidate (cages do not overlap), so the
// matching costs nothing extra, and duplicated boxes in a broken design are still handled.
std::vector<CageId> match_images(const std::vector<Cage>& cages, const Symmetry& s, Length tolerance) {
  const std::size_t n = cages.size();
  // Cages sorted by min.x, so that the candidates for an image are looked up in a window of
  // min.x instead of among all cages (mesh fitters give hundreds of cages).
  std::vector<std::size_t> by_x(n);
  std::iota(by_x.begin(), by_x.end(), std::size_t{0});
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t l, std::size_t r) {
    return std::pair(cages[l].box.min.x, l) < std::pair(cages[r].box.min.x, r);
  });

  std::vector<std::vector<std::size_t>> candidates(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Box img = s.apply(cages[i].box);
    auto it = std::lower_bound(by_x.begin(), by_x.end(), img.min.x - tolerance,
                               [&](std::size_t c, Length x) { return cages[c].box.min.x < x; });
    std::vector<std::pair<Length, std::size_t>> near;
    for (; it != by_x.end() && cages[*it].box.min.x <= img.min.x + tolerance; ++it) {
      const Length d = corner_distance(img, cages[*it].box);
      if (d <= tolerance) near.emplace_back(d, *it);
    }
    if (near.empty()) return {};
    std::sort(near.begin(), near.end());
    for (const auto& [d, j] : near) candidates[i].push_back(j);
  }

  constexpr std::size_t kFree = static_cast<std::size_t>(-1);
  std::vector<std::size_t> owner(n, kFree);  // owner[j]: the cage whose image is matched to j
  std::vector<char> seen(n, 0);
  const std::function<bool(std::size_t)> augment = [&](std::size_t i) {
    for (std::size_t j : candidates[i]) {
      if (seen[j]) continue;
      seen[j] = 1;
      if (owner[j] == kFree || augment(owner[j])) {
        owner[j] = i;
        return true;
      }
    }
    return false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(seen.begin(), seen.end(), 0);
    if (!augment(i)) return {};
  }
  std::vector<CageId> image(n);
  for (std::size_t j = 0; j < n; ++j) image[owner[j]] = id_at(j);
  return image;
}


void find_symmetries(const DesignCages& design, const SemanticsOptions& options, DesignSemantics& out) {
  if (design.cages.empty()) return;
  const Box bounds = design.bounds();
  // A symmetry maps the bounds onto themselves, so its plane (or axis) must pass through the
  // bounds' centre: one candidate per kind, no search over positions.
  const Vec3i twice_centre = bounds.min + bounds.max;
  const auto try_symmetry = [&](SymmetryKind kind, int axis) {
    Symmetry s{kind, axis, twice_centre, {}};
    s.image = match_images(design.cages, s, options.tolerance);
    if (s.image.empty()) return false;
    out.symmetries.push_back(std::move(s));
    return true;
  };
  const bool mirror_x = try_symmetry(SymmetryKind::Mirror, 0);
  const bool mirror_y = try_symmetry(SymmetryKind::Mirror, 1);
  if (options.z_mirror) try_symmetry(SymmetryKind::Mirror, 2);
  // With both vertical mirrors the half-turn is their product: it would only repeat them.
  if (options.half_turn && !(mirror_x && mirror_y)) try_symmetry(SymmetryKind::HalfTurn, 2);

  const std::size_t n = design.cages.size();
  DisjointSets orbits(n);
  for (const Symmetry& s : out.symmetries) {
    for (std::size_t i = 0; i < n; ++i) orbits.join(i, s.image[i].value);
  }
  std::vector<std::size_t> group_of_root(n, static_cast<std::size_t>(-1));
  std::vector<std::vector<CageId>> members(n);
  for (std::size_t i = 0; i < n; ++i) members[orbits.root(i)].push_back(id_at(i));
  for (std::size_t r = 0; r < n; ++r) {
    if (members[r].size() < 2) continue;
    group_of_root[r] = out.groups.size();
    out.groups.push_back(SymmetryGroup{std::move(members[r]), {}});
  }
  for (std::size_t k = 0; k < out.symmetries.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      if (out.symmetries[k].image[i] == id_at(i)) continue;
      auto& list = out.groups[group_of_root[orbits.root(i)]].symmetries;
      // k only grows in this loop, so checking the last entry keeps the list unique and sorted.
      if (list.empty() || list.back() != k) list.push_back(k);
    }
  }
}

void find_alignments(const DesignCages& design, const SemanticsOptions& options, DesignSemantics& out) {
  const std::size_t n = design.cages.size();
  // plane_of[i][d]: which plane (index into `planes`) cage i's face with outward normal d is on.
  std::vector<std::array<std::size_t, kDirectionCount>> plane_of(n);
  std::vector<FacePlane> planes;
  std::vector<std::vector<CageId>> on_plane;
  for (Direction d : kAllDirections) {
    const int ax = axis(d);
    std::vector<std::pair<Length, std::size_t>> faces;
    faces.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Box& b = design.cages[i].box;
      faces.emplace_back(sign(d) > 0 ? b.max[ax] : b.min[ax], i);
    }
    std::sort(faces.begin(), faces.end());
    // Planes grow from their smallest coordinate and take faces up to `alignment_tolerance`
    // beyond it. Measuring from the first face, not the previous one, keeps a slow drift of
    // coordinates from chaining far-apart faces into one plane.
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (f == 0 || faces[f].first - planes.back().coordinate > options.alignment_tolerance) {
        planes.push_back(FacePlane{d, faces[f].first});
        on_plane.emplace_back();
      }
      plane_of[faces[f].second][index(d)] = planes.size() - 1;
      on_plane.back().push_back(id_at(faces[f].second));
    }
  }

  std::set<std::pair<Index, Index>> touching;
  for (const CageContact& c : design.contacts) touching.emplace(std::min(c.a.value, c.b.value), std::max(c.a.value, c.b.value));
  const auto in_contact = [&](CageId a, CageId b) {
    return touching.count({std::min(a.value, b.value), std::max(a.value, b.value)}) != 0;
  };

  for (std::size_t p = 0; p < planes.size(); ++p) {
    std::vector<CageId>& cages = on_plane[p];
    if (cages.size() < 2) continue;
    std::sort(cages.begin(), cages.end());
    // Faces that share a plane only because their cages touch are what flush contacts report;
    // an alignment is a constraint beyond contact, so it needs two cages that do not touch.
    bool apart = false;
    for (std::size_t i = 0; i < cages.size() && !apart; ++i) {
      for (std::size_t j = i + 1; j < cages.size() && !apart; ++j) apart = !in_contact(cages[i], cages[j]);
    }
    if (apart) out.alignments.push_back(Alignment{planes[p], std::move(cages)});
  }
  std::sort(out.alignments.begin(), out.alignments.end(),
            [](const Alignment& l, const Alignment& r) { return l.plane < r.plane; });

  for (const CageContact& c : design.contacts) {
    if (!c.a.valid() || !c.b.valid() || c.a.value >= n || c.b.value >= n) continue;
    FlushContact flush{c.a, c.b, {}};
    for (Direction d : kAllDirections) {
      const std::size_t p = plane_of[c.a.value][index(d)];
      if (p == plane_of[c.b.value][index(d)]) flush.planes.push_back(planes[p]);
    }
    if (flush.planes.empty()) continue;
    std::sort(flush.planes.begin(), flush.planes.end());
    out.flush_contacts.push_back(std::move(flush));
  }
}

}  // namespace

std::strong_ordering FacePlane::operator<=>(const FacePlane& other) const {
  if (const auto c = axis(normal) <=> axis(other.normal); c != 0) return c;
  if (const auto c = coordinate <=> other.coordinate; c != 0) return c;
  return index(normal) <=> index(other.normal);
}

std::string FacePlane::describe() const {
  std::string out(to_string(normal));
  out += " at ";
  out += format_mm(coordinate);
  out += " mm";
  return out;
}

Box Symmetry::apply(const Box& b) const {
  Box r = b;
  // Reflecting an interval [lo, hi] through c gives [2c - hi, 2c - lo]: with 2c kept as an
  // integer the image is exact even when c is half-way between micrometres.
  const auto reflect = [&](int ax) {
    r.min[ax] = twice_centre[ax] - b.max[ax];
    r.max[ax] = twice_centre[ax] - b.min[ax];
  };
  if (kind == SymmetryKind::Mirror) {
    reflect(axis);
  } else {
    // A half-turn about a vertical line reflects both horizontal coordinates through the line.
    reflect(0);
    reflect(1);
  }
  return r;
}

bool Symmetry::fixes(CageId c) const { return c.valid() && c.value < image.size() && image[c.value] == c; }

std::string Symmetry::describe() const {
  std::string out;
  if (kind == SymmetryKind::Mirror) {
    out = "mirror ";
    out += axis_name(axis);
    out += " = ";
    out += format_half_mm(twice_centre[axis]);
  } else {
    out = "half-turn about x = ";
    out += format_half_mm(twice_centre.x);
    out += ", y = ";
    out += format_half_mm(twice_centre.y);
  }
  out += " mm";
  return out;
}

const SymmetryGroup* DesignSemantics::group_of(CageId c) const {
  for (const SymmetryGroup& g : groups) {
    if (std::binary_search(g.cages.begin(), g.cages.end(), c)) return &g;
  }
  return nullptr;
}

const DesignSemantics* SemanticsSet::find(std::string_view design) const {
  for (const DesignSemantics& d : designs) {
    if (d.design == design) return &d;
  }
  return nullptr;
}

DesignSemantics compute_semantics(const DesignCages& design, const SemanticsOptions& options) {
  DesignSemantics out;
  out.design = design.design;
  out.contacts = design.contacts;
  find_symmetries(design, options, out);
  find_alignments(design, options, out);
  return out;
}

SemanticsSet compute_semantics(const CageSet& cages, const SemanticsOptions& options) {
  SemanticsSet out;
  out.designs.reserve(cages.designs.size());
  for (const DesignCages& d : cages.designs) out.designs.push_back(compute_semantics(d, options));
  return out;
}

std::string format_half_mm(Length twice) {
  if (twice % 2 == 0) return format_mm(twice / 2);
  // An odd doubled value is a whole number of micrometres plus a half: one more decimal, always
  // ending in 5, so there are no trailing zeros to drop. Unsigned, as in format_mm, so that the
  // most negative Length does not overflow.
  const bool negative = twice < 0;
  const unsigned long long magnitude =
      negative ? 0ULL - static_cast<unsigned long long>(twice) : static_cast<unsigned long long>(twice);
  const unsigned long long micrometres = magnitude / 2;
  std::string out = negative ? "-" : "";
  out += std::to_string(micrometres / 1000);
  std::string digits = std::to_string(micrometres % 1000);
  digits.insert(0, 3 - digits.size(), '0');
  out += ".";
  out += digits;
  out += "5";
  return out;
}

std::string_view to_string(SymmetryKind kind) { return kind == SymmetryKind::Mirror ? "mirror" : "half_turn"; }

}  // namespace rif
