#include "dowel.hpp"

#include <cmath>

#include "rif/plugin/registry.hpp"

namespace rif::plugins::joints {

const config::Schema<Dowel::Options>& Dowel::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("joints.dowel options");
    s.field("peg_proportion", &Options::peg_proportion, "peg size as a fraction of its quadrant on each axis")
        .gt(0)
        .lt(1);
    s.field("depth_fraction", &Options::depth_fraction, "peg length as a fraction of the partner's thickness")
        .gt(0)
        .lt(1);
    s.field("clearance", &Options::clearance, "gap between peg and hole (mm)").ge(0);
    return s;
  }();
  return schema;
}

std::vector<Direction> Dowel::free_directions(const JointContext& ctx) const {
  return {opposite(ctx.contact.normal)};
}

std::vector<Cutter> Dowel::cutters(const JointContext& ctx, Direction free_of_a) const {
  require_free(ctx, free_of_a, "joints.dowel");

  const Box& r = ctx.contact.rectangle;
  const int u = ctx.tangent_axes[0], v = ctx.tangent_axes[1];
  // Quadrant bounds measured from the rectangle's centre, so that the pattern is symmetric
  // about it and a mirrored instance sees the same pegs.
  const auto halves = [&](int ax) {
    const Length lo = r.min[ax], hi = r.max[ax];
    const Length half = (hi - lo) / 2;
    return std::array<std::pair<Length, Length>, 2>{{{lo, lo + half}, {hi - half, hi}}};
  };
  const auto hu = halves(u), hv = halves(v);
  std::vector<Cutter> out;
  const Length clearance = mm_to_units(options_.clearance);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const bool on_a = (i + j) % 2 == 0;
      const JointPart owner = on_a ? JointPart::A : JointPart::B;
      const JointPart host = on_a ? JointPart::B : JointPart::A;
      const Length depth = static_cast<Length>(
          std::floor(double(box_of(ctx, host).size()[axis(ctx.contact.normal)]) * options_.depth_fraction));
      Box peg = extrude_into(ctx, host, depth);
      peg.min[u] = hu[static_cast<std::size_t>(i)].first;
      peg.max[u] = hu[static_cast<std::size_t>(i)].second;
      peg.min[v] = hv[static_cast<std::size_t>(j)].first;
      peg.max[v] = hv[static_cast<std::size_t>(j)].second;
      peg = central(central(peg, u, options_.peg_proportion), v, options_.peg_proportion);
      if (!peg.is_proper()) continue;
      out.push_back(Cutter{owner, CutterOp::Add, peg, JointRole::Tenon});
      out.push_back(Cutter{host, CutterOp::Remove, pocket_for(peg, box_of(ctx, host), clearance), JointRole::Mortise});
    }
  }
  return out;
}

}  // namespace rif::plugins::joints

namespace rif::plugins {

void register_joints_dowel(Registry& registry) {
  registry.add_plugin<joints::Dowel>(PluginKind::Joint, "dowel",
                                     "pegs in a checkerboard across a contact, the same on both parts (genderless); "
                                     "free only straight apart");
}

}  // namespace rif::plugins
