// Functional-stability constraints: a hand-written reader rather than a Schema<>, because a rule
// needs cross-field checks (design names against the experiment, exact lengths in the
// experiment's units, region shape) that the option schema does not express.

#include "rif/config/constraints.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "rif/config/schema.hpp"
#include "rif/io/units.hpp"

namespace rif::config {
namespace {

constexpr const char* kRoot = "constraints";
const char* const kAxisNames[3] = {"x", "y", "z"};

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

// yaml-cpp marks quoted scalars with the "!" tag; a quoted "true" or "12" is a string, and the
// rest of the config system refuses it where a bool or number is expected, so do we.
bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

// Unknown and repeated keys of one map, in the same words as Schema::load so that all config
// messages read alike. `map` must be a map.
void check_keys(const YAML::Node& map, const std::vector<std::string>& known, const std::string& file,
                const std::string& path, const std::string& prefix, Diagnostics& diags) {
  std::set<std::string> seen;
  for (const auto& entry : map) {
    const YAML::Node& key = entry.first;
    const std::string name = key.IsScalar() ? key.Scalar() : show_node(key);
    const std::string kp = prefix.empty() ? name : prefix + "." + name;
    // yaml-cpp keeps both entries of a repeated key but lookups see only the first.
    if (!seen.insert(name).second) {
      diags.error(mark_of(key, file), path, kp + ": duplicate key");
      continue;
    }
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string message = kp + ": unknown key";
      const std::string suggestion = closest_match(name, known);
      if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
      message += "; known keys: " + join(known, ", ");
      diags.error(mark_of(key, file), path, message);
    }
  }
}

// The map's value for `key`, found by iteration: operator[] on a const node is fine, but this
// also works for maps with repeated keys and keeps the first, as the duplicate message says.
YAML::Node find_key(const YAML::Node& map, const std::string& key) {
  for (const auto& entry : map) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

const char* const kRegionShape = "expected [[x0, y0, z0], [x1, y1, z1]]";

// Reads one region; false (after reporting) when it is unusable.
bool read_region(const YAML::Node& node, Length per_unit, const std::string& units, const std::string& file,
                 const std::string& path, Diagnostics& diags, Box& out) {
  const auto shape_error = [&] {
    diags.error(mark_of(node, file), path, "region = " + show_node(node) + ", " + kRegionShape);
  };
  if (!node.IsSequence() || node.size() != 2) {
    shape_error();
    return false;
  }
  for (std::size_t c = 0; c < 2; ++c) {
    if (!node[c].IsSequence() || node[c].size() != 3) {
      shape_error();
      return false;
    }
  }
  // Each length is checked on its own so that one run reports every bad number.
  bool ok = true;
  Vec3i corner[2];
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t a = 0; a < 3; ++a) {
      const YAML::Node v = node[c][a];
      const std::string what = "region[" + std::to_string(c) + "][" + std::to_string(a) + "] = " + show_node(v);
      Length value = 0;
      const io::LengthParse r =
          is_plain_scalar(v) ? io::parse_length(v.Scalar(), per_unit, value) : io::LengthParse::NotNumber;
      switch (r) {
        case io::LengthParse::Ok:
          corner[c][static_cast<int>(a)] = value;
          break;
        case io::LengthParse::NotNumber:
          diags.error(mark_of(v, file), path, what + ", expected a length (a number, in " + units + ")");
          ok = false;
          break;
        case io::LengthParse::NotWhole:
          diags.error(mark_of(v, file), path, what + ", not a whole number of micrometres (units: " + units + ")");
          ok = false;
          break;
        case io::LengthParse::TooLarge:
          diags.error(mark_of(v, file), path, what + ", beyond 1000 km");
          ok = false;
          break;
      }
    }
  }
  if (!ok) return false;
  out = Box{corner[0], corner[1]};
  // A flat or inverted region has no interior, so no part could ever overlap it: the rule would
  // silently do nothing, which is almost surely a typo.
  for (int a = 0; a < 3; ++a) {
    if (out.min[a] >= out.max[a]) {
      diags.error(mark_of(node, file), path,
                  "region = " + show_node(node) + ", empty or inverted: " + kAxisNames[a] + "0 = " +
                      node[0][a].Scalar() + " is not less than " + kAxisNames[a] + "1 = " + node[1][a].Scalar());
      return false;
    }
  }
  return true;
}

// Reads one forbid list; false (after reporting) when anything in it is wrong.
bool read_forbid(const YAML::Node& node, const std::string& file, const std::string& path, Diagnostics& diags,
                 std::vector<Direction>& out) {
  const std::string expected = ", expected a non-empty list of directions (+x, -x, +y, -y, +z, -z)";
  if (!node.IsSequence() || node.size() == 0) {
    diags.error(mark_of(node, file), path, "forbid = " + show_node(node) + expected);
    return false;
  }
  bool ok = true;
  std::array<int, kDirectionCount> first_at{};
  first_at.fill(-1);
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node v = node[i];
    const std::string what = "forbid[" + std::to_string(i) + "] = " + show_node(v);
    const auto d = v.IsScalar() ? parse_direction(v.Scalar()) : std::nullopt;
    if (!d) {
      diags.error(mark_of(v, file), path, what + ", expected a direction (+x, -x, +y, -y, +z, -z)");
      ok = false;
      continue;
    }
    // A repeat is harmless to the union but usually means another direction was meant.
    if (first_at[index(*d)] >= 0) {
      diags.error(mark_of(v, file), path,
                  what + ", already given as forbid[" + std::to_string(first_at[index(*d)]) + "]");
      ok = false;
      continue;
    }
    first_at[index(*d)] = static_cast<int>(i);
    out.push_back(*d);
  }
  return ok;
}

}  // namespace

const std::vector<std::string>& known_constraint_keys() {
  static const std::vector<std::string> keys = {"functional_stability", "keys_stay_put"};
  return keys;
}

FunctionalStability load_functional_stability(const ExperimentConfig& cfg, Diagnostics& diags) {
  FunctionalStability fs;
  const YAML::Node& root = cfg.constraints;
  const std::string& file = cfg.file;
  // A non-map `constraints:` was already reported by load_experiment; reporting it again would
  // only double the message.
  if (!root.IsDefined() || root.IsNull() || !root.IsMap()) return fs;

  check_keys(root, known_constraint_keys(), file, kRoot, "", diags);

  const YAML::Node stay = find_key(root, "keys_stay_put");
  if (stay.IsDefined() && !stay.IsNull()) {
    if (is_plain_scalar(stay) && (stay.Scalar() == "true" || stay.Scalar() == "false")) {
      fs.keys_stay_put = stay.Scalar() == "true";
    } else {
      diags.error(mark_of(stay, file), kRoot, "keys_stay_put = " + show_node(stay) + ", expected true or false");
    }
  }

  const YAML::Node list = find_key(root, "functional_stability");
  if (!list.IsDefined() || list.IsNull()) return fs;
  if (!list.IsSequence()) {
    diags.error(mark_of(list, file), kRoot,
                "functional_stability = " + show_node(list) + ", expected a list of {design, region, forbid}");
    return fs;
  }

  std::vector<std::string> design_names;
  for (const DesignInput& d : cfg.designs) design_names.push_back(d.name);
  // Unknown units were reported by load_experiment; mm keeps the remaining checks meaningful.
  const std::string units = io::micrometres_per(cfg.units) ? cfg.units : std::string("mm");
  const Length per_unit = *io::micrometres_per(units);
  static const std::vector<std::string> rule_keys = {"design", "region", "forbid"};

  // Index into the file's list of every accepted rule, for the duplicate message.
  std::vector<std::size_t> rule_index;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string path = std::string(kRoot) + ".functional_stability[" + std::to_string(i) + "]";
    if (!entry.IsMap()) {
      diags.error(mark_of(entry, file), path, "entry = " + show_node(entry) + ", expected a map {design, region, forbid}");
      continue;
    }
    check_keys(entry, rule_keys, file, path, "", diags);
    FunctionalStability::Rule rule;
    rule.mark = mark_of(entry, file);
    bool ok = true;
    for (const std::string& key : rule_keys) {
      if (!find_key(entry, key).IsDefined()) {
        diags.error(rule.mark, path, key + ": missing required key");
        ok = false;
      }
    }

    const YAML::Node design = find_key(entry, "design");
    if (design.IsDefined()) {
      if (!design.IsScalar()) {
        diags.error(mark_of(design, file), path, "design = " + show_node(design) + ", expected a design name");
        ok = false;
      } else if (std::find(design_names.begin(), design_names.end(), design.Scalar()) == design_names.end()) {
        std::string message = "design = " + show_node(design) + ", unknown design";
        const std::string suggestion = closest_match(design.Scalar(), design_names);
        if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
        message += "; known designs: " + (design_names.empty() ? std::string("(none)") : join(design_names, ", "));
        diags.error(mark_of(design, file), path, message);
        ok = false;
      } else {
        rule.design = design.Scalar();
      }
    }
    const YAML::Node region = find_key(entry, "region");
    if (region.IsDefined() && !read_region(region, per_unit, units, file, path, diags, rule.region)) ok = false;
    const YAML::Node forbid = find_key(entry, "forbid");
    if (forbid.IsDefined() && !read_forbid(forbid, file, path, diags, rule.forbid)) ok = false;
    if (!ok) continue;

    // Two rules on the same design and region are one rule written twice (or a copy-paste whose
    // region was meant to change); either way the author should see it.
    bool duplicate = false;
    for (std::size_t k = 0; k < fs.rules.size(); ++k) {
      if (fs.rules[k].design == rule.design && fs.rules[k].region == rule.region) {
        diags.error(rule.mark, path,
                    "same design and region as functional_stability[" + std::to_string(rule_index[k]) +
                        "]; merge their forbid lists");
        duplicate = true;
        break;
      }
    }
    if (duplicate) continue;
    fs.rules.push_back(std::move(rule));
    rule_index.push_back(i);
  }
  return fs;
}

std::vector<Direction> forbidden_directions(const FunctionalStability& fs, const std::string& design,
                                            const Box& part_box_world, bool is_key) {
  // A bitset over the six directions gives the union and the index order in one go.
  std::array<bool, kDirectionCount> forbidden{};
  for (const FunctionalStability::Rule& rule : fs.rules) {
    if (rule.design != design || !rule.region.overlaps_interior(part_box_world)) continue;
    for (Direction d : rule.forbid) forbidden[index(d)] = true;
  }
  if (is_key && fs.keys_stay_put) forbidden[index(Direction::NegZ)] = true;
  std::vector<Direction> out;
  for (Direction d : kAllDirections) {
    if (forbidden[index(d)]) out.push_back(d);
  }
  return out;
}

}  // namespace rif::config
