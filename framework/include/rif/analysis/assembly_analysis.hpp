#pragma once
/// @file Blocking graphs of joint-level assemblies, and validation of their geometry.

#include <string>
#include <vector>

#include "rif/analysis/blocking_graph.hpp"
#include "rif/model/model.hpp"

namespace rif {

/// A face contact found between two parts of an assembly.
struct PartContact {
  std::size_t a = 0;
  std::size_t b = 0;
  BoxContact contact;  ///< normal from a to b
};

/// All face contacts (positive area) between the parts' boxes, a < b, sorted by (a, b).
/// Sort-and-sweep along x: O(n log n + number of x-overlapping pairs).
std::vector<PartContact> find_contacts(const Assembly& assembly);

/// Problems that make an assembly meaningless: improper boxes, overlapping parts, joints between
/// parts that do not touch, a free direction pointing into the partner, repeated names, keys out
/// of range. Each message names the parts. Empty when the assembly is sound.
std::vector<std::string> validate(const Assembly& assembly);

/// G(d) from contacts and joints (DESIGN.md section 4): a plain face contact with normal n from a
/// to b gives a -> b in G(n); a joint with free direction f for a gives a -> b in every G(d) with
/// d != f. The assembly should have passed validate().
BlockingGraphs blocking_graphs(const Assembly& assembly);

}  // namespace rif
