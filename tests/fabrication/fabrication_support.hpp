#pragma once
// Shared by the fabrication tests: a minimal XML well-formedness checker (tags balanced, one
// root, quoted unique attributes, known entities), an RFC 4180 CSV reader, hand-made
// decompositions and the plan make_joint_plan gives for them, and a context to run one stage.

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rif/analysis/plan_check.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/config/experiment.hpp"
#include "rif/model/decomposition.hpp"
#include "rif/model/joint_graph.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/joint_type.hpp"
#include "rif/pipeline/context.hpp"
#include "support/decomposition_fixtures.hpp"
#include "support/fixtures.hpp"
#include "support/paths.hpp"

namespace rif::fab_test {

using test::add_cage;
using test::add_design;
using test::add_part;
using test::box;
using test::mm;

// ---- XML ------------------------------------------------------------------------------------

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;  // character data directly inside, entities left as written
  int depth = 0;
};

struct XmlDoc {
  bool ok = false;
  std::string error;
  std::vector<XmlElement> elements;  // document order (start tags)
  std::vector<const XmlElement*> named(const std::string& name) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& e : elements)
      if (e.name == name) out.push_back(&e);
    return out;
  }
};

inline bool xml_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
inline bool xml_name_char(char c) {
  return xml_name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
}

// Checks `&...;` at text[i]; returns the length of the reference, 0 when invalid.
inline std::size_t xml_entity(const std::string& text, std::size_t i) {
  for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
    const std::string s = e;
    if (text.compare(i, s.size(), s) == 0) return s.size();
  }
  if (text.compare(i, 2, "&#") == 0) {
    std::size_t j = i + 2;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
    if (j > i + 2 && j < text.size() && text[j] == ';') return j + 1 - i;
  }
  return 0;
}

// Well-formedness as far as these files need: prolog, comments, elements, attributes, text.
inline XmlDoc parse_xml(const std::string& s) {
  XmlDoc doc;
  std::vector<std::size_t> open;  // indices into doc.elements
  std::size_t i = 0;
  bool root_seen = false, root_closed = false;
  const auto fail = [&](const std::string& why) {
    doc.ok = false;
    doc.error = why + " at offset " + std::to_string(i);
    return doc;
  };
  if (s.compare(0, 5, "<?xml") == 0) {
    const std::size_t end = s.find("?>");
    if (end == std::string::npos) return fail("unterminated prolog");
    i = end + 2;
  }
  while (i < s.size()) {
    if (s[i] != '<') {
      const std::size_t end = s.find('<', i);
      const std::string text = s.substr(i, end == std::string::npos ? std::string::npos : end - i);
      for (std::size_t k = 0; k < text.size(); ++k) {
        if (text[k] == '&' && xml_entity(text, k) == 0) return fail("bad entity in text");
        if (text[k] == '>') return fail("stray '>' in text");
      }
      const bool blank = text.find_first_not_of(" \t\r\n") == std::string::npos;
      if (open.empty() && !blank) return fail("text outside the root element");
      if (!open.empty()) doc.elements[open.back()].text += text;
      if (end == std::string::npos) break;
      i = end;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t end = s.find("-->", i + 4);
      if (end == std::string::npos) return fail("unterminated comment");
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "</") == 0) {
      std::size_t j = i + 2;
      while (j < s.size() && xml_name_char(s[j])) ++j;
      const std::string name = s.substr(i + 2, j - i - 2);
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size() || s[j] != '>') return fail("bad end tag");
      if (open.empty() || doc.elements[open.back()].name != name) return fail("end tag </" + name + "> does not match");
      open.pop_back();
      if (open.empty()) root_closed = true;
      i = j + 1;
      continue;
    }
    // Start tag.
    if (root_closed) return fail("second root element");
    std::size_t j = i + 1;
    if (j >= s.size() || !xml_name_start(s[j])) return fail("bad tag name");
    while (j < s.size() && xml_name_char(s[j])) ++j;
    XmlElement e;
    e.name = s.substr(i + 1, j - i - 1);
    e.depth = static_cast<int>(open.size());
    bool self_closing = false;
    while (true) {
      const std::size_t before = j;
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size()) return fail("unterminated start tag");
      if (s[j] == '>') {
        ++j;
        break;
      }
      if (s.compare(j, 2, "/>") == 0) {
        j += 2;
        self_closing = true;
        break;
      }
      if (j == before) return fail("attributes must be separated by white space");
      if (!xml_name_start(s[j])) return fail("bad attribute name");
      const std::size_t a0 = j;
      while (j < s.size() && xml_name_char(s[j])) ++j;
      const std::string attr = s.substr(a0, j - a0);
      if (j >= s.size() || s[j] != '=') return fail("attribute " + attr + " without '='");
      ++j;
      if (j >= s.size() || (s[j] != '"' && s[j] != '\'')) return fail("unquoted attribute " + attr);
      const char q = s[j];
      const std::size_t end = s.find(q, j + 1);
      if (end == std::string::npos) return fail("unterminated attribute " + attr);
      const std::string value = s.substr(j + 1, end - j - 1);
      for (std::size_t k = 0; k < value.size(); ++k) {
        if (value[k] == '<') return fail("'<' in attribute " + attr);
        if (value[k] == '&' && xml_entity(value, k) == 0) return fail("bad entity in attribute " + attr);
      }
      if (!e.attrs.emplace(attr, value).second) return fail("duplicate attribute " + attr);
      j = end + 1;
    }
    root_seen = true;
    doc.elements.push_back(std::move(e));
    if (!self_closing) {
      open.push_back(doc.elements.size() - 1);
    } else if (open.empty()) {
      root_closed = true;
    }
    i = j;
  }
  if (!open.empty()) return fail("unclosed <" + doc.elements[open.back()].name + ">");
  if (!root_seen) return fail("no root element");
  doc.ok = true;
  return doc;
}

// The number in "123.4mm"; -1 when the text is not a number followed by "mm".
inline double mm_value(const std::string& text) {
  if (text.size() < 3 || text.compare(text.size() - 2, 2, "mm") != 0) return -1;
  try {
    std::size_t used = 0;
    const double v = std::stod(text.substr(0, text.size() - 2), &used);
    return used == text.size() - 2 ? v : -1;
  } catch (...) {
    return -1;
  }
}

// The numbers of an attribute such as viewBox or a path's d (letters and commas skipped).
inline std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.') {
      std::size_t used = 0;
      out.push_back(std::stod(text.substr(i), &used));
      i += used;
    } else {
      ++i;
    }
  }
  return out;
}

// Checks an SVG as the brief wants it: well-formed, an <svg> root with width/height in mm and a
// viewBox of the same size, every path a red hairline cut. Returns the parsed document.
inline XmlDoc expect_cut_svg(const std::string& text, const std::string& what) {
  const XmlDoc doc = parse_xml(text);
  EXPECT_TRUE(doc.ok) << what << ": " << doc.error;
  if (!doc.ok) return doc;
  EXPECT_EQ(doc.elements.front().name, "svg") << what;
  const auto& root = doc.elements.front().attrs;
  EXPECT_EQ(root.count("xmlns") ? root.at("xmlns") : "", "http://www.w3.org/2000/svg") << what;
  const double w = mm_value(root.count("width") ? root.at("width") : "");
  const double h = mm_value(root.count("height") ? root.at("height") : "");
  EXPECT_GT(w, 0) << what << ": width must be in mm";
  EXPECT_GT(h, 0) << what << ": height must be in mm";
  const std::vector<double> vb = numbers_in(root.count("viewBox") ? root.at("viewBox") : "");
  EXPECT_EQ(vb.size(), 4u) << what;
  if (vb.size() == 4) {
    EXPECT_NEAR(vb[2], w, 1e-9) << what << ": the viewBox must be in mm";
    EXPECT_NEAR(vb[3], h, 1e-9) << what << ": the viewBox must be in mm";
  }
  for (const XmlElement* p : doc.named("path")) {
    EXPECT_EQ(p->attrs.count("stroke") ? p->attrs.at("stroke") : "", "#ff0000") << what;
    EXPECT_EQ(p->attrs.count("fill") ? p->attrs.at("fill") : "", "none") << what;
    const std::string sw = p->attrs.count("stroke-width") ? p->attrs.at("stroke-width") : "";
    EXPECT_TRUE(sw == "0.01" || sw == "hairline") << what << ": stroke-width " << sw;
  }
  return doc;
}

// ---- CSV ------------------------------------------------------------------------------------

// RFC 4180 records (quoted fields, doubled quotes, line breaks inside quotes).
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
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
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}
// A cage filled by `part` placed by a pure translation onto `b`.
// Two designs of three parts (mm): P1 leg 20 x 20 x 100, P2 board 200 x 20 x 20, P3 foot
// 100 x 20 x 20.
//   "tee":  leg [0,0,0]-[20,20,100], board [0,0,100]-[200,20,120] on top, foot
//           [20,0,0]-[120,20,20] at the leg's +x side (the foot's -x end).
//   "pair": the same, plus a second foot [-100,0,0]-[0,20,20] at the leg's -x side (its +x end).
// Half joints, by part then face (+x, -x, +z, -z order) then region:
//   P1: J1.1 +x side (tee, pair), J1.2 -x side (pair), J1.3 top +z (tee, pair);
//   P2: J2.1 bottom -z under the leg (tee, pair);
//   P3: J3.1 +x end (pair, the second foot), J3.2 -x end (tee, pair).
// Connections: tee 2, pair 3. P3 is used twice by "pair": 2 pieces.
inline Decomposition leg_board_feet() {
  Decomposition d;
  add_part(d, 20, 20, 100);
  add_part(d, 200, 20, 20);
  add_part(d, 100, 20, 20);
  add_design(d, "tee");
  add_cage(d, 0, "leg", box(0, 0, 0, 20, 20, 100), 0);
  add_cage(d, 0, "board", box(0, 0, 100, 200, 20, 120), 1);
  add_cage(d, 0, "foot", box(20, 0, 0, 120, 20, 20), 2);
  add_design(d, "pair");
  add_cage(d, 1, "leg", box(0, 0, 0, 20, 20, 100), 0);
  add_cage(d, 1, "board", box(0, 0, 100, 200, 20, 120), 1);
  add_cage(d, 1, "foot", box(20, 0, 0, 120, 20, 20), 2);
  add_cage(d, 1, "foot_left", box(-100, 0, 0, 0, 20, 20), 2);
  test::fill_joint_locations(d);
  return d;
}

// The mortise-and-tenon joint type from the built-in registry (kept alive for the process).
inline std::vector<JointCatalogEntry> mortise_tenon_catalog() {
  static const Registry registry = test::builtin_registry();
  static std::unique_ptr<Plugin> plugin = [] {
    config::Diagnostics diags;
    auto p = registry.get("joints.mortise_tenon").create(YAML::Node(), "", "", diags);
    EXPECT_TRUE(diags.empty()) << diags.format();
    return p;
  }();
  const auto* type = dynamic_cast<const JointType*>(plugin.get());
  EXPECT_NE(type, nullptr);
  return {{"joints.mortise_tenon", type}};
}

// The plan of `d` taking each subgraph's solution `pick` (clamped to the last one).
inline JointPlan plan_for(const Decomposition& d, std::size_t pick = 0) {
  const auto catalog = mortise_tenon_catalog();
  JointGraphModel model = build_joint_graph(d, catalog);
  std::vector<DirectionCode> codes(model.half_joints.size(), kUnassigned);
  for (const JointSubgraph& sub : model.subgraphs) {
    EXPECT_FALSE(sub.solutions.empty());
    if (sub.solutions.empty()) continue;
    assign_solution(sub, std::min(pick, sub.solutions.size() - 1), codes);
  }
  return make_joint_plan(d, std::move(model), codes, catalog);
}

// A context writing below a fresh scratch folder.
inline std::unique_ptr<pipeline::Context> context_in(const std::string& dir, const std::string& name) {
  config::ExperimentConfig config;
  config.name = name;
  pipeline::RunOptions run;
  run.output_dir = dir;
  return std::make_unique<pipeline::Context>(config, run);
}

}  // namespace rif::fab_test
