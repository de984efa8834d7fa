#pragma once
/// @file `exporters.pictures`: a picture of every design, rendered offscreen
/// (rif/render/pictures.hpp), written below the run's output folder:
///
/// - `designs/<name>/assembled.png`: the design assembled, each part with its joints (when an
///   exporters.meshes stage made the solids; else its box), coloured by common part;
/// - `designs/<name>/exploded.png` (option `exploded`): the same, each part moved out along its
///   disassembly (rif/render/motion.hpp).
///
/// stats.md shows them. Seen from `azimuth` degrees about +z (counter-clockwise from +x) and
/// `elevation` degrees above the floor.
///
/// ```yaml
/// - { id: pictures, type: exporters.pictures, options: { width: 960, height: 720, azimuth: -55, elevation: 28 } }
/// ```

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"
#include "rif/render/raster.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.pictures` (see the file comment). Needs "plan".
class PicturesExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// Picture width, pixels.
    int width = 960;
    /// Picture height, pixels.
    int height = 720;
    /// Where the camera looks from: degrees about +z, counter-clockwise from +x.
    double azimuth = -55;
    /// Degrees above the floor.
    double elevation = 28;
    /// Also write the exploded view.
    bool exploded = true;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit PicturesExporter(Options options);

  /// Renders and writes the pictures (atomically); throws std::runtime_error when a file
  /// cannot be written.
  void run(pipeline::Context& ctx) override;
  /// {"plan"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// The view the options describe.
render::View picture_view(const PicturesExporter::Options& options);

}  // namespace rif::plugins::exporters
