// rif's voxel analysis against an independent reference: tools/reference/puz_check.py, written in
// Python from the definitions of DESIGN.md section 4 and sharing no code with the C++. For every
// fixture puzzle and a few dozen random assemblies (some with empty cells, so that parts can
// shift), keys, the interlocking verdict and the disassembly status must agree; each side's
// plan is replayed by the test replayer check_voxel_plan.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "rif/analysis/disassembly.hpp"
#include "rif/analysis/interlocking.hpp"
#include "rif/analysis/synthetic.hpp"
#include "rif/io/puz.hpp"
#include "support/paths.hpp"
#include "support/voxel_reference.hpp"

namespace rif {
namespace {

namespace fs = std::filesystem;

// State bounds: the Python search is much slower per configuration, so it gets the smaller one;
// a case where either side gives up ("not_found") is counted as undecided, not compared.
constexpr std::size_t kPythonMaxStates = 4000;
constexpr std::size_t kCppMaxStates = 200000;

bool python3_on_path() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  bool found = false;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && ::access((dir + "/python3").c_str(), X_OK) == 0) found = true;
  }
  // A shim on PATH may still have no interpreter behind it.
  return found && std::system("python3 -c 'import json, sys; sys.exit(sys.version_info < (3, 6))' >/dev/null 2>&1") == 0;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs the command and returns its standard output, with its exit status in `status`.
std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return out;
  }
  char buffer[4096];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, got);
  status = ::pclose(pipe);
  return out;
}

// A random assembly, written as .puz. A third are large full grids (interior parts cannot move:
// non-keys, so that interlocking can fail), a third small full grids, and a third small grids
// with about a fifth of the cells emptied (each part keeping at least one), which gives slack:
// partial moves, multi-step disassemblies; some of those are then closed in a box.
std::string write_random(const std::string& dir, std::uint64_t seed) {
  const int kind = static_cast<int>(seed % 3);
  int nx = 3, ny = 3, nz = 3, parts = 3 + static_cast<int>(seed * 7 % 4);  // 3..6
  if (kind == 0) {
    nx = 4, ny = 4, nz = 4;
    parts = 9 + static_cast<int>(seed * 5 % 5);  // 9..13
  } else if (kind == 1) {
    nx = 3 + static_cast<int>(seed / 3 % 2);
    parts = 4 + static_cast<int>(seed * 7 % 6);  // 4..9
  }
  const VoxelAssembly full = synthetic::random_voxel_assembly(nx, ny, nz, parts, seed);
  VoxelAssembly v = full;
  if (kind == 2) {
    std::mt19937_64 rng(seed * 977);
    std::vector<int> labels;
    std::vector<int> left;  // cells each part still has
    for (const auto& cells : full.cells()) left.push_back(static_cast<int>(cells.size()));
    for (int z = 0; z < nz; ++z) {
      for (int y = 0; y < ny; ++y) {
        for (int x = 0; x < nx; ++x) {
          const int p = full.at(x, y, z);
          int label = std::stoi(full.name(static_cast<std::size_t>(p)));
          if (left[static_cast<std::size_t>(p)] > 1 && rng() % 5 == 0) {
            --left[static_cast<std::size_t>(p)];
            label = 0;
          }
          labels.push_back(label);
        }
      }
    }
    if (seed % 6 == 5) {
      // Closed in a hollow box (one more part): the inside may shuffle but never get out, so the
      // planners must search every configuration of the inside to prove the deadlock.
      const int wx = nx + 2, wy = ny + 2, wz = nz + 2;
      std::vector<int> wrapped(static_cast<std::size_t>(wx * wy * wz), parts + 1);
      for (int z = 0; z < nz; ++z) {
        for (int y = 0; y < ny; ++y) {
          for (int x = 0; x < nx; ++x) {
            wrapped[static_cast<std::size_t>((x + 1) + wx * ((y + 1) + wy * (z + 1)))] =
                labels[static_cast<std::size_t>(x + nx * (y + ny * z))];
          }
        }
      }
      nx = wx, ny = wy, nz = wz;
      labels = std::move(wrapped);
    }
    v = VoxelAssembly::from_labels(nx, ny, nz, labels);
  }
  const std::string path = dir + "/random_" + std::to_string(seed) + ".puz";
  std::ofstream(path) << "# random assembly, seed " << seed << "\n" << io::format_puz(v);
  return path;
}

std::vector<DisassemblyMove> moves_from_json(const VoxelAssembly& v, const nlohmann::json& moves) {
  std::map<std::string, std::size_t> index_of;
  for (std::size_t i = 0; i < v.part_count(); ++i) index_of[v.name(i)] = i;
  std::vector<DisassemblyMove> out;
  for (const auto& m : moves) {
    DisassemblyMove move;
    for (const auto& p : m.at("parts")) move.parts.push_back(index_of.at(p.get<std::string>()));
    move.direction = parse_direction(m.at("direction").get<std::string>()).value();
    if (!m.at("distance").is_null()) move.distance = m.at("distance").get<int>();
    out.push_back(move);
  }
  return out;
}

// Moves up to and including the first removal (0 when there is none).
std::size_t level_of(const std::vector<DisassemblyMove>& moves) {
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (!moves[i].distance) return i + 1;
  }
  return 0;
}

TEST(ReferenceChecker, PythonReferenceAgreesWithAnalysis) {
  if (!python3_on_path()) GTEST_SKIP() << "python3 is not on PATH";
  const std::string script = test::source_path("tools/reference/puz_check.py");
  ASSERT_TRUE(fs::exists(script));

  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(test::source_path("tests/data/puzzles"))) {
    if (entry.path().extension() == ".puz") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  const std::size_t fixtures = files.size();
  ASSERT_GE(fixtures, 3u);
  const std::string dir = test::scratch_dir("puz-reference");
  for (std::uint64_t seed = 1; seed <= 30; ++seed) files.push_back(write_random(dir, seed));

  // One interpreter for all files: one JSON object per line, in order.
  std::string command = "python3 " + quoted(script) + " --max-states " + std::to_string(kPythonMaxStates);
  for (const std::string& f : files) command += " " + quoted(f);
  command += " 2>" + quoted(dir + "/stderr.txt");
  int status = 0;
  const std::string output = run(command, status);
  ASSERT_EQ(status, 0) << command << "\n" << output;
  std::map<std::string, nlohmann::json> reference;
  std::stringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line);
    reference[j.at("file").get<std::string>()] = j;
  }
  ASSERT_EQ(reference.size(), files.size()) << output;

  int keys_agree = 0, verdict_agree = 0, status_agree = 0, undecided = 0, python_plans = 0, same_level = 0;
  int interlocking = 0, not_interlocking = 0, disassembled = 0, deadlocked = 0;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const nlohmann::json& py = reference.at(file);
    const VoxelAssembly v = io::read_puz(file);
    ASSERT_EQ(py.at("parts").get<std::size_t>(), v.part_count());

    const BlockingGraphs g = blocking_graphs(v);
    const PartSet keys = find_keys(g);
    std::vector<std::string> key_names;
    for (std::size_t k : keys.members()) key_names.push_back(v.name(k));
    EXPECT_EQ(py.at("keys").get<std::vector<std::string>>(), key_names);
    keys_agree += py.at("keys").get<std::vector<std::string>>() == key_names;
    const bool verdict = is_interlocking(g, keys);
    EXPECT_EQ(py.at("interlocking").get<bool>(), verdict);
    verdict_agree += py.at("interlocking").get<bool>() == verdict;
    (verdict ? interlocking : not_interlocking)++;

    const DisassemblyPlan plan = plan_disassembly(v, VoxelPlanOptions{kCppMaxStates});
    const std::string cpp_status(to_string(plan.status));
    const std::string py_status = py.at("disassembly").get<std::string>();
    if (plan.status == DisassemblyStatus::Disassembled) {
      EXPECT_EQ(test::check_voxel_plan(v, plan.moves), "") << "C++ plan";
    }
    if (py_status == "disassembled") {
      // The reference's own plan must replay too: a check of the Python search itself.
      const std::vector<DisassemblyMove> moves = moves_from_json(v, py.at("moves"));
      EXPECT_EQ(test::check_voxel_plan(v, moves), "") << "Python plan " << py.at("moves").dump();
      ++python_plans;
      if (plan.status == DisassemblyStatus::Disassembled) {
        // The reference moves any group in one move, the planner its minimal groups (a union of
        // them takes several moves): its first removal cannot come sooner than the reference's.
        EXPECT_LE(py.at("level").get<std::size_t>(), level_of(plan.moves));
        same_level += py.at("level").get<std::size_t>() == level_of(plan.moves);
      }
    }
    if (py_status == "not_found" || plan.status == DisassemblyStatus::NotFound) {
      ++undecided;
      continue;
    }
    EXPECT_EQ(py_status, cpp_status);
    status_agree += py_status == cpp_status;
    (plan.status == DisassemblyStatus::Disassembled ? disassembled : deadlocked)++;
  }
  const int n = static_cast<int>(files.size());
  std::printf("%d assemblies (%zu fixtures): keys agree %d, verdict agree %d, disassembly agree %d of %d decided "
              "(%d undecided); Python plans replayed %d, same level %d\n",
              n, fixtures, keys_agree, verdict_agree, status_agree, n - undecided, undecided, python_plans, same_level);
  std::printf("verdicts: %d interlocking, %d not; disassembly: %d disassembled, %d deadlocked\n", interlocking,
              not_interlocking, disassembled, deadlocked);
  RecordProperty("keys_agree", keys_agree);
  RecordProperty("verdict_agree", verdict_agree);
  RecordProperty("disassembly_agree", status_agree);
  RecordProperty("undecided", undecided);
  // The comparison must see every kind of answer, or it proves little.
  EXPECT_GT(interlocking, 0);
  EXPECT_GT(not_interlocking, 0);
  EXPECT_GT(disassembled, 0);
  EXPECT_GT(deadlocked, 0);
  EXPECT_LE(undecided, n / 5);
}

}  // namespace
}  // namespace rif
