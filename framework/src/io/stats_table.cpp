#include "rif/io/stats_table.hpp"

#include <algorithm>
#include <filesystem>
#include <cstdio>

namespace rif::io {

namespace {

std::string seconds_text(double s, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, s);
  return buffer;
}

// Sum of the stages of one kind; nullopt when the run had none (a time of 0 would claim the
// stage ran and took no time).
std::optional<double> kind_seconds(const std::vector<pipeline::StageTiming>& timings, std::string_view kind) {
  std::optional<double> sum;
  for (const pipeline::StageTiming& t : timings) {
    if (t.type.size() > kind.size() && t.type.compare(0, kind.size(), kind) == 0 && t.type[kind.size()] == '.')
      sum = sum.value_or(0.0) + t.seconds;
  }
  return sum;
}

}  // namespace

const std::vector<PaperExperiment>& paper_table1() {
  // Table 1 of the paper, row by row. The #C cells of STEP LADDER - CHAIR and SHOE RACK -
  // LAUNDRY BOX are misprinted in the table; 9 and 10 are the counts the text and figures give.
  static const std::vector<PaperExperiment> table = {
      {"ladder_stool_hand_truck", "1, 4", {{"ladder", 9, 14, 2}, {"stool", 11, 16, 3}, {"hand_truck", 10, 14, 2}}, 11, 50,
       24.8, 35.6},
      {"step_ladder_chair", "3, 4, 6, 8, 9", {{"step_ladder", 9, 14, 2}, {"chair", 8, 17, 2}}, 9, 46, 0.4, 0.7},
      {"bookshelves",
       "11, 17",
       {{"bookshelf_1", 8, 12, 2}, {"bookshelf_2", 8, 12, 2}, {"bookshelf_3", 8, 12, 2}, {"bookshelf_4", 8, 12, 2}},
       8,
       27,
       2.7,
       1.1},
      {"bed_cot_desk", "13a", {{"bed", 8, 13, 1}, {"cot", 5, 8, 1}, {"desk", 6, 8, 1}}, 11, 44, 0.6, 0.5},
      {"bookshelf_table_chairs",
       "13b",
       {{"bookshelf", 15, 22, 1}, {"table", 6, 9, 1}, {"chair_1", 5, 8, 1}, {"chair_2", 5, 8, 1}},
       16,
       70,
       275.0,
       493.8},
      {"office_boxes",
       "16, 18",
       {{"office_box_1", 9, 19, 1}, {"office_box_2", 10, 21, 1}, {"office_box_3", 10, 20, 1}},
       11,
       64,
       38.0,
       272.2},
      {"shoe_rack_laundry_box", "19", {{"shoe_rack", 9, 16, 2}, {"laundry_box", 9, 16, 2}}, 10, 60, 0.5, 2.3},
  };
  return table;
}

const PaperExperiment* find_paper_experiment(std::string_view name, const std::vector<std::string>& designs) {
  const std::string_view wanted = name == "ladder_stool_truck" ? std::string_view("ladder_stool_hand_truck") : name;
  for (const PaperExperiment& e : paper_table1())
    if (e.name == wanted) return &e;
  if (designs.empty()) return nullptr;
  // An experiment file renamed by the user still compares when it holds the same designs.
  std::vector<std::string> have = designs;
  std::sort(have.begin(), have.end());
  for (const PaperExperiment& e : paper_table1()) {
    std::vector<std::string> theirs;
    for (const PaperDesignRow& r : e.designs) theirs.push_back(r.design);
    std::sort(theirs.begin(), theirs.end());
    if (theirs == have) return &e;
  }
  return nullptr;
}

namespace {

// The paper's figures for its tiled results (section 7): the basic box of Fig. 15 (left) and the
// ARMOIRE of Fig. 15 (right); 0 where the paper gives none.
struct PaperTiledDesign {
  const char* design;
  std::size_t parts, unique_parts, keys;
};
constexpr PaperTiledDesign kPaperTiled[] = {{"box", 0, 3, 1}, {"armoire", 65, 7, 3}};

// For a set of tileable parts (cupboards), per design: its placed parts, the unique parts they
// are instances of, and its keys, beside the paper's section 7 figures where it has them.
std::string tileable_section(const JointPlan& plan) {
  const Decomposition& d = plan.decomposition;
  if (std::none_of(d.parts.begin(), d.parts.end(), [](const DecompositionPart& p) { return p.tileable; })) return "";
  std::string out =
      "\nTileable parts (paper section 7): placed parts, the unique parts they are instances of, and keys per "
      "design; the paper's figures for its basic box (Fig. 15, left) and ARMOIRE (Fig. 15, right) beside.\n\n"
      "| design | placed | unique | #K | paper placed | paper unique | paper #K |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  const auto figure = [](std::size_t v) { return v ? std::to_string(v) : std::string("-"); };
  for (std::size_t di = 0; di < plan.designs.size() && di < d.designs.size(); ++di) {
    std::vector<bool> used(d.parts.size(), false);
    for (const DecomposedCage& c : d.designs[di].cages) used[c.part.value] = true;
    const auto unique = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
    out += "| " + plan.designs[di].design + " | " + std::to_string(d.designs[di].cages.size()) + " | " +
           std::to_string(unique) + " | " + std::to_string(plan.designs[di].keys.size()) + " |";
    const auto* paper = std::find_if(std::begin(kPaperTiled), std::end(kPaperTiled),
                                     [&](const PaperTiledDesign& p) { return plan.designs[di].design == p.design; });
    out += paper != std::end(kPaperTiled)
               ? " " + figure(paper->parts) + " | " + figure(paper->unique_parts) + " | " + figure(paper->keys) + " |\n"
               : " - | - | - |\n";
  }
  return out;
}

}  // namespace

std::string stats_markdown(const JointPlan& plan, const std::vector<pipeline::StageTiming>& timings,
                           const std::string& experiment_name) {
  std::vector<std::string> names;
  for (const DesignPlan& d : plan.designs) names.push_back(d.design);
  const PaperExperiment* paper = find_paper_experiment(experiment_name, names);

  std::string out = "# Statistics: " + experiment_name + "\n\n";
  if (paper) {
    out += "Beside the paper's Table 1 (" + paper->name + ", Fig. " + paper->figures +
           "). #P parts, #J joints, #K keys per design; #C common parts, #H half joints, T-co-D and T-co-C the "
           "seconds of co-decomposition and co-construction (the paper's on a 3.4 GHz desktop).\n\n";
    out += "| design | #P | #J | #K | paper #P | paper #J | paper #K |\n|---|---:|---:|---:|---:|---:|---:|\n";
  } else {
    out += "#P parts, #J joints, #K keys per design; #C common parts, #H half joints, T-co-D and T-co-C the seconds "
           "of co-decomposition and co-construction. (Not an experiment of the paper's Table 1.)\n\n";
    out += "| design | #P | #J | #K |\n|---|---:|---:|---:|\n";
  }
  for (const DesignPlan& d : plan.designs) {
    out += "| " + d.design + " | " + std::to_string(d.assembly.parts.size()) + " | " + std::to_string(d.joints.size()) +
           " | " + std::to_string(d.keys.size()) + " |";
    if (paper) {
      const auto row = std::find_if(paper->designs.begin(), paper->designs.end(),
                                    [&](const PaperDesignRow& r) { return r.design == d.design; });
      if (row != paper->designs.end()) {
        out += " " + std::to_string(row->parts) + " | " + std::to_string(row->joints) + " | " +
               std::to_string(row->keys) + " |";
      } else {
        out += " - | - | - |";
      }
    }
    out += "\n";
  }

  const std::optional<double> t_d = kind_seconds(timings, "decomposers");
  const std::optional<double> t_c = kind_seconds(timings, "interlocking");
  const auto ours_time = [](const std::optional<double>& t) { return t ? seconds_text(*t, 3) : std::string("-"); };
  out += paper ? "\n| | ours | paper |\n|---|---:|---:|\n" : "\n| | ours |\n|---|---:|\n";
  const auto line = [&](const std::string& what, const std::string& ours, const std::string& theirs) {
    out += "| " + what + " | " + ours + " |" + (paper ? " " + theirs + " |" : "") + "\n";
  };
  line("#C (common parts)", std::to_string(plan.decomposition.parts.size()),
       paper ? std::to_string(paper->common_parts) : "");
  line("#H (half joints)", std::to_string(plan.half_joints.size()), paper ? std::to_string(paper->half_joints) : "");
  line("T-co-D (s)", ours_time(t_d), paper ? seconds_text(paper->decomposition_seconds, 1) : "");
  line("T-co-C (s)", ours_time(t_c), paper ? seconds_text(paper->construction_seconds, 1) : "");
  // The paper's T-co-C is planning alone; ours includes judging plans by their part solids
  // (the check rif verify makes), which the paper did not do. Say how much of it that was.
  if (const std::optional<double> geometry = plan.stats.figure("geometry_seconds"); geometry && t_c) {
    const std::optional<double> tests = plan.stats.figure("geometry_tests");
    const auto n = tests ? static_cast<long long>(*tests) : 0;
    const std::string count = tests ? " (" + std::to_string(n) + (n == 1 ? " plan)" : " plans)") : "";
    line("of which plans judged by their solids (s)" + count, seconds_text(*geometry, 3), paper ? "-" : "");
  }
  out += tileable_section(plan);
  return out;
}

std::string pictures_markdown(const JointPlan& plan, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::string out;
  for (const DesignPlan& d : plan.designs) {
    std::string row;
    for (const char* view : {"assembled", "exploded"}) {
      const std::string rel = "designs/" + d.design + "/" + view + ".png";
      if (fs::exists(fs::path(out_dir) / rel)) row += "![" + d.design + ", " + view + "](" + rel + ") ";
    }
    if (!row.empty()) out += "**" + d.design + "**\n\n" + row.substr(0, row.size() - 1) + "\n\n";
  }
  return out.empty() ? out : "\n## Pictures\n\n" + out;
}

}  // namespace rif::io
