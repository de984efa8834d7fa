#pragma once
/// @file `exporters.viewer`: a page to look at the run in a browser, `OUT/viewer/`:
///
/// - `index.html`, `viewer.js` (three.js and the viewer, bundled: the page needs no network and
///   works opened from the folder, file://), `data.js` (the run, below);
/// - the page shows each design assembled (parts coloured by common part, keys marked), its
///   disassembly played step by step (play, pause, step, scrub; each move along its direction,
///   a group that leaves whole taken apart afterwards), an exploded view, the common set of
///   parts side by side (a picked part shows its cut-list row and every placement of it in every
///   design), and the switch from one design into another, each part moving to its place there.
///
/// `data.js` sets `window.RIF_DATA` (viewer_data.hpp says what it holds): per common part its
/// mesh (with its joints when an exporters.meshes stage made the solids, else its box), colour
/// and cut-list row (read from fabrication/cutlist.csv when an exporters.cutlist stage wrote it
/// before this one); per design its placements (by placement: a part placed twice is there
/// twice), keys, and the disassembly as motion (rif/render/motion.hpp).
///
/// `rif view OUT` prints the page's path or serves OUT on localhost.
///
/// ```yaml
/// - { id: viewer, type: exporters.viewer }
/// ```

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.viewer` (see the file comment). Needs "plan".
class ViewerExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// The page's title; empty: the experiment's name.
    std::string title;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit ViewerExporter(Options options);

  /// Writes viewer/index.html, viewer.js and data.js (atomically); throws std::runtime_error
  /// when a file cannot be written.
  void run(pipeline::Context& ctx) override;
  /// {"plan"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

}  // namespace rif::plugins::exporters
