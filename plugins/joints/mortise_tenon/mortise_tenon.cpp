#include "mortise_tenon.hpp"

#include "rif/plugin/registry.hpp"

namespace rif::plugins::joints {

const config::Schema<MortiseTenon::Options>& MortiseTenon::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("joints.mortise_tenon options");
    s.field("tenon_proportion", &Options::tenon_proportion,
            "tenon size as a fraction of the contact width on each axis")
        .gt(0)
        .lt(1);
    s.field("clearance", &Options::clearance, "gap between tenon and mortise (mm)").ge(0);
    s.field("depth_fraction", &Options::depth_fraction,
            "tenon length as a fraction of the mortised part's thickness")
        .gt(0)
        .le(1);
    return s;
  }();
  return schema;
}

std::vector<Direction> MortiseTenon::free_directions(const JointContext& ctx) const {
  // A tenon needs an end to grow from; the closed mortise then admits only the pull-out
  // motion, which for A is away from B whichever of the two carries the tenon.
  if (!end_and_face(ctx)) return {};
  return {opposite(ctx.contact.normal)};
}

std::vector<Cutter> MortiseTenon::cutters(const JointContext& ctx, Direction free_of_a) const {
  require_free(ctx, free_of_a, "joints.mortise_tenon");
  const EndFace ef = *end_and_face(ctx);
  const Box& host = box_of(ctx, ef.face);
  const Length depth = static_cast<Length>(double(host.size()[axis(ctx.contact.normal)]) * options_.depth_fraction);
  Box tenon = extrude_into(ctx, ef.face, depth);
  for (int ax : ctx.tangent_axes) tenon = central(tenon, ax, options_.tenon_proportion);
  const Box mortise = pocket_for(tenon, host, mm_to_units(options_.clearance));
  return {Cutter{ef.end, CutterOp::Add, tenon, JointRole::Tenon},
          Cutter{ef.face, CutterOp::Remove, mortise, JointRole::Mortise}};
}

std::optional<std::vector<Cutter>> MortiseTenon::swapped_cutters(const JointContext& ctx, Direction free_of_a) const {
  require_free(ctx, free_of_a, "joints.mortise_tenon");
  const EndFace ef = *end_and_face(ctx);
  const Box& host = box_of(ctx, ef.face);
  // The depth the unswapped tenon would have, so that the joint is the same size either way,
  // but no deeper than the end part (a thin end part then gets a through mortise).
  const Length depth = static_cast<Length>(double(host.size()[axis(ctx.contact.normal)]) * options_.depth_fraction);
  Box tenon = extrude_into(ctx, ef.end, depth);
  for (int ax : ctx.tangent_axes) tenon = central(tenon, ax, options_.tenon_proportion);
  if (!tenon.is_proper()) return std::nullopt;
  const Box mortise = pocket_for(tenon, box_of(ctx, ef.end), mm_to_units(options_.clearance));
  return std::vector<Cutter>{Cutter{ef.face, CutterOp::Add, tenon, JointRole::Tenon},
                             Cutter{ef.end, CutterOp::Remove, mortise, JointRole::Mortise}};
}

}  // namespace rif::plugins::joints

namespace rif::plugins {

void register_joints_mortise_tenon(Registry& registry) {
  registry.add_plugin<joints::MortiseTenon>(PluginKind::Joint, "mortise_tenon",
                                            "a tenon on the end of one part in a closed mortise in the other; "
                                            "free only straight out along the tenon");
}

}  // namespace rif::plugins
