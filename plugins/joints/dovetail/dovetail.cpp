#include "dovetail.hpp"

#include <algorithm>
#include <cmath>

#include "rif/plugin/registry.hpp"

namespace rif::plugins::joints {

const config::Schema<Dovetail::Options>& Dovetail::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("joints.dovetail options");
    s.field("tenon_proportion", &Options::tenon_proportion,
            "tail neck width as a fraction of the contact width across the slide")
        .gt(0)
        .lt(1);
    s.field("clearance", &Options::clearance, "gap between tail and socket (mm)").ge(0);
    s.field("slope", &Options::slope, "flank slope as a ratio (1:6 = 0.1667)").gt(0).lt(1);
    s.field("depth_fraction", &Options::depth_fraction, "tail depth as a fraction of the smaller of B's thickness and the joint's width")
        .gt(0)
        .lt(1);
    return s;
  }();
  return schema;
}

std::optional<std::vector<Box>> Dovetail::tail(const JointContext& ctx, Direction d) const {
  const int n = axis(ctx.contact.normal);
  const int t = axis(d);
  if (t == n) return std::nullopt;
  const int w = ctx.tangent_axes[0] == t ? ctx.tangent_axes[1] : ctx.tangent_axes[0];
  const int kt = ctx.tangent_axes[0] == t ? 0 : 1;
  // The groove must open out of B at the d end.
  if (ctx.b_past[kt][sign(d) > 0 ? 1 : 0]) return std::nullopt;
  const Length c = mm_to_units(options_.clearance);
  const Box& r = ctx.contact.rectangle;
  const Length rect_w = r.size()[w];
  // Bounded by the width as well, since B's thickness along n may be a whole length (a tail in
  // an end) and a deep tail would need a head wider than the joint.
  const Length depth =
      static_cast<Length>(double(std::min(ctx.b_thickness(), rect_w)) * options_.depth_fraction);
  const Length neck_w = static_cast<Length>(std::floor(double(rect_w) * options_.tenon_proportion));
  const Length head_w = neck_w + 2 * static_cast<Length>(std::ceil(double(depth) * options_.slope));
  // The socket's head must keep B's walls on both sides, or the tail would escape across w.
  if (depth < 2 || neck_w < 1 || head_w + 2 * c >= rect_w) return std::nullopt;
  Box slab = extrude_into(ctx, JointPart::B, depth);
  // Stop the tail (1 - p) / 2 short of the closed end so that it can leave only along d.
  const Length len = r.size()[t];
  const Length stop = static_cast<Length>(std::floor(double(len) * (1.0 - options_.tenon_proportion) / 2.0));
  if (stop < 1 + c) return std::nullopt;
  if (sign(d) > 0) slab.min[t] += stop; else slab.max[t] -= stop;
  const Length mid = r.min[w] + rect_w / 2;
  // The neck touches the contact plane; the head is the deeper half.
  const bool b_above = sign(ctx.contact.normal) > 0;
  const Length plane = ctx.plane();
  const Length split = b_above ? plane + depth / 2 : plane - depth / 2;
  Box neck = slab, head = slab;
  neck.min[w] = mid - neck_w / 2; neck.max[w] = neck.min[w] + neck_w;
  head.min[w] = mid - head_w / 2; head.max[w] = head.min[w] + head_w;
  if (b_above) { neck.max[n] = split; head.min[n] = split; } else { neck.min[n] = split; head.max[n] = split; }
  return std::vector<Box>{neck, head};
}

std::vector<Direction> Dovetail::free_directions(const JointContext& ctx) const {
  std::vector<Direction> out;
  for (Direction d : kAllDirections)
    if (tail(ctx, d)) out.push_back(d);
  return out;
}

std::vector<Cutter> Dovetail::cutters(const JointContext& ctx, Direction free_of_a) const {
  require_free(ctx, free_of_a, "joints.dovetail");
  const Length c = mm_to_units(options_.clearance);
  std::vector<Cutter> out;
  // Held in a named local: iterating `*tail(...)` directly would dangle.
  const std::vector<Box> boxes = *tail(ctx, free_of_a);
  for (const Box& part : boxes) {
    out.push_back(Cutter{JointPart::A, CutterOp::Add, part, JointRole::Tail});
    out.push_back(Cutter{JointPart::B, CutterOp::Remove, pocket_for(part, ctx.b, c), JointRole::Socket});
  }
  return out;
}

}  // namespace rif::plugins::joints

namespace rif::plugins {

void register_joints_dovetail(Registry& registry) {
  registry.add_plugin<joints::Dovetail>(PluginKind::Joint, "dovetail",
                                        "a stopped sliding dovetail, tail on A; free one way along the tail");
}

}  // namespace rif::plugins
