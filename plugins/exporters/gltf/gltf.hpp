#pragma once
/// @file `exporters.gltf`: each design as a glTF 2.0 binary file, `designs/<name>/<name>.glb`,
/// that Blender, the three.js editor or any glTF viewer opens and plays:
///
/// - one scene, named after the design, whose root node turns rif's z-up millimetres into
///   glTF's y-up metres;
/// - below it one node per placed part, named as in result.json ("P3", "P3#2" for a second
///   placement of P3), at its pose (rotation and translation), with `extras`
///   {part, cage, key}; the nodes of one common part share its mesh (named "P3": the part with
///   its joints when an exporters.meshes stage made the solids, else its box; flat normals);
/// - one material per common part ("part_P3"), the colour assembly.obj and the viewer give it;
/// - the animation "disassembly": the planned moves one after the other (rif/render/motion.hpp),
///   `step_seconds` each (three quarters moving, a quarter still), each part's translation
///   along its move's direction, and its scale dropping to 0 once it is apart from everything
///   (so that the animation ends with every part gone when the plan takes the design apart);
/// - the animation "exploded": from assembled to the exploded view in one second.
///
/// ```yaml
/// - { id: gltf, type: exporters.gltf, options: { step_seconds: 1.5 } }
/// ```

#include <string>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.gltf` (see the file comment). Needs "plan".
class GltfExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// Seconds per move of the disassembly animation.
    double step_seconds = 1.5;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit GltfExporter(Options options);

  /// Writes designs/<name>/<name>.glb for every design (atomically); throws std::runtime_error
  /// when a file cannot be written or tinygltf cannot encode it.
  void run(pipeline::Context& ctx) override;
  /// {"plan"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// The .glb file of design `design` of `plan` (see the file comment); `solids` may be null.
std::string design_glb(const JointPlan& plan, std::size_t design, const PartSolids* solids, double step_seconds);

}  // namespace rif::plugins::exporters
