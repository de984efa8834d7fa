#include "plates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "rif/geometry/solid_mesh.hpp"

namespace rif::plugins::exporters {

namespace {

using V3 = std::array<double, 3>;

V3 turned(const Rotation& r, const V3& p) {
  // Rotations are signed permutations: apply the integer one to the unit vectors.
  const Vec3i c[3] = {r.apply(Vec3i{1, 0, 0}), r.apply(Vec3i{0, 1, 0}), r.apply(Vec3i{0, 0, 1})};
  V3 out{};
  for (int a = 0; a < 3; ++a)
    out[static_cast<std::size_t>(a)] = c[0][a] * p[0] + c[1][a] * p[1] + c[2][a] * p[2];
  return out;
}

BoundsD bounds_of(const TriangleMesh& m) {
  BoundsD b;
  b.min = {1e300, 1e300, 1e300};
  b.max = {-1e300, -1e300, -1e300};
  for (const auto& v : m.vertices)
    for (std::size_t a = 0; a < 3; ++a) {
      b.min[a] = std::min(b.min[a], v[a]);
      b.max[a] = std::max(b.max[a], v[a]);
    }
  return b;
}

std::string mm(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1f", v);
  std::string s = buffer;
  if (s.size() > 2 && s.substr(s.size() - 2) == ".0") s.resize(s.size() - 2);
  return s;
}

std::string scale_words(double scale) {
  if (scale >= 1) return scale == 1 ? "full size" : "scale " + mm(scale);
  return "scale 1:" + mm(1 / scale);
}

// The object of one part: turned flat, scaled to mm, its bounds' lowest corner at the origin.
PrintObject print_object(const std::string& name, const TriangleMesh& mesh_units, double scale) {
  PrintObject o;
  o.name = name;
  o.turn = lay_flat(mesh_units);
  o.mesh = mesh_units;
  for (auto& v : o.mesh.vertices) v = turned(o.turn, v);
  const BoundsD b = bounds_of(o.mesh);
  const double k = scale / static_cast<double>(kUnitsPerMm);
  for (auto& v : o.mesh.vertices)
    for (std::size_t a = 0; a < 3; ++a) v[a] = (v[a] - b.min[a]) * k;
  o.width = (b.max[0] - b.min[0]) * k;
  o.depth = (b.max[1] - b.min[1]) * k;
  o.height = (b.max[2] - b.min[2]) * k;
  return o;
}

bool fits(const PrintObject& o, const PlateOptions& p) {
  return o.width + 2 * p.spacing <= p.bed_width + 1e-9 && o.depth + 2 * p.spacing <= p.bed_depth + 1e-9;
}

// Rows across each plate, deepest pieces first; a piece that does not fit the row goes to the
// next, a row that does not fit the plate to the next plate.
void pack(PrintLayout& layout) {
  std::vector<PrintPiece> order = layout.pieces;
  std::stable_sort(order.begin(), order.end(), [&](const PrintPiece& a, const PrintPiece& b) {
    return layout.objects[a.object].depth > layout.objects[b.object].depth;
  });
  const PlateOptions& p = layout.options;
  std::size_t plate = 0;
  double x = p.spacing, y = p.spacing, row_depth = 0;
  for (PrintPiece& piece : order) {
    const PrintObject& o = layout.objects[piece.object];
    if (x + o.width + p.spacing > p.bed_width + 1e-9) {  // next row
      x = p.spacing;
      y += row_depth + p.spacing;
      row_depth = 0;
    }
    if (y + o.depth + p.spacing > p.bed_depth + 1e-9) {  // next plate
      ++plate;
      x = y = p.spacing;
      row_depth = 0;
    }
    piece.plate = plate;
    piece.x = x;
    piece.y = y;
    x += o.width + p.spacing;
    row_depth = std::max(row_depth, o.depth);
  }
  layout.pieces = order;
  layout.plates = order.empty() ? 0 : plate + 1;
}

}  // namespace

Rotation lay_flat(const TriangleMesh& mesh) {
  const BoundsD b = bounds_of(mesh);
  // Per direction, the area of the triangles facing it that lie on the bounds' side there.
  std::array<double, 6> area{};
  for (const auto& t : mesh.triangles) {
    const V3& p = mesh.vertices[t[0]];
    const V3& q = mesh.vertices[t[1]];
    const V3& r = mesh.vertices[t[2]];
    const V3 u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const V3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len == 0) continue;
    for (int a = 0; a < 3; ++a) {
      const double c = n[static_cast<std::size_t>(a)] / len;
      if (std::abs(std::abs(c) - 1) > 1e-9) continue;
      const double side = c > 0 ? b.max[static_cast<std::size_t>(a)] : b.min[static_cast<std::size_t>(a)];
      if (std::abs(p[static_cast<std::size_t>(a)] - side) > 1e-6 || std::abs(q[static_cast<std::size_t>(a)] - side) > 1e-6 ||
          std::abs(r[static_cast<std::size_t>(a)] - side) > 1e-6)
        continue;
      area[static_cast<std::size_t>(index(make_direction(a, c > 0 ? 1 : -1)))] += len / 2;
    }
  }
  const auto extent = [&](int a) { return b.max[static_cast<std::size_t>(a)] - b.min[static_cast<std::size_t>(a)]; };
  Direction down = Direction::NegZ;
  for (const Direction d : kAllDirections) {
    const double ad = area[static_cast<std::size_t>(index(d))], best = area[static_cast<std::size_t>(index(down))];
    if (ad > best * (1 + 1e-9) || (std::abs(ad - best) <= best * 1e-9 && extent(axis(d)) < extent(axis(down))))
      down = d;
  }
  // Of the turns that send `down` to -z, the first with the longer side along x.
  const Rotation* pick = nullptr;
  for (const Rotation& r : Rotation::all()) {
    if (r.apply(down) != Direction::NegZ) continue;
    const V3 ex = turned(r, {extent(0), extent(1), extent(2)});
    if (!pick) pick = &r;
    if (std::abs(ex[0]) >= std::abs(ex[1])) {
      pick = &r;
      break;
    }
  }
  return *pick;
}

std::string PrintLayout::description() const {
  std::string out = "rif: the common set of parts, " + scale_words(scale) + ", laid flat on " + std::to_string(plates) +
                    " print plate" + (plates == 1 ? "" : "s") + " of " + mm(options.bed_width) + " x " +
                    mm(options.bed_depth) + " mm";
  if (plates > 1) out += " side by side along x, " + mm(options.plate_gap) + " mm apart";
  out += ".";
  for (std::size_t k = 0; k < plates; ++k) {
    out += " Plate " + std::to_string(k + 1) + " (x " + mm(plate_x(k)) + " to " + mm(plate_x(k) + options.bed_width) + "):";
    bool first = true;
    for (const PrintPiece& p : pieces)
      if (p.plate == k) {
        out += std::string(first ? " " : ", ") + objects[p.object].name;
        if (p.copies > 1) out += " (" + std::to_string(p.copy) + "/" + std::to_string(p.copies) + ")";
        first = false;
      }
    out += ".";
  }
  return out;
}

PrintLayout lay_out_parts(const JointPlan& plan, const PartSolids* solids, const PlateOptions& options) {
  const Decomposition& d = plan.decomposition;
  std::vector<TriangleMesh> meshes;
  for (std::size_t p = 0; p < d.parts.size(); ++p) {
    const bool solid = solids && p < solids->parts.size() && !solids->parts[p].mesh.triangles.empty();
    meshes.push_back(solid ? solids->parts[p].mesh : box_mesh(Box{{0, 0, 0}, d.parts[p].size}));
  }
  std::vector<double> scales;
  if (options.scale > 0) scales = {options.scale};
  else scales.assign(std::begin(kModelScales), std::end(kModelScales));
  for (const double scale : scales) {
    PrintLayout layout;
    layout.options = options;
    layout.scale = scale;
    std::optional<std::size_t> too_big;  // the first part that does not fit
    for (std::size_t p = 0; p < d.parts.size(); ++p) {
      layout.objects.push_back(print_object(d.parts[p].name, meshes[p], scale));
      PrintObject& o = layout.objects.back();
      // A piece too long for the bed may still fit turned a quarter about z.
      if (!fits(o, options)) {
        const Rotation quarter = Rotation::about_axis(2, 1);
        for (auto& v : o.mesh.vertices) v = {o.depth - v[1], v[0], v[2]};
        std::swap(o.width, o.depth);
        o.turn = quarter * o.turn;
      }
      if (!fits(o, options) && !too_big) too_big = p;
    }
    if (too_big) {
      if (scale != scales.back()) continue;
      const PrintObject& big = layout.objects[*too_big];
      throw std::invalid_argument(big.name + " (" + mm(big.width) + " x " + mm(big.depth) + " mm at " +
                                  scale_words(scale) + ") does not fit a " + mm(options.bed_width) + " x " +
                                  mm(options.bed_depth) + " mm bed with " + mm(options.spacing) +
                                  " mm around it; set a larger bed or a smaller scale");
    }
    for (std::size_t p = 0; p < d.parts.size(); ++p) {
      const std::size_t copies = std::max<std::size_t>(1, copies_needed(d, d.parts[p].id));
      for (std::size_t c = 1; c <= copies; ++c) layout.pieces.push_back({p, c, copies, 0, 0, 0});
    }
    pack(layout);
    return layout;
  }
  throw std::invalid_argument("no scale to lay the parts out at");
}

}  // namespace rif::plugins::exporters
