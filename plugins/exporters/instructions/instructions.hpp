#pragma once
/// @file `exporters.instructions`: how to put each design together, from the artifact "plan"
/// (rif::JointPlan). Written below the run's output folder:
///
/// - `instructions/<design>.md` (or `.txt`, option `format`): the assembly order, which is the
///   planned straight-line disassembly (DesignPlan::disassembly) reversed. Step 1 places the
///   part left standing when everything else has been taken away; every later step names the
///   part(s) by their assembly names ("P3", "P3#2" for a second instance of P3) with the cage
///   they fill, and the world direction to move them in (the opposite of their removal
///   direction). A group that the disassembly removes in one move is a sub-assembly: its own
///   steps (its disassembly, planned on its own, reversed) come first, then it goes in as one.
///   Keys are marked and listed by step, latest first (they normally go in last; the last one
///   locks the design).
/// - `instructions/<design>/step_<n>.png` (option `pictures`): a picture per step, rendered
///   offscreen (rif/render/pictures.hpp): the parts placed so far, the part(s) going in
///   highlighted and set back along their way in, with an arrow into place; shown in the
///   instructions below their step. Parts have their joints when an exporters.meshes stage made
///   the solids ("solids"), else they are boxes.
/// - `instructions/<design>.svg` (option `svg`): an exploded view, an isometric projection
///   (viewed from +x +y +z, z up) of each part's world box, moved away from its place along its
///   removal direction by `explode_step` times its assembly step (parts that go in later come
///   from farther), with a dashed line back to where it belongs and its name (group id
///   "part-P3-2" for P3#2). Lengths in mm
///   (`width`/`height` in mm, viewBox in mm).
///
/// ```text
/// 1. Place P1 (leg) as the base.
/// 2. Insert P2 (seat): move it along -z (down).
/// 3. Insert key P3 (back): move it along +y. The last key in locks the design.
/// ```

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// One assembly step of a design (or of a sub-assembly).
struct AssemblyStep {
  /// The parts (indices into DesignPlan::assembly.parts = cage ids) that go in at this step,
  /// increasing. For the first step, the parts that are there from the start.
  std::vector<std::size_t> parts;
  /// The world direction to move them in (the opposite of their removal direction); empty for
  /// the first step (they are simply placed).
  std::optional<Direction> direction;
  /// For a group of parts: how to build it first (empty for a single part, and for the first
  /// step's parts when they cannot be separated by straight-line moves).
  std::vector<AssemblyStep> substeps;
  /// True when the parts of the first step could not be separated (the disassembly got stuck):
  /// they must be put together by other means.
  bool stuck = false;
  /// True when one of the parts is a key of the design.
  bool key = false;
};

/// The assembly order of `design`: its disassembly reversed, with group moves expanded into
/// sub-assemblies (see the file comment). Every part of the design appears in exactly one step
/// at the top level (in a group step through its substeps too).
std::vector<AssemblyStep> assembly_steps(const DesignPlan& design);

/// Gives the link (relative to the instructions file) of the picture of one step, or "" for
/// none: called with the step's number ("3", "5.1"), the step, and the parts its group's earlier
/// steps placed.
using StepPicture = std::function<std::string(const std::string& number, const AssemblyStep& step,
                                              const std::vector<std::size_t>& placed)>;

/// The instructions text for one design (`markdown`: Markdown, else plain text).
/// `labels` names each cage (DecomposedCage::label, by cage id; may be empty). Each step shows
/// the picture `picture` links to, when given.
std::string instructions_text(const DesignPlan& design, const std::vector<std::string>& labels, bool markdown,
                              const StepPicture& picture = {});

/// The exploded view of one design as SVG; `step` is the displacement per assembly step in
/// units (0: a tenth of the design's largest extent).
std::string exploded_svg(const DesignPlan& design, Length step);

/// The stage `exporters.instructions` (see the file comment). Needs "plan".
class InstructionsExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// "md" (Markdown) or "txt" (plain text).
    std::string format = "md";
    /// Also write the exploded view `instructions/<design>.svg`.
    bool svg = true;
    /// Displacement per assembly step in the exploded view, mm; 0 picks a tenth of the
    /// design's largest extent.
    double explode_step = 0.0;
    /// Also render a PNG picture per step, shown in the instructions.
    bool pictures = true;
    /// Width of the step pictures, pixels (their height is three quarters of it).
    int picture_width = 640;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit InstructionsExporter(Options options);

  /// Writes the files below ctx.output_dir(); warns about a design that cannot be taken apart
  /// completely (its instructions say so); throws std::runtime_error when a file cannot be
  /// written.
  void run(pipeline::Context& ctx) override;
  /// {"plan"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

}  // namespace rif::plugins::exporters
