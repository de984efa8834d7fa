#include "rif/model/cupboard.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

namespace rif {

namespace {

constexpr Length kMinThickness = 3 * kUnitsPerMm;

std::size_t family_index(BoardFamily f) { return static_cast<std::size_t>(f); }

// The unit-grid interval of a cell along x and z.
int left_of(const CupboardCell& c) { return c.column; }
int right_of(const CupboardCell& c) { return c.column + c.columns; }
int bottom_of(const CupboardCell& c) { return c.row; }
int top_of(const CupboardCell& c) { return c.row + c.rows; }

bool overlap(int a0, int a1, int b0, int b1) { return std::max(a0, b0) < std::min(a1, b1); }

// Cells from the top row down, left to right: planners take out the lowest-numbered part that
// can leave first, so a cupboard comes apart from the top and goes together from the floor.
std::vector<CupboardCell> ordered_cells(const CupboardLayout& layout) {
  std::vector<CupboardCell> cells = layout.cells;
  std::stable_sort(cells.begin(), cells.end(), [](const CupboardCell& a, const CupboardCell& b) {
    return std::tuple(-(a.row + a.rows), a.column) < std::tuple(-(b.row + b.rows), b.column);
  });
  return cells;
}

// The stretches [x0, x1) (unit columns) of cell c's top edge on which no cell stands.
std::vector<std::pair<int, int>> exposed_top(const CupboardCell& c, const std::vector<CupboardCell>& cells) {
  std::vector<bool> covered(static_cast<std::size_t>(c.columns), false);
  for (const CupboardCell& o : cells) {
    if (bottom_of(o) != top_of(c)) continue;
    for (int k = std::max(left_of(c), left_of(o)); k < std::min(right_of(c), right_of(o)); ++k)
      covered[static_cast<std::size_t>(k - c.column)] = true;
  }
  std::vector<std::pair<int, int>> out;
  for (int k = 0; k < c.columns;) {
    if (covered[static_cast<std::size_t>(k)]) {
      ++k;
      continue;
    }
    int e = k;
    while (e < c.columns && !covered[static_cast<std::size_t>(e)]) ++e;
    out.emplace_back(c.column + k, c.column + e);
    k = e;
  }
  return out;
}

// A board's part: its family and span. Shelves span columns, sides rows, backs both.
struct PartKey {
  BoardFamily family;
  int columns;
  int rows;
  auto operator<=>(const PartKey&) const = default;
};

PartKey key_of(const CupboardBoard& b) {
  switch (family_of(b.role)) {
    case BoardFamily::Shelf:
      return {BoardFamily::Shelf, b.columns, 0};
    case BoardFamily::Side:
      return {BoardFamily::Side, 0, b.rows};
    case BoardFamily::Back:
      return {BoardFamily::Back, b.columns, b.rows};
  }
  return {BoardFamily::Shelf, 0, 0};
}

// Right sides are sides turned half a turn about z, so that a side's inner face is its +x face.
Rotation pose_rotation(BoardRole role) { return role == BoardRole::Right ? Rotation::about_axis(2, 2) : Rotation{}; }

Transform pose_onto(const Rotation& r, const Vec3i& size, const Box& box) {
  const Box turned = r.apply(Box{{0, 0, 0}, size});
  return Transform{r, box.min - turned.min};
}

std::vector<Rotation> candidate_poses(const Vec3i& size, const Vec3i& extent) {
  std::vector<Rotation> out;
  for (const Rotation& r : Rotation::all()) {
    const Vec3i m = r.apply(size);
    if (Vec3i{std::abs(m.x), std::abs(m.y), std::abs(m.z)} == extent) out.push_back(r);
  }
  return out;
}

const ConnectionRule* rule_for_axis(const std::vector<ConnectionRule>& rules, int axis) {
  for (const ConnectionRule& r : rules)
    if (r.axis == axis) return &r;
  return nullptr;
}

// The cells of `layout` that touch along x (side by side) or z (stacked), as index pairs.
struct Adjacency {
  std::vector<std::pair<std::size_t, std::size_t>> side_by_side, stacked;
};

Adjacency adjacency(const std::vector<CupboardCell>& cells) {
  Adjacency out;
  for (std::size_t a = 0; a < cells.size(); ++a) {
    for (std::size_t b = a + 1; b < cells.size(); ++b) {
      const CupboardCell& p = cells[a];
      const CupboardCell& q = cells[b];
      const bool x_touch = right_of(p) == left_of(q) || right_of(q) == left_of(p);
      const bool z_touch = top_of(p) == bottom_of(q) || top_of(q) == bottom_of(p);
      if (x_touch && overlap(bottom_of(p), top_of(p), bottom_of(q), top_of(q))) out.side_by_side.emplace_back(a, b);
      if (z_touch && overlap(left_of(p), right_of(p), left_of(q), right_of(q))) out.stacked.emplace_back(a, b);
    }
  }
  return out;
}

// The axis of the connection that joins cells p and q: 2 when stacked (touching along z over
// some width), 0 when side by side (touching along x over some height); cells that meet only at
// a corner go by the contact's normal (their boards meet end to end across the corner).
int connection_axis(const CupboardCell& p, const CupboardCell& q, Direction normal) {
  const bool z_touch = top_of(p) == bottom_of(q) || top_of(q) == bottom_of(p);
  const bool x_touch = right_of(p) == left_of(q) || right_of(q) == left_of(p);
  if (z_touch && overlap(left_of(p), right_of(p), left_of(q), right_of(q))) return 2;
  if (x_touch && overlap(bottom_of(p), top_of(p), bottom_of(q), top_of(q))) return 0;
  return axis(normal) == 2 ? 2 : 0;
}

// How the contact between boards a and b (of cells `cells[a.cell]` and `cells[b.cell]`) is made.
ContactMaking making_of(const CupboardBoard& a, const CupboardBoard& b, Direction normal,
                        const std::vector<CupboardCell>& cells, const std::vector<ConnectionRule>& rules,
                        const std::string& layout) {
  if (a.cell == b.cell) return ContactMaking::Joint;
  const int ax = connection_axis(cells[a.cell], cells[b.cell], normal);
  const ConnectionRule* rule = rule_for_axis(rules, ax);
  if (!rule)
    throw std::invalid_argument("cupboard '" + layout + "': boards " + a.label + " and " + b.label + " touch " +
                                (ax == 0 ? "side by side" : "one on the other") +
                                " but no connection rule joins cells that way");
  return rule->making[family_index(family_of(a.role))][family_index(family_of(b.role))];
}

// Joint locations: one per (part, face, patch), over every design given, uses in (design,
// cage, neighbour) order.
struct LocationKey {
  std::uint32_t part;
  int face;
  Box region;
  auto operator<=>(const LocationKey&) const = default;
};

struct BuiltDesign {
  DecomposedDesign design;
  std::vector<CupboardBoard> boards;
};

BuiltDesign build_design(const CupboardUnit& unit, const CupboardLayout& layout, std::map<PartKey, PartId>& parts,
                         std::vector<PartKey>& part_keys, const std::vector<ConnectionRule>& rules) {
  BuiltDesign out;
  out.boards = cupboard_boards(unit, layout);
  const std::vector<CupboardCell> cells = ordered_cells(layout);
  DecomposedDesign& dd = out.design;
  dd.design = layout.name;
  for (std::size_t i = 0; i < out.boards.size(); ++i) {
    const CupboardBoard& b = out.boards[i];
    const PartKey key = key_of(b);
    auto [it, added] = parts.try_emplace(key, PartId(static_cast<PartId::value_type>(part_keys.size())));
    if (added) part_keys.push_back(key);
    DecomposedCage c;
    c.id = CageId(static_cast<CageId::value_type>(i));
    c.label = b.label;
    c.box = b.box;
    c.origin = c.id;
    c.reference = b.box;
    c.part = it->second;
    dd.cages.push_back(std::move(c));
  }
  std::vector<Box> boxes;
  boxes.reserve(out.boards.size());
  for (const CupboardBoard& b : out.boards) boxes.push_back(b.box);
  for (const IndexedContact& k : face_contacts(boxes)) {
    const ContactMaking m = making_of(out.boards[k.a], out.boards[k.b], k.contact.normal, cells, rules, layout.name);
    if (m == ContactMaking::Plain)
      dd.plain_contacts.emplace_back(CageId(static_cast<CageId::value_type>(k.a)),
                                     CageId(static_cast<CageId::value_type>(k.b)));
  }
  dd.input_cages = dd.cages.size();
  dd.c3 = static_cast<double>(dd.cages.size());
  return out;
}

// The size of a part of key `k`.
Vec3i part_size(const CupboardUnit& u, const PartKey& k) {
  switch (k.family) {
    case BoardFamily::Shelf:
      return {u.width * k.columns, u.depth, u.thickness};
    case BoardFamily::Side:
      return {u.thickness, u.depth, u.height * k.rows - u.thickness};
    case BoardFamily::Back:
      return {u.width * k.columns, u.thickness, u.height * k.rows};
  }
  return {};
}

// The parts, numbered in the order of first use (by design, then cage), and per part key its
// new id.
std::vector<PartId> number_parts(const CupboardUnit& unit, const std::vector<DecomposedDesign>& designs,
                                 const std::vector<PartKey>& keys, std::vector<DecompositionPart>& parts) {
  std::vector<PartId> renumber(keys.size());
  std::vector<bool> named(keys.size(), false);
  for (const DecomposedDesign& dd : designs)
    for (const DecomposedCage& c : dd.cages) {
      if (named[c.part.value]) continue;
      named[c.part.value] = true;
      const PartId id(static_cast<PartId::value_type>(parts.size()));
      renumber[c.part.value] = id;
      DecompositionPart p;
      p.id = id;
      p.name = "P" + std::to_string(parts.size() + 1);
      p.size = part_size(unit, keys[c.part.value]);
      p.tileable = true;
      parts.push_back(std::move(p));
    }
  return renumber;
}

// Each cage's part (renumbered) and its pose on the cage, with the candidate poses.
void place_parts(std::vector<DecomposedDesign>& designs, const std::vector<std::vector<CupboardBoard>>& boards,
                 const std::vector<PartId>& renumber, const std::vector<DecompositionPart>& parts) {
  for (std::size_t di = 0; di < designs.size(); ++di) {
    for (DecomposedCage& c : designs[di].cages) {
      c.part = renumber[c.part.value];
      const Vec3i size = parts[c.part.value].size;
      c.pose = pose_onto(pose_rotation(boards[di][c.id.value].role), size, c.box);
      c.candidate_poses = candidate_poses(size, c.box.size());
    }
  }
}

// Joint locations from every jointed contact of every design, merged where instances share a
// place on their part; uses in (design, cage, neighbour) order.
std::map<LocationKey, JointLocation> shared_locations(const std::vector<DecomposedDesign>& designs) {
  std::map<LocationKey, JointLocation> locations;
  for (std::size_t di = 0; di < designs.size(); ++di) {
    const DecomposedDesign& dd = designs[di];
    std::vector<Box> boxes;
    boxes.reserve(dd.cages.size());
    for (const DecomposedCage& c : dd.cages) boxes.push_back(c.box);
    const std::set<std::pair<CageId, CageId>> plain(dd.plain_contacts.begin(), dd.plain_contacts.end());
    for (const IndexedContact& k : face_contacts(boxes)) {
      const CageId a(static_cast<CageId::value_type>(k.a)), b(static_cast<CageId::value_type>(k.b));
      if (plain.count({a, b})) continue;
      for (const auto& [self, other, normal] :
           {std::tuple{a, b, k.contact.normal}, std::tuple{b, a, opposite(k.contact.normal)}}) {
        const DecomposedCage& c = dd.cages[self.value];
        const Transform inverse = c.pose.inverse();
        const Box region = inverse.apply(k.contact.rectangle);
        const Direction face = inverse.apply(normal);
        JointLocation& loc = locations[LocationKey{c.part.value, static_cast<int>(index(face)), region}];
        loc.face = face;
        loc.region = region;
        loc.uses.push_back({DesignId(static_cast<DesignId::value_type>(di)), self, other,
                            dd.cages[other.value].part, region});
      }
    }
  }
  for (auto& [key, loc] : locations)
    std::sort(loc.uses.begin(), loc.uses.end(), [](const JointLocation::Use& x, const JointLocation::Use& y) {
      return std::tie(x.design, x.cage, x.neighbour) < std::tie(y.design, y.cage, y.neighbour);
    });
  return locations;
}

// The report numbers: common parts, correspondences (pairs of cages of different designs filled
// by one part) and C3.
void count_stats(Decomposition& d) {
  d.stats.common_parts = d.parts.size();
  std::vector<std::size_t> total(d.parts.size(), 0), same(d.parts.size(), 0);
  for (const DecomposedDesign& dd : d.designs) {
    std::vector<std::size_t> here(d.parts.size(), 0);
    for (const DecomposedCage& c : dd.cages) ++here[c.part.value];
    for (std::size_t p = 0; p < here.size(); ++p) {
      total[p] += here[p];
      same[p] += here[p] * here[p];
    }
    d.stats.c3 += dd.c3;
  }
  for (std::size_t p = 0; p < total.size(); ++p) d.stats.correspondences += (total[p] * total[p] - same[p]) / 2;
}

// The decomposition of designs built with one part numbering (`keys`).
void finish(const CupboardUnit& unit, std::vector<DecomposedDesign>& designs,
            const std::vector<std::vector<CupboardBoard>>& boards, const std::vector<PartKey>& keys,
            Decomposition& out) {
  const std::vector<PartId> renumber = number_parts(unit, designs, keys, out.parts);
  place_parts(designs, boards, renumber, out.parts);
  for (auto& [key, loc] : shared_locations(designs)) out.parts[key.part].joints.push_back(std::move(loc));
  for (std::size_t di = 0; di < designs.size(); ++di) {
    const DesignId id(static_cast<DesignId::value_type>(di));
    for (const DecomposedCage& c : designs[di].cages) {
      std::vector<DesignId>& list = out.parts[c.part.value].designs;
      if (list.empty() || list.back() != id) list.push_back(id);
    }
    designs[di].refresh_parts_graph();
    out.designs.push_back(std::move(designs[di]));
  }
  count_stats(out);
}

}  // namespace

std::string_view to_string(BoardFamily family) {
  switch (family) {
    case BoardFamily::Shelf:
      return "shelf";
    case BoardFamily::Side:
      return "side";
    case BoardFamily::Back:
      return "back";
  }
  return "board";
}

std::string_view to_string(BoardRole role) {
  switch (role) {
    case BoardRole::Bottom:
      return "bottom";
    case BoardRole::Left:
      return "left";
    case BoardRole::Right:
      return "right";
    case BoardRole::Back:
      return "back";
    case BoardRole::Top:
      return "top";
  }
  return "board";
}

BoardFamily family_of(BoardRole role) {
  switch (role) {
    case BoardRole::Bottom:
    case BoardRole::Top:
      return BoardFamily::Shelf;
    case BoardRole::Left:
    case BoardRole::Right:
      return BoardFamily::Side;
    case BoardRole::Back:
      return BoardFamily::Back;
  }
  return BoardFamily::Shelf;
}

CupboardLayout grid_layout(std::string name, int columns, int rows) {
  CupboardLayout out;
  out.name = std::move(name);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      out.cells.push_back({"c" + std::to_string(c) + "r" + std::to_string(r), c, r, 1, 1});
  return out;
}

ConnectionRule side_by_side_rule() {
  ConnectionRule r;
  r.name = "connections.side_by_side";
  r.axis = 0;
  for (auto& row : r.making) row.fill(ContactMaking::Joint);
  // Shelves of neighbouring columns butt end to end: a joint there would tie the top shelves of
  // neighbouring columns together, and then neither could leave first.
  r.making[family_index(BoardFamily::Shelf)][family_index(BoardFamily::Shelf)] = ContactMaking::Plain;
  return r;
}

ConnectionRule stacked_rule() {
  ConnectionRule r;
  r.name = "connections.stacked";
  r.axis = 2;
  for (auto& row : r.making) row.fill(ContactMaking::Joint);
  return r;
}

std::vector<CupboardBoard> cupboard_boards(const CupboardUnit& u, const CupboardLayout& layout) {
  const std::vector<CupboardCell> cells = ordered_cells(layout);
  std::vector<CupboardBoard> out;
  const Length t = u.thickness, W = u.width, H = u.height, D = u.depth;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const CupboardCell& c = cells[i];
    const Length x0 = W * c.column, x1 = W * (c.column + c.columns);
    const Length z0 = H * c.row, z1 = H * (c.row + c.rows);
    const auto add = [&](BoardRole role, Box box, std::string suffix) {
      out.push_back({i, role, c.columns, c.rows, box, c.name + "." + std::string(to_string(role)) + suffix});
    };
    const auto tops = exposed_top(c, cells);
    for (std::size_t k = 0; k < tops.size(); ++k) {
      const Box box{{W * tops[k].first, 0, z1}, {W * tops[k].second, D, z1 + t}};
      out.push_back({i, BoardRole::Top, tops[k].second - tops[k].first, c.rows, box,
                     c.name + ".top" + (tops.size() > 1 ? std::to_string(k + 1) : "")});
    }
    if (u.back) add(BoardRole::Back, {{x0, D, z0 + t}, {x1, D + t, z1 + t}}, "");
    add(BoardRole::Left, {{x0, 0, z0 + t}, {x0 + t, D, z1}}, "");
    add(BoardRole::Right, {{x1 - t, 0, z0 + t}, {x1, D, z1}}, "");
    add(BoardRole::Bottom, {{x0, 0, z0}, {x1, D, z0 + t}}, "");
  }
  return out;
}

std::vector<std::string> check_unit(const CupboardUnit& u) {
  std::vector<std::string> problems;
  if (u.thickness < kMinThickness)
    problems.push_back("boards " + format_mm(u.thickness) + " mm thick cannot hold a joint (at least 3 mm)");
  const auto at_least_three = [&](Length v, const char* what) {
    if (v < 3 * u.thickness)
      problems.push_back(std::string("the unit ") + what + " (" + format_mm(v) + " mm) is under three board thicknesses (" +
                         format_mm(3 * u.thickness) + " mm): a board there could not hold its joints");
  };
  at_least_three(u.width, "width");
  at_least_three(u.height, "height");
  at_least_three(u.depth, "depth");
  return problems;
}

namespace {

// Names, grid positions and overlaps: what must hold before anything else can be asked.
void check_cells(const std::vector<CupboardCell>& cells, const std::string& where, std::vector<std::string>& problems) {
  std::set<std::string> names;
  for (const CupboardCell& c : cells) {
    if (c.columns < 1 || c.rows < 1 || c.column < 0 || c.row < 0)
      problems.push_back(where + "cell " + c.name + " is not on the grid");
    if (!names.insert(c.name).second) problems.push_back(where + "two cells are named " + c.name);
  }
  if (!problems.empty()) return;
  for (std::size_t a = 0; a < cells.size(); ++a)
    for (std::size_t b = a + 1; b < cells.size(); ++b)
      if (overlap(left_of(cells[a]), right_of(cells[a]), left_of(cells[b]), right_of(cells[b])) &&
          overlap(bottom_of(cells[a]), top_of(cells[a]), bottom_of(cells[b]), top_of(cells[b])))
        problems.push_back(where + "cells " + cells[a].name + " and " + cells[b].name + " overlap");
}

// Every unit column under a cell is the top of some cell.
void check_support(const std::vector<CupboardCell>& cells, const std::string& where,
                   std::vector<std::string>& problems) {
  for (const CupboardCell& c : cells) {
    if (c.row == 0) continue;
    for (int k = left_of(c); k < right_of(c); ++k) {
      bool held = false;
      for (const CupboardCell& o : cells) held = held || (top_of(o) == c.row && left_of(o) <= k && k < right_of(o));
      if (!held) {
        problems.push_back(where + "cell " + c.name + " stands over empty space (unit column " + std::to_string(k) +
                           " under it holds no cell): every cell rests on the floor or on cells across its width");
        break;
      }
    }
  }
}

// Every cell reaches every other through side-by-side or stacked neighbours, and each way cells
// meet has a rule.
void check_joined(const std::vector<CupboardCell>& cells, const std::vector<ConnectionRule>& rules,
                  const std::string& where, std::vector<std::string>& problems) {
  const Adjacency adj = adjacency(cells);
  std::vector<std::size_t> group(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) group[i] = i;
  const auto root = [&](std::size_t i) {
    while (group[i] != i) i = group[i] = group[group[i]];
    return i;
  };
  for (const auto* list : {&adj.side_by_side, &adj.stacked})
    for (const auto& [a, b] : *list) group[root(a)] = root(b);
  for (std::size_t i = 1; i < cells.size(); ++i)
    if (root(i) != root(0)) {
      problems.push_back(where + "cell " + cells[i].name + " is not joined to cell " + cells[0].name +
                         " (no chain of cells side by side or stacked links them)");
      break;
    }
  if (!adj.side_by_side.empty() && !rule_for_axis(rules, 0)) {
    const auto& [a, b] = adj.side_by_side.front();
    problems.push_back(where + "cells " + cells[a].name + " and " + cells[b].name +
                       " stand side by side, but no connection joins cells side by side (add connections.side_by_side)");
  }
  if (!adj.stacked.empty() && !rule_for_axis(rules, 2)) {
    const auto& [a, b] = adj.stacked.front();
    problems.push_back(where + "cells " + cells[a].name + " and " + cells[b].name +
                       " are stacked, but no connection joins stacked cells (add connections.stacked)");
  }
}

}  // namespace

std::vector<std::string> check_layout(const CupboardLayout& layout, const std::vector<ConnectionRule>& rules) {
  std::vector<std::string> problems;
  const std::string where = "cupboard '" + layout.name + "': ";
  if (layout.cells.empty()) {
    problems.push_back(where + "the layout has no cell");
    return problems;
  }
  const std::vector<CupboardCell> cells = ordered_cells(layout);
  check_cells(cells, where, problems);
  if (!problems.empty()) return problems;
  check_support(cells, where, problems);
  check_joined(cells, rules, where, problems);
  return problems;
}

std::vector<CupboardLayout> certificate_windows(const std::vector<ConnectionRule>& rules) {
  const bool x = rule_for_axis(rules, 0) != nullptr, z = rule_for_axis(rules, 2) != nullptr;
  std::vector<CupboardLayout> out{grid_layout("tile_1x1", 1, 1)};
  if (x) out.push_back(grid_layout("tile_2x1", 2, 1));
  if (z) out.push_back(grid_layout("tile_1x2", 1, 2));
  if (x && z) out.push_back(grid_layout("tile_2x2", 2, 2));
  return out;
}

TiledCupboards make_cupboards(const CupboardUnit& unit, const std::vector<CupboardLayout>& layouts,
                              const std::vector<ConnectionRule>& rules, const std::vector<CupboardLayout>& windows) {
  TiledCupboards out;
  std::map<PartKey, PartId> parts;
  std::vector<PartKey> keys;
  std::vector<DecomposedDesign> designs;
  std::vector<std::vector<CupboardBoard>> boards;
  for (const CupboardLayout& l : layouts) {
    BuiltDesign b = build_design(unit, l, parts, keys, rules);
    designs.push_back(std::move(b.design));
    boards.push_back(std::move(b.boards));
  }
  for (const CupboardLayout& w : windows) {
    BuiltDesign b = build_design(unit, w, parts, keys, rules);
    std::vector<CageId> expected;
    for (std::size_t i = 0; i < b.boards.size(); ++i)
      if (b.boards[i].role == BoardRole::Top) expected.push_back(CageId(static_cast<CageId::value_type>(i)));
    b.design.certificate = true;
    out.windows.designs.push_back(DesignId(static_cast<DesignId::value_type>(designs.size())));
    out.windows.expected_keys.push_back(std::move(expected));
    designs.push_back(std::move(b.design));
    boards.push_back(std::move(b.boards));
  }
  for (std::size_t di = 0; di < designs.size(); ++di) {
    std::vector<Cage> cages;
    for (const CupboardBoard& b : boards[di]) cages.push_back({CageId{}, b.label, b.box});
    out.cages.designs.push_back(make_design_cages(designs[di].design, std::move(cages)));
  }
  finish(unit, designs, boards, keys, out.decomposition);
  return out;
}

namespace {

using LayoutProblems = std::vector<std::pair<std::pair<int, int>, std::string>>;

// The units of a drawn layout: per non-blank row, its unit characters with their text columns,
// and the row's index in the text.
struct UnitGrid {
  std::vector<std::vector<std::pair<char, int>>> rows;
  std::vector<int> text_row;
};

UnitGrid read_units(const std::vector<std::string>& rows, LayoutProblems& problems) {
  UnitGrid grid;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<std::pair<char, int>> units;
    for (std::size_t i = 0; i < rows[r].size(); ++i) {
      const char ch = rows[r][i];
      if (ch == ' ' || ch == '\t' || ch == '\r') continue;
      if (ch != '.' && ch != '+' && !std::isalnum(static_cast<unsigned char>(ch))) {
        problems.push_back({{static_cast<int>(r), static_cast<int>(i)},
                            std::string("'") + ch +
                                "' is not a cell name (letters and digits), '+' (a unit cell of its own) or '.' (empty)"});
        continue;
      }
      units.emplace_back(ch, static_cast<int>(i));
    }
    if (units.empty()) continue;
    grid.rows.push_back(std::move(units));
    grid.text_row.push_back(static_cast<int>(r));
  }
  if (grid.rows.empty()) problems.push_back({{0, 0}, "the layout has no row"});
  for (std::size_t r = 1; r < grid.rows.size(); ++r)
    if (grid.rows[r].size() != grid.rows[0].size())
      problems.push_back({{grid.text_row[r], 0}, "this row has " + std::to_string(grid.rows[r].size()) +
                                                     " units, the first has " + std::to_string(grid.rows[0].size())});
  return grid;
}

// The cells of a well-formed unit grid: each letter's bounding rectangle, which it must fill
// alone, and a cell of its own per '+'.
std::vector<CupboardCell> cells_of(const UnitGrid& grid, LayoutProblems& problems) {
  const int height = static_cast<int>(grid.rows.size()), width = static_cast<int>(grid.rows[0].size());
  const auto at = [&](int r, int c) -> const std::pair<char, int>& {
    return grid.rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  };
  std::vector<CupboardCell> cells;
  std::map<char, std::array<int, 4>> extent;  // min col, max col, min row, max row (rows from the top)
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const char ch = at(r, c).first;
      if (ch == '+') cells.push_back({"c" + std::to_string(c) + "r" + std::to_string(height - 1 - r), c, height - 1 - r, 1, 1});
      if (ch == '+' || ch == '.') continue;
      auto [it, fresh] = extent.try_emplace(ch, std::array<int, 4>{c, c, r, r});
      auto& e = it->second;
      e = {std::min(e[0], c), std::max(e[1], c), std::min(e[2], r), std::max(e[3], r)};
    }
  for (const auto& [ch, e] : extent) {
    bool filled = true;
    for (int r = e[2]; r <= e[3] && filled; ++r)
      for (int c = e[0]; c <= e[1] && filled; ++c) {
        if (at(r, c).first == ch) continue;
        problems.push_back({{grid.text_row[static_cast<std::size_t>(r)], at(r, c).second},
                            std::string("cell ") + ch + " is not a rectangle: this unit lies inside its extent but is '" +
                                at(r, c).first + "'"});
        filled = false;
      }
    cells.push_back({std::string(1, ch), e[0], height - 1 - e[3], e[1] - e[0] + 1, e[3] - e[2] + 1});
  }
  return cells;
}

}  // namespace

std::optional<CupboardLayout> parse_layout(std::string name, const std::vector<std::string>& rows,
                                           std::vector<std::pair<std::pair<int, int>, std::string>>& problems) {
  const std::size_t before = problems.size();
  const UnitGrid grid = read_units(rows, problems);
  if (problems.size() != before) return std::nullopt;
  CupboardLayout out{std::move(name), cells_of(grid, problems)};
  if (problems.size() != before) return std::nullopt;
  return out;
}

}  // namespace rif
