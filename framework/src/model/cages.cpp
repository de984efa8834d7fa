#include "rif/graph/disjoint_sets.hpp"
#include "rif/model/cages.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace rif {

namespace {

// Calls f(i, j) with i < j for every pair of boxes whose x-intervals meet (overlap or touch).
// Contacts and overlaps both need that, so a sweep along x skips the pairs that are apart there;
// mesh fitters can produce hundreds of cages per design, where all pairs would add up.
template <class F>
void for_each_x_meeting_pair(const std::vector<Cage>& cages, F&& f) {
  std::vector<std::size_t> order(cages.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) {
    return cages[l].box.min.x != cages[r].box.min.x ? cages[l].box.min.x < cages[r].box.min.x : l < r;
  });
  for (std::size_t p = 0; p < order.size(); ++p) {
    const Box& first = cages[order[p]].box;
    for (std::size_t q = p + 1; q < order.size(); ++q) {
      const Box& second = cages[order[q]].box;
      if (second.min.x > first.max.x) break;
      f(std::min(order[p], order[q]), std::max(order[p], order[q]));
    }
  }
}

std::string quoted(const std::string& label) { return "'" + label + "'"; }

// Labels may be empty in a broken design; messages still have to say which cage they mean.
std::string cage_name(const Cage& c, std::size_t position) {
  if (!c.label.empty()) return quoted(c.label);
  // Appending instead of `"#" + std::to_string(...)` also sidesteps a GCC 12 -Wrestrict false
  // positive on that pattern.
  std::string out = "#";
  out += std::to_string(position);
  return out;
}


}  // namespace

Length CageContact::area() const {
  const Vec3i s = rectangle.size();
  const int flat = axis(normal);
  Length result = 1;
  for (int ax = 0; ax < 3; ++ax) {
    if (ax != flat) result *= s[ax];
  }
  return result;
}

const Cage* DesignCages::find(std::string_view label) const {
  for (const Cage& c : cages) {
    if (c.label == label) return &c;
  }
  return nullptr;
}

const Cage& DesignCages::cage(CageId id) const {
  if (!id.valid() || id.value >= cages.size()) {
    throw std::out_of_range("design '" + design + "' has no cage with id " + std::to_string(id.value));
  }
  return cages[id.value];
}

Box DesignCages::bounds() const {
  if (cages.empty()) return Box{};
  Box b = cages.front().box;
  for (const Cage& c : cages) b = b.united(c.box);
  return b;
}

const DesignCages* CageSet::find(std::string_view design) const {
  for (const DesignCages& d : designs) {
    if (d.design == design) return &d;
  }
  return nullptr;
}

std::vector<CageContact> find_contacts(const std::vector<Cage>& cages) {
  std::vector<CageContact> contacts;
  for_each_x_meeting_pair(cages, [&](std::size_t i, std::size_t j) {
    // An improper box (validate_cages reports it) has no faces to touch with: a "contact" with
    // it would mean nothing to later stages.
    if (!cages[i].box.is_proper() || !cages[j].box.is_proper()) return;
    if (const auto c = face_contact(cages[i].box, cages[j].box)) {
      contacts.push_back(CageContact{CageId(static_cast<CageId::value_type>(i)),
                                     CageId(static_cast<CageId::value_type>(j)), c->normal, c->rectangle});
    }
  });
  std::sort(contacts.begin(), contacts.end(),
            [](const CageContact& l, const CageContact& r) { return std::pair(l.a, l.b) < std::pair(r.a, r.b); });
  return contacts;
}

DesignCages make_design_cages(std::string design, std::vector<Cage> cages) {
  for (std::size_t i = 0; i < cages.size(); ++i) cages[i].id = CageId(static_cast<CageId::value_type>(i));
  DesignCages out;
  out.design = std::move(design);
  out.contacts = find_contacts(cages);
  out.cages = std::move(cages);
  return out;
}

std::vector<CageProblem> validate_cages(const DesignCages& design) {
  using Kind = CageProblem::Kind;
  std::vector<CageProblem> problems;
  const auto& cages = design.cages;
  const auto id_at = [](std::size_t i) { return CageId(static_cast<CageId::value_type>(i)); };

  std::map<std::string, std::size_t> first_with_label;
  for (std::size_t i = 0; i < cages.size(); ++i) {
    const Cage& c = cages[i];
    if (c.id != id_at(i)) {
      problems.push_back({Kind::BadId, id_at(i), CageId{}, Box{},
                          "cage " + cage_name(c, i) + " at position " + std::to_string(i) + " has id " +
                              (c.id.valid() ? std::to_string(c.id.value) : std::string("(invalid)")) +
                              "; ids must be the positions 0, 1, 2, ..."});
    }
    if (c.label.empty()) {
      problems.push_back({Kind::EmptyLabel, id_at(i), CageId{}, Box{},
                          "cage #" + std::to_string(i) + " has no name"});
    } else if (const auto [it, inserted] = first_with_label.emplace(c.label, i); !inserted) {
      problems.push_back({Kind::DuplicateLabel, id_at(i), id_at(it->second), Box{},
                          "cage name " + quoted(c.label) + " is used twice (cages #" + std::to_string(it->second) +
                              " and #" + std::to_string(i) + ")"});
    }
    if (!c.box.is_proper()) {
      problems.push_back({Kind::ImproperBox, id_at(i), CageId{}, c.box,
                          "cage " + cage_name(c, i) + " has an empty or inverted box " + format_mm(c.box) +
                              " mm; min must be below max on every axis"});
    }
  }

  std::vector<std::pair<std::size_t, std::size_t>> overlapping;
  for_each_x_meeting_pair(cages, [&](std::size_t i, std::size_t j) {
    if (cages[i].box.is_proper() && cages[j].box.is_proper() && cages[i].box.overlaps_interior(cages[j].box)) {
      overlapping.emplace_back(i, j);
    }
  });
  // Report in file order (by the later cage, then the earlier) whatever order the sweep found.
  std::sort(overlapping.begin(), overlapping.end(),
            [](const auto& l, const auto& r) { return std::pair(l.second, l.first) < std::pair(r.second, r.first); });
  for (const auto& [i, j] : overlapping) {
    const Box common = cages[i].box.intersected(cages[j].box);
    problems.push_back({Kind::Overlap, id_at(j), id_at(i), common,
                        "cage " + cage_name(cages[j], j) + " overlaps cage " + cage_name(cages[i], i) + " in " +
                            format_mm(common) + " mm; cages may touch but not overlap"});
  }

  // Only worth comparing when the ids are the positions, which find_contacts assumes.
  const bool ids_ok = std::none_of(problems.begin(), problems.end(), [](const CageProblem& p) { return p.kind == Kind::BadId; });
  if (ids_ok && design.contacts != find_contacts(cages)) {
    problems.push_back({Kind::StaleContacts, CageId{}, CageId{}, Box{},
                        "the design's " + std::to_string(design.contacts.size()) +
                            " contacts do not match the boxes (they give " + std::to_string(find_contacts(cages).size()) +
                            "); recompute them with find_contacts"});
  }
  return problems;
}

std::vector<std::vector<CageId>> contact_pieces(const DesignCages& design) {
  const std::size_t n = design.cages.size();
  DisjointSets pieces(n);
  for (const CageContact& c : design.contacts) {
    if (c.a.valid() && c.b.valid() && c.a.value < n && c.b.value < n) pieces.join(c.a.value, c.b.value);
  }
  std::vector<std::vector<CageId>> out;
  std::map<std::size_t, std::size_t> piece_of_root;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = pieces.root(i);
    const auto [it, inserted] = piece_of_root.emplace(r, out.size());
    if (inserted) out.emplace_back();
    out[it->second].push_back(CageId(static_cast<CageId::value_type>(i)));
  }
  return out;
}

std::string format_mm(Length micrometres) {
  // Exact decimal: integer millimetres, then up to three digits with trailing zeros dropped.
  const bool negative = micrometres < 0;
  // Work on the magnitude as unsigned so that the most negative Length does not overflow.
  const unsigned long long magnitude =
      negative ? 0ULL - static_cast<unsigned long long>(micrometres) : static_cast<unsigned long long>(micrometres);
  std::string out = negative ? "-" : "";
  out += std::to_string(magnitude / 1000);
  unsigned long long fraction = magnitude % 1000;
  if (fraction != 0) {
    std::string digits = std::to_string(fraction);
    digits.insert(0, 3 - digits.size(), '0');
    while (digits.back() == '0') digits.pop_back();
    out += "." + digits;
  }
  return out;
}

// Built by appending: `"[" + ...` trips the same GCC 12 -Wrestrict false positive as above.
std::string format_mm(const Vec3i& v) {
  std::string out = "[";
  out += format_mm(v.x);
  out += ", ";
  out += format_mm(v.y);
  out += ", ";
  out += format_mm(v.z);
  out += "]";
  return out;
}

std::string format_mm(const Box& b) {
  std::string out = "[";
  out += format_mm(b.min);
  out += ", ";
  out += format_mm(b.max);
  out += "]";
  return out;
}

}  // namespace rif
