// The paper's furniture designs shipped in configs/designs/: every spec has a current, watertight
// OBJ whose volume is the boards' total, the designs of each experiment share boards so that the
// paper's number of common parts (Table 1, #C) is reachable, and rif-make-designs refuses bad specs.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kDesigns = {
    "step_ladder", "chair",        "bookshelf_1",  "bookshelf_2",  "bookshelf_3", "bookshelf_4", "bed",
    "cot",         "desk",         "ladder",       "stool",        "hand_truck",  "bookshelf",   "table",
    "chair_1",     "chair_2",      "office_box_1", "office_box_2", "office_box_3", "shoe_rack",  "laundry_box"};

std::string spec_path(const std::string& name) { return rif::test::source_path("configs/designs/specs/" + name + ".yaml"); }
std::string obj_path(const std::string& name) { return rif::test::source_path("configs/designs/" + name + ".obj"); }
std::string tool_path() { return rif::test::binary_dir() + "/tools/designs/rif-make-designs"; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ----- a tiny OBJ reader and mesh checks -------------------------------------------------------

struct Obj {
  std::string object;
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> faces;  // 0-based
  std::string error;                      // empty when parsed
};

Obj read_obj(const std::string& path) {
  Obj obj;
  std::ifstream in(path);
  if (!in) {
    obj.error = "cannot open " + path;
    return obj;
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream s(line);
    std::string tag;
    if (!(s >> tag) || tag[0] == '#') continue;
    if (tag == "o") {
      s >> obj.object;
    } else if (tag == "v") {
      std::array<double, 3> v{};
      if (!(s >> v[0] >> v[1] >> v[2])) obj.error = "line " + std::to_string(number) + ": bad vertex";
      obj.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> ids;
      std::string item;
      while (s >> item) ids.push_back(std::stoi(item.substr(0, item.find('/'))) - 1);
      if (ids.size() != 3) {
        obj.error = "line " + std::to_string(number) + ": not a triangle";
        continue;
      }
      obj.faces.push_back({ids[0], ids[1], ids[2]});
    }
  }
  for (const auto& f : obj.faces) {
    for (int i : f) {
      if (i < 0 || i >= static_cast<int>(obj.vertices.size())) obj.error = "face index out of range";
    }
  }
  return obj;
}

/// Every directed edge once and its reverse once: closed, manifold edges, consistently oriented.
std::string edge_problem(const Obj& obj) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : obj.faces) {
    for (int k = 0; k < 3; ++k) ++directed[{f[static_cast<std::size_t>(k)], f[static_cast<std::size_t>((k + 1) % 3)]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " used " + std::to_string(count) + " times in one direction";
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end()) return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " has no opposite (open or inconsistently oriented)";
  }
  return "";
}

int components(const Obj& obj) {
  std::vector<int> parent(obj.faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) { return parent[static_cast<std::size_t>(i)] == i ? i : parent[static_cast<std::size_t>(i)] = find(parent[static_cast<std::size_t>(i)]); };
  std::map<std::pair<int, int>, int> first_face;
  for (std::size_t i = 0; i < obj.faces.size(); ++i) {
    const auto& f = obj.faces[i];
    for (int k = 0; k < 3; ++k) {
      int a = f[static_cast<std::size_t>(k)], b = f[static_cast<std::size_t>((k + 1) % 3)];
      if (a > b) std::swap(a, b);
      auto [it, inserted] = first_face.emplace(std::make_pair(a, b), static_cast<int>(i));
      if (!inserted) parent[static_cast<std::size_t>(find(static_cast<int>(i)))] = find(it->second);
    }
  }
  std::set<int> roots;
  for (std::size_t i = 0; i < obj.faces.size(); ++i) roots.insert(find(static_cast<int>(i)));
  return static_cast<int>(roots.size());
}

double signed_volume(const Obj& obj) {
  double six = 0;
  for (const auto& f : obj.faces) {
    const auto& a = obj.vertices[static_cast<std::size_t>(f[0])];
    const auto& b = obj.vertices[static_cast<std::size_t>(f[1])];
    const auto& c = obj.vertices[static_cast<std::size_t>(f[2])];
    six += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return six / 6;
}

// ----- the specs ------------------------------------------------------------------------------

struct Board {
  std::string name;
  std::array<double, 3> lo{}, hi{};
  double radius = 0;
  int axis = 2;
  std::array<double, 3> size() const { return {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}; }
};

struct Design {
  std::string name;
  std::vector<Board> boards;
  std::vector<Board> features;
};

Board read_board(const YAML::Node& node) {
  Board b;
  b.name = node["name"].as<std::string>();
  for (std::size_t k = 0; k < 3; ++k) {
    b.lo[k] = node["box"][0][k].as<double>();
    b.hi[k] = node["box"][1][k].as<double>();
  }
  if (node["round"]) {
    b.radius = node["round"]["radius"].as<double>();
    b.axis = node["round"]["axis"].as<std::string>()[0] - 'x';
  }
  return b;
}

Design read_design(const std::string& name) {
  const YAML::Node root = YAML::LoadFile(spec_path(name));
  Design d;
  d.name = root["name"].as<std::string>();
  for (const auto& n : root["boards"]) d.boards.push_back(read_board(n));
  if (root["features"]) {
    for (const auto& n : root["features"]) d.features.push_back(read_board(n));
  }
  return d;
}

/// Sum of the boards' and features' volumes, less the rounded edges (analytic quarter circles).
double expected_volume(const Design& d) {
  double total = 0;
  for (const auto* list : {&d.boards, &d.features}) {
    for (const auto& b : *list) {
      const auto s = b.size();
      double v = s[0] * s[1] * s[2];
      if (b.radius > 0) v -= 4 * (1 - std::numbers::pi / 4) * b.radius * b.radius * s[static_cast<std::size_t>(b.axis)];
      total += v;
    }
  }
  return total;
}

// ----- shipped meshes ---------------------------------------------------------------------------

class ShippedDesign : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedDesign, ObjIsOneClosedComponentWithTheBoardsVolume) {
  const std::string name = GetParam();
  ASSERT_TRUE(fs::exists(spec_path(name))) << spec_path(name);
  const Design design = read_design(name);
  EXPECT_EQ(design.name, name);
  const Obj obj = read_obj(obj_path(name));
  ASSERT_EQ(obj.error, "") << obj_path(name);
  EXPECT_EQ(obj.object, name);
  ASSERT_GE(obj.faces.size(), 12u);
  EXPECT_LE(obj.faces.size(), 3000u) << "keep the designs light";
  EXPECT_EQ(edge_problem(obj), "");
  EXPECT_EQ(components(obj), 1);
  const double volume = signed_volume(obj);
  const double expected = expected_volume(design);
  EXPECT_GT(volume, 0) << "faces must point outwards";
  EXPECT_NEAR(volume, expected, 0.005 * expected);

  // The mesh spans exactly the boards, standing on the floor.
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& v : obj.vertices) {
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
  }
  std::array<double, 3> blo{1e300, 1e300, 1e300}, bhi{-1e300, -1e300, -1e300};
  for (const auto* list : {&design.boards, &design.features}) {
    for (const auto& b : *list) {
      for (std::size_t k = 0; k < 3; ++k) {
        blo[k] = std::min(blo[k], b.lo[k]);
        bhi[k] = std::max(bhi[k], b.hi[k]);
      }
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(lo[k], blo[k]);
    EXPECT_DOUBLE_EQ(hi[k], bhi[k]);
  }
  EXPECT_EQ(lo[2], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Designs, ShippedDesign, ::testing::ValuesIn(kDesigns),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(Designs, EverySpecIsListedAndHasAMesh) {
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(rif::test::source_path("configs/designs/specs"))) {
    if (entry.path().extension() == ".yaml") found.insert(entry.path().stem().string());
  }
  EXPECT_EQ(found, std::set<std::string>(kDesigns.begin(), kDesigns.end()));
}

// ----- co-decomposability: the paper's #C is reachable -----------------------------------------

/// Paper Eq. 1: volume of intersection over union of two centred boxes, best axis permutation.
double similarity(std::array<double, 3> a, std::array<double, 3> b) {
  std::sort(b.begin(), b.end());
  double best = 0;
  do {
    const double inter = std::min(a[0], b[0]) * std::min(a[1], b[1]) * std::min(a[2], b[2]);
    best = std::max(best, inter / (a[0] * a[1] * a[2] + b[0] * b[1] * b[2] - inter));
  } while (std::next_permutation(b.begin(), b.end()));
  return best;
}

/// Common parts needed when the designs are matched in this order: each design's boards are
/// matched (maximum bipartite matching, similarity >= 0.8, i.e. at most ~20% resizing) to the
/// parts so far; unmatched boards become new parts.
int common_parts(const std::vector<const Design*>& order) {
  std::vector<std::array<double, 3>> parts;
  for (const Design* d : order) {
    const std::size_t n = d->boards.size();
    std::vector<int> owner(parts.size(), -1);
    std::function<bool(std::size_t, std::vector<char>&)> augment = [&](std::size_t i, std::vector<char>& seen) {
      for (std::size_t j = 0; j < parts.size(); ++j) {
        if (seen[j] || similarity(d->boards[i].size(), parts[j]) < 0.8 - 1e-12) continue;
        seen[j] = 1;
        if (owner[j] < 0 || augment(static_cast<std::size_t>(owner[j]), seen)) {
          owner[j] = static_cast<int>(i);
          return true;
        }
      }
      return false;
    };
    std::vector<char> matched(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<char> seen(parts.size(), 0);
      augment(i, seen);
    }
    for (int o : owner) {
      if (o >= 0) matched[static_cast<std::size_t>(o)] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!matched[i]) parts.push_back(d->boards[i].size());
    }
  }
  return static_cast<int>(parts.size());
}

struct Experiment {
  std::vector<std::string> designs;
  int common;  // paper Table 1, #C
};

TEST(Designs, ExperimentsReachThePapersCommonPartCounts) {
  const std::vector<Experiment> experiments = {
      {{"step_ladder", "chair"}, 9},
      {{"bookshelf_1", "bookshelf_2", "bookshelf_3", "bookshelf_4"}, 8},
      {{"bed", "cot", "desk"}, 11},
      {{"ladder", "stool", "hand_truck"}, 11},
      {{"bookshelf", "table", "chair_1", "chair_2"}, 16},
      {{"office_box_1", "office_box_2", "office_box_3"}, 11},
      {{"shoe_rack", "laundry_box"}, 10},
  };
  for (const auto& e : experiments) {
    std::vector<Design> designs;
    for (const auto& name : e.designs) designs.push_back(read_design(name));
    std::vector<std::size_t> index(designs.size());
    std::iota(index.begin(), index.end(), 0);
    int best = 1 << 30;
    do {
      std::vector<const Design*> order;
      for (std::size_t i : index) order.push_back(&designs[i]);
      best = std::min(best, common_parts(order));
    } while (std::next_permutation(index.begin(), index.end()));
    EXPECT_EQ(best, e.common) << e.designs.front() << " ...";

    // Most boards of each design have a counterpart in another design of the experiment.
    for (const auto& d : designs) {
      int with = 0;
      for (const auto& b : d.boards) {
        bool found = false;
        for (const auto& other : designs) {
          if (&other == &d) continue;
          for (const auto& c : other.boards) found = found || similarity(b.size(), c.size()) >= 0.8 - 1e-12;
        }
        with += found ? 1 : 0;
      }
      EXPECT_GE(2 * with, static_cast<int>(d.boards.size())) << d.name << ": " << with << " of " << d.boards.size();
    }
  }
}

// ----- the tool ---------------------------------------------------------------------------------

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(DesignsTool, RegeneratesTheShippedMeshes) {
  if (!fs::exists(tool_path())) GTEST_SKIP() << "rif-make-designs not built: " << tool_path();
  const std::string out = rif::test::scratch_dir("designs");
  std::string command = "'" + tool_path() + "'";
  for (const auto& name : kDesigns) command += " '" + spec_path(name) + "'";
  command += " -o '" + out + "' > '" + out + "/log.txt' 2>&1";
  ASSERT_EQ(run(command), 0) << read_text(out + "/log.txt");
  for (const auto& name : kDesigns) {
    SCOPED_TRACE(name);
    const Obj fresh = read_obj(out + "/" + name + ".obj");
    const Obj shipped = read_obj(obj_path(name));
    ASSERT_EQ(fresh.error, "");
    EXPECT_NEAR(signed_volume(fresh), signed_volume(shipped), 1e-9 * std::abs(signed_volume(shipped)));
    EXPECT_EQ(fresh.vertices.size(), shipped.vertices.size());
    EXPECT_EQ(fresh.faces.size(), shipped.faces.size());
    // Deterministic: the shipped file is exactly what the tool writes (regenerate after editing a spec).
    EXPECT_TRUE(read_text(out + "/" + name + ".obj") == read_text(obj_path(name)))
        << "configs/designs/" << name << ".obj is stale; regenerate it (see configs/designs/README.md)";
  }
}

struct BadSpec {
  std::string file;
  std::string text;
  std::string expected;  // in the message, after "file:line:col: "
};

TEST(DesignsTool, RefusesBadSpecsWithLocatedMessages) {
  if (!fs::exists(tool_path())) GTEST_SKIP() << "rif-make-designs not built: " << tool_path();
  const std::vector<BadSpec> cases = {
      {"overlap.yaml",
       "name: overlap\nunits: mm\nboards:\n  - { name: a, box: [[0, 0, 0], [100, 100, 20]] }\n"
       "  - { name: b, box: [[50, 0, 10], [150, 100, 30]] }\n",
       ":5:5: boards[1] (b): overlaps boards[0] (a) with positive volume"},
      {"edge.yaml",
       "name: edge\nunits: mm\nboards:\n  - { name: a, box: [[0, 0, 0], [100, 100, 20]] }\n"
       "  - { name: b, box: [[100, 0, 20], [200, 100, 40]] }\n  - { name: c, box: [[0, 100, 0], [200, 120, 40]] }\n",
       ":5:5: boards[1] (b): touches boards[0] (a) only along an edge"},
      {"apart.yaml",
       "name: apart\nunits: mm\nboards:\n  - { name: a, box: [[0, 0, 0], [100, 100, 20]] }\n"
       "  - { name: b, box: [[0, 0, 20], [100, 100, 40]] }\n  - { name: c, box: [[300, 0, 0], [400, 100, 20]] }\n",
       ":6:5: boards[2] (c): the design is not one piece"},
      {"unknown.yaml",
       "name: unknown\nunits: mm\nboards:\n  - { name: a, box: [[0, 0, 0], [100, 100, 20]], colour: red }\n",
       ":4:50: boards[0] (a).colour: unknown key 'colour'"},
      {"rounded.yaml",
       "name: rounded\nunits: mm\nboards:\n"
       "  - { name: top, box: [[0, 0, 700], [900, 600, 720]], round: { radius: 20, axis: z } }\n"
       "  - { name: leg, box: [[0, 0, 0], [40, 40, 700]] }\n",
       ":5:5: boards[1] (leg): touches the rounded edges of 'top'"},
  };
  const std::string dir = rif::test::scratch_dir("designs-bad");
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = dir + "/" + c.file;
    std::ofstream(path) << c.text;
    const std::string log = dir + "/" + c.file + ".log";
    EXPECT_EQ(run("'" + tool_path() + "' '" + path + "' -o '" + dir + "/out' > '" + log + "' 2>&1"), 2);
    const std::string text = read_text(log);
    EXPECT_NE(text.find(path + c.expected), std::string::npos) << text;
  }
  // Nothing is written for a bad spec.
  EXPECT_FALSE(fs::exists(dir + "/out/overlap.obj"));
}

TEST(DesignsTool, AcceptsEdgeContactsThatOtherBoardsFillIn) {
  if (!fs::exists(tool_path())) GTEST_SKIP() << "rif-make-designs not built: " << tool_path();
  const std::string dir = rif::test::scratch_dir("designs-step");
  // b touches a only along an edge, but c fills the corner: the union is an L, manifold.
  std::ofstream(dir + "/step.yaml") << "name: step\nunits: mm\nboards:\n"
                                       "  - { name: a, box: [[0, 0, 0], [100, 100, 20]] }\n"
                                       "  - { name: b, box: [[100, 0, 20], [200, 100, 40]] }\n"
                                       "  - { name: c, box: [[100, 0, 0], [200, 100, 20]] }\n";
  ASSERT_EQ(run("'" + tool_path() + "' '" + dir + "/step.yaml' -o '" + dir + "' > /dev/null 2>&1"), 0);
  const Obj obj = read_obj(dir + "/step.obj");
  ASSERT_EQ(obj.error, "");
  EXPECT_EQ(edge_problem(obj), "");
  EXPECT_NEAR(signed_volume(obj), 600000.0, 1e-6);
}

}  // namespace
