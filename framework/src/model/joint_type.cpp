#include "rif/model/joint_type.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rif {

std::string_view to_string(JointConfiguration c) {
  switch (c) {
    case JointConfiguration::Butt: return "butt";
    case JointConfiguration::EndToFace: return "end_to_face";
    case JointConfiguration::FaceToEnd: return "face_to_end";
    case JointConfiguration::Corner: return "corner";
    case JointConfiguration::Cross: return "cross";
    case JointConfiguration::TeeLap: return "tee_lap";
    case JointConfiguration::Offset: return "offset";
  }
  return "offset";
}

bool JointContext::a_ends() const { return a_past_count(0) == 0 && a_past_count(1) == 0; }
bool JointContext::b_ends() const { return b_past_count(0) == 0 && b_past_count(1) == 0; }
Length JointContext::a_thickness() const { return a.size()[axis(contact.normal)]; }
Length JointContext::b_thickness() const { return b.size()[axis(contact.normal)]; }
Length JointContext::plane() const { return contact.rectangle.min[axis(contact.normal)]; }

namespace {

// Which tangent axes (0 or 1) a part runs past the rectangle along, given its past flags.
int past_axes_mask(const std::array<std::array<bool, 2>, 2>& past) {
  int mask = 0;
  for (int k = 0; k < 2; ++k)
    if (past[k][0] || past[k][1]) mask |= 1 << k;
  return mask;
}

int sides(const std::array<std::array<bool, 2>, 2>& past) {
  return int(past[0][0]) + int(past[0][1]) + int(past[1][0]) + int(past[1][1]);
}

JointConfiguration classify(const JointContext& c) {
  const bool ae = c.a_ends();
  const bool be = c.b_ends();
  if (ae && be) return JointConfiguration::Butt;
  // One part ends: it is an L when the other runs past on a single side only (the end part is
  // flush with the face part's end), a T otherwise.
  if (ae) return sides(c.b_past) == 1 ? JointConfiguration::Corner : JointConfiguration::EndToFace;
  if (be) return sides(c.a_past) == 1 ? JointConfiguration::Corner : JointConfiguration::FaceToEnd;
  // Neither ends. Because the rectangle is the intersection of the two faces, A and B can only
  // both run past along one axis on opposite sides; that is an offset, not a crossing.
  const int am = past_axes_mask(c.a_past);
  const int bm = past_axes_mask(c.b_past);
  if ((am & bm) != 0 || (am | bm) != 3) return JointConfiguration::Offset;
  const int ka = am == 1 ? 0 : 1;
  const int kb = 1 - ka;
  const int na = c.a_past_count(ka);
  const int nb = c.b_past_count(kb);
  if (na == 2 && nb == 2) return JointConfiguration::Cross;
  if (na == 1 && nb == 1) return JointConfiguration::Corner;
  return JointConfiguration::TeeLap;
}

}  // namespace

std::optional<JointContext> make_joint_context(const Box& a, const Box& b) {
  const auto contact = face_contact(a, b);
  if (!contact) return std::nullopt;
  JointContext c;
  c.a = a;
  c.b = b;
  c.contact = *contact;
  const int n = axis(contact->normal);
  int k = 0;
  for (int ax = 0; ax < 3; ++ax)
    if (ax != n) c.tangent_axes[k++] = ax;
  const Box& r = contact->rectangle;
  for (int i = 0; i < 2; ++i) {
    const int ax = c.tangent_axes[i];
    c.a_past[i] = {a.min[ax] < r.min[ax], a.max[ax] > r.max[ax]};
    c.b_past[i] = {b.min[ax] < r.min[ax], b.max[ax] > r.max[ax]};
  }
  c.configuration = classify(c);
  return c;
}

Length mm_to_units(double mm) { return static_cast<Length>(std::llround(mm * double(kUnitsPerMm))); }

Box pocket_for(const Box& added, const Box& host, Length clearance) {
  Box p = added.grown(clearance);
  for (int ax = 0; ax < 3; ++ax) {
    p.min[ax] = std::max(p.min[ax], host.min[ax]);
    p.max[ax] = std::min(p.max[ax], host.max[ax]);
  }
  return p;
}

Box extrude_into(const JointContext& ctx, JointPart part, Length depth) {
  const int n = axis(ctx.contact.normal);
  // The normal points from A to B, so B lies on the side the normal points to.
  const bool towards = (part == JointPart::B) == (sign(ctx.contact.normal) > 0);
  Box r = ctx.contact.rectangle;
  if (towards) r.max[n] = r.min[n] + depth; else r.min[n] = r.max[n] - depth;
  return pocket_for(r, box_of(ctx, part), 0);
}

Box central(const Box& box, int ax, double fraction) {
  const Length len = box.max[ax] - box.min[ax];
  const Length keep = static_cast<Length>(std::floor(double(len) * fraction));
  Box r = box;
  r.min[ax] = box.min[ax] + (len - keep) / 2;
  r.max[ax] = r.min[ax] + keep;
  return r;
}

std::optional<EndFace> end_and_face(const JointContext& ctx) {
  if (ctx.a_ends()) return EndFace{JointPart::A, JointPart::B, ctx.b_past};
  if (ctx.b_ends()) return EndFace{JointPart::B, JointPart::A, ctx.a_past};
  return std::nullopt;
}

const Box& box_of(const JointContext& ctx, JointPart part) { return part == JointPart::A ? ctx.a : ctx.b; }

void JointType::require_free(const JointContext& ctx, Direction free_of_a, std::string_view type) const {
  const auto dirs = free_directions(ctx);
  if (std::find(dirs.begin(), dirs.end(), free_of_a) == dirs.end())
    throw std::invalid_argument(std::string(type) + ": " + std::string(to_string(free_of_a)) +
                                " is not a free direction at this " +
                                std::string(to_string(ctx.configuration)) + " contact");
}

bool mates_with_itself(const JointType& type, const JointContext& ctx, Direction free_of_a, const Transform& pose_a,
                       const Transform& pose_b, Length tolerance) {
  struct Piece {
    CutterOp op;
    Box box;
  };
  std::vector<Piece> on_a, on_b;
  const Transform to_a = pose_a.inverse(), to_b = pose_b.inverse();
  for (const Cutter& c : type.cutters(ctx, free_of_a))
    (c.part == JointPart::A ? on_a : on_b).push_back({c.op, (c.part == JointPart::A ? to_a : to_b).apply(c.box)});
  if (on_a.size() != on_b.size()) return false;
  const auto close = [&](const Box& x, const Box& y) {
    for (int ax = 0; ax < 3; ++ax)
      if (std::abs(x.min[ax] - y.min[ax]) > tolerance || std::abs(x.max[ax] - y.max[ax]) > tolerance) return false;
    return true;
  };
  std::vector<bool> used(on_b.size(), false);
  for (const Piece& p : on_a) {
    bool matched = false;
    for (std::size_t i = 0; i < on_b.size() && !matched; ++i)
      if (!used[i] && on_b[i].op == p.op && close(on_b[i].box, p.box)) matched = used[i] = true;
    if (!matched) return false;
  }
  return true;
}

}  // namespace rif
