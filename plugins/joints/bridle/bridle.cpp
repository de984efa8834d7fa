#include "bridle.hpp"

#include "rif/plugin/registry.hpp"

namespace rif::plugins::joints {

const config::Schema<Bridle::Options>& Bridle::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("joints.bridle options");
    s.field("tenon_proportion", &Options::tenon_proportion,
            "the tongue between the cheeks as a fraction of the fork's width")
        .gt(0)
        .lt(1);
    s.field("clearance", &Options::clearance, "gap around each cheek (mm)").ge(0);
    s.field("depth_fraction", &Options::depth_fraction,
            "cheek length as a fraction of the notched part's thickness")
        .gt(0)
        .le(1);
    return s;
  }();
  return schema;
}

int Bridle::fork_axis(const JointContext& ctx) {
  const auto ef = end_and_face(ctx);
  // Two ends butted together leave no face to wrap.
  if (!ef || (ctx.a_ends() && ctx.b_ends())) return -1;
  for (int k = 0; k < 2; ++k) {
    const auto& p = ef->face_past;
    if (!p[k][0] && !p[k][1] && p[1 - k][0] && p[1 - k][1]) return k;
  }
  return -1;
}

std::vector<Direction> Bridle::free_directions(const JointContext& ctx) const {
  if (fork_axis(ctx) < 0) return {};
  return {opposite(ctx.contact.normal)};
}

std::vector<Cutter> Bridle::cutters(const JointContext& ctx, Direction free_of_a) const {
  require_free(ctx, free_of_a, "joints.bridle");
  const EndFace ef = *end_and_face(ctx);
  const int w = ctx.tangent_axes[fork_axis(ctx)];
  const Box& host = box_of(ctx, ef.face);
  const Length depth = static_cast<Length>(double(host.size()[axis(ctx.contact.normal)]) * options_.depth_fraction);
  const Box slab = extrude_into(ctx, ef.face, depth);
  const Box tongue = central(slab, w, options_.tenon_proportion);
  Box low = slab, high = slab;
  low.max[w] = tongue.min[w];
  high.min[w] = tongue.max[w];
  const Length c = mm_to_units(options_.clearance);
  std::vector<Cutter> out;
  for (const Box& cheek : {low, high}) {
    out.push_back(Cutter{ef.end, CutterOp::Add, cheek, JointRole::Other});
    out.push_back(Cutter{ef.face, CutterOp::Remove, pocket_for(cheek, host, c), JointRole::Other});
  }
  return out;
}

}  // namespace rif::plugins::joints

namespace rif::plugins {

void register_joints_bridle(Registry& registry) {
  registry.add_plugin<joints::Bridle>(PluginKind::Joint, "bridle",
                                      "a T-bridle: the end part's fork wraps a tongue left in the other; "
                                      "free only straight off");
}

}  // namespace rif::plugins
