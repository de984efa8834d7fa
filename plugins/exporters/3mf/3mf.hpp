#pragma once
/// @file `exporters.3mf`: the common set of parts as a 3MF file for a slicer,
/// `fabrication/parts.3mf` (millimetres):
///
/// - one mesh object per common part, named after it ("P3", also its part number), with its
///   joints when an exporters.meshes stage made the solids (else its box);
/// - as many build items of it as pieces are needed (the most placements of the part in any one
///   design, as in the cut list), each laid flat: turned so that its largest face on its
///   outside lies on the bed, its longer side along x, its lowest point at z = 0;
/// - the pieces packed on print plates of `bed_width` x `bed_depth` mm, `spacing` apart and
///   from the plate's edges. 3MF has one build plate, so plate k (from 0) lies at
///   x = k * (bed_width + plate_gap); each item's part number says its plate
///   ("P3, piece 2 of 2, plate 1"), and the model's Description metadata lists the plates;
/// - at `scale` (1: full size); 0 picks the largest of 1, 1/2, 1/5, 1/10, 1/20, 1/50, 1/100 at
///   which every part fits the bed, and says so in the Description and the run's info.
///
/// A part that does not fit the bed at the scale given is an error that names it.
///
/// ```yaml
/// - { id: print, type: exporters.3mf, options: { bed_width: 256, bed_depth: 256, scale: 0 } }
/// ```

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"
#include "plates.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.3mf` (see the file comment). Needs "plan".
class ThreeMfExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// The print bed, mm.
    double bed_width = 256;
    /// See bed_width.
    double bed_depth = 256;
    /// Gap between pieces, and between a piece and the plate's edge, mm.
    double spacing = 5;
    /// Gap between plates along x in the file, mm.
    double plate_gap = 30;
    /// Print scale (1: full size); 0: the largest of the usual model scales at which every
    /// part fits the bed.
    double scale = 0;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit ThreeMfExporter(Options options);

  /// Lays out the parts and writes fabrication/parts.3mf (atomically). Throws
  /// pipeline::NoSolutionError when a part does not fit the bed, std::runtime_error when lib3mf
  /// fails or the file cannot be written.
  void run(pipeline::Context& ctx) override;
  /// {"plan"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// The 3MF file of `layout` (lib3mf): its objects, items and Description; `title` names the
/// model. Throws std::runtime_error when lib3mf fails.
std::string parts_3mf(const PrintLayout& layout, const std::string& title);

}  // namespace rif::plugins::exporters
