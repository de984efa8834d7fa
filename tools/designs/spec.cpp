#include "spec.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace rif::designs {
namespace {

constexpr const char* kAxisNames = "xyz";

/// Collects `file:line:col: path: message` lines.
class Reporter {
 public:
  Reporter(std::string file, std::vector<std::string>& out) : file_(std::move(file)), out_(out) {}

  void at(const YAML::Mark& mark, const std::string& path, const std::string& message) {
    // yaml-cpp marks are 0-based; a default mark (no position) has line -1.
    at(mark.line + 1, mark.column + 1, path, message);
  }
  void at(int line, int column, const std::string& path, const std::string& message) {
    std::ostringstream s;
    s << file_ << ':' << std::max(line, 1) << ':' << std::max(column, 1) << ": ";
    if (!path.empty()) s << path << ": ";
    s << message;
    out_.push_back(s.str());
    ++count_;
  }
  int count() const { return count_; }

 private:
  std::string file_;
  std::vector<std::string>& out_;
  int count_ = 0;
};

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string format_box(const Box& b) {
  std::ostringstream s;
  s << "[[" << format_number(b.lo[0]) << ", " << format_number(b.lo[1]) << ", " << format_number(b.lo[2])
    << "], [" << format_number(b.hi[0]) << ", " << format_number(b.hi[1]) << ", " << format_number(b.hi[2]) << "]]";
  return s.str();
}

/// Reports keys of `map` that are not in `allowed`.
void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& path,
                Reporter& report) {
  for (const auto& item : map) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string("?");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      report.at(item.first.Mark(), path.empty() ? key : path + "." + key,
                "unknown key '" + key + "' (known: " + known + ")");
    }
  }
}

std::optional<std::string> read_string(const YAML::Node& map, const std::string& key, const std::string& path,
                                       Reporter& report, bool required) {
  const YAML::Node node = map[key];
  if (!node) {
    if (required) report.at(map.Mark(), path, "missing key '" + key + "'");
    return std::nullopt;
  }
  const std::string where = path.empty() ? key : path + "." + key;
  if (!node.IsScalar() || node.Scalar().empty()) {
    report.at(node.Mark(), where, "must be a non-empty string");
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<double> read_number(const YAML::Node& node, const std::string& where, Reporter& report) {
  if (!node.IsScalar()) {
    report.at(node.Mark(), where, "must be a number");
    return std::nullopt;
  }
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    report.at(node.Mark(), where, "'" + node.Scalar() + "' is not a number");
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    report.at(node.Mark(), where, "must be finite");
    return std::nullopt;
  }
  return value;
}

std::optional<Box> read_box(const YAML::Node& map, const std::string& path, Reporter& report) {
  const YAML::Node node = map["box"];
  if (!node) {
    report.at(map.Mark(), path, "missing key 'box'");
    return std::nullopt;
  }
  const std::string where = path + ".box";
  if (!node.IsSequence() || node.size() != 2 || !node[0].IsSequence() || !node[1].IsSequence() ||
      node[0].size() != 3 || node[1].size() != 3) {
    report.at(node.Mark(), where, "must be [[x0, y0, z0], [x1, y1, z1]]");
    return std::nullopt;
  }
  Box box;
  bool ok = true;
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 3; ++k) {
      const auto v = read_number(node[c][k], where + "[" + std::to_string(c) + "][" + std::to_string(k) + "]", report);
      if (!v) {
        ok = false;
        continue;
      }
      (c == 0 ? box.lo : box.hi)[static_cast<std::size_t>(k)] = *v;
    }
  }
  if (!ok) return std::nullopt;
  for (std::size_t k = 0; k < 3; ++k) {
    if (!(box.lo[k] < box.hi[k])) {
      report.at(node.Mark(), where,
                std::string("min corner must be below max corner along ") + kAxisNames[k] + " (" +
                    format_number(box.lo[k]) + " >= " + format_number(box.hi[k]) + ")");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return box;
}

std::optional<Rounding> read_round(const YAML::Node& node, const Box& box, const std::string& path,
                                   Reporter& report) {
  const std::string where = path + ".round";
  if (!node.IsMap()) {
    report.at(node.Mark(), where, "must be a map {radius: r, axis: x|y|z, segments: 6..8}");
    return std::nullopt;
  }
  check_keys(node, {"radius", "axis", "segments"}, where, report);
  Rounding r;
  bool ok = true;
  if (!node["radius"]) {
    report.at(node.Mark(), where, "missing key 'radius'");
    ok = false;
  } else if (auto v = read_number(node["radius"], where + ".radius", report)) {
    r.radius = *v;
    if (!(r.radius > 0)) {
      report.at(node["radius"].Mark(), where + ".radius", "must be > 0");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (!node["axis"]) {
    report.at(node.Mark(), where, "missing key 'axis'");
    ok = false;
  } else {
    const YAML::Node a = node["axis"];
    const std::string s = a.IsScalar() ? a.Scalar() : "";
    if (s == "x" || s == "y" || s == "z") {
      r.axis = s[0] - 'x';
    } else {
      report.at(a.Mark(), where + ".axis", "must be one of x, y, z");
      ok = false;
    }
  }
  if (node["segments"]) {
    const YAML::Node s = node["segments"];
    int value = 0;
    bool good = s.IsScalar();
    if (good) {
      try {
        value = s.as<int>();
      } catch (const YAML::Exception&) {
        good = false;
      }
    }
    if (!good || value < 6 || value > 8) {
      report.at(s.Mark(), where + ".segments", "must be an integer from 6 to 8");
      ok = false;
    } else {
      r.segments = value;
    }
  }
  if (!ok) return std::nullopt;
  const int u = (r.axis + 1) % 3;
  const int v = (r.axis + 2) % 3;
  const double du = box.hi[static_cast<std::size_t>(u)] - box.lo[static_cast<std::size_t>(u)];
  const double dv = box.hi[static_cast<std::size_t>(v)] - box.lo[static_cast<std::size_t>(v)];
  if (!(2 * r.radius < du) || !(2 * r.radius < dv)) {
    report.at(node["radius"].Mark(), where + ".radius",
              "radius " + format_number(r.radius) + " must be less than half of the box's sides across the " +
                  kAxisNames[r.axis] + " axis (" + format_number(du) + " x " + format_number(dv) + ")");
    return std::nullopt;
  }
  return r;
}

/// Parses one entry of `boards` or `features`.
std::optional<Solid> read_solid(const YAML::Node& node, const std::string& list, std::size_t index,
                                Reporter& report) {
  const std::string base = list + "[" + std::to_string(index) + "]";
  if (!node.IsMap()) {
    report.at(node.Mark(), base, "must be a map");
    return std::nullopt;
  }
  const bool feature = list == "features";
  Solid solid;
  solid.feature = feature;
  solid.line = node.Mark().line + 1;
  solid.column = node.Mark().column + 1;
  const auto name = read_string(node, "name", base, report, true);
  solid.path = name ? base + " (" + *name + ")" : base;
  if (feature) {
    check_keys(node, {"name", "type", "box", "round"}, solid.path, report);
  } else {
    check_keys(node, {"name", "box", "round"}, solid.path, report);
  }
  bool ok = name.has_value();
  if (name) solid.name = *name;
  if (feature) {
    const auto type = read_string(node, "type", solid.path, report, true);
    if (type && *type != "relief") {
      report.at(node["type"].Mark(), solid.path + ".type", "unknown feature type '" + *type + "' (known: relief)");
      ok = false;
    } else if (!type) {
      ok = false;
    } else {
      solid.type = *type;
    }
  }
  const auto box = read_box(node, solid.path, report);
  if (!box) return std::nullopt;
  solid.box = *box;
  if (node["round"]) {
    auto r = read_round(node["round"], solid.box, solid.path, report);
    if (!r) return std::nullopt;
    solid.round = r;
  }
  if (!ok) return std::nullopt;
  return solid;
}

// ----- geometric checks ------------------------------------------------------------------------

struct Interval {
  double lo, hi;
};

/// Closed intersection of two boxes, per axis; empty when some lo > hi.
bool intersect(const Box& a, const Box& b, Box& out) {
  for (std::size_t k = 0; k < 3; ++k) {
    out.lo[k] = std::max(a.lo[k], b.lo[k]);
    out.hi[k] = std::min(a.hi[k], b.hi[k]);
    if (out.lo[k] > out.hi[k]) return false;
  }
  return true;
}

int dimension(const Box& b) {
  int d = 0;
  for (std::size_t k = 0; k < 3; ++k) d += b.lo[k] < b.hi[k] ? 1 : 0;
  return d;
}

/// Whether the closed region `contact` on the surface of rounded solid `s` reaches its rounded
/// edges (the quarter-circle columns), where the solid is not its bounding box.
bool touches_rounded_part(const Solid& s, const Box& contact) {
  if (!s.round) return false;
  const auto u = static_cast<std::size_t>((s.round->axis + 1) % 3);
  const auto v = static_cast<std::size_t>((s.round->axis + 2) % 3);
  const double r = s.round->radius;
  const bool low_u = contact.lo[u] < s.box.lo[u] + r;
  const bool high_u = contact.hi[u] > s.box.hi[u] - r;
  const bool low_v = contact.lo[v] < s.box.lo[v] + r;
  const bool high_v = contact.hi[v] > s.box.hi[v] - r;
  return (low_u || high_u) && (low_v || high_v);
}

class Occupancy {
 public:
  explicit Occupancy(const std::vector<Solid>& solids) : solids_(solids) {
    for (std::size_t k = 0; k < 3; ++k) {
      std::vector<double> values;
      for (const auto& s : solids) {
        values.push_back(s.box.lo[k]);
        values.push_back(s.box.hi[k]);
      }
      std::sort(values.begin(), values.end());
      double gap = 1.0;
      for (std::size_t i = 1; i < values.size(); ++i) {
        if (values[i] > values[i - 1]) gap = std::min(gap, values[i] - values[i - 1]);
      }
      eps_[k] = gap / 4;
    }
  }

  /// Whether the point `p + signs * eps` lies inside some solid (as a box).
  bool filled(const std::array<double, 3>& p, const std::array<int, 3>& signs) const {
    std::array<double, 3> q{};
    for (std::size_t k = 0; k < 3; ++k) q[k] = p[k] + signs[k] * eps_[k];
    for (const auto& s : solids_) {
      bool inside = true;
      for (std::size_t k = 0; k < 3 && inside; ++k) inside = s.box.lo[k] < q[k] && q[k] < s.box.hi[k];
      if (inside) return true;
    }
    return false;
  }

  /// Manifoldness of the union around the line along axis `t` through `p` (4 quadrants).
  bool edge_is_manifold(const std::array<double, 3>& p, int t) const {
    const int a = (t + 1) % 3;
    const int b = (t + 2) % 3;
    // Quadrants in cyclic order around the line.
    const int order[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    bool f[4];
    for (int i = 0; i < 4; ++i) {
      std::array<int, 3> signs{0, 0, 0};
      signs[static_cast<std::size_t>(a)] = order[i][0];
      signs[static_cast<std::size_t>(b)] = order[i][1];
      f[i] = filled(p, signs);
    }
    const bool diagonal = (f[0] && f[2] && !f[1] && !f[3]) || (f[1] && f[3] && !f[0] && !f[2]);
    return !diagonal;
  }

  /// Manifoldness of the union around the point `p` (8 octants).
  bool vertex_is_manifold(const std::array<double, 3>& p) const {
    bool f[8];
    for (int i = 0; i < 8; ++i) {
      f[i] = filled(p, {(i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1});
    }
    // Edges leaving the vertex along each half axis: 4 octants around each, none diagonal.
    for (int t = 0; t < 3; ++t) {
      for (int side = 0; side < 2; ++side) {
        const int a = (t + 1) % 3;
        const int b = (t + 2) % 3;
        const int cyc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        bool q[4];
        for (int i = 0; i < 4; ++i) {
          const int idx = (side << t) | (cyc[i][0] << a) | (cyc[i][1] << b);
          q[i] = f[idx];
        }
        if ((q[0] && q[2] && !q[1] && !q[3]) || (q[1] && q[3] && !q[0] && !q[2])) return false;
      }
    }
    // Filled octants and empty octants must each be connected through shared faces.
    for (bool colour : {true, false}) {
      int first = -1;
      int total = 0;
      for (int i = 0; i < 8; ++i) {
        if (f[i] == colour) {
          ++total;
          if (first < 0) first = i;
        }
      }
      if (total == 0) continue;
      int seen = 1 << first;
      std::vector<int> stack{first};
      int reached = 1;
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        for (int bit = 0; bit < 3; ++bit) {
          const int j = i ^ (1 << bit);
          if (f[j] == colour && !(seen & (1 << j))) {
            seen |= 1 << j;
            ++reached;
            stack.push_back(j);
          }
        }
      }
      if (reached != total) return false;
    }
    return true;
  }

  /// Every coordinate of any solid along axis t strictly inside (lo, hi).
  std::vector<double> breakpoints(int t, double lo, double hi) const {
    std::set<double> values;
    for (const auto& s : solids_) {
      for (double v : {s.box.lo[static_cast<std::size_t>(t)], s.box.hi[static_cast<std::size_t>(t)]}) {
        if (lo < v && v < hi) values.insert(v);
      }
    }
    return {values.begin(), values.end()};
  }

 private:
  const std::vector<Solid>& solids_;
  std::array<double, 3> eps_{};
};

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[static_cast<std::size_t>(i)] == i ? i : parent[static_cast<std::size_t>(i)] = find(parent[static_cast<std::size_t>(i)]); }
  void join(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

void check_geometry(const Spec& spec, Reporter& report) {
  const auto& solids = spec.solids;
  const std::size_t n = solids.size();
  const Occupancy occupancy(solids);
  UnionFind components(n);

  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const Solid& a = solids[i];
      const Solid& b = solids[j];
      Box contact;
      if (!intersect(a.box, b.box, contact)) continue;
      const int dim = dimension(contact);
      if (dim == 3) {
        components.join(static_cast<int>(i), static_cast<int>(j));  // one problem, not two
        report.at(b.line, b.column, b.path,
                  "overlaps " + a.path + " with positive volume in " + format_box(contact) +
                      " (boards may touch but not overlap)");
        continue;
      }
      for (const Solid* s : {&a, &b}) {
        if (touches_rounded_part(*s, contact)) {
          const Solid& other = s == &a ? b : a;
          report.at(other.line, other.column, other.path,
                    "touches the rounded edges of '" + s->name + "' at " + format_box(contact) +
                        "; contacts must stay on its flat faces, at least the radius away from rounded edges");
        }
      }
      if (dim == 2) {
        components.join(static_cast<int>(i), static_cast<int>(j));
        continue;
      }
      // Edge or corner contact: fine where other solids fill in (the union stays manifold).
      std::string problem;
      std::array<double, 3> p = contact.lo;
      if (dim == 1) {
        int t = 0;
        while (!(contact.lo[static_cast<std::size_t>(t)] < contact.hi[static_cast<std::size_t>(t)])) ++t;
        const auto ts = static_cast<std::size_t>(t);
        std::vector<double> cuts{contact.lo[ts]};
        for (double v : occupancy.breakpoints(t, contact.lo[ts], contact.hi[ts])) cuts.push_back(v);
        cuts.push_back(contact.hi[ts]);
        for (std::size_t c = 0; c + 1 < cuts.size() && problem.empty(); ++c) {
          p[ts] = (cuts[c] + cuts[c + 1]) / 2;
          if (!occupancy.edge_is_manifold(p, t)) {
            std::array<double, 3> lo = contact.lo, hi = contact.hi;
            lo[ts] = cuts[c];
            hi[ts] = cuts[c + 1];
            problem = "touches " + a.path + " only along an edge, " + format_box(Box{lo, hi}) +
                      ", where the union would be non-manifold (two diagonally opposite quadrants filled)";
          }
        }
        for (double v : cuts) {
          if (!problem.empty()) break;
          p[ts] = v;
          if (!occupancy.vertex_is_manifold(p)) {
            problem = "touches " + a.path + " only along an edge; the union would have a non-manifold vertex at (" +
                      format_number(p[0]) + ", " + format_number(p[1]) + ", " + format_number(p[2]) + ")";
          }
        }
      } else if (!occupancy.vertex_is_manifold(p)) {
        problem = "touches " + a.path + " only at the corner (" + format_number(p[0]) + ", " + format_number(p[1]) +
                  ", " + format_number(p[2]) + "), where the union would be non-manifold";
      }
      if (!problem.empty()) report.at(b.line, b.column, b.path, problem);
    }
  }

  // All solids must form one piece through face contacts.
  std::map<int, std::vector<std::string>> groups;
  std::map<int, std::size_t> first_of;
  for (std::size_t i = 0; i < n; ++i) {
    const int root = components.find(static_cast<int>(i));
    groups[root].push_back(solids[i].name);
    first_of.emplace(root, i);
  }
  if (groups.size() > 1) {
    std::string text;
    std::vector<std::pair<std::size_t, int>> ordered;
    for (const auto& [root, first] : first_of) ordered.emplace_back(first, root);
    std::sort(ordered.begin(), ordered.end());
    for (const auto& [first, root] : ordered) {
      std::string names;
      for (const auto& name : groups[root]) names += (names.empty() ? "" : ", ") + name;
      text += (text.empty() ? "{" : " | {") + names + "}";
    }
    const Solid& s = solids[ordered[1].first];
    report.at(s.line, s.column, s.path,
              "the design is not one piece: its solids fall into " + std::to_string(groups.size()) +
                  " groups connected by face contacts: " + text);
  }

  // Floor at z = 0.
  double lowest = solids.front().box.lo[2];
  std::size_t lowest_index = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (solids[i].box.lo[2] < lowest) {
      lowest = solids[i].box.lo[2];
      lowest_index = i;
    }
  }
  if (lowest != 0) {
    const Solid& s = solids[lowest_index];
    report.at(s.line, s.column, s.path,
              "the design must stand on the floor z = 0; its lowest solid starts at z = " + format_number(lowest));
  }
}

}  // namespace

int extrusion_axis(const Solid& solid) { return solid.round ? solid.round->axis : 2; }

std::vector<std::array<double, 2>> cross_section(const Solid& solid) {
  const int axis = extrusion_axis(solid);
  const auto u = static_cast<std::size_t>((axis + 1) % 3);
  const auto v = static_cast<std::size_t>((axis + 2) % 3);
  const double u0 = solid.box.lo[u], u1 = solid.box.hi[u];
  const double v0 = solid.box.lo[v], v1 = solid.box.hi[v];
  if (!solid.round) return {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  const double r = solid.round->radius;
  const int n = solid.round->segments;
  // Corner centres counter-clockwise from the bottom right, and the exact tangent points.
  struct Corner {
    double cu, cv;
    double start_angle;
  };
  const Corner corners[4] = {{u1 - r, v0 + r, -std::numbers::pi / 2}, {u1 - r, v1 - r, 0}, {u0 + r, v1 - r, std::numbers::pi / 2},
                             {u0 + r, v0 + r, std::numbers::pi}};
  std::vector<std::array<double, 2>> out;
  for (int c = 0; c < 4; ++c) {
    const Corner& k = corners[c];
    for (int i = 0; i <= n; ++i) {
      std::array<double, 2> p{};
      if (i == 0 || i == n) {
        // Tangent points are exact: they lie on the box's flat sides.
        const int quadrant = (c + 3 + (i == n ? 1 : 0)) % 4;  // direction: 0 +u, 1 +v, 2 -u, 3 -v
        const double du[4] = {r, 0, -r, 0};
        const double dv[4] = {0, r, 0, -r};
        p = {k.cu + du[quadrant], k.cv + dv[quadrant]};
        if (quadrant == 0) p[0] = u1;
        if (quadrant == 1) p[1] = v1;
        if (quadrant == 2) p[0] = u0;
        if (quadrant == 3) p[1] = v0;
      } else {
        const double angle = k.start_angle + (std::numbers::pi / 2) * i / n;
        // Rounded to 0.1 um so that the OBJ holds short decimals; far below the arcs' sagitta.
        auto snap = [](double x) { return std::round(x * 1e4) / 1e4; };
        p = {snap(k.cu + r * std::cos(angle)), snap(k.cv + r * std::sin(angle))};
      }
      out.push_back(p);
    }
  }
  return out;
}

double solid_volume(const Solid& solid) {
  if (!solid.round) return solid.box.volume();
  const auto poly = cross_section(solid);
  double area2 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    area2 += p[0] * q[1] - q[0] * p[1];
  }
  const auto a = static_cast<std::size_t>(solid.round->axis);
  return area2 / 2 * (solid.box.hi[a] - solid.box.lo[a]);
}

std::optional<Spec> load_spec(const std::string& path, std::vector<std::string>& diagnostics) {
  Reporter report(path, diagnostics);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    report.at(1, 1, "", "cannot read the file");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    report.at(e.mark, "", "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
  if (!root.IsMap()) {
    report.at(root.Mark(), "", "a design spec must be a map with name, units, boards (and optional features)");
    return std::nullopt;
  }
  check_keys(root, {"name", "units", "description", "boards", "features"}, "", report);
  Spec spec;
  spec.file = path;
  if (const auto name = read_string(root, "name", "", report, true)) {
    spec.name = *name;
    const bool safe = std::all_of(spec.name.begin(), spec.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!safe) report.at(root["name"].Mark(), "name", "must use only letters, digits, '_' and '-' (it names the OBJ file)");
  }
  if (const auto units = read_string(root, "units", "", report, true)) {
    spec.units = *units;
    if (*units != "mm") report.at(root["units"].Mark(), "units", "must be mm (got '" + *units + "')");
  }
  if (root["description"] && !root["description"].IsScalar()) {
    report.at(root["description"].Mark(), "description", "must be a string");
  }
  for (const char* list : {"boards", "features"}) {
    const YAML::Node seq = root[list];
    const bool boards = std::string(list) == "boards";
    if (!seq) {
      if (boards) report.at(root.Mark(), "", "missing key 'boards'");
      continue;
    }
    if (!seq.IsSequence() || (boards && seq.size() == 0)) {
      report.at(seq.Mark(), list, boards ? "must be a non-empty list of boards" : "must be a list of features");
      continue;
    }
    for (std::size_t i = 0; i < seq.size(); ++i) {
      if (auto s = read_solid(seq[i], list, i, report)) spec.solids.push_back(*s);
    }
    if (boards) spec.board_count = static_cast<int>(spec.solids.size());
  }
  // Names are unique across boards and features.
  std::map<std::string, const Solid*> names;
  for (const auto& s : spec.solids) {
    auto [it, inserted] = names.emplace(s.name, &s);
    if (!inserted) report.at(s.line, s.column, s.path, "duplicate name '" + s.name + "' (also " + it->second->path + ")");
  }
  if (report.count() > 0) return std::nullopt;
  check_geometry(spec, report);
  if (report.count() > 0) return std::nullopt;
  return spec;
}

}  // namespace rif::designs
