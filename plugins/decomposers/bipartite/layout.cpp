// Editing one design's cages while keeping its semantics (paper section 4, step 3: "we may
// slightly translate adjacent cages to avoid cage collision and to enforce the contact and
// alignment constraints"). Only translations of neighbours are made, never resizes of them: a
// neighbour that would have to change size makes the edit fail, and the correspondence that
// asked for it is discarded, as the paper discards pairs whose resize breaks the constraints.

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "engine.hpp"

namespace rif::plugins::decomposers::engine {

namespace {

Length face(const Box& b, int ax, int side) { return side ? b.max[ax] : b.min[ax]; }

Length abs_length(Length v) { return v < 0 ? -v : v; }

// The box `old` resized to `size` with each changed axis anchored: 0 keeps the min face, 1 the
// max face, 2 the centre.
Box anchored(const Box& old, const Vec3i& size, const std::array<int, 3>& anchor) {
  Box b = old;
  for (int ax = 0; ax < 3; ++ax) {
    const Length have = old.max[ax] - old.min[ax];
    if (have == size[ax]) continue;
    switch (anchor[ax]) {
      case 0:
        b.max[ax] = old.min[ax] + size[ax];
        break;
      case 1:
        b.min[ax] = old.max[ax] - size[ax];
        break;
      default:
        b.min[ax] = old.min[ax] + (have - size[ax]) / 2;
        b.max[ax] = b.min[ax] + size[ax];
        break;
    }
  }
  return b;
}

// Anchoring number `combo` (0 .. 3^changed.size() - 1) of the changed axes, in base 3 (see
// anchored()).
std::array<int, 3> anchoring(int combo, const std::vector<int>& changed) {
  std::array<int, 3> anchor{0, 0, 0};
  for (int ax : changed) {
    anchor[static_cast<std::size_t>(ax)] = combo % 3;
    combo /= 3;
  }
  return anchor;
}

}  // namespace

std::optional<Length> PlaneGroup::face_at(const Piece& piece, const Box* box) const {
  if (!piece.alive) return std::nullopt;
  return face(box ? *box : piece.box, axis(normal), sign(normal) > 0 ? 1 : 0);
}

bool PlaneGroup::coplanar(const std::vector<Piece>& all, const std::vector<Box>* boxes,
                          const std::vector<PieceFace>* ignored) const {
  const int ax = axis(normal);
  const int side = sign(normal) > 0 ? 1 : 0;
  bool seen = false;
  Length at = 0;
  for (int p : pieces) {
    const std::size_t i = static_cast<std::size_t>(p);
    if (!all[i].alive) continue;
    if (ignored && std::any_of(ignored->begin(), ignored->end(),
                               [&](const PieceFace& f) { return f.piece == p && f.normal == normal; }))
      continue;
    const Length c = face(boxes ? (*boxes)[i] : all[i].box, ax, side);
    if (seen && at != c) return false;
    seen = true;
    at = c;
  }
  return true;
}

void DesignState::refresh_touches() {
  // The contacts as the pair loop finds them (each pair once), then laid out piece by piece,
  // each piece's in the order found, which is the order of the other pieces' indices. The
  // scratch list keeps its capacity across the many refreshes of a run.
  struct Found {
    std::size_t a;
    std::size_t b;
    Direction normal;
  };
  thread_local std::vector<Found> found;
  found.clear();
  touch_start.assign(pieces.size() + 1, 0);
  for (std::size_t a = 0; a < pieces.size(); ++a) {
    if (!pieces[a].alive) continue;
    for (std::size_t b = a + 1; b < pieces.size(); ++b) {
      if (!pieces[b].alive) continue;
      const auto c = face_contact(pieces[a].box, pieces[b].box);
      if (!c) continue;
      found.push_back(Found{a, b, c->normal});
      ++touch_start[a + 1];
      ++touch_start[b + 1];
    }
  }
  for (std::size_t p = 0; p < pieces.size(); ++p) touch_start[p + 1] += touch_start[p];
  touch_list.resize(touch_start.back());
  // Where the next contact of each piece goes (touch_start[p + 1] once it has all of them).
  thread_local std::vector<std::size_t> next;
  next.assign(touch_start.begin(), touch_start.end() - 1);
  for (const Found& f : found) {
    touch_list[next[f.a]++] = Touch{static_cast<int>(f.b), f.normal};
    touch_list[next[f.b]++] = Touch{static_cast<int>(f.a), opposite(f.normal)};
  }
}

std::vector<int> DesignState::alive() const {
  std::vector<int> out;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (pieces[p].alive) out.push_back(static_cast<int>(p));
  }
  return out;
}

Edit propose_edit(const Problem& problem, const DesignState& design, int design_index,
                  const std::vector<std::pair<int, Box>>& changes, bool follow_flush,
                  const std::vector<PieceFace>* remade) {
  const bool given_apart = remade != nullptr;
  const std::vector<Piece>& pieces = design.pieces;
  const std::size_t n = pieces.size();
  const Params& params = problem.params();
  const Length max_move = problem.max_move(design_index);
  const Length floor = problem.floor(design_index);
  // Per-thread scratch: an edit is proposed thousands of times per run, and the runs go on
  // in parallel, each call finishing before its thread takes other work.
  struct Event {
    int piece;
    int ax;
    int side;
    Length delta;
  };
  struct Scratch {
    std::vector<Box> nb;
    std::vector<std::uint8_t> state;
    std::vector<std::uint8_t> axes;
    std::vector<int> touched;
    std::vector<Event> queue;
    std::vector<FailKind> given_failures;
    std::vector<int> alive;
  };
  thread_local Scratch scratch;
  std::vector<Box>& nb = scratch.nb;
  nb.resize(n);
  for (std::size_t i = 0; i < n; ++i) nb[i] = pieces[i].box;
  // 0: untouched, 1: given by the caller (fixed), 2: translated by the propagation.
  std::vector<std::uint8_t>& state = scratch.state;
  state.assign(n, 0);
  std::vector<std::uint8_t>& axes = scratch.axes;
  axes.assign(n, 0);
  std::vector<int>& touched = scratch.touched;
  touched.clear();
  std::vector<Event>& queue = scratch.queue;
  queue.clear();
  Edit edit;

  for (const auto& [p, box] : changes) {
    const std::size_t i = static_cast<std::size_t>(p);
    nb[i] = box;
    state[i] = 1;
    touched.push_back(p);
    for (int ax = 0; ax < 3; ++ax) {
      for (int side = 0; side < 2; ++side) {
        const Length delta = face(box, ax, side) - face(pieces[i].box, ax, side);
        if (delta != 0) queue.push_back({p, ax, side, delta});
      }
    }
  }

  // The checks of piece i's new box on its own, not against the other pieces.
  const auto own_failure = [&](std::size_t i) {
    const Box& old = pieces[i].box;
    const Box& now = nb[i];
    if (!now.is_proper()) return FailKind::BreaksSemantics;
    if (now.size() != old.size()) {
      if (relative_change(now, pieces[i].ref) > params.alpha + 1e-12) return FailKind::ResizeTooLarge;
    } else {
      // The bound is on the cage's total translation, so that many small moves cannot add up
      // to a large one.
      const Vec3i total = pieces[i].moved + (now.min - old.min);
      if (std::max({abs_length(total.x), abs_length(total.y), abs_length(total.z)}) > max_move)
        return FailKind::BreaksSemantics;
    }
    if (params.keep_floor && old.min.z == floor && now.min.z != floor) return FailKind::BreaksSemantics;
    return FailKind::None;
  };
  // Most edits asked for fail. Unless a given box is resized beyond alpha (ResizeTooLarge, which
  // the checks below find first), every check before the alignments' fails an edit as
  // BreaksSemantics, so the edit is refused at the first sign of such a failure, without
  // propagating or checking the rest: a given box failing on its own, or a translation the
  // checks below would refuse (a cage lifted off the floor or moved too far). With a given box
  // beyond alpha everything is done in order.
  std::vector<FailKind>& given_failures = scratch.given_failures;
  given_failures.clear();
  bool beyond_alpha = false;
  for (int p : touched) {
    given_failures.push_back(own_failure(static_cast<std::size_t>(p)));
    beyond_alpha = beyond_alpha || given_failures.back() == FailKind::ResizeTooLarge;
  }
  if (!beyond_alpha) {
    for (FailKind f : given_failures) {
      if (f != FailKind::None) {
        edit.fail = f;
        return edit;
      }
    }
  }
  // Whether translating piece i by delta along ax makes the checks below refuse the edit (each
  // axis is translated once, so the cage's total translation on it is final).
  const auto refused_translation = [&](std::size_t i, int ax, Length delta) {
    if (params.keep_floor && ax == 2 && pieces[i].box.min.z == floor) return true;
    return abs_length(pieces[i].moved[ax] + delta) > max_move;
  };

  // A piece asked to have its face (ax, side) moved by delta: translate it when it is free on
  // that axis; otherwise check that the face already moves so. False when the edit fails: a
  // contact that cannot be kept (hard), or a translation refused (see above). A flush face that
  // cannot follow only loses its alignment.
  const auto require = [&](int q, int ax, int side, Length delta, bool hard) {
    const std::size_t i = static_cast<std::size_t>(q);
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << ax);
    if (state[i] == 0 || (state[i] == 2 && !(axes[i] & bit))) {
      if (state[i] == 0) touched.push_back(q);
      state[i] = 2;
      axes[i] |= bit;
      nb[i].min[ax] += delta;
      nb[i].max[ax] += delta;
      queue.push_back({q, ax, 0, delta});
      queue.push_back({q, ax, 1, delta});
      return beyond_alpha || !refused_translation(i, ax, delta);
    }
    const Length moved = face(nb[i], ax, side) - face(pieces[i].box, ax, side);
    return moved == delta || !hard;
  };

  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Event ev = queue[head];
    const Box& old = pieces[static_cast<std::size_t>(ev.piece)].box;
    const Length at = face(old, ev.ax, ev.side);
    for (const Touch& t : design.touches(ev.piece)) {
      bool kept = true;
      if (axis(t.normal) == ev.ax) {
        // The neighbour sits on the moving face when the contact normal points out of it.
        if ((sign(t.normal) > 0) != (ev.side == 1)) continue;
        // Two pieces both given by the caller may part (their required contacts are checked
        // below).
        if (given_apart && state[static_cast<std::size_t>(ev.piece)] == 1 &&
            state[static_cast<std::size_t>(t.other)] == 1)
          continue;
        kept = require(t.other, ev.ax, 1 - ev.side, ev.delta, true);
      } else if (follow_flush) {
        const Box& qb = pieces[static_cast<std::size_t>(t.other)].box;
        if (face(qb, ev.ax, ev.side) == at) kept = require(t.other, ev.ax, ev.side, ev.delta, false);
      }
      if (!kept) {
        edit.fail = FailKind::BreaksSemantics;
        return edit;
      }
    }
  }

  std::vector<int>& alive = scratch.alive;
  alive.clear();
  for (std::size_t q = 0; q < n; ++q) {
    if (pieces[q].alive) alive.push_back(static_cast<int>(q));
  }
  double cost = 0.0;
  for (std::size_t k = 0; k < touched.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(touched[k]);
    const Box& old = pieces[i].box;
    const Box& now = nb[i];
    const FailKind own = k < given_failures.size() ? given_failures[k] : own_failure(i);
    if (own != FailKind::None) {
      edit.fail = own;
      return edit;
    }
    if (now.size() == old.size()) {
      const Vec3i t = now.min - old.min;
      cost += static_cast<double>(abs_length(t.x) + abs_length(t.y) + abs_length(t.z));
    }
    for (int q : alive) {
      if (static_cast<std::size_t>(q) != i && now.overlaps_interior(nb[static_cast<std::size_t>(q)])) {
        edit.fail = FailKind::BreaksSemantics;
        return edit;
      }
    }
  }
  for (const auto& [a, b] : design.required) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const std::size_t ib = static_cast<std::size_t>(b);
    if (!state[ia] && !state[ib]) continue;
    if (!face_contact(nb[ia], nb[ib])) {
      edit.fail = FailKind::BreaksSemantics;
      return edit;
    }
  }
  // Paper step 3 moves neighbours "to enforce the contact and alignment constraints": with
  // keep_alignments an input plane group the edit takes apart refuses the edit, as a lost
  // contact does (the correspondence asking for it is discarded). A group only checks what the
  // edit touches and what was co-planar before (with a semantics tolerance a group may start
  // uneven; it is then not held). The faces of two pieces of one cut board are not an input
  // alignment: losing their plane only makes the edit dearer, so that the pieces of a board may
  // still match boards of different thicknesses. Nor are the planes of a contact the caller is
  // remaking (a neighbour slid off a shrinking board to stand beside it): the flush planes of
  // the two, and the neighbour's face that rested on the board, whose plane with other cages
  // standing on that board was the board's doing.
  std::size_t broken = 0;
  for (std::size_t gi = 0; gi < design.planes.size(); ++gi) {
    const PlaneGroup& g = design.planes[gi];
    bool involved = false;
    bool all_given = true;
    for (int p : g.pieces) {
      const std::uint8_t s = state[static_cast<std::size_t>(p)];
      involved = involved || s != 0;
      all_given = all_given && s == 1;
    }
    if (!involved || !g.coplanar(pieces) || g.coplanar(pieces, &nb, remade)) continue;
    const bool contact_remade = given_apart && g.flush && all_given;
    if (params.keep_alignments && g.input && !contact_remade) {
      edit.fail = FailKind::BreaksAlignment;
      edit.broken_plane = static_cast<int>(gi);
      // The boxes as proposed, for a caller that repairs the alignment (resize_edit).
      for (int p : touched) edit.boxes.emplace_back(p, nb[static_cast<std::size_t>(p)]);
      return edit;
    }
    ++broken;
  }
  cost += static_cast<double>(broken) * static_cast<double>(problem.extent(design_index));

  edit.cost = cost;
  edit.boxes.reserve(touched.size());
  for (int p : touched) edit.boxes.emplace_back(p, nb[static_cast<std::size_t>(p)]);
  return edit;
}

namespace {

// How many times resize_edit stretches lagging cages to repair one anchoring's alignments.
constexpr int kAlignRepairRounds = 4;

// Beyond the paper, with keep_alignments: `failed` (a proposal of `changes` that would break
// the input plane group failed.broken_plane) repaired by stretching the group's lagging cages.
// The group's faces that the edit moves all land on one new plane; each member whose face the
// edit leaves behind, untouched by it and shared with no other design, is given a box with that
// face on the new plane (the opposite face kept), appended to `changes`. So a back as tall as
// the uprights beside it grows with them, as the paper resizes a symmetry group together,
// rather than the first resize of either being refused although matching both (each needing
// the same resize) keeps the alignment. The stretch is a resize like any other (within alpha
// of its reference, counted in C3). False when the group cannot be repaired so.
bool align_followers(const RunState& state, int design_index, const Edit& failed,
                     std::vector<std::pair<int, Box>>& changes) {
  const DesignState& design = state.designs[static_cast<std::size_t>(design_index)];
  if (failed.broken_plane < 0) return false;
  const PlaneGroup& g = design.planes[static_cast<std::size_t>(failed.broken_plane)];
  const int ax = axis(g.normal);
  const int side = sign(g.normal) > 0 ? 1 : 0;
  const auto proposed = [&](int p) -> const Box* {
    for (const auto& [q, box] : failed.boxes) {
      if (q == p) return &box;
    }
    return nullptr;
  };
  std::optional<Length> target;
  std::vector<int> lagging;
  for (int p : g.pieces) {
    const Piece& pc = design.pieces[static_cast<std::size_t>(p)];
    if (!pc.alive) continue;
    const Box* now = proposed(p);
    const Length at = face(now ? *now : pc.box, ax, side);
    if (now && at != face(pc.box, ax, side)) {
      if (target && *target != at) return false;
      target = at;
    } else if (now) {
      // Touched by the edit but its face stays: moved across, or given as it is.
      return false;
    } else {
      lagging.push_back(p);
    }
  }
  if (!target || lagging.empty()) return false;
  for (int p : lagging) {
    const Piece& pc = design.pieces[static_cast<std::size_t>(p)];
    if (pc.extra || state.classes[static_cast<std::size_t>(pc.cls)].members.size() > 1) return false;
    Box stretched = pc.box;
    (side ? stretched.max : stretched.min)[ax] = *target;
    if (!stretched.is_proper()) return false;
    changes.emplace_back(p, stretched);
  }
  return true;
}

}  // namespace

Edit resize_edit(const Problem& problem, const RunState& state, int design_index, int piece, const Vec3i& size) {
  const DesignState& design = state.designs[static_cast<std::size_t>(design_index)];
  const Piece& pc = design.pieces[static_cast<std::size_t>(piece)];
  Edit none;
  if (pc.box.size() == size) return none;
  if (size.x <= 0 || size.y <= 0 || size.z <= 0) {
    none.fail = FailKind::ResizeTooLarge;
    return none;
  }

  // Symmetry partners (paper step 3: "in case we resize a cage in a symmetry group ..., other
  // cages in the group should also be resized accordingly"): every whole cage of the group
  // that still has the piece's size, resized the same way mirrored.
  struct Partner {
    int piece;
    std::uint8_t flip;
  };
  std::vector<Partner> partners;
  if (pc.group >= 0) {
    for (std::size_t q = 0; q < design.pieces.size(); ++q) {
      const Piece& other = design.pieces[q];
      if (static_cast<int>(q) == piece || !other.alive || other.group != pc.group) continue;
      if (other.box.size() != pc.box.size()) continue;
      const std::uint8_t flip = problem.flip(design_index, piece, static_cast<int>(q));
      if (flip == 0xFF) continue;
      // A partner that is already a part shared with other designs cannot change alone.
      if (state.classes[static_cast<std::size_t>(other.cls)].members.size() > 1) {
        none.fail = FailKind::BreaksSemantics;
        return none;
      }
      partners.push_back({static_cast<int>(q), flip});
    }
  }

  std::vector<int> changed;
  for (int ax = 0; ax < 3; ++ax) {
    if (pc.box.size()[ax] != size[ax]) changed.push_back(ax);
  }
  int combos = 1;
  for (std::size_t k = 0; k < changed.size(); ++k) combos *= 3;

  Edit best;
  best.fail = FailKind::BreaksSemantics;
  best.cost = std::numeric_limits<double>::infinity();
  FailKind worst = FailKind::None;
  int worst_plane = -1;
  // The strongest failure of the anchorings tried, with the plane it would break (for the
  // report of unmatched cages).
  const auto note = [&](const Edit& e) {
    if (static_cast<int>(e.fail) <= static_cast<int>(worst)) return;
    worst = e.fail;
    worst_plane = e.broken_plane;
  };
  // One anchoring's given boxes, and the same with lagging cages stretched (both reused from
  // one anchoring to the next).
  std::vector<std::pair<int, Box>> changes;
  std::vector<std::pair<int, Box>> stretched;
  // propose_edit of `changes`, and while it would break an input alignment, again with the
  // group's lagging cages stretched to the plane (see align_followers); the first failure is
  // noted.
  const auto attempt = [&](bool follow, const std::vector<PieceFace>* remade) {
    stretched = changes;
    Edit e = propose_edit(problem, design, design_index, stretched, follow, remade);
    if (e.fail != FailKind::None) note(e);
    for (int round = 0; round < kAlignRepairRounds && e.fail == FailKind::BreaksAlignment; ++round) {
      if (!align_followers(state, design_index, e, stretched)) break;
      e = propose_edit(problem, design, design_index, stretched, follow, remade);
    }
    return e;
  };
  for (int combo = 0; combo < combos; ++combo) {
    const std::array<int, 3> anchor = anchoring(combo, changed);
    changes.clear();
    changes.emplace_back(piece, anchored(pc.box, size, anchor));
    for (const Partner& partner : partners) {
      // A mirror across an axis swaps which face of that axis is the anchored one.
      std::array<int, 3> mirrored = anchor;
      for (int ax = 0; ax < 3; ++ax) {
        if ((partner.flip >> ax) & 1u) {
          int& a = mirrored[static_cast<std::size_t>(ax)];
          if (a == 0)
            a = 1;
          else if (a == 1)
            a = 0;
        }
      }
      const Box& ob = design.pieces[static_cast<std::size_t>(partner.piece)].box;
      changes.emplace_back(partner.piece, anchored(ob, size, mirrored));
    }
    for (int follow = 1; follow >= 0; --follow) {
      Edit e = attempt(follow == 1, nullptr);
      if (e.fail == FailKind::None) {
        if (e.cost < best.cost) best = std::move(e);
        break;
      }
    }
  }
  // Beyond the paper: a cage that shrinks (on every changed axis) and carries neighbours on the
  // strip it gives up lets them slide into the freed space: a neighbour touching it across
  // another axis, wholly on the removed strip and flush with the new end, is moved across the
  // cage's thickness so that it touches the new end instead (a side standing on a bottom board
  // that was fused with the side's foot goes down to the floor beside the board).
  bool shrinks = !changed.empty() && partners.empty();
  for (int ax : changed) shrinks = shrinks && size[ax] < pc.box.size()[ax];
  if (shrinks && best.cost == std::numeric_limits<double>::infinity()) {
    for (int combo = 0; combo < combos; ++combo) {
      const Box nb = anchored(pc.box, size, anchoring(combo, changed));
      changes.clear();
      changes.emplace_back(piece, nb);
      // The slid neighbours' faces that rested on the piece (see propose_edit).
      std::vector<PieceFace> remade;
      bool any = false;
      for (const Touch& t : design.touches(piece)) {
        const int b = axis(t.normal);
        if (std::find(changed.begin(), changed.end(), b) != changed.end()) continue;
        const Box& ob = design.pieces[static_cast<std::size_t>(t.other)].box;
        bool off = false;
        bool flush = false;
        for (int ax : changed) {
          if (ob.max[ax] <= nb.min[ax] || ob.min[ax] >= nb.max[ax]) off = true;
          if (ob.max[ax] == nb.min[ax] || ob.min[ax] == nb.max[ax]) flush = true;
        }
        if (!off) continue;
        if (!flush) {
          any = false;
          break;
        }
        Box moved = ob;
        const Length by = static_cast<Length>(-sign(t.normal)) * pc.box.size()[b];
        moved.min[b] += by;
        moved.max[b] += by;
        changes.emplace_back(t.other, moved);
        remade.push_back(PieceFace{t.other, opposite(t.normal)});
        any = true;
      }
      if (!any) continue;
      for (int follow = 1; follow >= 0; --follow) {
        Edit e = attempt(follow == 1, &remade);
        if (e.fail == FailKind::None) {
          if (e.cost < best.cost) best = std::move(e);
          break;
        }
      }
    }
  }
  if (best.cost == std::numeric_limits<double>::infinity()) {
    best.fail = worst == FailKind::None ? FailKind::BreaksSemantics : worst;
    best.broken_plane = best.fail == FailKind::BreaksAlignment ? worst_plane : -1;
    best.boxes.clear();
  }
  return best;
}

const Edit& ResizeMemo::resize(const Problem& problem, const RunState& state, int design_index, int piece,
                               const Vec3i& size) {
  const Key key{state.designs[static_cast<std::size_t>(design_index)].revision, design_index, piece, size};
  auto it = edits_.find(key);
  if (it == edits_.end()) it = edits_.emplace(key, resize_edit(problem, state, design_index, piece, size)).first;
  return it->second;
}

void commit(RunState& state, int design_index, const Edit& edit) {
  DesignState& design = state.designs[static_cast<std::size_t>(design_index)];
  for (const auto& [p, box] : edit.boxes) {
    Piece& pc = design.pieces[static_cast<std::size_t>(p)];
    if (box.size() == pc.box.size()) {
      // A move carries the reference along: only resizing counts as a change of the cage.
      const Vec3i t = box.min - pc.box.min;
      pc.ref = pc.ref.translated(t);
      pc.moved += t;
    }
    pc.box = box;
    PartClass& cls = state.classes[static_cast<std::size_t>(pc.cls)];
    if (cls.members.size() == 1) {
      cls.size = box.size();
      cls.members[0].perm = {0, 1, 2};
    }
  }
  design.refresh_touches();
  mark_changed(state, design_index);
}

std::pair<int, int> split_piece(RunState& state, int d, int p, int split_axis, Length at) {
  DesignState& design = state.designs[static_cast<std::size_t>(d)];
  const Piece parent = design.pieces[static_cast<std::size_t>(p)];
  const int lower = static_cast<int>(design.pieces.size());
  const int upper = lower + 1;

  Piece lo = parent;
  lo.box.max[split_axis] = at;
  Piece hi = parent;
  hi.box.min[split_axis] = at;
  // Each piece is measured against the part of the parent's reference on its side of the cut;
  // a piece beyond the reference has an empty one, so it can never pass the alpha bound.
  lo.ref.max[split_axis] = std::max(lo.ref.min[split_axis], std::min(lo.ref.max[split_axis], at));
  hi.ref.min[split_axis] = std::min(hi.ref.max[split_axis], std::max(hi.ref.min[split_axis], at));
  for (Piece* c : {&lo, &hi}) {
    c->parent = p;
    c->lower = c->upper = -1;
    c->split_axis = -1;
    c->group = -1;
    c->alive = true;
    c->at_split = Box{};
  }
  lo.cls = static_cast<int>(state.classes.size());
  hi.cls = lo.cls + 1;
  for (int k = 0; k < 2; ++k) {
    const Piece& c = k == 0 ? lo : hi;
    PartClass cls;
    cls.size = c.box.size();
    cls.members.push_back(Member{d, k == 0 ? lower : upper, {0, 1, 2}});
    cls.designs = std::uint64_t{1} << d;
    state.classes.push_back(std::move(cls));
  }
  mark_members_changed(state, parent.cls);
  PartClass& old_class = state.classes[static_cast<std::size_t>(parent.cls)];
  old_class.alive = false;
  old_class.members.clear();
  old_class.designs = 0;

  design.pieces.push_back(lo);
  design.pieces.push_back(hi);
  Piece& cut = design.pieces[static_cast<std::size_t>(p)];
  cut.alive = false;
  cut.lower = lower;
  cut.upper = upper;
  cut.split_axis = split_axis;
  cut.split_at = at;
  cut.at_split = parent.box;
  cut.group = -1;

  // The parent's required contacts pass to the pieces that touch the neighbour; the two pieces
  // must stay together.
  std::vector<std::pair<int, int>> required;
  required.reserve(design.required.size() + 2);
  for (const auto& [a, b] : design.required) {
    if (a != p && b != p) {
      required.emplace_back(a, b);
      continue;
    }
    const int other = a == p ? b : a;
    const Box& ob = design.pieces[static_cast<std::size_t>(other)].box;
    for (int c : {lower, upper}) {
      if (face_contact(design.pieces[static_cast<std::size_t>(c)].box, ob)) required.emplace_back(c, other);
    }
  }
  required.emplace_back(lower, upper);
  design.required = std::move(required);

  for (PlaneGroup& g : design.planes) {
    const auto it = std::find(g.pieces.begin(), g.pieces.end(), p);
    if (it == g.pieces.end()) continue;
    g.pieces.erase(it);
    const int ax = axis(g.normal);
    const int side = sign(g.normal) > 0 ? 1 : 0;
    const Length want = face(parent.box, ax, side);
    for (int c : {lower, upper}) {
      if (face(design.pieces[static_cast<std::size_t>(c)].box, ax, side) == want) g.pieces.push_back(c);
    }
  }

  // The two pieces were one board: their faces along the cut stay co-planar where possible.
  for (int ax = 0; ax < 3; ++ax) {
    if (ax == split_axis) continue;
    for (int sg = 1; sg >= -1; sg -= 2) design.planes.push_back(PlaneGroup{make_direction(ax, sg), {lower, upper}});
  }

  state.failures[static_cast<std::size_t>(d)].resize(design.pieces.size());
  state.split_order[static_cast<std::size_t>(d)].push_back(p);
  design.refresh_touches();
  mark_changed(state, d);
  return {lower, upper};
}

}  // namespace rif::plugins::decomposers::engine
