#pragma once
/// @file The statistics of a run beside the paper's Table 1 ("Statistics of results produced
/// by our method"), as Markdown: per design #P (parts = cages), #J (joints), #K (keys); for the
/// set #C (common parts), #H (half joints), T-co-D (seconds in the decomposers.* stage) and
/// T-co-C (seconds in the interlocking.* stage). For the seven experiments of the paper the
/// paper's figures are shown side by side.
///
/// ```cpp
/// const rif::pipeline::ExperimentRun run = rif::pipeline::run_experiment(path, {}, registry, options);
/// std::cout << rif::io::stats_markdown(run.context->get<rif::JointPlan>(), run.timings, "step_ladder_chair");
/// ```

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rif/model/joint_plan.hpp"
#include "rif/pipeline/pipeline.hpp"

namespace rif::io {

/// One design row of the paper's Table 1.
struct PaperDesignRow {
  /// The design's name in configs/ (e.g. "step_ladder").
  std::string design;
  /// #P: parts.
  int parts = 0;
  /// #J: joints.
  int joints = 0;
  /// #K: keys.
  int keys = 0;
};

/// One experiment (a group of rows) of the paper's Table 1.
struct PaperExperiment {
  /// The experiment's name in configs/ (e.g. "step_ladder_chair").
  std::string name;
  /// The paper's figure numbers for it.
  std::string figures;
  /// Its designs, in the paper's order.
  std::vector<PaperDesignRow> designs;
  /// #C: common parts. The printed table garbles this column for STEP LADDER - CHAIR and SHOE
  /// RACK - LAUNDRY BOX; the values here are 9 (from the text, Fig. 3) and 10.
  int common_parts = 0;
  /// #H: half joints.
  int half_joints = 0;
  /// T-co-D in seconds (3.4 GHz CPU, 8 GB).
  double decomposition_seconds = 0;
  /// T-co-C in seconds.
  double construction_seconds = 0;
};

/// The seven experiments of Table 1, in the paper's order.
const std::vector<PaperExperiment>& paper_table1();

/// The paper's experiment called `name` ("ladder_stool_truck" is also accepted for
/// "ladder_stool_hand_truck"); failing that, the one whose design names are exactly
/// `designs` (in any order); nullptr when neither matches.
const PaperExperiment* find_paper_experiment(std::string_view name, const std::vector<std::string>& designs = {});

/// The statistics table of `plan` as Markdown (see the file comment): a heading naming
/// `experiment_name`, one row per design (with the paper's #P #J #K where the experiment and
/// design are known), and a table of the totals and times (ours and the paper's). Times are
/// the sums of the `timings` whose type starts with "decomposers." and "interlocking."; a
/// time with no such stage is shown as "-".
std::string stats_markdown(const JointPlan& plan, const std::vector<pipeline::StageTiming>& timings,
                           const std::string& experiment_name);

/// A "Pictures" section for stats.md showing, per design of `plan`, the pictures an
/// exporters.pictures stage wrote below `out_dir` (designs/<name>/assembled.png, exploded.png;
/// links relative to out_dir); empty when there are none.
std::string pictures_markdown(const JointPlan& plan, const std::string& out_dir);

}  // namespace rif::io
