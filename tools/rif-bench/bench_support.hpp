#pragma once
// What the benchmarks share: the registry of every built-in plugin, and the paper's seven
// experiments (Table 1) with the figures they are held against.

#include <string>
#include <vector>

#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::bench {

// Every built-in plugin, registered once per process.
inline const Registry& registry() {
  static const Registry r = [] {
    Registry reg;
    plugins::register_all(reg);
    return reg;
  }();
  return r;
}

// One experiment of Table 1.
struct PaperExperiment {
  const char* config;                     // configs/<config>.yaml
  std::vector<const char*> designs;       // its designs, in the config's order
  std::vector<std::string> together;      // designs standing at once (the decomposer's `together`)
  int common_parts;                       // #C
  double co_decomposition_seconds;        // T-co-D
  double co_construction_seconds;         // T-co-C
};

// The seven, in Table 1's order as the benchmarks number them (0 to 6).
inline const std::vector<PaperExperiment>& paper_experiments() {
  static const std::vector<PaperExperiment> list = {
      {"step_ladder_chair", {"step_ladder", "chair"}, {}, 9, 0.4, 0.7},
      {"bookshelves", {"bookshelf_1", "bookshelf_2", "bookshelf_3", "bookshelf_4"}, {}, 8, 2.7, 1.1},
      {"bed_cot_desk", {"bed", "cot", "desk"}, {}, 11, 0.6, 0.5},
      {"ladder_stool_hand_truck", {"ladder", "stool", "hand_truck"}, {}, 11, 24.8, 35.6},
      {"bookshelf_table_chairs", {"bookshelf", "table", "chair_1", "chair_2"}, {"table chair_1 chair_2"}, 16, 275.0, 493.8},
      {"office_boxes", {"office_box_1", "office_box_2", "office_box_3"}, {}, 11, 38.0, 272.2},
      {"shoe_rack_laundry_box", {"shoe_rack", "laundry_box"}, {}, 10, 0.5, 2.3},
  };
  return list;
}

}  // namespace rif::bench
