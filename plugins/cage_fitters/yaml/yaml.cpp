#include "yaml.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "rif/io/units.hpp"
#include "rif/config/experiment.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::cage_fitters {

namespace {

namespace fs = std::filesystem;

// The top level and the entries of a cage file go through config::Schema, like the experiment
// file's own maps, so that unknown keys (with "did you mean"), duplicate keys, wrong types and
// missing keys read exactly as they do everywhere else. Lengths and boxes are taken as raw YAML
// and checked by hand, because they must be exact (see parse_length).
struct FileTop {
  std::string units = "mm";
  YAML::Node cages;
  YAML::Node contacts;
  std::string format;
  std::string design;
  std::string description;
};

struct CageEntry {
  std::string name;
  YAML::Node box;
  YAML::Node min;
  YAML::Node size;
};

struct ContactEntry {
  std::string a;
  std::string b;
  Direction normal = Direction::PosX;
  YAML::Node rectangle;
};

constexpr const char* kFormat = "rif-cages/1";

const config::Schema<FileTop>& top_schema() {
  static const config::Schema<FileTop> schema = [] {
    config::Schema<FileTop> s("cage file settings (units, cages)");
    s.key_style("", "key");
    s.field("units", &FileTop::units, "the unit of every length in the file").one_of(config::known_units());
    s.field("cages", &FileTop::cages, "the design's cages").required();
    s.field("contacts", &FileTop::contacts, "the contacts, as written by exporters.cages (checked)");
    s.field("format", &FileTop::format, "the format tag written by exporters.cages").one_of({kFormat});
    s.field("design", &FileTop::design, "the design the file was written for (ignored)");
    s.field("description", &FileTop::description, "free text (ignored)");
    return s;
  }();
  return schema;
}

const config::Schema<CageEntry>& cage_schema() {
  static const config::Schema<CageEntry> schema = [] {
    config::Schema<CageEntry> s("cage settings (name, and box or min and size)");
    s.key_style("", "key");
    s.field("name", &CageEntry::name, "the cage's unique name").required().non_empty();
    s.field("box", &CageEntry::box, "[[x0, y0, z0], [x1, y1, z1]]");
    s.field("min", &CageEntry::min, "[x, y, z], the min corner");
    s.field("size", &CageEntry::size, "[x, y, z], the extent");
    return s;
  }();
  return schema;
}

const config::Schema<ContactEntry>& contact_schema() {
  static const config::Schema<ContactEntry> schema = [] {
    config::Schema<ContactEntry> s("contact settings (a, b, normal, rectangle)");
    s.key_style("", "key");
    s.field("a", &ContactEntry::a, "one cage's name").required().non_empty();
    s.field("b", &ContactEntry::b, "the other cage's name").required().non_empty();
    s.field("normal", &ContactEntry::normal, "the contact normal, from a to b").required();
    s.field("rectangle", &ContactEntry::rectangle, "the shared patch").required();
    return s;
  }();
  return schema;
}


bool valid_cage_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

std::string peek_name(const YAML::Node& entry) {
  if (!entry.IsMap()) return "";
  const YAML::Node& const_entry = entry;  // const lookup: does not add the key
  const YAML::Node name = const_entry["name"];
  return name.IsDefined() && name.IsScalar() ? name.Scalar() : "";
}

YAML::Node child(const YAML::Node& map, const char* key) {
  const YAML::Node& const_map = map;
  return const_map[key];
}

// The key node of `key` in `map` (messages about a list as a whole point at its key, which is
// where one reads "cages:"), or the value when the key cannot be found.
YAML::Node key_node(const YAML::Node& map, const char* key) {
  for (const auto& kv : map) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.first;
  }
  return child(map, key);
}

const char* axis_name(int axis) { return axis == 0 ? "x" : (axis == 1 ? "y" : "z"); }

// One file's reading: its name for marks, its unit, and where the diagnostics go.
class FileReader {
 public:
  FileReader(std::string file, config::Diagnostics& diags) : file_(std::move(file)), diags_(diags) {}

  void error(const YAML::Node& node, const std::string& path, const std::string& message) {
    diags_.error(config::mark_of(node, file_), path, message);
  }
  void error(const config::SourceMark& mark, const std::string& path, const std::string& message) {
    diags_.error(mark, path, message);
  }
  const std::string& file() const { return file_; }
  std::size_t problems() const { return diags_.size(); }
  config::Diagnostics& diags() { return diags_; }

  void set_units(const std::string& units) {
    units_ = units;
    per_unit_ = *io::micrometres_per(units);
  }

  std::optional<Length> length(const YAML::Node& node, const std::string& path, const std::string& key) {
    if (!node.IsScalar() || node.Tag() == "!") {  // "!" marks a quoted scalar: "12" is text
      error(node, path, key + " = " + config::show_node(node) + ", expected a number");
      return std::nullopt;
    }
    Length um = 0;
    switch (io::parse_length(node.Scalar(), per_unit_, um)) {
      case io::LengthParse::Ok: return um;
      case io::LengthParse::NotNumber:
        error(node, path, key + " = " + config::show_node(node) + ", expected a number");
        break;
      case io::LengthParse::NotWhole:
        error(node, path,
              key + " = " + node.Scalar() + ", must be a whole number of micrometres (units: " + units_ + ")");
        break;
      case io::LengthParse::TooLarge:
        error(node, path, key + " = " + node.Scalar() + ", out of range (lengths are at most 1000 km)");
        break;
    }
    return std::nullopt;
  }

  std::optional<Vec3i> point(const YAML::Node& node, const std::string& path, const std::string& key) {
    if (!node.IsSequence() || node.size() != 3) {
      error(node, path, key + " = " + config::show_node(node) + ", expected [x, y, z]");
      return std::nullopt;
    }
    Vec3i p;
    bool ok = true;
    for (int ax = 0; ax < 3; ++ax) {
      const auto v = length(node[ax], path, key + "[" + std::to_string(ax) + "]");
      if (v) p[ax] = *v;
      else ok = false;
    }
    return ok ? std::optional<Vec3i>(p) : std::nullopt;
  }

  std::optional<Box> corners(const YAML::Node& node, const std::string& path, const std::string& key) {
    if (!node.IsSequence() || node.size() != 2) {
      error(node, path, key + " = " + config::show_node(node) + ", expected [[x0, y0, z0], [x1, y1, z1]]");
      return std::nullopt;
    }
    const auto lo = point(node[0], path, key + "[0]");
    const auto hi = point(node[1], path, key + "[1]");
    if (!lo || !hi) return std::nullopt;
    return Box{*lo, *hi};
  }

 private:
  std::string file_;
  config::Diagnostics& diags_;
  std::string units_ = "mm";
  Length per_unit_ = 1'000;
};

// Where each kept cage came from in the file, to locate messages about it.
struct CageSource {
  std::size_t index = 0;  // position in the file's `cages:` list
  YAML::Node entry;
  std::string path;
};

std::string cage_ref(const CageSource& s, const Cage& c) {
  return "cages[" + std::to_string(s.index) + "] (" + c.label + ")";
}

// Reads one `cages:` entry into `out`; false (with diagnostics) when it cannot be used.
bool read_cage(FileReader& r, const YAML::Node& entry, const std::string& path, Cage& out) {
  const std::size_t before = r.problems();
  CageEntry e;
  cage_schema().load(entry, e, r.file(), path, r.diags());
  // A schema problem (an unknown key, a missing name, not a map) usually means the entry was
  // misspelt; judging its box as well would only add follow-on noise.
  if (r.problems() != before) return false;

  if (!valid_cage_name(e.name)) {
    r.error(child(entry, "name"), path,
            "name = " + config::show_node(child(entry, "name")) +
                ", must contain only letters, digits, '_', '-' and '.' (it names OBJ objects)");
  }
  out.label = e.name;

  // The Node members default to a (defined) null node, so presence is asked of the map itself.
  const bool has_box = child(entry, "box").IsDefined();
  const bool has_min = child(entry, "min").IsDefined();
  const bool has_size = child(entry, "size").IsDefined();
  if (has_box && (has_min || has_size)) {
    r.error(entry, path, "give box, or min and size, not both");
    return false;
  }
  if (has_box) {
    const auto box = r.corners(e.box, path, "box");
    if (!box) return false;
    for (int ax = 0; ax < 3; ++ax) {
      if (box->min[ax] >= box->max[ax]) {
        r.error(e.box, path,
                "box = " + config::show_node(e.box) + ", must have min < max on every axis (not on " + axis_name(ax) +
                    ")");
        return false;
      }
    }
    out.box = *box;
  } else if (has_min && has_size) {
    const auto lo = r.point(e.min, path, "min");
    const auto size = r.point(e.size, path, "size");
    if (!lo || !size) return false;
    for (int ax = 0; ax < 3; ++ax) {
      if ((*size)[ax] <= 0) {
        r.error(e.size, path,
                "size = " + config::show_node(e.size) + ", must be > 0 on every axis (not on " + axis_name(ax) + ")");
        return false;
      }
    }
    out.box = Box{*lo, *lo + *size};
  } else if (has_min) {
    r.error(entry, path, "size: missing required key (min needs it)");
    return false;
  } else if (has_size) {
    r.error(entry, path, "min: missing required key (size needs it)");
    return false;
  } else {
    r.error(entry, path, "box: missing required key (or give min and size)");
    return false;
  }
  return r.problems() == before;
}

// Checks a `contacts:` list against the contacts the boxes make: exported files carry them for
// people to read, and a hand edit that moved a box without updating them must not pass unseen.
void check_contacts(FileReader& r, const YAML::Node& list, const YAML::Node& where, const DesignCages& design) {
  if (!list.IsSequence()) {
    r.error(list, "", "contacts = " + config::show_node(list) + ", expected a list of contacts {a, b, normal, rectangle}");
    return;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, const CageContact*> expected;
  for (const CageContact& c : design.contacts) expected.emplace(std::pair(c.a.value, c.b.value), &c);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> listed;

  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string path = "contacts[" + std::to_string(i) + "]";
    const std::size_t before = r.problems();
    ContactEntry e;
    contact_schema().load(entry, e, r.file(), path, r.diags());
    if (r.problems() != before) continue;
    const Cage* a = design.find(e.a);
    const Cage* b = design.find(e.b);
    if (!a) r.error(child(entry, "a"), path, "a = " + config::show_node(child(entry, "a")) + ", no such cage");
    if (!b) r.error(child(entry, "b"), path, "b = " + config::show_node(child(entry, "b")) + ", no such cage");
    const auto rectangle = r.corners(e.rectangle, path, "rectangle");
    if (!a || !b || !rectangle) continue;
    if (a == b) {
      r.error(child(entry, "b"), path, "b = " + config::show_node(child(entry, "b")) + ", a cage cannot touch itself");
      continue;
    }
    // Stored contacts run from the smaller id to the larger; a listed pair may be either way.
    const bool flipped = b->id < a->id;
    const auto key = flipped ? std::pair(b->id.value, a->id.value) : std::pair(a->id.value, b->id.value);
    const auto found = expected.find(key);
    if (found == expected.end()) {
      r.error(entry, path, "'" + e.a + "' and '" + e.b + "' do not touch");
      continue;
    }
    if (const auto [it, inserted] = listed.emplace(key, i); !inserted) {
      r.error(entry, path, "'" + e.a + "' and '" + e.b + "' are already listed by contacts[" +
                               std::to_string(it->second) + "]");
      continue;
    }
    const CageContact& actual = *found->second;
    const Direction normal = flipped ? opposite(actual.normal) : actual.normal;
    if (e.normal != normal) {
      r.error(child(entry, "normal"), path,
              "normal = " + std::string(to_string(e.normal)) + ", but the boxes give " + std::string(to_string(normal)) +
                  " (from '" + e.a + "' to '" + e.b + "')");
    }
    if (*rectangle != actual.rectangle) {
      r.error(e.rectangle, path,
              "rectangle = " + config::show_node(e.rectangle) + ", but the boxes touch on " +
                  format_mm(actual.rectangle) + " mm");
    }
  }

  std::string missing;
  std::size_t missing_count = 0;
  for (const CageContact& c : design.contacts) {
    if (listed.count(std::pair(c.a.value, c.b.value))) continue;
    if (missing_count++ < 10) {
      missing += (missing.empty() ? "" : ", ") + design.cage(c.a).label + "-" + design.cage(c.b).label;
    }
  }
  if (missing_count > 10) missing += ", ...";
  if (missing_count > 0) {
    r.error(where, "",
            "contacts: lists " + std::to_string(design.contacts.size() - missing_count) + " of the " +
                std::to_string(design.contacts.size()) + " contacts the boxes make; missing " + missing +
                " (delete contacts: to have them computed)");
  }
}

std::string join_piece(const DesignCages& design, const std::vector<CageId>& piece) {
  std::string out = "[";
  for (std::size_t i = 0; i < piece.size(); ++i) {
    if (i > 0) out += ", ";
    out += design.cage(piece[i]).label;
  }
  return out + "]";
}

// The message for a design the stage cannot read; shared by validate and run.
std::string mesh_message(const config::DesignInput& d) {
  return "design '" + d.name +
         "' is given as a mesh; cage_fitters.yaml reads only designs given as cages: (boxes in YAML), and a "
         "mesh needs a mesh cage fitter (cage_fitters.plane_grid or cage_fitters.voxel)";
}

}  // namespace

DesignCages read_cage_file(const std::string& path, const std::string& design,
                           const YamlCageFitter::Options& options, config::Diagnostics& diags) {
  DesignCages out;
  out.design = design;
  FileReader r(path, diags);

  std::error_code ec;
  std::ifstream in;
  if (fs::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  // is_open, not !in: a stream that was never opened has no error bits set.
  if (!in.is_open() || !in) {
    r.error(config::SourceMark{path, 0, 0}, "", "cannot open cage file");
    return out;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(buffer.str());
  } catch (const YAML::Exception& e) {
    // The exception's own mark and bare message: its what() repeats the place in other words.
    config::SourceMark m{path, 0, 0};
    if (!e.mark.is_null() && e.mark.line >= 0) {
      m.line = e.mark.line + 1;
      m.column = e.mark.column >= 0 ? e.mark.column + 1 : 0;
    }
    r.error(m, "", "YAML syntax error: " + e.msg);
    return out;
  }
  if (!root.IsDefined() || root.IsNull()) {
    r.error(config::SourceMark{path, 0, 0}, "", "cage file is empty; expected a map with units and cages");
    return out;
  }

  const std::size_t before = r.problems();
  FileTop top;
  top_schema().load(root, top, path, "", diags);
  if (!root.IsMap()) return out;
  // A rejected unit keeps the default, so that the lengths are still checked for their form.
  r.set_units(io::micrometres_per(top.units) ? top.units : "mm");

  const YAML::Node list = top.cages;
  if (!child(root, "cages").IsDefined()) return out;  // reported as a missing required key
  if (!list.IsSequence()) {
    r.error(list, "", "cages = " + config::show_node(list) + ", expected a list of cages");
    return out;
  }
  if (list.size() == 0) {
    r.error(list, "", "cages = [], expected at least one cage");
    return out;
  }

  std::vector<Cage> cages;
  std::vector<CageSource> sources;
  std::map<std::string, std::size_t> index_of_name;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string peeked = peek_name(entry);
    const std::string entry_path = "cages[" + std::to_string(i) + "]" + (peeked.empty() ? "" : " (" + peeked + ")");
    Cage cage;
    if (!read_cage(r, entry, entry_path, cage)) continue;
    if (const auto [it, inserted] = index_of_name.emplace(cage.label, i); !inserted) {
      r.error(child(entry, "name"), entry_path,
              "name = " + config::show_node(child(entry, "name")) + ", already used by cages[" +
                  std::to_string(it->second) + "]");
      continue;
    }
    cages.push_back(std::move(cage));
    sources.push_back(CageSource{i, entry, entry_path});
  }
  out = make_design_cages(design, std::move(cages));

  for (const CageProblem& p : validate_cages(out)) {
    // Entries with bad boxes or names were not kept, so only overlaps can be left to report;
    // anything else would be a reader bug and is reported plainly rather than lost.
    if (p.kind == CageProblem::Kind::Overlap) {
      const CageSource& later = sources.at(p.cage.value);
      const CageSource& earlier = sources.at(p.other.value);
      r.error(later.entry, later.path,
              "overlaps " + cage_ref(earlier, out.cage(p.other)) + " in " + format_mm(p.region) +
                  " mm; cages may touch but not overlap");
    } else {
      r.error(list, "", p.message);
    }
  }

  // The checks below are about the design as a whole and mean little while entries are missing.
  if (r.problems() != before) return out;
  if (options.require_connected) {
    const auto pieces = contact_pieces(out);
    if (pieces.size() > 1) {
      std::string listed;
      for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (i > 0) listed += (i + 1 == pieces.size()) ? " and " : ", ";
        listed += join_piece(out, pieces[i]);
      }
      r.error(key_node(root, "cages"), "",
              "cages: the boxes form " + std::to_string(pieces.size()) + " separate pieces, " + listed +
                  "; every cage must be joined to the others by face contacts (option require_connected)");
    }
  }
  if (child(root, "contacts").IsDefined()) check_contacts(r, top.contacts, key_node(root, "contacts"), out);
  return out;
}

const config::Schema<YamlCageFitter::Options>& YamlCageFitter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("cage_fitters.yaml options");
    s.field("require_connected", &Options::require_connected,
            "all cages of a design must form one piece through face contacts");
    return s;
  }();
  return schema;
}

YamlCageFitter::YamlCageFitter(Options options) : options_(options) {}

std::vector<std::string> YamlCageFitter::needs() const { return {pipeline::kDesignsArtifact}; }

std::vector<std::string> YamlCageFitter::provides() const { return {CageSet::kArtifact}; }

void YamlCageFitter::validate(const pipeline::ValidationContext& check) const {
  // A file listed by several designs is read once: its problems are the same each time.
  std::set<std::string> read;
  for (const config::DesignInput& d : check.config.designs) {
    if (d.source_key == "mesh") {
      check.diags.error(d.source_mark.known() ? d.source_mark : d.mark, check.path, mesh_message(d));
      continue;
    }
    // A design without a readable file was already reported by the experiment loader.
    std::error_code ec;
    if (d.source_key != "cages" || d.source.empty() || !fs::is_regular_file(d.source, ec)) continue;
    if (!read.insert(d.source).second) continue;
    read_cage_file(d.source, d.name, options_, check.diags);
  }
}

void YamlCageFitter::run(pipeline::Context& ctx) {
  // Read again rather than trust validate: the stage may be run without a fresh build, and the
  // files may have changed since.
  config::Diagnostics diags;
  CageSet set;
  for (const config::DesignInput& d : ctx.config().designs) {
    if (d.source_key != "cages") {
      diags.error(d.source_mark.known() ? d.source_mark : d.mark, "cage_fitters.yaml", mesh_message(d));
      continue;
    }
    const std::size_t before = diags.size();
    DesignCages design = read_cage_file(d.source, d.name, options_, diags);
    if (diags.size() == before) {
      ctx.info("cage_fitters.yaml: " + d.name + ": " + std::to_string(design.cages.size()) + " cages, " +
               std::to_string(design.contacts.size()) + " contacts");
    }
    set.designs.push_back(std::move(design));
  }
  diags.throw_if_any();
  ctx.put_value(std::move(set));
}

}  // namespace rif::plugins::cage_fitters

namespace rif::plugins {

void register_cage_fitters_yaml(Registry& registry) {
  registry.add_plugin<cage_fitters::YamlCageFitter>(PluginKind::CageFitter, "yaml",
                                                    "designs given directly as cages (boxes) in YAML files");
}

}  // namespace rif::plugins
