// Reading generators.cupboard's options: lengths, layouts and connections, every problem located.

#include <cmath>
#include <memory>
#include <sstream>

#include "cupboard.hpp"
#include "rif/io/units.hpp"
#include "rif/model/connection_type.hpp"

namespace rif::plugins::generators {

namespace {

// A length in `units` as micrometres: whole micrometres only, so that equal sizes stay equal.
std::optional<Length> to_micrometres(double value, Length per_unit) {
  const double um = value * static_cast<double>(per_unit);
  if (!std::isfinite(um) || um <= 0 || um > static_cast<double>(io::kMaxLength)) return std::nullopt;
  const double whole = std::round(um);
  if (std::abs(um - whole) > 1e-6 * std::max(1.0, std::abs(um))) return std::nullopt;
  return static_cast<Length>(whole);
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// The rows of one layout node and the mark of each (a block of text: the lines after its mark).
struct Rows {
  std::vector<std::string> text;
  std::vector<config::SourceMark> marks;
};

std::optional<Rows> layout_rows(const YAML::Node& node, const std::string& file, const std::string& where,
                                config::Diagnostics& diags) {
  Rows rows;
  if (node.IsSequence()) {
    for (const YAML::Node& row : node) {
      if (!row.IsScalar()) {
        diags.error(config::mark_of(row, file), where, "each row of a layout is a string of cell characters");
        return std::nullopt;
      }
      rows.text.push_back(row.Scalar());
      rows.marks.push_back(config::mark_of(row, file));
    }
    return rows;
  }
  if (node.IsScalar()) {
    rows.text = split_lines(node.Scalar());
    const config::SourceMark m = config::mark_of(node, file);
    const bool block = node.Scalar().find('\n') != std::string::npos;
    for (std::size_t r = 0; r < rows.text.size(); ++r) {
      config::SourceMark rm = m;
      if (block && m.known()) {
        rm.line = m.line + 1 + static_cast<int>(r);
        rm.column = 0;
      }
      rows.marks.push_back(rm);
    }
    return rows;
  }
  diags.error(config::mark_of(node, file), where, "a layout is a list of rows or a block of text, one row per line");
  return std::nullopt;
}

std::vector<ConnectionRule> read_rules(const YAML::Node& node, const Registry& registry, const std::string& file,
                                       const std::string& path, config::Diagnostics& diags) {
  std::vector<ConnectionRule> rules;
  if (!node || node.IsNull()) {
    for (const char* name : {"connections.side_by_side", "connections.stacked"}) {
      const PluginInfo* info = registry.find(name);
      if (!info) continue;
      config::Diagnostics scratch;
      const std::unique_ptr<Plugin> made = info->create(YAML::Node(), file, path, scratch);
      if (const auto* c = dynamic_cast<const ConnectionType*>(made.get())) rules.push_back(c->rule());
    }
    return rules;
  }
  if (!node.IsSequence()) {
    diags.error(config::mark_of(node, file), path, "options.connections: expected a list of connections.* plugins");
    return rules;
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node entry = node[i];
    const std::string where = path + ": options.connections[" + std::to_string(i) + "]";
    // reset(), not assignment: assigning a YAML::Node writes through to the node it refers to.
    YAML::Node type, options;
    type.reset(entry);
    if (entry.IsMap()) {
      type.reset(entry["type"]);
      options.reset(entry["options"]);
      for (const auto& kv : entry) {
        const std::string key = kv.first.Scalar();
        if (key != "type" && key != "options")
          diags.error(config::mark_of(kv.first, file), where, "unknown key '" + key + "' (expected type, options)");
      }
    }
    if (!type || !type.IsScalar()) {
      diags.error(config::mark_of(entry, file), where, "expected a connections.* plugin name or {type, options}");
      continue;
    }
    const PluginInfo* info = registry.find(type.Scalar());
    if (!info || info->kind != PluginKind::Connection) {
      diags.error(config::mark_of(type, file), where,
                  info ? type.Scalar() + " is not a connections.* plugin" : registry.unknown_message(type.Scalar()));
      continue;
    }
    const std::unique_ptr<Plugin> made = info->create(options, file, where, diags);
    const auto* c = dynamic_cast<const ConnectionType*>(made.get());
    if (!c) continue;
    ConnectionRule rule = c->rule();
    for (const ConnectionRule& r : rules)
      if (r.axis == rule.axis)
        diags.error(config::mark_of(type, file), where,
                    rule.name + " joins cells along the same axis as " + r.name + "; list one connection per axis");
    rules.push_back(std::move(rule));
  }
  return rules;
}

}  // namespace

CupboardInput read_cupboard_input(const Cupboard::Options& o, const std::string& units, const Registry& registry,
                                  const config::SourceMark& at, const std::string& path, config::Diagnostics& diags) {
  const std::string& file = at.file;
  CupboardInput in;
  const Length per_unit = io::micrometres_per(units).value_or(kUnitsPerMm);
  const auto length = [&](double v, const std::string& key) -> Length {
    const auto um = to_micrometres(v, per_unit);
    if (!um) diags.error(at, path, "options." + key + " = " + std::to_string(v) + " " + units +
                                                 " is not a positive whole number of micrometres");
    return um.value_or(0);
  };
  if (o.unit.size() != 2) {
    diags.error(at, path, "options.unit: expected [width, height] of a unit cell");
  } else {
    in.unit.width = length(o.unit[0], "unit[0]");
    in.unit.height = length(o.unit[1], "unit[1]");
  }
  in.unit.depth = length(o.depth, "depth");
  in.unit.thickness = length(o.thickness, "thickness");
  if (in.unit.width > 0 && in.unit.height > 0 && in.unit.depth > 0 && in.unit.thickness > 0)
    for (const std::string& p : check_unit(in.unit)) diags.error(at, path, "options: " + p);
  in.unit.back = true;
  for (const std::string& face : o.open) {
    if (face == "back") in.unit.back = false;
    else if (face != "front")
      diags.error(at, path, "options.open: '" + face + "' is not a face a cell can leave open (front, back)");
  }
  const std::size_t before_rules = diags.size();
  in.rules = read_rules(o.connections, registry, file, path, diags);
  // A connection that could not be read is reported once, not again by every layout needing it.
  const std::vector<ConnectionRule> layout_rules =
      diags.size() == before_rules ? in.rules : std::vector<ConnectionRule>{side_by_side_rule(), stacked_rule()};

  if (!o.designs || !o.designs.IsSequence() || o.designs.size() == 0) {
    diags.error(config::mark_of(o.designs, file), path, "options.designs: expected a non-empty list of {name, layout}");
    return in;
  }
  for (std::size_t i = 0; i < o.designs.size(); ++i) {
    const YAML::Node entry = o.designs[i];
    const std::string where = path + ": options.designs[" + std::to_string(i) + "]";
    if (!entry.IsMap() || !entry["name"] || !entry["name"].IsScalar() || (!entry["layout"] == !entry["grid"])) {
      diags.error(config::mark_of(entry, file), where, "expected {name: ..., layout: ...} or {name: ..., grid: [columns, rows]}");
      continue;
    }
    for (const auto& kv : entry) {
      const std::string key = kv.first.Scalar();
      if (key != "name" && key != "layout" && key != "grid")
        diags.error(config::mark_of(kv.first, file), where, "unknown key '" + key + "' (expected name, layout or grid)");
    }
    const std::string name = entry["name"].Scalar();
    if (o.certify)
      for (const CupboardLayout& w : certificate_windows(in.rules))
        if (w.name == name)
          diags.error(config::mark_of(entry["name"], file), where,
                      name + " names a certificate window of the set; choose another name or set certify: false");
    for (const CupboardLayout& l : in.layouts)
      if (l.name == name) diags.error(config::mark_of(entry["name"], file), where, "a design named " + name + " is given twice");
    if (const YAML::Node g = entry["grid"]) {
      const auto count = [&](std::size_t k) -> int {
        if (!g.IsSequence() || g.size() != 2 || !g[k].IsScalar()) return 0;
        try {
          const int v = std::stoi(g[k].Scalar());
          return std::to_string(v) == g[k].Scalar() && v >= 1 && v <= 1000 ? v : 0;
        } catch (const std::exception&) {
          return 0;
        }
      };
      const int columns = count(0), rows = count(1);
      if (columns == 0 || rows == 0) {
        diags.error(config::mark_of(g, file), where + ".grid", "expected [columns, rows], whole numbers from 1 to 1000");
        continue;
      }
      CupboardLayout grid = grid_layout(name, columns, rows);
      for (const std::string& p : check_layout(grid, layout_rules))
        diags.error(config::mark_of(g, file), where + ".grid", p);
      in.layouts.push_back(std::move(grid));
      continue;
    }
    const auto rows = layout_rows(entry["layout"], file, where + ".layout", diags);
    if (!rows) continue;
    std::vector<std::pair<std::pair<int, int>, std::string>> problems;
    std::optional<CupboardLayout> layout = parse_layout(name, rows->text, problems);
    for (const auto& [at, message] : problems) {
      const std::size_t r = static_cast<std::size_t>(at.first);
      const config::SourceMark m = r < rows->marks.size() ? rows->marks[r] : config::mark_of(entry["layout"], file);
      diags.error(m, where + ".layout",
                  "row " + std::to_string(at.first + 1) + ", column " + std::to_string(at.second + 1) + ": " + message);
    }
    if (!layout) continue;
    for (const std::string& p : check_layout(*layout, layout_rules))
      diags.error(config::mark_of(entry["layout"], file), where + ".layout", p);
    in.layouts.push_back(std::move(*layout));
  }
  return in;
}

}  // namespace rif::plugins::generators
