#include "rif/io/assembly_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/io/units.hpp"

namespace rif::io {

std::optional<Length> to_micrometres(double value, const std::string& units) {
  const auto per_unit = micrometres_per(units);
  if (!per_unit || !std::isfinite(value)) return std::nullopt;
  const double um = value * static_cast<double>(*per_unit);
  if (std::abs(um) > static_cast<double>(kMaxLength)) return std::nullopt;
  const double rounded = std::round(um);
  // JSON numbers arrive as doubles: accept them only when they are a whole number of
  // micrometres up to the double's own precision (files written by rif always are).
  if (std::abs(um - rounded) > 1e-6 * std::max(1.0, std::abs(um))) return std::nullopt;
  return static_cast<Length>(rounded);
}

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  config::Diagnostics diags;

  void error(const YAML::Node& node, const std::string& path, const std::string& message) {
    diags.error(config::mark_of(node, file_), path, message);
  }

  // Reports keys of `map` not in `known`.
  void check_keys(const YAML::Node& map, const std::string& path, const std::set<std::string>& known) {
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (!known.count(key)) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        diags.error(config::mark_of(kv.first, file_), path, "unknown key '" + key + "' (known: " + list + ")");
      }
    }
  }

  std::optional<Length> length(const YAML::Node& node, const std::string& path, const std::string& units) {
    Length um = 0;
    // Exact decimal parsing (never through double): contacts are decided by equal coordinates.
    switch (node.IsScalar() ? parse_length(node.Scalar(), *micrometres_per(units), um) : LengthParse::NotNumber) {
      case LengthParse::Ok: return um;
      case LengthParse::NotNumber: error(node, path, "expected a number"); break;
      case LengthParse::NotWhole:
        error(node, path, "length " + node.Scalar() + " " + units + " is not a whole number of micrometres");
        break;
      case LengthParse::TooLarge: error(node, path, "length " + node.Scalar() + " " + units + " is too large"); break;
    }
    return std::nullopt;
  }

  std::optional<Vec3i> point(const YAML::Node& node, const std::string& path, const std::string& units) {
    if (!node.IsSequence() || node.size() != 3) {
      error(node, path, "expected [x, y, z]");
      return std::nullopt;
    }
    Vec3i p;
    bool ok = true;
    for (int a = 0; a < 3; ++a) {
      auto v = length(node[a], path + "[" + std::to_string(a) + "]", units);
      if (v) p[a] = *v; else ok = false;
    }
    return ok ? std::optional<Vec3i>(p) : std::nullopt;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace

Assembly read_assembly_yaml(const std::string& path) {
  Reader r(path);
  YAML::Node root;
  try {
    if (!std::filesystem::exists(path)) {
      r.diags.error({path, 0, 0}, "", "cannot open file");
      r.diags.throw_if_any();
    }
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    r.diags.error({path, e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
    r.diags.throw_if_any();
  } catch (const YAML::BadFile&) {
    r.diags.error({path, 0, 0}, "", "cannot open file");
    r.diags.throw_if_any();
  }
  Assembly assembly;
  assembly.name = std::filesystem::path(path).stem().string();
  if (!root.IsMap()) {
    r.error(root, "", "an assembly file must be a map with 'parts' (and optionally name, units, joints, keys)");
    r.diags.throw_if_any();
  }
  r.check_keys(root, "", {"format", "name", "units", "parts", "joints", "keys"});
  if (root["name"]) {
    if (root["name"].IsScalar()) assembly.name = root["name"].Scalar();
    else r.error(root["name"], "name", "expected a string");
  }
  std::string units = "mm";
  if (root["units"]) {
    units = root["units"].IsScalar() ? root["units"].Scalar() : "";
    if (!micrometres_per(units)) {
      r.error(root["units"], "units", "unknown unit '" + units + "' (known: mm, cm, m, in)");
      units = "mm";
    }
  }
  std::map<std::string, std::size_t> index_of;
  const YAML::Node parts = root["parts"];
  if (!parts) {
    r.error(root, "parts", "missing required key 'parts'");
  } else if (!parts.IsSequence() || parts.size() == 0) {
    r.error(parts, "parts", "expected a non-empty list of parts");
  } else {
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const YAML::Node p = parts[i];
      const std::string at = "parts[" + std::to_string(i) + "]";
      if (!p.IsMap()) {
        r.error(p, at, "expected a map with name and box (or min and size)");
        continue;
      }
      r.check_keys(p, at, {"name", "box", "min", "size"});
      AssemblyPart part;
      if (!p["name"] || !p["name"].IsScalar()) {
        r.error(p["name"] ? p["name"] : p, at + ".name", p["name"] ? "expected a string" : "missing required key 'name'");
        continue;
      }
      part.name = p["name"].Scalar();
      bool ok = true;
      if (p["box"]) {
        if (p["min"] || p["size"]) r.error(p, at, "give either box or min and size, not both");
        const YAML::Node b = p["box"];
        if (!b.IsSequence() || b.size() != 2) {
          r.error(b, at + ".box", "expected [[x0, y0, z0], [x1, y1, z1]]");
          ok = false;
        } else {
          auto lo = r.point(b[0], at + ".box[0]", units);
          auto hi = r.point(b[1], at + ".box[1]", units);
          if (lo && hi) part.box = {*lo, *hi}; else ok = false;
        }
      } else if (p["min"] && p["size"]) {
        auto lo = r.point(p["min"], at + ".min", units);
        auto sz = r.point(p["size"], at + ".size", units);
        if (lo && sz) part.box = {*lo, *lo + *sz}; else ok = false;
      } else {
        r.error(p, at, "missing the part's box (box: [[x0, y0, z0], [x1, y1, z1]] or min: and size:)");
        ok = false;
      }
      if (ok && !part.box.is_proper()) {
        r.error(p["box"] ? p["box"] : p["size"], at, "box of part '" + part.name + "' is empty or inverted");
      }
      if (!index_of.emplace(part.name, assembly.parts.size()).second) {
        r.error(p["name"], at + ".name", "part name '" + part.name + "' is used twice");
        continue;
      }
      assembly.parts.push_back(part);
    }
  }
  const auto part_ref = [&](const YAML::Node& n, const std::string& at) -> std::optional<std::size_t> {
    if (!n || !n.IsScalar()) {
      r.error(n ? n : root, at, n ? "expected a part name" : "missing part name");
      return std::nullopt;
    }
    auto it = index_of.find(n.Scalar());
    if (it == index_of.end()) {
      r.error(n, at, "unknown part '" + n.Scalar() + "'");
      return std::nullopt;
    }
    return it->second;
  };
  if (const YAML::Node joints = root["joints"]) {
    if (!joints.IsSequence()) {
      r.error(joints, "joints", "expected a list of joints {a, b, free}");
    } else {
      for (std::size_t i = 0; i < joints.size(); ++i) {
        const YAML::Node j = joints[i];
        const std::string at = "joints[" + std::to_string(i) + "]";
        if (!j.IsMap()) {
          r.error(j, at, "expected a map {a, b, free}");
          continue;
        }
        r.check_keys(j, at, {"a", "b", "free"});
        auto a = part_ref(j["a"], at + ".a");
        auto b = part_ref(j["b"], at + ".b");
        std::optional<Direction> free;
        if (!j["free"]) r.error(j, at + ".free", "missing required key 'free' (the free direction of a: +x -x +y -y +z -z)");
        else if (!j["free"].IsScalar() || !(free = parse_direction(j["free"].Scalar())))
          r.error(j["free"], at + ".free", "expected one of +x -x +y -y +z -z");
        if (!a || !b || !free) continue;
        if (*a == *b) {
          r.error(j, at, "a joint needs two different parts");
          continue;
        }
        const auto contact = face_contact(assembly.parts[*a].box, assembly.parts[*b].box);
        if (!contact) {
          r.error(j, at, "parts '" + assembly.parts[*a].name + "' and '" + assembly.parts[*b].name + "' do not touch on a face");
          continue;
        }
        if (contact->normal == *free) {
          r.error(j["free"], at + ".free", "free direction " + std::string(to_string(*free)) + " of '" +
                                               assembly.parts[*a].name + "' points into '" + assembly.parts[*b].name + "'");
          continue;
        }
        assembly.joints.push_back({*a, *b, *free});
      }
    }
  }
  if (const YAML::Node keys = root["keys"]) {
    if (!keys.IsSequence()) {
      r.error(keys, "keys", "expected a list of part names");
    } else {
      for (std::size_t i = 0; i < keys.size(); ++i) {
        if (auto k = part_ref(keys[i], "keys[" + std::to_string(i) + "]")) assembly.declared_keys.push_back(*k);
      }
    }
  }
  if (r.diags.empty()) {
    // Whole-assembly checks (overlaps, joints twice) once every part is known.
    for (const std::string& problem : validate(assembly)) r.diags.error({path, 0, 0}, "", problem);
  }
  r.diags.throw_if_any();
  return assembly;
}

}  // namespace rif::io
