#include "rif/config/experiment.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "rif/config/schema.hpp"

namespace rif::config {

namespace {

namespace fs = std::filesystem;

// The top level and the entries of designs/pipeline are read through the same Schema as plugin
// options, so that their messages (unknown key with suggestion, wrong type, missing key) look
// exactly alike. The structural keys are taken as raw YAML and checked by hand below.
struct TopLevel {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  std::string units = "mm";
  YAML::Node designs;
  YAML::Node pipeline;
  YAML::Node constraints;
};

struct DesignEntry {
  std::string name;
  std::string mesh;
  std::string cages;
};

struct StageEntry {
  std::string id;
  std::string type;
  YAML::Node options;
};

const Schema<TopLevel>& top_schema() {
  static const Schema<TopLevel> schema = [] {
    Schema<TopLevel> s("experiment settings");
    s.key_style("", "key");
    s.field("name", &TopLevel::name, "the experiment's name").required().non_empty();
    s.field("description", &TopLevel::description, "free text, ignored");
    s.field("seed", &TopLevel::seed, "the root of all randomness");
    s.field("units", &TopLevel::units, "the unit of lengths in designs and options").one_of(known_units());
    s.field("designs", &TopLevel::designs, "the input designs");
    s.field("pipeline", &TopLevel::pipeline, "the stages, in run order").required();
    s.field("constraints", &TopLevel::constraints, "constraints for the stages that read them");
    return s;
  }();
  return schema;
}

const Schema<DesignEntry>& design_schema() {
  static const Schema<DesignEntry> schema = [] {
    Schema<DesignEntry> s("design settings (name, mesh or cages)");
    s.key_style("", "key");
    s.field("name", &DesignEntry::name, "unique design name").required().non_empty();
    s.field("mesh", &DesignEntry::mesh, "a triangle mesh file (.obj, .stl)").non_empty();
    s.field("cages", &DesignEntry::cages, "a YAML file of cages (boxes)").non_empty();
    return s;
  }();
  return schema;
}

const Schema<StageEntry>& stage_schema() {
  static const Schema<StageEntry> schema = [] {
    Schema<StageEntry> s("stage settings (id, type, options)");
    s.key_style("", "key");
    s.field("id", &StageEntry::id, "unique stage id (default: the type)").non_empty();
    s.field("type", &StageEntry::type, "the plugin, kind.name").required().non_empty();
    s.field("options", &StageEntry::options, "the plugin's options");
    return s;
  }();
  return schema;
}

bool is_name_char(char c, bool allow_dot) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         (allow_dot && c == '.');
}

// Design names become folder names (OUT/designs/<name>/): no separators, no hidden or "..".
bool valid_design_name(const std::string& s) {
  return !s.empty() && s[0] != '.' && std::all_of(s.begin(), s.end(), [](char c) { return is_name_char(c, true); });
}

// Stage ids are segments of `--set pipeline.<id>.…`, so they cannot contain the separator.
bool valid_stage_id(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return is_name_char(c, false); });
}

bool valid_plugin_type(const std::string& s) {
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return false;
  if (s.find('.', dot + 1) != std::string::npos) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return c == '.' || is_name_char(c, false); });
}

// The scalar under `key` in a map, or "" (without creating the key: const lookup).
std::string peek_scalar(const YAML::Node& map, const char* key) {
  if (!map.IsMap()) return "";
  const YAML::Node& cmap = map;
  const YAML::Node v = cmap[key];
  return v.IsDefined() && v.IsScalar() ? v.Scalar() : "";
}

bool has_key(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return false;
  const YAML::Node& cmap = map;
  return cmap[key].IsDefined();
}

SourceMark mark_or(const YAML::Node& node, const std::string& file, const SourceMark& fallback) {
  SourceMark m = mark_of(node, file);
  return m.known() ? m : fallback;
}

SourceMark value_mark(const YAML::Node& map, const char* key, const std::string& file, const SourceMark& fallback) {
  const YAML::Node& cmap = map;
  return mark_or(cmap[key], file, fallback);
}

std::string resolve(const std::string& config_file, const std::string& relative) {
  const fs::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(config_file).parent_path() / p).lexically_normal().string();
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

void load_designs(const YAML::Node& node, const std::string& file, ExperimentConfig& cfg, Diagnostics& diags) {
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsSequence()) {
    diags.error(mark_of(node, file), "", "designs = " + show_node(node) + ", expected a list of designs");
    return;
  }
  std::map<std::string, int> seen;
  int index = 0;
  for (auto it = node.begin(); it != node.end(); ++it, ++index) {
    const YAML::Node entry = *it;
    const std::string peeked = peek_scalar(entry, "name");
    const std::string path = "designs[" + std::to_string(index) + "]" + (peeked.empty() ? "" : " (" + peeked + ")");
    const SourceMark entry_mark = mark_of(entry, file);
    DesignEntry d;
    design_schema().load(entry, d, file, path, diags);
    // Every entry is kept, even a broken one: only the throwing load_experiment promises a clean
    // config, and the collecting one must not make Pipeline::build think there are no designs.
    DesignInput input{d.name, "", "", entry_mark, entry_mark};
    if (!entry.IsMap()) {
      cfg.designs.push_back(std::move(input));
      continue;
    }

    if (!d.name.empty()) {
      const SourceMark name_mark = value_mark(entry, "name", file, entry_mark);
      if (!valid_design_name(d.name)) {
        diags.error(name_mark, path,
                    "name = " + show_node(YAML::Node(d.name)) +
                        ", must contain only letters, digits, '_', '-' and '.' and not start with '.'");
      } else if (auto [pos, inserted] = seen.emplace(d.name, index); !inserted) {
        diags.error(name_mark, path,
                    "name = " + show_node(YAML::Node(d.name)) + ", already used by designs[" +
                        std::to_string(pos->second) + "]");
      }
    }

    const bool has_mesh = has_key(entry, "mesh");
    const bool has_cages = has_key(entry, "cages");
    if (has_mesh && has_cages) {
      diags.error(entry_mark, path, "give exactly one of mesh: and cages:, not both");
    } else if (!has_mesh && !has_cages) {
      diags.error(entry_mark, path, "missing mesh: or cages: (the design's file)");
    } else {
      const char* key = has_mesh ? "mesh" : "cages";
      const std::string& written = has_mesh ? d.mesh : d.cages;
      input.source_key = key;
      input.source_mark = value_mark(entry, key, file, entry_mark);
      if (!written.empty()) {  // else already reported (wrong type or empty)
        input.source = resolve(file, written);
        std::error_code ec;
        const auto status = fs::status(input.source, ec);
        if (!fs::exists(status)) {
          diags.error(input.source_mark, path,
                      std::string(key) + " = " + show_node(YAML::Node(written)) + ", file not found: " + input.source);
        } else if (fs::is_directory(status)) {
          diags.error(input.source_mark, path,
                      std::string(key) + " = " + show_node(YAML::Node(written)) +
                          ", is a folder, not a file: " + input.source);
        }
      }
    }
    cfg.designs.push_back(std::move(input));
  }
}

void load_pipeline(const YAML::Node& node, bool present, const std::string& file, ExperimentConfig& cfg,
                   Diagnostics& diags) {
  if (!present) return;  // reported as a missing required key
  if (!node.IsSequence()) {
    diags.error(mark_of(node, file), "", "pipeline = " + show_node(node) + ", expected a list of stages");
    return;
  }
  if (node.size() == 0) {
    diags.error(mark_of(node, file), "", "pipeline = [], must list at least one stage");
    return;
  }
  std::map<std::string, int> seen;
  int index = 0;
  for (auto it = node.begin(); it != node.end(); ++it, ++index) {
    const YAML::Node entry = *it;
    const std::string peeked = peek_scalar(entry, "type");
    const std::string path = "pipeline[" + std::to_string(index) + "]" + (peeked.empty() ? "" : " (" + peeked + ")");
    const SourceMark entry_mark = mark_of(entry, file);
    StageEntry s;
    stage_schema().load(entry, s, file, path, diags);
    if (!entry.IsMap()) {
      // Kept (as broken) so that the stages after it keep their index and Pipeline::build knows
      // that something unknown stood here.
      StageSpec spec;
      spec.mark = entry_mark;
      spec.index = index;
      spec.type_mark = entry_mark;
      spec.options_mark = entry_mark;
      spec.broken = true;
      cfg.pipeline.push_back(std::move(spec));
      continue;
    }
    const SourceMark type_mark = value_mark(entry, "type", file, entry_mark);
    if (!s.type.empty() && !valid_plugin_type(s.type)) {
      diags.error(type_mark, path,
                  "type = " + show_node(YAML::Node(s.type)) + ", expected kind.name (e.g. cage_fitters.plane_grid)");
    }

    const bool explicit_id = has_key(entry, "id");
    if (explicit_id && !s.id.empty() && !valid_stage_id(s.id)) {
      diags.error(value_mark(entry, "id", file, entry_mark), path,
                  "id = " + show_node(YAML::Node(s.id)) + ", must contain only letters, digits, '_' and '-'");
    }
    const std::string id = explicit_id ? s.id : s.type;
    if (!id.empty()) {
      if (auto [pos, inserted] = seen.emplace(id, index); !inserted) {
        const std::string other = "pipeline[" + std::to_string(pos->second) + "]";
        if (explicit_id) {
          diags.error(value_mark(entry, "id", file, entry_mark), path,
                      "id = " + show_node(YAML::Node(id)) + ", already used by " + other);
        } else {
          diags.error(type_mark, path,
                      "id " + show_node(YAML::Node(id)) + " (the default: the stage's type) is already used by " +
                          other + "; give the stages their own ids");
        }
      }
    }

    // `options` is left to the plugin's schema (Pipeline::build), whose message names the plugin.
    StageSpec spec;
    spec.id = id;
    spec.type = s.type;
    spec.options = s.options;
    spec.mark = entry_mark;
    spec.index = index;
    spec.type_mark = type_mark;
    spec.options_mark = mark_or(s.options, file, entry_mark);
    spec.broken = s.type.empty() || !valid_plugin_type(s.type);
    cfg.pipeline.push_back(std::move(spec));
  }
}

// An override value is not in the file, so its nodes must not carry marks: yaml-cpp would give
// them positions inside the --set text, which would then be reported as lines of the config.
// Rebuilding the tree from scalars drops the marks but keeps each scalar's plain/quoted tag.
YAML::Node without_marks(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: {
      YAML::Node out(node.Scalar());
      out.SetTag(node.Tag());
      return out;
    }
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const auto& element : node) out.push_back(without_marks(element));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (auto it = node.begin(); it != node.end(); ++it) out.force_insert(without_marks(it->first), without_marks(it->second));
      return out;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Whether list element `e` is named `name`: by id, by type for a stage without id, or by name.
bool element_named(const YAML::Node& e, const std::string& name) {
  if (!e.IsMap()) return false;
  if (has_key(e, "id")) return peek_scalar(e, "id") == name;
  if (peek_scalar(e, "type") == name) return true;
  return peek_scalar(e, "name") == name;
}

std::string element_label(const YAML::Node& e) {
  if (!e.IsMap()) return "";
  if (has_key(e, "id")) return peek_scalar(e, "id");
  if (has_key(e, "type")) return peek_scalar(e, "type");
  return peek_scalar(e, "name");
}

}  // namespace

std::string StageSpec::path() const {
  return "pipeline[" + std::to_string(index) + "]" + (type.empty() ? "" : " (" + type + ")");
}

const DesignInput* ExperimentConfig::find_design(const std::string& wanted) const {
  for (const auto& d : designs) {
    if (d.name == wanted) return &d;
  }
  return nullptr;
}

const StageSpec* ExperimentConfig::find_stage(const std::string& wanted) const {
  for (const auto& s : pipeline) {
    if (s.id == wanted) return &s;
  }
  return nullptr;
}

const std::vector<std::string>& known_units() {
  static const std::vector<std::string> units = {"mm", "cm", "m", "in"};
  return units;
}

void apply_override(YAML::Node& root, const std::string& text, Diagnostics& diags) {
  const std::string where = "--set " + text;
  const auto fail = [&](const std::string& message) { diags.error(SourceMark{}, where, message); };

  const auto eq = text.find('=');
  if (eq == std::string::npos) return fail("expected KEY=VALUE");
  const std::string key = text.substr(0, eq);
  if (key.empty()) return fail("expected KEY=VALUE, the key is empty");
  std::vector<std::string> segments;
  {
    std::size_t start = 0;
    while (true) {
      const auto dot = key.find('.', start);
      segments.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  if (std::any_of(segments.begin(), segments.end(), [](const std::string& s) { return s.empty(); })) {
    return fail("empty segment in key '" + key + "'");
  }

  YAML::Node value;
  try {
    value = without_marks(YAML::Load(text.substr(eq + 1)));
  } catch (const YAML::Exception& e) {
    return fail("value is not valid YAML: " + e.msg);
  }

  if (!root.IsMap()) return fail("the config is not a map of keys");

  // Walk with a rebinding handle: `cur = child` would overwrite the node in the tree (yaml-cpp
  // assignment writes through), `cur.reset(child)` only moves the handle.
  YAML::Node cur;
  cur.reset(root);
  std::string walked;  // the path so far, for messages
  bool at_stage = false;  // `cur` is an element of the top-level pipeline list
  std::size_t i = 0;
  while (i < segments.size()) {
    const std::string& seg = segments[i];
    const bool last = i + 1 == segments.size();
    const std::string here = walked.empty() ? seg : walked + "." + seg;
    if (cur.IsMap()) {
      const bool exists = has_key(cur, seg);
      if (last) {
        cur[seg] = value;
        return;
      }
      if (!exists || cur[seg].IsNull()) {
        // A stage without options means "all defaults": setting one option creates the map.
        if (at_stage && seg == "options") {
          cur[seg] = YAML::Node(YAML::NodeType::Map);
        } else if (!exists) {
          return fail(walked.empty() ? "the config has no key '" + seg + "'"
                                     : "'" + walked + "' has no key '" + seg + "'");
        }
      }
      YAML::Node child = cur[seg];
      cur.reset(child);
      walked = here;
      at_stage = false;
      ++i;
      continue;
    }
    if (cur.IsSequence()) {
      const bool is_pipeline = walked == "pipeline";
      // A stage without id is named by its type, which itself contains a dot: try joining
      // segments, shortest first.
      std::size_t found = cur.size();
      std::size_t consumed = 0;
      std::string joined;
      for (std::size_t j = i; j < segments.size() && found == cur.size(); ++j) {
        joined += (j > i ? "." : "") + segments[j];
        for (std::size_t k = 0; k < cur.size(); ++k) {
          if (element_named(cur[k], joined)) {
            found = k;
            consumed = j - i + 1;
            break;
          }
        }
      }
      if (found == cur.size() && all_digits(seg)) {
        const auto idx = std::stoull(seg);
        if (idx < cur.size()) {
          found = idx;
          consumed = 1;
        }
      }
      if (found == cur.size()) {
        std::vector<std::string> labels;
        for (std::size_t k = 0; k < cur.size(); ++k) {
          const std::string l = element_label(cur[k]);
          if (!l.empty()) labels.push_back(l);
        }
        const std::string known = labels.empty() ? "" : join(labels, ", ") + ", or ";
        const std::string range = cur.size() == 0 ? "none: the list is empty"
                                                  : known + "an index 0.." + std::to_string(cur.size() - 1);
        return fail(std::string(is_pipeline ? "no stage '" : "no element '") + seg + "' in '" + walked + "' (" + range + ")");
      }
      walked += "." + joined;
      if (i + consumed == segments.size()) {
        cur[found] = value;
        return;
      }
      YAML::Node child = cur[found];
      cur.reset(child);
      at_stage = is_pipeline;
      i += consumed;
      continue;
    }
    return fail("'" + walked + "' is " + (cur.IsNull() ? std::string("null") : "a single value") +
                ", not a map or list; cannot set '" + key + "'");
  }
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  Diagnostics diags;
  ExperimentConfig cfg = load_experiment(path, overrides, diags);
  diags.throw_if_any();
  return cfg;
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides,
                                 Diagnostics& diags) {
  ExperimentConfig cfg;
  cfg.file = path;

  std::error_code ec;
  std::ifstream in;
  if (fs::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  if (!in.is_open()) {
    diags.error(SourceMark{path, 0, 0}, "", "cannot open config file");
    return cfg;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();

  YAML::Node root;
  try {
    root = YAML::Load(buffer.str());
  } catch (const YAML::Exception& e) {  // ParserException, or DeepRecursion on absurd nesting
    // Use the exception's own mark and bare message: its what() repeats the position in
    // yaml-cpp's words ("error at line 3, column 5"), which would disagree with our format.
    SourceMark m{path, 0, 0};
    if (!e.mark.is_null() && e.mark.line >= 0) {
      m.line = e.mark.line + 1;
      m.column = e.mark.column >= 0 ? e.mark.column + 1 : 0;
    }
    diags.error(m, "", "YAML syntax error: " + e.msg);
    return cfg;
  }

  if (!root.IsDefined() || root.IsNull()) {
    diags.error(SourceMark{path, 0, 0}, "", "config file is empty; expected a map with name, designs and pipeline");
    return cfg;
  }

  for (const auto& o : overrides) apply_override(root, o, diags);

  TopLevel top;
  top_schema().load(root, top, path, "", diags);
  if (root.IsMap()) {
    cfg.name = top.name;
    cfg.description = top.description;
    cfg.seed = top.seed;
    cfg.units = top.units;
    load_designs(top.designs, path, cfg, diags);
    load_pipeline(top.pipeline, has_key(root, "pipeline"), path, cfg, diags);
    if (top.constraints.IsDefined() && !top.constraints.IsNull() && !top.constraints.IsMap()) {
      diags.error(mark_of(top.constraints, path), "", "constraints = " + show_node(top.constraints) + ", expected a map");
    }
    cfg.constraints = top.constraints;
  }
  cfg.root = root;
  return cfg;
}

}  // namespace rif::config
