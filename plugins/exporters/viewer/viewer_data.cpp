#include "viewer_data.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "rif/geometry/solid_mesh.hpp"
#include "rif/render/motion.hpp"
#include "rif/render/pictures.hpp"

namespace rif::plugins::exporters {

namespace {

using nlohmann::ordered_json;

double mm(Length units) { return static_cast<double>(units) / kUnitsPerMm; }

ordered_json point(const Vec3i& v) { return ordered_json::array({mm(v.x), mm(v.y), mm(v.z)}); }

std::string hex_colour(const render::Colour& c) {
  char buffer[8];
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return buffer;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Whether a cut-list cell names `part`: equal, or one of its words ("P1;P4", "P1 P4").
bool names_part(const std::string& cell, const std::string& part) {
  std::string word;
  for (const char c : cell + ";") {
    if (c == ';' || c == ',' || c == ' ') {
      if (word == part) return true;
      word.clear();
    } else {
      word += c;
    }
  }
  return false;
}

// The cut-list row of `part` with the header, from the cut list's rows; null when none names it.
ordered_json cutlist_row(const std::vector<std::vector<std::string>>& rows, const std::string& part) {
  if (rows.size() < 2) return nullptr;
  const std::vector<std::string>& header = rows.front();
  std::size_t column = 0;
  for (std::size_t c = 0; c < header.size(); ++c)
    if (const std::string h = lower(header[c]); h == "id" || h == "part" || h == "parts") {
      column = c;
      break;
    }
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (column < rows[r].size() && names_part(rows[r][column], part))
      return ordered_json{{"source", "fabrication/cutlist.csv"}, {"columns", header}, {"row", rows[r]}};
  return nullptr;
}

ordered_json part_mesh(const DecompositionPart& part, const PartSolids* solids, ordered_json& out) {
  const bool solid = solids && part.id.value < solids->parts.size() && !solids->parts[part.id.value].mesh.triangles.empty();
  const TriangleMesh mesh = solid ? solids->parts[part.id.value].mesh : box_mesh(Box{{0, 0, 0}, part.size});
  ordered_json vertices = ordered_json::array(), triangles = ordered_json::array();
  for (const auto& v : mesh.vertices)
    for (const double c : v) vertices.push_back(std::round(c) / kUnitsPerMm);
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t i : t) triangles.push_back(i);
  out["vertices"] = std::move(vertices);
  out["triangles"] = std::move(triangles);
  return out;
}

ordered_json design_data(const JointPlan& plan, std::size_t di, const PartSolids* solids) {
  const DesignPlan& dp = plan.designs[di];
  const DecomposedDesign& dd = plan.decomposition.designs[di];
  const std::vector<Box> bounds = render::placement_bounds(plan, di, solids);
  const render::DesignMotion motion = render::design_motion(dp, bounds);
  std::vector<bool> key(dd.cages.size(), false);
  for (const CageId k : dp.keys)
    if (k.value < key.size()) key[k.value] = true;
  ordered_json placements = ordered_json::array();
  Box all = bounds.empty() ? Box{} : bounds.front();
  for (std::size_t i = 0; i < dd.cages.size(); ++i) {
    const DecomposedCage& c = dd.cages[i];
    all = all.united(bounds[i]);
    ordered_json rotation = ordered_json::array();
    const Vec3i cols[3] = {c.pose.rotation.apply(Vec3i{1, 0, 0}), c.pose.rotation.apply(Vec3i{0, 1, 0}),
                           c.pose.rotation.apply(Vec3i{0, 0, 1})};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) rotation.push_back(cols[k][r]);
    const Vec3i centre2 = bounds[i].min + bounds[i].max;
    placements.push_back({{"name", i < dp.assembly.parts.size() ? dp.assembly.parts[i].name : plan.decomposition.part(c.part).name},
                          {"part", c.part.value},
                          {"cage", c.label},
                          {"key", static_cast<bool>(key[i])},
                          {"rotation", rotation},
                          {"translation", point(c.pose.translation)},
                          {"centre", {mm(centre2.x) / 2, mm(centre2.y) / 2, mm(centre2.z) / 2}}});
  }
  ordered_json steps = ordered_json::array();
  for (const render::MotionStep& s : motion.steps) {
    const render::Vec3d u = render::unit_vector(s.direction);
    steps.push_back({{"placements", s.placements},
                     {"staying", s.staying},
                     {"direction", std::string(to_string(s.direction))},
                     {"vector", {u[0], u[1], u[2]}},
                     {"distance", std::round(s.distance * 1000) / 1000},
                     {"gone", s.gone}});
  }
  ordered_json exploded = ordered_json::array();
  for (const render::Vec3d& e : motion.exploded)
    exploded.push_back({std::round(e[0] * 1000) / 1000, std::round(e[1] * 1000) / 1000, std::round(e[2] * 1000) / 1000});
  return {{"name", dp.design},
          {"joints", dp.joints.size()},
          {"interlocking", dp.interlocking},
          {"status", std::string(to_string(dp.disassembly.status))},
          {"bounds", {point(all.min), point(all.max)}},
          {"placements", placements},
          {"steps", steps},
          {"exploded", exploded},
          {"complete", motion.complete}};
}

}  // namespace

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
      }
      row.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::ordered_json viewer_data(const JointPlan& plan, const PartSolids* solids, const std::string& name,
                                   const std::string& cutlist_csv) {
  const Decomposition& d = plan.decomposition;
  const std::vector<std::vector<std::string>> cutlist = parse_csv(cutlist_csv);
  ordered_json parts = ordered_json::array();
  for (const DecompositionPart& p : d.parts) {
    ordered_json used = ordered_json::array();
    for (std::size_t di = 0; di < plan.designs.size() && di < d.designs.size(); ++di)
      for (std::size_t ci = 0; ci < d.designs[di].cages.size(); ++ci) {
        if (d.designs[di].cages[ci].part != p.id) continue;
        const auto& keys = plan.designs[di].keys;
        used.push_back({{"design", plan.designs[di].design},
                        {"placement", ci < plan.designs[di].assembly.parts.size() ? plan.designs[di].assembly.parts[ci].name : p.name},
                        {"cage", d.designs[di].cages[ci].label},
                        {"key", std::find(keys.begin(), keys.end(), CageId(static_cast<std::uint32_t>(ci))) != keys.end()}});
      }
    ordered_json part{{"id", p.name},
                      {"colour", hex_colour(render::part_colour(p.id.value))},
                      {"size", point(p.size)},
                      {"qty", copies_needed(d, p.id)},
                      {"extra", p.extra}};
    part_mesh(p, solids, part);
    part["cutlist"] = cutlist_row(cutlist, p.name);
    part["used"] = std::move(used);
    parts.push_back(std::move(part));
  }
  ordered_json designs = ordered_json::array();
  for (std::size_t di = 0; di < plan.designs.size() && di < d.designs.size(); ++di)
    designs.push_back(design_data(plan, di, solids));
  return {{"format", "rif-viewer/1"}, {"name", name}, {"units", "mm"}, {"parts", parts}, {"designs", designs}};
}

}  // namespace rif::plugins::exporters
