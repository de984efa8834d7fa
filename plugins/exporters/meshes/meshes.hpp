#pragma once
/// @file `exporters.meshes`: cuts the joint geometry of the plan into every common part (paper
/// section 6.3, end; rif::build_part_solids) and writes the parts, below the run's output
/// folder (DESIGN.md section 5), in mm:
///
/// - `parts/P<i>.stl`: each common part with its joints, in its own frame (the part's box is
///   [0, size] before joints; tenons stand out of it).
/// - `designs/<name>/P<i>.stl`: each part placed in that design (world frame). A second
///   instance of one part in a design, named "P3#2" in the design's assembly, is written to
///   `P3_2.stl`.
/// - `designs/<name>/assembly.obj` with `assembly.mtl`: the assembled design, one object per
///   placed part (`o P3`, `o P3_2`), each with the material `part_P3` of its common part, so the
///   same part has the same colour in every design.
///
/// It provides the artifact "solids" (rif::PartSolids) for later exporters (cut lists, laser
/// sheets). The joint types are made, with their default options, from the names the plan
/// gives its half joints (the interlocking stages plan with default options too). Warnings of
/// the solids (tenons left on the floor, parts whose solids overlap, meshes made by the Nef
/// fallback) are passed to the run's warnings. Files are written atomically.
///
/// ```yaml
/// - { id: out, type: exporters.meshes, options: { clearance: 0.2, swap_ground_tenons: true, stl: binary } }
/// ```

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.meshes` (see the file comment). Needs "plan", provides "solids".
class MeshesExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// Gap between a tenon (or any added joint material) and the walls of its pocket, per side,
    /// in mm (>= 0). 0 gives parts that touch exactly.
    double clearance = 0.2;
    /// Exchange mortise and tenon where a tenon would stand out of a face on the floor or on the
    /// outside of a design that does not use the half joint (paper section 7).
    bool swap_ground_tenons = true;
    /// STL encoding: "binary" (compact, float32) or "ascii" (exact decimals).
    std::string stl = "binary";
    /// Also write each design's placed parts, designs/<name>/P<i>.stl.
    bool design_parts = true;
    /// Also write each design's designs/<name>/assembly.obj and assembly.mtl.
    bool assembly = true;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit MeshesExporter(Options options);

  /// Builds the solids of ctx's plan, writes the files below ctx.output_dir() and puts the
  /// "solids" artifact. Throws std::runtime_error when a file cannot be written or a joint type
  /// of the plan cannot be made.
  void run(pipeline::Context& ctx) override;
  /// {"plan"}.
  std::vector<std::string> needs() const override;
  /// {"solids"}.
  std::vector<std::string> provides() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// The file stem of a placed part named `instance` in a design's assembly: "P3" -> "P3",
/// "P3#2" -> "P3_2" ('#' starts a comment in OBJ and is awkward in file names; other
/// characters that cannot be in a file name become '_' too).
std::string instance_stem(const std::string& instance);

/// The material name of a common part in assembly.obj / assembly.mtl: "part_" + its name.
std::string part_material(const std::string& part_name);

}  // namespace rif::plugins::exporters
