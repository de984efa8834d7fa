#include "laser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "rif/io/xml.hpp"
#include "rif/io/files.hpp"
#include "rif/model/cages.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;

// Edge directions on the grid, counter-clockwise order, so that a left turn is (d + 1) % 4.
enum GridDir : int { kRight = 0, kUp = 1, kLeft = 2, kDown = 3 };

struct GridEdge {
  std::size_t from = 0;  // vertex index into the (nx + 1) x (ny + 1) grid
  std::size_t to = 0;
  int dir = kRight;
  bool used = false;
};

int sign_of(Length v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

std::int64_t twice_signed_area(const std::vector<Point2>& p) {
  std::int64_t sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum;
}

// Drops corners where the loop goes straight on: edges were made cell by cell.
std::vector<Point2> drop_collinear(const std::vector<Point2>& p) {
  std::vector<Point2> out;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& prev = p[(i + n - 1) % n];
    const Point2& cur = p[i];
    const Point2& next = p[(i + 1) % n];
    const bool straight = sign_of(cur.x - prev.x) == sign_of(next.x - cur.x) &&
                          sign_of(cur.y - prev.y) == sign_of(next.y - cur.y);
    if (!straight) out.push_back(cur);
  }
  return out;
}

std::string mm(Length units) { return format_mm(units); }

using io::xml_escape;

Length to_units(double millimetres) { return static_cast<Length>(std::llround(millimetres * kUnitsPerMm)); }

// The in-plane axes (u, v) for a stacking axis, so that (u, v, axis) is right-handed and the
// SVG (which flips v) shows the layer from the +axis side without mirroring it.
std::array<int, 2> plane_axes(int axis) {
  if (axis == 0) return {1, 2};
  if (axis == 1) return {2, 0};
  return {0, 1};
}

// One layer ready to draw: its kerf-compensated loops in (u, v), their bounding box, and a
// point inside the material for the label.
struct Piece {
  std::string part;
  std::size_t layer = 0;  // from 1
  std::vector<OutlineLoop> loops;
  Rect2 bounds;
  Point2 label_at;
  Length label_size = 0;
};

Rect2 bounds_of(const std::vector<OutlineLoop>& loops) {
  Rect2 b{0, 0, 0, 0};
  bool first = true;
  for (const OutlineLoop& l : loops) {
    for (const Point2& p : l.points) {
      if (first) {
        b = {p.x, p.y, p.x, p.y};
        first = false;
      }
      b.x0 = std::min(b.x0, p.x);
      b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x);
      b.y1 = std::max(b.y1, p.y);
    }
  }
  return b;
}

// Maps a point of a piece's (u, v) frame to a sheet: the piece's box is put at its top-left
// corner (x, y), v flipped (SVG's y grows downwards), then optionally turned a quarter turn
// (a proper rotation, so the layer is still seen from the same side).
struct Placement2 {
  Rect2 bounds;
  Length x = 0;
  Length y = 0;
  bool rotated = false;
  Point2 map(const Point2& p) const {
    const Length lx = p.x - bounds.x0;
    const Length ly = bounds.y1 - p.y;
    if (!rotated) return {x + lx, y + ly};
    return {x + (bounds.y1 - bounds.y0) - ly, y + lx};
  }
};

std::string svg_header(Length width, Length height) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         mm(width) + "mm\" height=\"" + mm(height) + "mm\" viewBox=\"0 0 " + mm(width) + " " + mm(height) + "\">\n";
}

std::string piece_paths(const Piece& piece, const std::string& id, const Placement2& at, bool label) {
  std::string out = "  <g id=\"" + xml_escape(id) + "\">\n";
  for (const OutlineLoop& loop : piece.loops) {
    std::string d;
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const Point2 p = at.map(loop.points[i]);
      d += (i ? " L " : "M ") + mm(p.x) + " " + mm(p.y);
    }
    out += "    <path d=\"" + d + " Z\" fill=\"none\" stroke=\"#ff0000\" stroke-width=\"0.01\"/>\n";
  }
  if (label) {
    const Point2 p = at.map(piece.label_at);
    out += "    <text x=\"" + mm(p.x) + "\" y=\"" + mm(p.y) + "\" font-family=\"sans-serif\" font-size=\"" +
           mm(piece.label_size) + "\" fill=\"#000000\" stroke=\"none\" text-anchor=\"middle\" " +
           "dominant-baseline=\"middle\">" + xml_escape(piece.part + " L" + std::to_string(piece.layer)) +
           "</text>\n";
  }
  return out + "  </g>\n";
}

}  // namespace

std::vector<OutlineLoop> union_outline(std::span<const Rect2> rects) {
  std::vector<Length> xs, ys;
  for (const Rect2& r : rects) {
    if (r.x0 >= r.x1 || r.y0 >= r.y1) continue;
    xs.insert(xs.end(), {r.x0, r.x1});
    ys.insert(ys.end(), {r.y0, r.y1});
  }
  if (xs.empty()) return {};
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  const std::size_t nx = xs.size() - 1, ny = ys.size() - 1;

  // Cells of the grid of all coordinates, filled when a rectangle covers them: on this grid the
  // union is exact, whatever the rectangles' overlaps.
  std::vector<char> filled(nx * ny, 0);
  for (const Rect2& r : rects) {
    if (r.x0 >= r.x1 || r.y0 >= r.y1) continue;
    const auto i0 = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), r.x0) - xs.begin());
    const auto i1 = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), r.x1) - xs.begin());
    const auto j0 = static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), r.y0) - ys.begin());
    const auto j1 = static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), r.y1) - ys.begin());
    for (std::size_t i = i0; i < i1; ++i)
      for (std::size_t j = j0; j < j1; ++j) filled[i * ny + j] = 1;
  }
  const auto cell = [&](std::ptrdiff_t i, std::ptrdiff_t j) {
    return i >= 0 && j >= 0 && i < static_cast<std::ptrdiff_t>(nx) && j < static_cast<std::ptrdiff_t>(ny) &&
           filled[static_cast<std::size_t>(i) * ny + static_cast<std::size_t>(j)];
  };
  const auto vertex = [&](std::size_t i, std::size_t j) { return i * (ny + 1) + j; };

  // Boundary edges of filled cells facing empty ones, each with the cell on its left.
  std::vector<GridEdge> edges;
  std::vector<std::array<int, 2>> outgoing((nx + 1) * (ny + 1), {-1, -1});
  const auto add = [&](std::size_t from, std::size_t to, int dir) {
    auto& slot = outgoing[from];
    (slot[0] < 0 ? slot[0] : slot[1]) = static_cast<int>(edges.size());
    edges.push_back({from, to, dir, false});
  };
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j < ny; ++j) {
      if (!filled[i * ny + j]) continue;
      const auto si = static_cast<std::ptrdiff_t>(i), sj = static_cast<std::ptrdiff_t>(j);
      if (!cell(si, sj - 1)) add(vertex(i, j), vertex(i + 1, j), kRight);
      if (!cell(si + 1, sj)) add(vertex(i + 1, j), vertex(i + 1, j + 1), kUp);
      if (!cell(si, sj + 1)) add(vertex(i + 1, j + 1), vertex(i, j + 1), kLeft);
      if (!cell(si - 1, sj)) add(vertex(i, j + 1), vertex(i, j), kDown);
    }
  }

  std::vector<OutlineLoop> loops;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (edges[start].used) continue;
    std::vector<Point2> points;
    std::size_t cur = start;
    while (true) {
      GridEdge& e = edges[cur];
      e.used = true;
      points.push_back({xs[e.from / (ny + 1)], ys[e.from % (ny + 1)]});
      const auto& out = outgoing[e.to];
      // Two edges leave a vertex only where two cells touch at a corner; turning left keeps
      // walking round the same cell, so corner-touching cells stay separate loops.
      std::size_t next = static_cast<std::size_t>(out[0]);
      if (out[1] >= 0 && edges[next].dir != (e.dir + 1) % 4) next = static_cast<std::size_t>(out[1]);
      if (next == start) break;
      if (edges[next].used) throw std::logic_error("union_outline: boundary walk met a used edge");
      cur = next;
    }
    OutlineLoop loop;
    loop.points = drop_collinear(points);
    loop.hole = twice_signed_area(loop.points) < 0;
    // Start each loop at its lowest, then leftmost corner, so the output does not depend on
    // the order the rectangles came in.
    const auto first = std::min_element(loop.points.begin(), loop.points.end(), [](const Point2& a, const Point2& b) {
      return a.y != b.y ? a.y < b.y : a.x < b.x;
    });
    std::rotate(loop.points.begin(), first, loop.points.end());
    loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(), [](const OutlineLoop& a, const OutlineLoop& b) {
    const Point2 pa = a.points.front(), pb = b.points.front();
    return pa.y != pb.y ? pa.y < pb.y : (pa.x != pb.x ? pa.x < pb.x : (!a.hole && b.hole));
  });
  return loops;
}

Length outline_perimeter(std::span<const OutlineLoop> loops) {
  Length sum = 0;
  for (const OutlineLoop& l : loops) {
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const Point2& a = l.points[i];
      const Point2& b = l.points[(i + 1) % l.points.size()];
      sum += std::abs(b.x - a.x) + std::abs(b.y - a.y);
    }
  }
  return sum;
}

std::int64_t outline_area(std::span<const OutlineLoop> loops) {
  std::int64_t twice = 0;
  for (const OutlineLoop& l : loops) twice += twice_signed_area(l.points);
  return twice / 2;
}

std::vector<Rect2> grow_rects(std::span<const Rect2> rects, Length distance) {
  std::vector<Rect2> out;
  out.reserve(rects.size());
  for (const Rect2& r : rects) {
    if (r.x0 >= r.x1 || r.y0 >= r.y1) continue;
    out.push_back({r.x0 - distance, r.y0 - distance, r.x1 + distance, r.y1 + distance});
  }
  return out;
}

PartLayers slice_part(const std::string& name, const Vec3i& size, const BoxSolid& solid, Length sheet,
                      Length tolerance) {
  if (sheet <= 0) throw std::invalid_argument("slice_part: sheet thickness must be positive");
  PartLayers result;
  int axis = 2;
  for (int a = 1; a >= 0; --a)
    if (size[a] < size[axis]) axis = a;
  result.axis = axis;
  const Length t = size[axis];
  const Length n = std::max<Length>(1, static_cast<Length>(std::llround(static_cast<double>(t) / sheet)));
  result.body_layers = static_cast<std::size_t>(n);
  const char* axis_name = axis == 0 ? "x" : (axis == 1 ? "y" : "z");
  if (std::abs(t - n * sheet) > tolerance) {
    result.warnings.push_back(name + " is " + format_mm(t) + " mm thick across " + axis_name + ", not a multiple of the " +
                              format_mm(sheet) + " mm sheet: cut as " + std::to_string(n) + " layer" +
                              (n == 1 ? "" : "s") + " (" + format_mm(n * sheet) + " mm)");
  }

  // Slabs: the body divided evenly (so a rounded thickness spreads over all layers), then whole
  // sheets for whatever joint geometry sticks out of the body along the stacking axis.
  std::vector<std::pair<Length, Length>> slabs;
  for (Length k = 0; k < n; ++k) slabs.push_back({t * k / n, t * (k + 1) / n});
  Length lo = 0, hi = t;
  for (const Box& b : solid.boxes) {
    lo = std::min(lo, b.min[axis]);
    hi = std::max(hi, b.max[axis]);
  }
  for (Length at = 0; at > lo; at -= sheet) slabs.insert(slabs.begin(), {at - sheet, at});
  for (Length at = t; at < hi; at += sheet) slabs.push_back({at, at + sheet});

  // Faces across the stacking axis strictly inside a slab: a stack of flat sheets cannot cut a
  // step there, and the mid-plane section only approximates it.
  std::set<Length> inexact;
  for (const Box& b : solid.boxes) {
    for (const Length c : {b.min[axis], b.max[axis]}) {
      // Within the tolerance of a layer boundary counts as on it: joint types round their
      // fractions of the thickness to whole units, the slabs divide it with integer division.
      for (const auto& [from, to] : slabs)
        if (from + tolerance < c && c + tolerance < to) inexact.insert(c);
    }
  }
  if (!inexact.empty()) {
    std::string where;
    for (const Length c : inexact) where += (where.empty() ? "" : ", ") + format_mm(c);
    result.warnings.push_back(name + ": joint geometry ends at " + std::string(axis_name) + " = " + where +
                              " mm, inside a layer; those layers are cut at their mid-plane");
  }

  const auto [ua, va] = plane_axes(axis);
  for (const auto& [from, to] : slabs) {
    PartLayers::Layer layer;
    layer.from = from;
    layer.to = to;
    // The mid-plane in doubled coordinates, so that it is exact; half-open boxes so that a
    // plane on a face between two stacked boxes belongs to exactly one of them.
    const Length mid2 = from + to;
    for (const Box& b : solid.boxes) {
      if (2 * b.min[axis] <= mid2 && mid2 < 2 * b.max[axis])
        layer.rects.push_back({b.min[ua], b.min[va], b.max[ua], b.max[va]});
    }
    layer.outline = union_outline(layer.rects);
    if (!layer.outline.empty()) result.layers.push_back(std::move(layer));
  }
  return result;
}

NestResult nest_pieces(std::span<const NestPiece> pieces, Length sheet_width, Length sheet_height, Length margin) {
  NestResult result;
  // Each piece is packed inflated by the margin on its right and lower side, into the sheet
  // less the margin on its left and upper side: inflated pieces that do not overlap keep the
  // margin between the real ones, and the last row and column keep it from the edges.
  const auto fits = [&](Length w, Length h) { return w + 2 * margin <= sheet_width && h + 2 * margin <= sheet_height; };
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const NestPiece& p = pieces[i];
    if (fits(p.width, p.height) || fits(p.height, p.width)) {
      order.push_back(i);
    } else {
      result.errors.push_back(p.name + " (" + format_mm(p.width) + " x " + format_mm(p.height) +
                              " mm) does not fit on a " + format_mm(sheet_width) + " x " + format_mm(sheet_height) +
                              " mm sheet with a " + format_mm(margin) + " mm margin, either way round");
    }
  }
  // Big pieces first: small ones then fill the gaps beside them.
  const auto long_side = [&](std::size_t i) { return std::max(pieces[i].width, pieces[i].height); };
  const auto short_side = [&](std::size_t i) { return std::min(pieces[i].width, pieces[i].height); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return long_side(a) != long_side(b) ? long_side(a) > long_side(b) : short_side(a) > short_side(b);
  });

  // A skyline per sheet: segments [x0, x1) of the sheet's width with the lowest free y below
  // everything placed over them (y grows downwards).
  struct Segment {
    Length x0, x1, y;
  };
  std::vector<std::vector<Segment>> skylines;
  const auto new_sheet = [&] { skylines.push_back({{margin, sheet_width, margin}}); };
  struct Spot {
    Length x = 0, y = 0;
    bool rotated = false;
    bool found = false;
  };
  // Bottom-left: the spot at a segment start where the piece's lower edge ends highest, then
  // leftmost, trying both ways round.
  const auto best_spot = [&](const std::vector<Segment>& sky, Length w0, Length h0) {
    Spot best;
    Length best_bottom = 0;
    for (int turn = 0; turn < 2; ++turn) {
      const Length w = turn ? h0 : w0, h = turn ? w0 : h0;
      if (!fits(w, h)) continue;
      for (const Segment& start : sky) {
        const Length x = start.x0;
        if (x + w + margin > sheet_width) break;
        Length y = margin;
        for (const Segment& s : sky)
          if (s.x1 > x && s.x0 < x + w + margin) y = std::max(y, s.y);
        if (y + h + margin > sheet_height) continue;
        if (!best.found || y + h < best_bottom || (y + h == best_bottom && x < best.x)) {
          best = {x, y, turn == 1, true};
          best_bottom = y + h;
        }
      }
    }
    return best;
  };
  const auto occupy = [&](std::vector<Segment>& sky, Length x0, Length x1, Length y) {
    std::vector<Segment> out;
    for (const Segment& s : sky) {
      if (s.x1 <= x0 || s.x0 >= x1) {
        out.push_back(s);
        continue;
      }
      if (s.x0 < x0) out.push_back({s.x0, x0, s.y});
      if (s.x1 > x1) out.push_back({x1, s.x1, s.y});
    }
    out.push_back({x0, std::min(x1, sheet_width), y});
    std::sort(out.begin(), out.end(), [](const Segment& a, const Segment& b) { return a.x0 < b.x0; });
    sky.clear();
    for (const Segment& s : out) {
      if (!sky.empty() && sky.back().y == s.y && sky.back().x1 == s.x0) {
        sky.back().x1 = s.x1;
      } else {
        sky.push_back(s);
      }
    }
  };

  for (const std::size_t i : order) {
    const NestPiece& p = pieces[i];
    std::size_t sheet = 0;
    Spot spot;
    for (; sheet < skylines.size() && !spot.found; ++sheet) spot = best_spot(skylines[sheet], p.width, p.height);
    if (spot.found) {
      --sheet;
    } else {
      new_sheet();
      sheet = skylines.size() - 1;
      spot = best_spot(skylines[sheet], p.width, p.height);
    }
    const Length w = spot.rotated ? p.height : p.width, h = spot.rotated ? p.width : p.height;
    occupy(skylines[sheet], spot.x, spot.x + w + margin, spot.y + h + margin);
    result.placements.push_back({i, sheet, spot.x, spot.y, spot.rotated});
  }
  result.sheets = skylines.size();
  return result;
}

const config::Schema<LaserExporter::Options>& LaserExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.laser options");
    s.field("thickness", &Options::thickness, "sheet thickness T (mm); parts are cut as layers of T").gt(0);
    s.field("thickness_tolerance", &Options::thickness_tolerance,
            "largest difference (mm) between a part's thickness and a multiple of T, or a joint face and a layer "
            "boundary, without a warning")
        .ge(0);
    s.field("kerf", &Options::kerf, "laser kerf (mm); outlines are offset by half of it").ge(0).lt(10);
    s.field("sheet_width", &Options::sheet_width, "sheet width (mm), along the SVG's x").gt(0);
    s.field("sheet_height", &Options::sheet_height, "sheet height (mm), along the SVG's y").gt(0);
    s.field("margin", &Options::margin, "space (mm) between nested pieces and from the sheet's edges").ge(0);
    s.field("labels", &Options::labels, "engrave each piece's part and layer on the sheets");
    return s;
  }();
  return schema;
}

LaserExporter::LaserExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> LaserExporter::needs() const { return {JointPlan::kArtifact, PartSolids::kArtifact}; }

void LaserExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();
  const PartSolids& solids = ctx.get<PartSolids>();
  const fs::path folder = fs::path(ctx.output_dir()) / "fabrication" / "laser";
  const Length sheet = to_units(options_.thickness);
  const Length tolerance = to_units(options_.thickness_tolerance);
  const Length half_kerf = to_units(options_.kerf / 2.0);
  const Length margin = to_units(options_.margin);
  const Length sheet_w = to_units(options_.sheet_width), sheet_h = to_units(options_.sheet_height);
  if (sheet <= 0) throw std::invalid_argument("exporters.laser: thickness rounds to 0 micrometres");

  std::vector<Piece> pieces;        // one per part and layer
  std::vector<NestPiece> to_nest;   // one per copy to cut
  std::vector<std::pair<std::size_t, std::size_t>> nest_of;  // to_nest index -> (pieces index, copy)
  for (const DecompositionPart& part : plan.decomposition.parts) {
    BoxSolid fallback;
    const BoxSolid* solid = nullptr;
    if (part.id.value < solids.parts.size() && !solids.parts[part.id.value].solid.boxes.empty()) {
      solid = &solids.parts[part.id.value].solid;
    } else {
      // Cutting the plain board is still useful, but the user must know the joints are missing.
      ctx.warn("exporters.laser: " + part.name + " has no solid in \"solids\"; cutting its plain box without joints");
      fallback.boxes.push_back(Box{{0, 0, 0}, part.size});
      solid = &fallback;
    }
    const PartLayers layers = slice_part(part.name, part.size, *solid, sheet, tolerance);
    for (const std::string& w : layers.warnings) ctx.warn("exporters.laser: " + w);
    const std::size_t copies = copies_needed(plan.decomposition, part.id);
    for (std::size_t k = 0; k < layers.layers.size(); ++k) {
      const PartLayers::Layer& layer = layers.layers[k];
      Piece piece;
      piece.part = part.name;
      piece.layer = k + 1;
      piece.loops = union_outline(grow_rects(layer.rects, half_kerf));
      piece.bounds = bounds_of(piece.loops);
      // The label goes on the largest rectangle of material, away from holes.
      const Rect2* big = &layer.rects.front();
      for (const Rect2& r : layer.rects)
        if ((r.x1 - r.x0) * (r.y1 - r.y0) > (big->x1 - big->x0) * (big->y1 - big->y0)) big = &r;
      piece.label_at = {(big->x0 + big->x1) / 2, (big->y0 + big->y1) / 2};
      piece.label_size = std::max<Length>(1, std::min<Length>(8 * kUnitsPerMm, std::min(big->x1 - big->x0, big->y1 - big->y0) / 3));

      const Length w = piece.bounds.x1 - piece.bounds.x0, h = piece.bounds.y1 - piece.bounds.y0;
      Placement2 alone{piece.bounds, margin, margin, false};
      io::write_file_atomically((folder / (part.name + "_layer" + std::to_string(piece.layer) + ".svg")).string(),
                                svg_header(w + 2 * margin, h + 2 * margin) +
                                    piece_paths(piece, part.name + "_layer" + std::to_string(piece.layer), alone, false) +
                                    "</svg>\n");
      for (std::size_t c = 0; c < copies; ++c) {
        to_nest.push_back({part.name + " layer " + std::to_string(piece.layer) +
                               (copies > 1 ? " (copy " + std::to_string(c + 1) + ")" : ""),
                           w, h});
        nest_of.push_back({pieces.size(), copies > 1 ? c + 1 : 0});
      }
      pieces.push_back(std::move(piece));
    }
  }

  const NestResult nest = nest_pieces(to_nest, sheet_w, sheet_h, margin);
  std::vector<std::string> sheets(nest.sheets);
  for (std::size_t s = 0; s < nest.sheets; ++s) sheets[s] = svg_header(sheet_w, sheet_h);
  for (const NestPlacement& p : nest.placements) {
    const auto [index, copy] = nest_of[p.piece];
    const Piece& piece = pieces[index];
    // Ids stay unique on a sheet holding several copies of one layer.
    const std::string id = piece.part + "_layer" + std::to_string(piece.layer) +
                           (copy ? "_copy" + std::to_string(copy) : std::string());
    sheets[p.sheet] += piece_paths(piece, id, Placement2{piece.bounds, p.x, p.y, p.rotated}, options_.labels);
  }
  for (std::size_t s = 0; s < nest.sheets; ++s)
    io::write_file_atomically((folder / ("sheet" + std::to_string(s + 1) + ".svg")).string(), sheets[s] + "</svg>\n");

  if (!nest.errors.empty()) {
    std::string message = "exporters.laser: " + std::to_string(nest.errors.size()) + " piece" +
                          (nest.errors.size() == 1 ? "" : "s") + " fit no sheet (enlarge sheet_width/sheet_height): ";
    for (std::size_t i = 0; i < nest.errors.size(); ++i) message += (i ? "; " : "") + nest.errors[i];
    throw pipeline::NoSolutionError(message);
  }
  ctx.info("exporters.laser: " + std::to_string(pieces.size()) + " layer files, " + std::to_string(to_nest.size()) +
           " pieces on " + std::to_string(nest.sheets) + " sheet" + (nest.sheets == 1 ? "" : "s") + " of " +
           format_mm(sheet_w) + " x " + format_mm(sheet_h) + " mm");
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_laser(Registry& registry) {
  registry.add_plugin<exporters::LaserExporter>(
      PluginKind::Exporter, "laser",
      "writes laser-cutting SVGs: every part as stacked sheet layers, kerf-compensated, nested on sheets");
}

}  // namespace rif::plugins
