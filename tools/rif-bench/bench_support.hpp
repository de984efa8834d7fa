#pragma once
// What the benchmarks share: the registry of every built-in plugin, and the paper's seven
// experiments (Table 1) with the figures they are held against.

#include <stdexcept>
#include <string>
#include <vector>

#include "rif/io/stats_table.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::bench {

// Every built-in plugin, registered once per process.
inline const Registry& registry() { return plugins::builtin_registry(); }

// One experiment of Table 1 as the benchmarks run it.
struct PaperExperiment {
  const char* config;                     // configs/<config>.yaml
  std::vector<const char*> designs;       // its designs, in the config's order
  std::vector<std::string> together;      // designs standing at once (the decomposer's `together`)

  // The paper's figures it is held against (#C, T-co-D, T-co-C): rif::io::paper_table1, the
  // table stats.md prints too.
  const io::PaperExperiment& table1() const {
    const io::PaperExperiment* row = io::find_paper_experiment(config);
    if (row == nullptr) throw std::logic_error(std::string("rif-bench: ") + config + " is not in Table 1");
    return *row;
  }
};

// The seven, in Table 1's order as the benchmarks number them (0 to 6).
inline const std::vector<PaperExperiment>& paper_experiments() {
  static const std::vector<PaperExperiment> list = {
      {"step_ladder_chair", {"step_ladder", "chair"}, {}},
      {"bookshelves", {"bookshelf_1", "bookshelf_2", "bookshelf_3", "bookshelf_4"}, {}},
      {"bed_cot_desk", {"bed", "cot", "desk"}, {}},
      {"ladder_stool_hand_truck", {"ladder", "stool", "hand_truck"}, {}},
      {"bookshelf_table_chairs", {"bookshelf", "table", "chair_1", "chair_2"}, {"table chair_1 chair_2"}},
      {"office_boxes", {"office_box_1", "office_box_2", "office_box_3"}, {}},
      {"shoe_rack_laundry_box", {"shoe_rack", "laundry_box"}, {}},
  };
  return list;
}

}  // namespace rif::bench
