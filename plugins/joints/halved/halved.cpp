#include "halved.hpp"

#include <algorithm>

#include "rif/plugin/registry.hpp"

namespace rif::plugins::joints {

namespace {

// The half of `box` on side `s` (+1 / -1) of its middle along `ax`.
Box half(const Box& box, int ax, int s) {
  Box r = box;
  const Length mid = box.min[ax] + (box.max[ax] - box.min[ax]) / 2;
  if (s > 0) r.min[ax] = mid; else r.max[ax] = mid;
  return r;
}

// The tangent index (0/1) along which `past` runs past on both sides, or -1.
int both_sides_axis(const JointContext& c, bool of_b) {
  for (int k = 0; k < 2; ++k)
    if ((of_b ? c.b_past_count(k) : c.a_past_count(k)) == 2) return k;
  return -1;
}

}  // namespace

const config::Schema<Halved::Options>& Halved::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("joints.halved options");
    s.field("clearance", &Options::clearance, "gap around each lap (mm)").ge(0);
    s.field("depth_fraction", &Options::depth_fraction,
            "lap depth as a fraction of a thickness along the contact normal")
        .gt(0)
        .lt(1);
    return s;
  }();
  return schema;
}

std::vector<Direction> Halved::free_directions(const JointContext& ctx) const {
  std::vector<Direction> out;
  for (int k = 0; k < 2; ++k) {
    const bool flush_w = ctx.a_past_count(k) == 0 && ctx.b_past_count(k) == 0;
    // Shoulders along t hold the laps there; one part passing on both sides provides them.
    const bool shoulders = ctx.a_past_count(1 - k) == 2 || ctx.b_past_count(1 - k) == 2;
    if (flush_w && shoulders) {
      out.push_back(make_direction(ctx.tangent_axes[k], +1));
      out.push_back(make_direction(ctx.tangent_axes[k], -1));
    }
  }
  if (!end_and_face(ctx) && (both_sides_axis(ctx, true) >= 0 || both_sides_axis(ctx, false) >= 0))
    out.push_back(opposite(ctx.contact.normal));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Cutter> Halved::cutters(const JointContext& ctx, Direction free_of_a) const {
  require_free(ctx, free_of_a, "joints.halved");
  const Length c = mm_to_units(options_.clearance);
  const int n = axis(ctx.contact.normal);
  if (axis(free_of_a) == n) {
    // Stacked: the block goes into the part that runs past on both sides (B preferred).
    const int kb = both_sides_axis(ctx, true);
    const bool into_b = kb >= 0;
    const int kv = into_b ? kb : both_sides_axis(ctx, false);
    const JointPart host = into_b ? JointPart::B : JointPart::A;
    const JointPart guest = into_b ? JointPart::A : JointPart::B;
    const Box& hb = box_of(ctx, host);
    const Length depth = static_cast<Length>(double(hb.size()[n]) * options_.depth_fraction);
    // Half across the other axis leaves host material on both sides of the block there.
    const Box block = central(extrude_into(ctx, host, depth), ctx.tangent_axes[1 - kv], 0.5);
    return {Cutter{guest, CutterOp::Add, block, JointRole::Lap},
            Cutter{host, CutterOp::Remove, pocket_for(block, hb, c), JointRole::Lap}};
  }
  const int w = axis(free_of_a);
  const int s = sign(free_of_a);
  const int kw = ctx.tangent_axes[0] == w ? 0 : 1;
  const int t = ctx.tangent_axes[1 - kw];
  const Length depth = static_cast<Length>(double(std::min(ctx.a_thickness(), ctx.b_thickness())) *
                                           options_.depth_fraction);
  // A plain pair of half laps would also slide apart along the normal (nothing stands behind
  // a lap that touches the contact), so the lap lying in the part without shoulders along t is
  // stepped like a dovetail: a neck of half the width near the contact, a full-width head
  // deeper; the host's material beside the neck then holds the head.
  const bool step_in_a = ctx.b_past_count(1 - kw) == 2;
  auto lap = [&](JointPart host, int side, bool stepped) {
    const Box full = half(extrude_into(ctx, host, depth), w, side);
    if (!stepped) return std::vector<Box>{full};
    const Box neck = central(half(extrude_into(ctx, host, depth / 2), w, side), t, 0.5);
    Box head = full;
    const bool host_above = (host == JointPart::B) == (sign(ctx.contact.normal) > 0);
    const int n = axis(ctx.contact.normal);
    if (host_above) head.min[n] = neck.max[n]; else head.max[n] = neck.min[n];
    return std::vector<Box>{neck, head};
  };
  std::vector<Cutter> out;
  for (const Box& b : lap(JointPart::B, s, !step_in_a)) {  // A's lap, in B's slab
    out.push_back(Cutter{JointPart::A, CutterOp::Add, b, JointRole::Lap});
    out.push_back(Cutter{JointPart::B, CutterOp::Remove, pocket_for(b, ctx.b, c), JointRole::Lap});
  }
  for (const Box& b : lap(JointPart::A, -s, step_in_a)) {  // B's lap, in A's slab
    out.push_back(Cutter{JointPart::B, CutterOp::Add, b, JointRole::Lap});
    out.push_back(Cutter{JointPart::A, CutterOp::Remove, pocket_for(b, ctx.a, c), JointRole::Lap});
  }
  return out;
}

}  // namespace rif::plugins::joints

namespace rif::plugins {

void register_joints_halved(Registry& registry) {
  registry.add_plugin<joints::Halved>(PluginKind::Joint, "halved",
                                      "halved (lap) joints where parts cross or butt side by side; free "
                                      "perpendicular to both boards");
}

}  // namespace rif::plugins
