#pragma once
/// @file `exporters.cutlist`: the shop's lists for a planned reconfigurable set (DESIGN.md
/// section 5), written below the run's output folder from the artifact "plan" (rif::JointPlan):
///
/// - `fabrication/cutlist.csv`, one row per common part:
///   ```
///   id,qty,length_mm,width_mm,thickness_mm,material,designs
///   P1,2,400,220,20,plywood,step_ladder;chair
///   ```
///   `qty` is the number of pieces to make: the most instances of the part any one design uses
///   (the designs are built one at a time from the same set). length >= width >= thickness are
///   the part's extents sorted. `designs` lists the designs using the part, separated by ';'.
/// - `fabrication/joints.csv`, one row per half joint (option `joints`):
///   ```
///   part,joint,type,role,face,offset_x_mm,offset_y_mm,offset_z_mm,size_x_mm,size_y_mm,size_z_mm,free_direction,designs
///   P1,J1.1,mortise_tenon,tenon,+z,0,0,400,20,220,0,+x,step_ladder;chair
///   ```
///   All in the part's own frame (the part occupies [0, size]): `offset` is the min corner of
///   the half joint's location (measured from the part's reference corner, the origin), `size`
///   the location's extents (0 across the face), `free_direction` d_{i,j}, the direction in
///   which the part slides off its partners.
///
/// Both files are CSV after RFC 4180: a header row, then rows; a field holding a comma, a
/// double quote or a line break is enclosed in double quotes with inner quotes doubled; lines
/// end in "\n". Lengths are exact decimal millimetres. Each file is written atomically.

#include <string>
#include <string_view>
#include <vector>

#include "rif/config/schema.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/pipeline/context.hpp"
#include "rif/pipeline/stage.hpp"

namespace rif::plugins::exporters {

/// The stage `exporters.cutlist` (see the file comment). Needs "plan".
class CutlistExporter : public pipeline::Stage {
 public:
  /// The stage's options (`options:` of its pipeline entry).
  struct Options {
    /// The material written in every cutlist row (one material for the whole set).
    std::string material = "plywood";
    /// Also write `fabrication/joints.csv`.
    bool joints = true;
  };

  /// The option schema (what `rif plugins` lists).
  static const config::Schema<Options>& schema();

  /// A stage with checked options.
  explicit CutlistExporter(Options options);

  /// Writes the files below ctx.output_dir(); throws std::runtime_error when one cannot be
  /// written.
  void run(pipeline::Context& ctx) override;
  /// {"plan"}.
  std::vector<std::string> needs() const override;

  /// The options the stage was made with.
  const Options& options() const { return options_; }

 private:
  Options options_;
};

/// One CSV field as RFC 4180 wants it: unchanged when it holds no comma, double quote, CR or
/// LF, else enclosed in double quotes with every inner double quote doubled.
std::string csv_field(std::string_view text);

/// The text of `fabrication/cutlist.csv` (header row first, one row per part in PartId order).
std::string cutlist_csv(const JointPlan& plan, const std::string& material);

/// The text of `fabrication/joints.csv` (header row first, one row per half joint in
/// HalfJointId order).
std::string joints_csv(const JointPlan& plan);

}  // namespace rif::plugins::exporters
