#pragma once
/// @file Pictures of a plan's designs, rendered offscreen (rif/render/raster.hpp): a design
/// assembled, the same exploded along its disassembly (rif/render/motion.hpp), and one picture
/// per assembly step (the parts placed so far, the parts going in highlighted and drawn back along
/// the way they come, an arrow for their move). Parts are drawn with their joints when the
/// solids are given (else as their boxes), each placement by its pose, coloured by common part
/// as assembly.obj and the viewer colour them (rif::io::palette_colour of the part's index).
///
/// ```cpp
/// const rif::render::Image a = rif::render::design_picture(plan, 0, &solids, {});
/// const rif::render::Image s = rif::render::step_picture(plan, 0, &solids, placed, {3}, rif::Direction::NegZ, {});
/// ```

#include <cstddef>
#include <optional>
#include <vector>

#include "rif/geometry/direction.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/render/motion.hpp"
#include "rif/render/raster.hpp"

namespace rif::render {

/// The colour of common part `part` (index into the plan's parts) in every picture.
Colour part_colour(std::size_t part);

/// Design `design` of `plan` with each placement moved by `offsets` (mm, one per placement;
/// empty: assembled). Throws std::out_of_range for a design out of range.
Image design_picture(const JointPlan& plan, std::size_t design, const PartSolids* solids,
                     const std::vector<Vec3d>& offsets, const View& view = {});

/// The exploded view of design `design` (DesignMotion::exploded).
Image exploded_picture(const JointPlan& plan, std::size_t design, const PartSolids* solids, const View& view = {});

/// One assembly step of design `design`: the placements `placed` (indices into the design's
/// placements) stand in their places; `moving` goes in along `direction` (world), drawn
/// highlighted and set back along the opposite way by a share of the scene, with an arrow into
/// place. Without a direction (the first part placed), `moving` stands in its place,
/// highlighted.
Image step_picture(const JointPlan& plan, std::size_t design, const PartSolids* solids,
                   const std::vector<std::size_t>& placed, const std::vector<std::size_t>& moving,
                   std::optional<Direction> direction, const View& view = {});

}  // namespace rif::render
