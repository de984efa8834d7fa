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

std::vector<CupboardCell> ordered_cells(const CupboardLayout& layout) {
  std::vector<CupboardCell> cells = layout.cells;
  std::stable_sort(cells.begin(), cells.end(), [](const CupboardCell& a, const CupboardCell& b) {
    return std::tie(a.row, a.column) < std::tie(b.row, b.column);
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

// Poses, joint locations and the parts list of the designs (built with one part numbering).
void finish(const CupboardUnit& unit, std::vector<DecomposedDesign>& designs,
            const std::vector<std::vector<CupboardBoard>>& boards, const std::vector<PartKey>& keys,
            Decomposition& out) {
  // Parts numbered in the order of first use: by design, then cage.
  std::vector<std::uint32_t> order;
  std::vector<bool> named(keys.size(), false);
  for (const DecomposedDesign& dd : designs)
    for (const DecomposedCage& c : dd.cages)
      if (!named[c.part.value]) {
        named[c.part.value] = true;
        order.push_back(c.part.value);
      }
  std::vector<PartId> renumber(keys.size());
  out.parts.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    renumber[order[i]] = PartId(static_cast<PartId::value_type>(i));
    DecompositionPart& p = out.parts[i];
    p.id = PartId(static_cast<PartId::value_type>(i));
    p.name = "P" + std::to_string(i + 1);
    p.size = part_size(unit, keys[order[i]]);
    p.tileable = true;
  }
  for (std::size_t di = 0; di < designs.size(); ++di) {
    for (DecomposedCage& c : designs[di].cages) {
      c.part = renumber[c.part.value];
      const Vec3i size = out.parts[c.part.value].size;
      c.pose = pose_onto(pose_rotation(boards[di][c.id.value].role), size, c.box);
      c.candidate_poses = candidate_poses(size, c.box.size());
    }
  }
  // Joint locations from every jointed contact of every design, merged where instances share a
  // place on their part; uses in (design, cage, neighbour) order, as they are found.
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
  for (auto& [key, loc] : locations) {
    std::sort(loc.uses.begin(), loc.uses.end(), [](const JointLocation::Use& x, const JointLocation::Use& y) {
      return std::tie(x.design, x.cage, x.neighbour) < std::tie(y.design, y.cage, y.neighbour);
    });
    out.parts[key.part].joints.push_back(std::move(loc));
  }
  for (std::size_t di = 0; di < designs.size(); ++di) {
    const DesignId id(static_cast<DesignId::value_type>(di));
    for (const DecomposedCage& c : designs[di].cages) {
      std::vector<DesignId>& list = out.parts[c.part.value].designs;
      if (list.empty() || list.back() != id) list.push_back(id);
    }
    designs[di].refresh_parts_graph();
    out.designs.push_back(std::move(designs[di]));
  }
  out.stats.common_parts = out.parts.size();
  // Correspondences: pairs of cages of different designs filled by one part.
  for (const DecompositionPart& p : out.parts) {
    std::size_t total = 0, same = 0;
    for (const DecomposedDesign& dd : out.designs) {
      std::size_t n = 0;
      for (const DecomposedCage& c : dd.cages) n += c.part == p.id ? 1 : 0;
      total += n;
      same += n * n;
    }
    out.stats.correspondences += (total * total - same) / 2;
  }
  for (const DecomposedDesign& dd : out.designs) out.stats.c3 += dd.c3;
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
    add(BoardRole::Bottom, {{x0, 0, z0}, {x1, D, z0 + t}}, "");
    add(BoardRole::Left, {{x0, 0, z0 + t}, {x0 + t, D, z1}}, "");
    add(BoardRole::Right, {{x1 - t, 0, z0 + t}, {x1, D, z1}}, "");
    if (u.back) add(BoardRole::Back, {{x0, D, z0 + t}, {x1, D + t, z1 + t}}, "");
    const auto tops = exposed_top(c, cells);
    for (std::size_t k = 0; k < tops.size(); ++k) {
      const Box box{{W * tops[k].first, 0, z1}, {W * tops[k].second, D, z1 + t}};
      out.push_back({i, BoardRole::Top, tops[k].second - tops[k].first, c.rows, box,
                     c.name + ".top" + (tops.size() > 1 ? std::to_string(k + 1) : "")});
    }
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

std::vector<std::string> check_layout(const CupboardLayout& layout, const std::vector<ConnectionRule>& rules) {
  std::vector<std::string> problems;
  const std::string where = "cupboard '" + layout.name + "': ";
  if (layout.cells.empty()) {
    problems.push_back(where + "the layout has no cell");
    return problems;
  }
  const std::vector<CupboardCell> cells = ordered_cells(layout);
  std::set<std::string> names;
  for (const CupboardCell& c : cells) {
    if (c.columns < 1 || c.rows < 1 || c.column < 0 || c.row < 0)
      problems.push_back(where + "cell " + c.name + " is not on the grid");
    if (!names.insert(c.name).second) problems.push_back(where + "two cells are named " + c.name);
  }
  if (!problems.empty()) return problems;
  for (std::size_t a = 0; a < cells.size(); ++a)
    for (std::size_t b = a + 1; b < cells.size(); ++b)
      if (overlap(left_of(cells[a]), right_of(cells[a]), left_of(cells[b]), right_of(cells[b])) &&
          overlap(bottom_of(cells[a]), top_of(cells[a]), bottom_of(cells[b]), top_of(cells[b])))
        problems.push_back(where + "cells " + cells[a].name + " and " + cells[b].name + " overlap");
  if (!problems.empty()) return problems;
  // Support: every unit column under a cell is the top of some cell.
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
  const Adjacency adj = adjacency(cells);
  // Joined: every cell reaches every other through side-by-side or stacked neighbours.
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

std::optional<CupboardLayout> parse_layout(std::string name, const std::vector<std::string>& rows,
                                           std::vector<std::pair<std::pair<int, int>, std::string>>& problems) {
  const std::size_t before = problems.size();
  // Unit columns of each row: the characters that are not blanks, with their text columns.
  std::vector<std::vector<std::pair<char, int>>> grid;
  std::vector<int> text_row;  // per grid row, its row in `rows`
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
    if (!units.empty()) {
      grid.push_back(std::move(units));
      text_row.push_back(static_cast<int>(r));
    }
  }
  if (grid.empty()) {
    problems.push_back({{0, 0}, "the layout has no row"});
    return std::nullopt;
  }
  for (std::size_t r = 1; r < grid.size(); ++r)
    if (grid[r].size() != grid[0].size())
      problems.push_back({{text_row[r], 0}, "this row has " + std::to_string(grid[r].size()) +
                                                        " units, the first has " + std::to_string(grid[0].size())});
  if (problems.size() != before) return std::nullopt;
  const int height = static_cast<int>(grid.size()), width = static_cast<int>(grid[0].size());
  // Each name's bounding rectangle must be filled by it alone.
  std::map<char, std::tuple<int, int, int, int>> extent;  // min col, max col, min row, max row (rows from the top)
  CupboardLayout out;
  out.name = std::move(name);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const char ch = grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].first;
      if (ch == '+') {
        const int row = height - 1 - r;
        out.cells.push_back({"c" + std::to_string(c) + "r" + std::to_string(row), c, row, 1, 1});
        continue;
      }
      if (ch == '.') continue;
      auto [it, fresh] = extent.try_emplace(ch, c, c, r, r);
      if (!fresh) {
        auto& [c0, c1, r0, r1] = it->second;
        c0 = std::min(c0, c);
        c1 = std::max(c1, c);
        r0 = std::min(r0, r);
        r1 = std::max(r1, r);
      }
    }
  for (const auto& [ch, e] : extent) {
    const auto [c0, c1, r0, r1] = e;
    bool filled = true;
    for (int r = r0; r <= r1 && filled; ++r)
      for (int c = c0; c <= c1 && filled; ++c) {
        const auto& unit = grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
        if (unit.first != ch) {
          problems.push_back({{text_row[static_cast<std::size_t>(r)], unit.second}, std::string("cell ") + ch +
                                                    " is not a rectangle: this unit lies inside its extent but is '" +
                                                    unit.first + "'"});
          filled = false;
        }
      }
    out.cells.push_back({std::string(1, ch), c0, height - 1 - r1, c1 - c0 + 1, r1 - r0 + 1});
  }
  if (problems.size() != before) return std::nullopt;
  return out;
}

}  // namespace rif
