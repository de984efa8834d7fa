#pragma once
/// @file `cage_fitters.yaml`: designs given directly as cages (boxes) in YAML files. For every
/// design of the experiment listed with `cages: FILE`, the stage reads FILE and adds the design's
/// cages, with the contacts the boxes make, to the "cages" artifact (rif::CageSet). A design
/// listed with `mesh:` is rejected when the pipeline is built: meshes need a mesh cage fitter.
///
/// Cage file schema (every key listed; anything else is an error):
///
/// ```yaml
/// units: mm        # one of mm, cm, m, in; default mm. The unit of every length in this file.
///                  #   (Not the experiment's `units:`: a cage file means the same boxes in
///                  #   every experiment that lists it.)
/// cages:           # list, required, non-empty: the boards of the design
///   - name: seat                               # string, required, unique in the file; letters,
///                                              #   digits, '_', '-', '.' (it names OBJ objects)
///     box: [[0, 0, 430], [400, 400, 450]]      # the min and max corners, or
///   - { name: leg, min: [0, 0, 0], size: [40, 40, 430] }   # the min corner and the size
/// contacts:        # list, optional: as written by exporters.cages; when given it must list
///                  #   exactly the contacts the boxes make (checked, never used instead of them)
///   - { a: seat, b: leg, normal: -z, rectangle: [[0, 0, 430], [40, 40, 430]] }
/// format: rif-cages/1   # string, optional, only this value: written by exporters.cages
/// design: chair         # string, optional, ignored: the design it was written for
/// description: "..."    # string, optional, ignored: free text
/// ```
///
/// Lengths are plain YAML numbers (`12`, `12.5`, `1.25e1`; not quoted, not `.inf`) that must be
/// a whole number of micrometres in the file's unit (0.001 mm; 0.001 in is not). z is up. Boxes
/// must have positive size on every axis; cages may touch but not overlap; with the option
/// `require_connected` (the default) the face contacts must join all cages of a file into one
/// piece. Every problem is reported as `file:line:col: path: message`, all of them at once, e.g.
/// `configs/cages/chair.yaml:7:5: cages[3] (seat): overlaps cages[0] (leg_fl) in
/// [[0, 0, 430], [40, 40, 440]] mm; cages may touch but not overlap`. The checks run when the
/// pipeline is built (`rif validate`) and again when the stage runs.

#include <string>
#include <vector>

#include "rif/config/diagnostics.hpp"
#include "rif/config/schema.hpp"
#include "rif/model/cages.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::cage_fitters {

/// The stage `cage_fitters.yaml` (see the file comment). Needs "designs", provides "cages".
class YamlCageFitter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// When true, the cages of each design must form one piece through face contacts (furniture
    /// holds together); a design in several pieces is an error that names the pieces. Set it to
    /// false for sub-assemblies or designs still being drawn.
    bool require_connected = true;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit YamlCageFitter(Options options);

  /// Reads every `cages:` design's file and puts the CageSet. Throws config::ConfigError (exit
  /// code 2) with every problem when a file is bad or a design is a mesh.
  void run(pipeline::Context& ctx) override;
  /// {"designs"}.
  std::vector<std::string> needs() const override;
  /// {"cages"}.
  std::vector<std::string> provides() const override;
  /// Rejects designs given as meshes (at their `mesh:` value) and reads every cage file,
  /// reporting its problems located in that file, so that `rif validate` finds them.
  void validate(const pipeline::ValidationContext& check) const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// Reads the cage file at `path` (as given: messages name it so) for the design `design`,
/// adding every problem to `diags` (see the file comment for the schema and the checks).
/// Returns the cages that could be read, with ids and contacts set; use the result only when no
/// diagnostic was added. Never throws on bad input.
DesignCages read_cage_file(const std::string& path, const std::string& design,
                           const YamlCageFitter::Options& options, config::Diagnostics& diags);

}  // namespace rif::plugins::cage_fitters
