#include "rif/render/motion.hpp"

#include <algorithm>
#include <stdexcept>

#include "rif/analysis/disassembly.hpp"

namespace rif::render {

namespace {

// A box in mm, moved by its placement's offset.
struct BoxD {
  Vec3d min{}, max{};
};

BoxD moved(const Box& b, const Vec3d& offset) {
  BoxD out;
  for (int a = 0; a < 3; ++a) {
    out.min[a] = static_cast<double>(b.min[a]) / kUnitsPerMm + offset[a];
    out.max[a] = static_cast<double>(b.max[a]) / kUnitsPerMm + offset[a];
  }
  return out;
}

BoxD united(const std::vector<std::size_t>& ids, const std::vector<Box>& bounds, const std::vector<Vec3d>& offsets) {
  BoxD out{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (const std::size_t i : ids) {
    const BoxD b = moved(bounds[i], offsets[i]);
    for (int a = 0; a < 3; ++a) {
      out.min[a] = std::min(out.min[a], b.min[a]);
      out.max[a] = std::max(out.max[a], b.max[a]);
    }
  }
  return out;
}

// How far `moving` must travel along d for its box to clear `staying`'s (0 when it already has).
double clearing_travel(const BoxD& moving, const BoxD& staying, Direction d) {
  const int a = axis(d);
  const double travel = sign(d) > 0 ? staying.max[a] - moving.min[a] : moving.max[a] - staying.min[a];
  return std::max(0.0, travel);
}

double largest_extent(const std::vector<Box>& bounds) {
  if (bounds.empty()) return 0;
  Box all = bounds.front();
  for (const Box& b : bounds) all = all.united(b);
  const Vec3i s = all.size();
  return static_cast<double>(std::max({s.x, s.y, s.z})) / kUnitsPerMm;
}

// The plan's removals with travels that clear each group by `margin` mm; fills `offsets` with
// where every placement ends up.
std::vector<MotionStep> moves_with_travel(const DesignPlan& design, const std::vector<Box>& bounds, double margin,
                                          std::vector<Vec3d>& offsets) {
  const std::size_t n = design.assembly.parts.size();
  offsets.assign(n, Vec3d{0, 0, 0});
  std::vector<MotionStep> steps;
  for (const RemovalStep& r : removal_steps(design.disassembly, n)) {
    MotionStep s;
    for (std::size_t i = 0; i < n; ++i)
      if (r.moving[i]) s.placements.push_back(i);
    s.staying = r.staying;
    s.direction = r.move->direction;
    s.distance = margin;
    if (!s.staying.empty())
      s.distance += clearing_travel(united(s.placements, bounds, offsets), united(s.staying, bounds, offsets), s.direction);
    const Vec3d u = unit_vector(s.direction);
    for (const std::size_t i : s.placements)
      for (int a = 0; a < 3; ++a) offsets[i][a] += u[a] * s.distance;
    if (s.placements.size() == 1) s.gone.push_back(s.placements.front());
    if (s.staying.size() == 1) s.gone.push_back(s.staying.front());
    std::sort(s.gone.begin(), s.gone.end());
    steps.push_back(std::move(s));
  }
  return steps;
}

}  // namespace

Vec3d unit_vector(Direction d) {
  const Vec3i u = unit(d);
  return {static_cast<double>(u.x), static_cast<double>(u.y), static_cast<double>(u.z)};
}

DesignMotion design_motion(const DesignPlan& design, const std::vector<Box>& bounds, const MotionOptions& options) {
  const std::size_t n = design.assembly.parts.size();
  if (bounds.size() != n) throw std::invalid_argument("design_motion: one bounds box per placement is needed");
  const double extent = largest_extent(bounds);
  DesignMotion out;
  std::vector<Vec3d> end;
  out.steps = moves_with_travel(design, bounds, options.travel_margin * extent, end);
  moves_with_travel(design, bounds, options.explode_gap * extent, out.exploded);
  std::vector<bool> gone(n, n <= 1);
  for (const MotionStep& s : out.steps)
    for (const std::size_t i : s.gone) gone[i] = true;
  out.complete = design.disassembly.status == DisassemblyStatus::Disassembled &&
                 std::all_of(gone.begin(), gone.end(), [](bool g) { return g; });
  return out;
}

std::vector<Box> placement_bounds(const JointPlan& plan, std::size_t design, const PartSolids* solids) {
  const DesignPlan& dp = plan.designs.at(design);
  std::vector<Box> out;
  out.reserve(dp.assembly.parts.size());
  const DecomposedDesign* dd = design < plan.decomposition.designs.size() ? &plan.decomposition.designs[design] : nullptr;
  for (std::size_t i = 0; i < dp.assembly.parts.size(); ++i) {
    Box b = dp.assembly.parts[i].box;
    if (solids && dd && i < dd->cages.size()) {
      const DecomposedCage& c = dd->cages[i];
      if (c.part.value < solids->parts.size() && !solids->parts[c.part.value].solid.boxes.empty())
        b = c.pose.apply(solids->parts[c.part.value].solid.bounds());
    }
    out.push_back(b);
  }
  return out;
}

std::vector<Vec3d> offsets_after(const DesignMotion& motion, std::size_t steps, std::size_t count) {
  std::vector<Vec3d> out(count, Vec3d{0, 0, 0});
  for (std::size_t k = 0; k < std::min(steps, motion.steps.size()); ++k) {
    const MotionStep& s = motion.steps[k];
    const Vec3d u = unit_vector(s.direction);
    for (const std::size_t i : s.placements)
      if (i < count)
        for (int a = 0; a < 3; ++a) out[i][a] += u[a] * s.distance;
  }
  return out;
}

}  // namespace rif::render
