#pragma once
/// @file The common frame of cage fitters that read designs given as meshes (`mesh: FILE`):
/// reading and checking every mesh (its repairs become warnings), refusing designs given as
/// cages, collecting every problem before failing, and putting the "cages" artifact. A fitter
/// only says how it fits one mesh.

#include <string>
#include <string_view>
#include <vector>

#include "rif/geometry/mesh_query.hpp"
#include "rif/model/cages.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::pipeline {

/// Base class of `cage_fitters.*` stages working on meshes. Needs "designs", provides "cages".
class MeshCageFitter : public Stage {
 public:
  std::vector<std::string> needs() const override;
  std::vector<std::string> provides() const override;
  /// Reads every mesh design once (so `rif validate` reports bad meshes) and applies check_mesh;
  /// a design given as `cages:` is an error at its value.
  void validate(const ValidationContext& check) const final;
  /// Fits every design; throws config::ConfigError listing every design that failed.
  void run(Context& ctx) final;

 protected:
  /// The stage's full name, e.g. "cage_fitters.plane_grid", used in messages.
  virtual std::string_view stage_name() const = 0;
  /// A problem this fitter's options have with this mesh, found before fitting ("" if none),
  /// e.g. a voxel size that needs too many voxels.
  virtual std::string check_mesh(const TriangleMesh& mesh) const;
  /// The cages of one design.
  virtual DesignCages fit(const std::string& design, const TriangleMesh& mesh) const = 0;
  /// Why `fit` may have found no cage at all, naming the options to look at.
  virtual std::string no_cages_message() const = 0;
};

}  // namespace rif::pipeline
