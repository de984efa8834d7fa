#include "rif/io/result_json.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>

#include "rif/analysis/assembly_analysis.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/io/assembly_yaml.hpp"

namespace rif::io {
namespace {

using nlohmann::json;

// Collects problems with their JSON path; JSON has no line numbers once parsed, so the path is
// what locates a problem.
struct JsonReader {
  std::string file;
  config::Diagnostics diags;

  void error(const std::string& path, const std::string& message) { diags.error({file, 0, 0}, path, message); }

  const json* member(const json& obj, const char* key, const std::string& path) {
    if (!obj.is_object() || !obj.contains(key)) {
      error(path, std::string("missing '") + key + "'");
      return nullptr;
    }
    return &obj.at(key);
  }

  std::optional<Length> mm(const json& v, const std::string& path) {
    if (!v.is_number()) {
      error(path, "expected a number (mm)");
      return std::nullopt;
    }
    auto um = to_micrometres(v.get<double>(), "mm");
    if (!um) error(path, "not a whole number of micrometres");
    return um;
  }

  std::optional<Vec3i> vec(const json& v, const std::string& path) {
    if (!v.is_array() || v.size() != 3) {
      error(path, "expected [x, y, z]");
      return std::nullopt;
    }
    Vec3i p;
    for (int a = 0; a < 3; ++a) {
      auto c = mm(v[a], path + "[" + std::to_string(a) + "]");
      if (!c) return std::nullopt;
      p[a] = *c;
    }
    return p;
  }
};

struct HalfJointInfo {
  std::string part;
  Direction free;
};

}  // namespace

std::vector<Assembly> read_result_designs(const std::string& path) {
  JsonReader r{path, {}};
  json doc;
  {
    std::ifstream in(path);
    if (!in) {
      r.error("", "cannot open file");
      r.diags.throw_if_any();
    }
    try {
      doc = json::parse(in);
    } catch (const json::parse_error& e) {
      r.error("", std::string("JSON syntax error at byte ") + std::to_string(e.byte) + ": " + e.what());
      r.diags.throw_if_any();
    }
  }
  if (!doc.is_object() || doc.value("format", "") != "rif-result/1") {
    r.error("format", "not a rif result (expected \"format\": \"rif-result/1\")");
    r.diags.throw_if_any();
  }
  std::map<std::string, Vec3i> size_of;
  std::map<std::string, HalfJointInfo> half_joints;
  if (const json* parts = r.member(doc, "parts", "parts"); parts && parts->is_array()) {
    for (std::size_t i = 0; i < parts->size(); ++i) {
      const json& p = (*parts)[i];
      const std::string at = "parts[" + std::to_string(i) + "]";
      const json* id = r.member(p, "id", at);
      const json* size = r.member(p, "size", at);
      if (!id || !size || !id->is_string()) continue;
      if (auto s = r.vec(*size, at + ".size")) size_of[id->get<std::string>()] = *s;
      if (p.contains("half_joints") && p["half_joints"].is_array()) {
        for (std::size_t k = 0; k < p["half_joints"].size(); ++k) {
          const json& h = p["half_joints"][k];
          const std::string hat = at + ".half_joints[" + std::to_string(k) + "]";
          const json* hid = r.member(h, "id", hat);
          const json* fd = r.member(h, "free_direction", hat);
          if (!hid || !fd || !hid->is_string() || !fd->is_string()) continue;
          auto d = parse_direction(fd->get<std::string>());
          if (!d) {
            r.error(hat + ".free_direction", "expected one of +x -x +y -y +z -z");
            continue;
          }
          half_joints[hid->get<std::string>()] = {id->get<std::string>(), *d};
        }
      }
    }
  }
  std::vector<Assembly> out;
  const json* designs = r.member(doc, "designs", "designs");
  if (designs && designs->is_array()) {
    for (std::size_t di = 0; di < designs->size(); ++di) {
      const json& d = (*designs)[di];
      const std::string at = "designs[" + std::to_string(di) + "]";
      Assembly a;
      a.name = d.value("name", "design" + std::to_string(di));
      std::vector<Rotation> rotations;
      std::multimap<std::string, std::size_t> placements_of;
      if (const json* pl = r.member(d, "placements", at); pl && pl->is_array()) {
        for (std::size_t k = 0; k < pl->size(); ++k) {
          const json& p = (*pl)[k];
          const std::string pat = at + ".placements[" + std::to_string(k) + "]";
          const json* part = r.member(p, "part", pat);
          const json* rot = r.member(p, "rotation", pat);
          const json* tr = r.member(p, "translation", pat);
          if (!part || !rot || !tr) continue;
          const std::string pid = part->is_string() ? part->get<std::string>() : "";
          if (!size_of.count(pid)) {
            r.error(pat + ".part", "unknown part '" + pid + "'");
            continue;
          }
          std::array<std::array<int, 3>, 3> m{};
          bool ok = rot->is_array() && rot->size() == 3;
          for (int i = 0; ok && i < 3; ++i) {
            ok = (*rot)[i].is_array() && (*rot)[i].size() == 3;
            for (int j = 0; ok && j < 3; ++j) {
              ok = (*rot)[i][j].is_number_integer();
              if (ok) m[i][j] = (*rot)[i][j].get<int>();
            }
          }
          Transform pose;
          try {
            if (!ok) throw std::invalid_argument("expected a 3x3 integer matrix");
            pose.rotation = Rotation::from_matrix(m);
          } catch (const std::invalid_argument& e) {
            r.error(pat + ".rotation", e.what());
            continue;
          }
          auto t = r.vec(*tr, pat + ".translation");
          if (!t) continue;
          pose.translation = *t;
          placements_of.emplace(pid, a.parts.size());
          rotations.push_back(pose.rotation);
          const std::string suffix = placements_of.count(pid) > 1 ? "#" + std::to_string(placements_of.count(pid)) : "";
          a.parts.push_back({pid + suffix, pose.apply(Box{{0, 0, 0}, size_of[pid]})});
        }
      }
      const auto resolve = [&](const json& j, const char* key, const std::string& jat,
                               Direction* free) -> std::optional<std::size_t> {
        const json* h = r.member(j, key, jat);
        if (!h || !h->is_string()) return std::nullopt;
        const auto it = half_joints.find(h->get<std::string>());
        if (it == half_joints.end()) {
          r.error(jat + "." + key, "unknown half joint '" + h->get<std::string>() + "'");
          return std::nullopt;
        }
        const auto [lo, hi] = placements_of.equal_range(it->second.part);
        std::vector<std::size_t> candidates;
        for (auto p = lo; p != hi; ++p) candidates.push_back(p->second);
        std::sort(candidates.begin(), candidates.end());
        if (candidates.empty()) {
          r.error(jat + "." + key, "half joint '" + h->get<std::string>() + "' is on part '" + it->second.part +
                                       "', which this design does not place");
          return std::nullopt;
        }
        std::size_t chosen = candidates[0];
        const std::string pkey = std::string(key) + "_placement";
        if (j.contains(pkey)) {
          const json& pi = j[pkey];
          const bool valid = pi.is_number_integer() && pi.get<long long>() >= 0 &&
                             std::find(candidates.begin(), candidates.end(), pi.get<std::size_t>()) != candidates.end();
          if (!valid) {
            r.error(jat + "." + pkey, "not a placement of part '" + it->second.part + "'");
            return std::nullopt;
          }
          chosen = pi.get<std::size_t>();
        } else if (candidates.size() > 1) {
          r.error(jat, "part '" + it->second.part + "' is placed " + std::to_string(candidates.size()) +
                           " times: say which with '" + pkey + "'");
          return std::nullopt;
        }
        *free = rotations[chosen].apply(it->second.free);
        return chosen;
      };
      if (d.contains("joints") && d["joints"].is_array()) {
        for (std::size_t k = 0; k < d["joints"].size(); ++k) {
          const json& j = d["joints"][k];
          const std::string jat = at + ".joints[" + std::to_string(k) + "]";
          Direction fa{}, fb{};
          auto pa = resolve(j, "a", jat, &fa);
          auto pb = resolve(j, "b", jat, &fb);
          if (!pa || !pb) continue;
          if (fb != opposite(fa)) {
            r.error(jat, std::string("half joints disagree: free directions ") + std::string(to_string(fa)) + " and " +
                             std::string(to_string(fb)) + " in the world are not opposite");
            continue;
          }
          a.joints.push_back({*pa, *pb, fa});
        }
      }
      if (d.contains("keys") && d["keys"].is_array()) {
        for (const json& k : d["keys"]) {
          const std::string kid = k.is_string() ? k.get<std::string>() : "";
          // A key is a part id (its first placement) or a placement's name ("P3#2").
          std::optional<std::size_t> found;
          if (const auto it = placements_of.find(kid); it != placements_of.end()) found = it->second;
          for (std::size_t i = 0; i < a.parts.size() && !found; ++i)
            if (a.parts[i].name == kid) found = i;
          if (!found) r.error(at + ".keys", "key '" + kid + "' is not placed in this design");
          else a.declared_keys.push_back(*found);
        }
      }
      for (const std::string& problem : validate(a)) r.error(at, problem);
      out.push_back(std::move(a));
    }
  }
  r.diags.throw_if_any();
  return out;
}

}  // namespace rif::io
