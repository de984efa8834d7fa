// Post-processing of a co-decomposed state (paper section 4, "Post-processing") and the
// artifact built from it.
//
// - Poses: each common part gets, per design, one of the rotations that fit it in its cage,
//   chosen so that the connections of all designs fall on as few places of the part as possible
//   (the paper initialises the T_{k,i} while simplifying the connections; same-place
//   connections become one half joint).
// - Simplify connections: a connection close to one of another design on the same face of the
//   part is brought onto it by moving the neighbouring cage slightly (Fig. 8 (b, c)), when the
//   move keeps every contact and lowers the number of joint locations overall.
// - Facilitate interlocking: every parts-graph edge in no 3- or 4-cycle gets a connector box
//   touching both of its cages (a 3-cycle), proposed and, with insert_extra_parts, inserted.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "engine.hpp"

namespace rif::plugins::decomposers::engine {

namespace {

// Where each final cage's part is and how it may be posed.
struct Frames {
  std::vector<int> part_of_class;
  std::vector<int> class_of_part;
  std::vector<Vec3i> size;
  std::vector<std::vector<int>> order;
  std::vector<std::vector<int>> cage_of_piece;
  std::vector<std::vector<std::vector<Rotation>>> candidates;
  std::vector<std::vector<int>> chosen;
};

Frames make_frames(const RunState& state) {
  Frames f;
  f.part_of_class.assign(state.classes.size(), -1);
  const std::size_t n = state.designs.size();
  f.order.resize(n);
  f.cage_of_piece.resize(n);
  f.candidates.resize(n);
  f.chosen.resize(n);
  for (std::size_t d = 0; d < n; ++d) {
    const DesignState& ds = state.designs[d];
    const std::function<void(int)> visit = [&](int p) {
      const Piece& pc = ds.pieces[static_cast<std::size_t>(p)];
      if (pc.alive) {
        f.order[d].push_back(p);
      } else if (pc.lower >= 0) {
        visit(pc.lower);
        visit(pc.upper);
      }
    };
    for (std::size_t p = 0; p < ds.pieces.size(); ++p) {
      if (ds.pieces[p].parent < 0 && !ds.pieces[p].extra) visit(static_cast<int>(p));
    }
    for (std::size_t p = 0; p < ds.pieces.size(); ++p) {
      if (ds.pieces[p].extra && ds.pieces[p].alive) f.order[d].push_back(static_cast<int>(p));
    }
    f.cage_of_piece[d].assign(ds.pieces.size(), -1);
    for (std::size_t k = 0; k < f.order[d].size(); ++k)
      f.cage_of_piece[d][static_cast<std::size_t>(f.order[d][k])] = static_cast<int>(k);
    for (int p : f.order[d]) {
      const int c = ds.pieces[static_cast<std::size_t>(p)].cls;
      if (f.part_of_class[static_cast<std::size_t>(c)] < 0) {
        f.part_of_class[static_cast<std::size_t>(c)] = static_cast<int>(f.class_of_part.size());
        f.class_of_part.push_back(c);
        f.size.push_back(ds.pieces[static_cast<std::size_t>(p)].box.size());
      }
    }
  }
  for (std::size_t d = 0; d < n; ++d) {
    const DesignState& ds = state.designs[d];
    f.candidates[d].assign(ds.pieces.size(), {});
    f.chosen[d].assign(ds.pieces.size(), 0);
    for (int p : f.order[d]) {
      const Piece& pc = ds.pieces[static_cast<std::size_t>(p)];
      const Vec3i s = f.size[static_cast<std::size_t>(f.part_of_class[static_cast<std::size_t>(pc.cls)])];
      const Vec3i want = pc.box.size();
      for (const Rotation& r : Rotation::all()) {
        // The box [0, s] turned by r spans |r s| on each axis.
        const Vec3i turned = r.apply(s);
        if (std::abs(turned.x) == want.x && std::abs(turned.y) == want.y && std::abs(turned.z) == want.z)
          f.candidates[d][static_cast<std::size_t>(p)].push_back(r);
      }
    }
  }
  return f;
}

Transform pose_of(const Frames& f, const RunState& state, std::size_t d, int p, int candidate) {
  const Piece& pc = state.designs[d].pieces[static_cast<std::size_t>(p)];
  const Vec3i s = f.size[static_cast<std::size_t>(f.part_of_class[static_cast<std::size_t>(pc.cls)])];
  const Rotation& r = f.candidates[d][static_cast<std::size_t>(p)][static_cast<std::size_t>(candidate)];
  return Transform{r, pc.box.min - r.apply(Box{{0, 0, 0}, s}).min};
}

// A connection of a part in one design, in the part's frame.
struct Conn {
  int design = 0;
  int piece = 0;
  int other = 0;
  Direction face = Direction::PosX;
  Box rect;
};

// The connections of piece p of design d when its part is posed by `pose`.
void connections_of(const RunState& state, std::size_t d, int p, const Transform& pose, std::vector<Conn>& out) {
  const DesignState& ds = state.designs[d];
  const Transform to_local = pose.inverse();
  const Box& box = ds.pieces[static_cast<std::size_t>(p)].box;
  for (const Touch& t : ds.touches(p)) {
    const auto c = face_contact(box, ds.pieces[static_cast<std::size_t>(t.other)].box);
    if (!c) continue;
    out.push_back(Conn{static_cast<int>(d), p, t.other, to_local.apply(c->normal), to_local.apply(c->rectangle)});
  }
}

// Joint locations the connections make (the same greedy rule as rif::joint_locations).
int cluster_count(const std::vector<Conn>& conns, double merge_iou) {
  struct Cluster {
    Direction face;
    Box region;
    std::uint64_t designs;
  };
  thread_local std::vector<Cluster> clusters;
  clusters.clear();
  for (const Conn& c : conns) {
    const std::uint64_t bit = std::uint64_t{1} << c.design;
    bool joined = false;
    for (Cluster& k : clusters) {
      if (k.face != c.face || (k.designs & bit)) continue;
      if (patch_iou(k.region, c.rect, axis(c.face)) >= merge_iou) {
        k.region = k.region.united(c.rect);
        k.designs |= bit;
        joined = true;
        break;
      }
    }
    if (!joined) clusters.push_back(Cluster{c.face, c.rect, bit});
  }
  return static_cast<int>(clusters.size());
}

// The members (design, piece) of each part, in design order.
std::vector<std::vector<std::pair<std::size_t, int>>> members_of(const Frames& f, const RunState& state) {
  std::vector<std::vector<std::pair<std::size_t, int>>> out(f.class_of_part.size());
  for (std::size_t d = 0; d < f.order.size(); ++d) {
    for (int p : f.order[d]) {
      const int part =
          f.part_of_class[static_cast<std::size_t>(state.designs[d].pieces[static_cast<std::size_t>(p)].cls)];
      out[static_cast<std::size_t>(part)].emplace_back(d, p);
    }
  }
  return out;
}

// Picks the poses of every part: the first design keeps the part as its cage lies (identity),
// the others take the combination of candidates with the fewest joint locations (exhaustive up
// to 16 combinations, else coordinate descent from a design-by-design greedy start), the
// first such in candidate order.
void choose_poses(const RunState& state, Frames& f, double merge_iou) {
  const auto members = members_of(f, state);
  std::vector<Conn> all;
  for (const auto& list : members) {
    if (list.empty()) continue;
    std::vector<int> pick(list.size(), 0);
    {
      const auto [d, p] = list[0];
      const auto& cands = f.candidates[d][static_cast<std::size_t>(p)];
      pick[0] = static_cast<int>(std::find(cands.begin(), cands.end(), Rotation()) - cands.begin());
      if (pick[0] >= static_cast<int>(cands.size())) pick[0] = 0;
    }
    if (list.size() > 1) {
      // Connections of every member for every candidate pose, computed once (the contacts once
      // per member, then only mapped into each candidate frame).
      std::vector<std::vector<std::vector<Conn>>> per(list.size());
      for (std::size_t m = 0; m < list.size(); ++m) {
        const auto [d, p] = list[m];
        const std::size_t count = f.candidates[d][static_cast<std::size_t>(p)].size();
        std::vector<Conn> world;
        connections_of(state, d, p, Transform{}, world);
        per[m].resize(count);
        for (std::size_t c = 0; c < count; ++c) {
          if (m == 0 && static_cast<int>(c) != pick[0]) continue;
          const Transform to_local = pose_of(f, state, d, p, static_cast<int>(c)).inverse();
          per[m][c].reserve(world.size());
          for (const Conn& w : world)
            per[m][c].push_back(Conn{w.design, w.piece, w.other, to_local.apply(w.face), to_local.apply(w.rect)});
        }
      }
      const auto count_for = [&](const std::vector<int>& choice, std::size_t upto) {
        all.clear();
        for (std::size_t m = 0; m < upto; ++m) {
          const auto& c = per[m][static_cast<std::size_t>(choice[m])];
          all.insert(all.end(), c.begin(), c.end());
        }
        return cluster_count(all, merge_iou);
      };
      double combos = 1.0;
      for (std::size_t m = 1; m < list.size(); ++m) combos *= static_cast<double>(per[m].size());
      if (combos <= 16.0) {
        std::vector<int> best = pick;
        int best_count = std::numeric_limits<int>::max();
        std::vector<int> cur = pick;
        const std::function<void(std::size_t)> walk = [&](std::size_t m) {
          if (m == list.size()) {
            const int c = count_for(cur, list.size());
            if (c < best_count) {
              best_count = c;
              best = cur;
            }
            return;
          }
          for (std::size_t c = 0; c < per[m].size(); ++c) {
            cur[m] = static_cast<int>(c);
            walk(m + 1);
          }
        };
        walk(1);
        pick = best;
      } else {
        for (std::size_t m = 1; m < list.size(); ++m) {
          int best_count = std::numeric_limits<int>::max();
          int best = 0;
          for (std::size_t c = 0; c < per[m].size(); ++c) {
            pick[m] = static_cast<int>(c);
            const int n = count_for(pick, m + 1);
            if (n < best_count) {
              best_count = n;
              best = static_cast<int>(c);
            }
          }
          pick[m] = best;
        }
        int current = count_for(pick, list.size());
        for (int pass = 0; pass < 4; ++pass) {
          bool better = false;
          for (std::size_t m = 1; m < list.size(); ++m) {
            const int keep = pick[m];
            for (std::size_t c = 0; c < per[m].size(); ++c) {
              if (static_cast<int>(c) == keep) continue;
              pick[m] = static_cast<int>(c);
              const int n = count_for(pick, list.size());
              if (n < current) {
                current = n;
                better = true;
                break;
              }
              pick[m] = keep;
            }
          }
          if (!better) break;
        }
      }
    }
    for (std::size_t m = 0; m < list.size(); ++m)
      f.chosen[list[m].first][static_cast<std::size_t>(list[m].second)] = pick[m];
  }
}

// The joint locations of the listed parts only (the ones a move can change).
int locations_of(const RunState& state, const Frames& f,
                 const std::vector<std::vector<std::pair<std::size_t, int>>>& members, const std::vector<int>& parts,
                 double merge_iou) {
  int total = 0;
  std::vector<Conn> all;
  for (int part : parts) {
    all.clear();
    for (const auto& [d, p] : members[static_cast<std::size_t>(part)]) {
      connections_of(state, d, p, pose_of(f, state, d, p, f.chosen[d][static_cast<std::size_t>(p)]), all);
    }
    total += cluster_count(all, merge_iou);
  }
  return total;
}

// Fig. 8 (b, c): brings nearby connections of different designs together by moving cages.
// A move is tried only when it makes the two patches overlap enough to merge, and kept when
// the joint locations of the parts it touches decrease in number.
void merge_joints(const Problem& problem, RunState& state) {
  const Params& params = problem.params();
  // Moves change no size, so the parts, their candidate poses and the chosen rotations stay
  // valid through the loop (pose translations follow the boxes); build() chooses the final
  // poses again once the cages have settled.
  Frames f = make_frames(state);
  choose_poses(state, f, params.joint_merge_iou);
  const auto members = members_of(f, state);
  for (int iteration = 0; iteration < 64; ++iteration) {
    bool improved = false;
    for (std::size_t part = 0; part < members.size() && !improved; ++part) {
      if (members[part].size() < 2) continue;
      std::vector<Conn> conns;
      for (const auto& [d, p] : members[part])
        connections_of(state, d, p, pose_of(f, state, d, p, f.chosen[d][static_cast<std::size_t>(p)]), conns);
      const Vec3i s = f.size[part];
      const double reach = params.joint_merge_distance * static_cast<double>(std::max({s.x, s.y, s.z}));
      for (std::size_t i = 0; i < conns.size() && !improved; ++i) {
        for (std::size_t j = i + 1; j < conns.size() && !improved; ++j) {
          const Conn& ci = conns[i];
          const Conn& cj = conns[j];
          if (ci.design == cj.design || ci.face != cj.face) continue;
          const int flat = axis(ci.face);
          if (patch_iou(ci.rect, cj.rect, flat) >= params.joint_merge_iou) continue;
          Vec3i twice;
          double far = 0.0;
          for (int ax = 0; ax < 3; ++ax) {
            if (ax == flat) continue;
            twice[ax] = (ci.rect.min[ax] + ci.rect.max[ax]) - (cj.rect.min[ax] + cj.rect.max[ax]);
            far = std::max(far, std::abs(static_cast<double>(twice[ax])) / 2.0);
          }
          if (far == 0.0 || far > reach) continue;
          for (int way = 0; way < 2 && !improved; ++way) {
            // way 0 moves j's neighbour onto i, way 1 i's onto j.
            const Conn& mover = way == 0 ? cj : ci;
            const Conn& target = way == 0 ? ci : cj;
            Vec3i local;
            for (int ax = 0; ax < 3; ++ax) local[ax] = (way == 0 ? twice[ax] : -twice[ax]) / 2;
            if (patch_iou(mover.rect.translated(local), target.rect, flat) < params.joint_merge_iou) continue;
            const std::size_t d = static_cast<std::size_t>(mover.design);
            const Transform pose =
                pose_of(f, state, d, mover.piece, f.chosen[d][static_cast<std::size_t>(mover.piece)]);
            const Vec3i world = pose.rotation.apply(local);
            if (world == Vec3i{}) continue;
            const DesignState& ds = state.designs[d];
            const Box moved_box = ds.pieces[static_cast<std::size_t>(mover.other)].box.translated(world);
            const Edit e = propose_edit(problem, ds, mover.design, {{mover.other, moved_box}}, false);
            if (e.fail != FailKind::None) continue;
            // The parts whose connections the move can change: those of the moved cages and of
            // everything they touch before or after.
            std::vector<int> affected;
            const auto add_piece = [&](int p) {
              const int part =
                  f.part_of_class[static_cast<std::size_t>(state.designs[d].pieces[static_cast<std::size_t>(p)].cls)];
              if (part >= 0 && std::find(affected.begin(), affected.end(), part) == affected.end())
                affected.push_back(part);
            };
            const auto add_around = [&]() {
              for (const auto& [p, box] : e.boxes) {
                add_piece(p);
                for (const Touch& t : state.designs[d].touches(p)) add_piece(t.other);
              }
            };
            // Tried in place and undone by the inverse edit (moves only, so references and
            // totals come back exactly), cheaper than copying the whole state per trial: apply
            // to learn the new neighbours, undo to count before, apply again to count after.
            Edit undo;
            for (const auto& [p, box] : e.boxes)
              undo.boxes.emplace_back(p, state.designs[d].pieces[static_cast<std::size_t>(p)].box);
            add_around();
            commit(state, mover.design, e);
            add_around();
            commit(state, mover.design, undo);
            const int before = locations_of(state, f, members, affected, params.joint_merge_iou);
            commit(state, mover.design, e);
            const int after = locations_of(state, f, members, affected, params.joint_merge_iou);
            if (after < before) {
              improved = true;
            } else {
              commit(state, mover.design, undo);
            }
          }
        }
      }
    }
    if (!improved) return;
  }
}

// Completes a connector candidate `x` along axis v (centred on the contact rectangle, at most
// `side` long) and says whether it is usable: proper, clear of every live piece, and touching
// both boards it joins.
bool fits_connector(Box& x, int v, const Box& rectangle, Length side, const DesignState& ds, const Box& A,
                    const Box& B) {
  const Length r0 = rectangle.min[v];
  const Length r1 = rectangle.max[v];
  const Length len = std::min(side, r1 - r0);
  if (len <= 0) return false;
  x.min[v] = r0 + (r1 - r0 - len) / 2;
  x.max[v] = x.min[v] + len;
  if (!x.is_proper()) return false;
  for (const Piece& pc : ds.pieces) {
    if (pc.alive && pc.box.overlaps_interior(x)) return false;
  }
  return face_contact(x, A) && face_contact(x, B);
}

// A connector touching both a and b (a 3-cycle with them): a cube as thick as the thinner of
// the two, set in the corner where one of them reaches past the other, or across the seam of
// two that meet flush; overlapping nothing.
Box connector(const DesignState& ds, int a, int b) {
  const Box& A = ds.pieces[static_cast<std::size_t>(a)].box;
  const Box& B = ds.pieces[static_cast<std::size_t>(b)].box;
  const auto contact = face_contact(A, B);
  if (!contact) return Box{};
  const int na = axis(contact->normal);
  const int s = sign(contact->normal);
  const Length plane = contact->rectangle.min[na];
  const auto smallest = [](const Box& x) {
    const Vec3i e = x.size();
    return std::min({e.x, e.y, e.z});
  };
  const Length side = std::max<Length>(1, std::min(smallest(A), smallest(B)));
  for (int role = 0; role < 2; ++role) {
    const Box& P = role == 0 ? A : B;  // the cage the connector stands beside
    const Box& O = role == 0 ? B : A;  // the cage whose face it touches across the plane
    const int into = role == 0 ? -s : s;
    for (int u = 0; u < 3; ++u) {
      if (u == na) continue;
      const int v = 3 - na - u;
      for (int su = 1; su >= -1; su -= 2) {
        Box x;
        x.min[na] = into < 0 ? plane - side : plane;
        x.max[na] = into < 0 ? plane : plane + side;
        if (su > 0) {
          const Length w = std::min(side, O.max[u] - P.max[u]);
          if (w <= 0) continue;
          x.min[u] = P.max[u];
          x.max[u] = P.max[u] + w;
        } else {
          const Length w = std::min(side, P.min[u] - O.min[u]);
          if (w <= 0) continue;
          x.min[u] = P.min[u] - w;
          x.max[u] = P.min[u];
        }
        if (fits_connector(x, v, contact->rectangle, side, ds, A, B)) return x;
      }
    }
  }
  // Two boards meeting flush (a back in two halves): a cleat across the seam, against a face
  // the two share, half on each.
  for (int u = 0; u < 3; ++u) {
    if (u == na) continue;
    const int v = 3 - na - u;
    for (int su = 1; su >= -1; su -= 2) {
      const Length fa = su > 0 ? A.max[u] : A.min[u];
      const Length fb = su > 0 ? B.max[u] : B.min[u];
      if (fa != fb) continue;
      const Length half = std::max<Length>(1, side / 2);
      const Length ha = std::min(half, A.max[na] - A.min[na]);
      const Length hb = std::min(half, B.max[na] - B.min[na]);
      Box x;
      x.min[na] = s > 0 ? plane - ha : plane - hb;
      x.max[na] = s > 0 ? plane + hb : plane + ha;
      x.min[u] = su > 0 ? fa : fa - side;
      x.max[u] = su > 0 ? fa + side : fa;
      if (fits_connector(x, v, contact->rectangle, side, ds, A, B)) return x;
    }
  }
  return Box{};
}

void extra_parts(const Problem& problem, RunState& state) {
  const Params& params = problem.params();
  for (std::size_t d = 0; d < state.designs.size(); ++d) {
    std::vector<std::pair<int, int>> done;
    for (;;) {
      DesignState& ds = state.designs[d];
      const std::vector<int> alive = ds.alive();
      std::vector<Box> boxes;
      for (int p : alive) boxes.push_back(ds.pieces[static_cast<std::size_t>(p)].box);
      const PartsGraph graph = PartsGraph::from_boxes(boxes);
      std::optional<std::pair<int, int>> next;
      for (const PartsGraphEdge& e : graph.edges_in_no_short_cycle()) {
        const std::pair<int, int> edge{alive[e.a.value], alive[e.b.value]};
        if (std::find(done.begin(), done.end(), edge) == done.end()) {
          next = edge;
          break;
        }
      }
      if (!next) break;
      done.push_back(*next);
      Proposal pr;
      pr.a = next->first;
      pr.b = next->second;
      pr.box = connector(ds, pr.a, pr.b);
      if (params.insert_extra_parts && pr.box.is_proper()) {
        Piece x;
        x.box = pr.box;
        x.ref = pr.box;
        x.extra = true;
        x.cls = static_cast<int>(state.classes.size());
        pr.piece = static_cast<int>(ds.pieces.size());
        pr.inserted = true;
        ds.pieces.push_back(x);
        PartClass cls;
        cls.size = x.box.size();
        cls.members.push_back(Member{static_cast<int>(d), pr.piece, {0, 1, 2}});
        cls.designs = std::uint64_t{1} << d;
        state.classes.push_back(std::move(cls));
        state.failures[d].resize(ds.pieces.size());
        ds.refresh_touches();
        mark_changed(state, static_cast<int>(d));
      }
      state.proposals[d].push_back(pr);
    }
  }
  // Connectors of one size in different designs can be one common part.
  for (std::size_t d1 = 0; d1 < state.designs.size(); ++d1) {
    for (const Proposal& a : state.proposals[d1]) {
      if (!a.inserted) continue;
      for (std::size_t d2 = d1 + 1; d2 < state.designs.size(); ++d2) {
        for (const Proposal& b : state.proposals[d2]) {
          if (!b.inserted) continue;
          const Vec3i sa = state.designs[d1].pieces[static_cast<std::size_t>(a.piece)].box.size();
          const Vec3i sb = state.designs[d2].pieces[static_cast<std::size_t>(b.piece)].box.size();
          if (cage_similarity(sa, sb) < 1.0 - 1e-12) continue;
          const auto& ca =
              state.classes[static_cast<std::size_t>(state.designs[d1].pieces[static_cast<std::size_t>(a.piece)].cls)];
          const auto& cb =
              state.classes[static_cast<std::size_t>(state.designs[d2].pieces[static_cast<std::size_t>(b.piece)].cls)];
          if (problem.conflict(ca.designs, cb.designs)) continue;
          form(problem, state, static_cast<int>(d1), a.piece, static_cast<int>(d2), b.piece);
        }
      }
    }
  }
}

std::string mm(Length v) { return format_mm(v); }

std::string size_text(const Vec3i& s) { return mm(s.x) + " x " + mm(s.y) + " x " + mm(s.z); }

std::string percent(double v) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << v * 100.0 << "%";
  return o.str();
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace

void postprocess(const Problem& problem, RunState& state) {
  if (problem.params().merge_joints) merge_joints(problem, state);
  if (problem.params().propose_extra_parts) extra_parts(problem, state);
}

Decomposition build(const Problem& problem, const RunResult& result) {
  const Params& params = problem.params();
  const RunState& s = result.state;
  const CageSet& input = problem.cages();
  const std::size_t n = s.designs.size();
  Frames f = make_frames(s);
  choose_poses(s, f, params.joint_merge_iou);

  // Labels: input label, ".a" / ".b" per cut, extra parts after the edge they serve.
  std::vector<std::map<int, std::string>> extra_labels(n);
  std::function<std::string(std::size_t, int)> label = [&](std::size_t d, int p) -> std::string {
    const Piece& pc = s.designs[d].pieces[static_cast<std::size_t>(p)];
    if (pc.extra) {
      const auto it = extra_labels[d].find(p);
      return it != extra_labels[d].end() ? it->second : "extra." + std::to_string(p);
    }
    if (pc.parent < 0) return input.designs[d].cages[static_cast<std::size_t>(pc.origin)].label;
    const Piece& parent = s.designs[d].pieces[static_cast<std::size_t>(pc.parent)];
    return label(d, pc.parent) + (parent.lower == p ? ".a" : ".b");
  };
  for (std::size_t d = 0; d < n; ++d) {
    for (const Proposal& pr : s.proposals[d]) {
      if (pr.inserted) extra_labels[d][pr.piece] = "extra." + label(d, pr.a) + "." + label(d, pr.b);
    }
  }

  Decomposition out;
  const auto members = members_of(f, s);
  for (std::size_t part = 0; part < f.class_of_part.size(); ++part) {
    DecompositionPart dp;
    dp.id = PartId(static_cast<PartId::value_type>(part));
    dp.name = "P" + std::to_string(part + 1);
    dp.size = f.size[part];
    dp.extra = true;
    for (const auto& [d, p] : members[part]) {
      dp.designs.push_back(DesignId(static_cast<DesignId::value_type>(d)));
      if (!s.designs[d].pieces[static_cast<std::size_t>(p)].extra) dp.extra = false;
    }
    out.parts.push_back(std::move(dp));
  }

  for (std::size_t d = 0; d < n; ++d) {
    const DesignState& ds = s.designs[d];
    DecomposedDesign dd;
    dd.design = input.designs[d].design;
    dd.input_cages = input.designs[d].cages.size();
    for (std::size_t k = 0; k < f.order[d].size(); ++k) {
      const int p = f.order[d][k];
      const Piece& pc = ds.pieces[static_cast<std::size_t>(p)];
      DecomposedCage c;
      c.id = CageId(static_cast<CageId::value_type>(k));
      c.label = label(d, p);
      c.box = pc.box;
      c.origin = pc.origin >= 0 ? CageId(static_cast<CageId::value_type>(pc.origin)) : CageId();
      c.reference = pc.ref;
      c.part = PartId(static_cast<PartId::value_type>(f.part_of_class[static_cast<std::size_t>(pc.cls)]));
      c.pose = pose_of(f, s, d, p, f.chosen[d][static_cast<std::size_t>(p)]);
      c.candidate_poses = f.candidates[d][static_cast<std::size_t>(p)];
      c.resize = pc.extra ? 0.0 : relative_change(pc.box, pc.ref);
      c.moved = pc.moved;
      c.extra = pc.extra;
      dd.cages.push_back(std::move(c));
    }
    for (int p : s.split_order[d]) {
      const Piece& pc = ds.pieces[static_cast<std::size_t>(p)];
      dd.splits.push_back(CageSplit{label(d, p), pc.split_axis, pc.split_at, label(d, pc.lower), label(d, pc.upper)});
    }
    dd.refresh_parts_graph();
    const auto cage_id = [&](int p) {
      const int k = f.cage_of_piece[d][static_cast<std::size_t>(p)];
      return k >= 0 ? CageId(static_cast<CageId::value_type>(k)) : CageId();
    };
    for (const Proposal& pr : s.proposals[d]) {
      ExtraPartProposal ep;
      ep.a = cage_id(pr.a);
      ep.b = cage_id(pr.b);
      ep.box = pr.box;
      ep.inserted = pr.inserted;
      if (pr.inserted) ep.cage = cage_id(pr.piece);
      const std::string edge = "edge " + label(d, pr.a) + " - " + label(d, pr.b) + " is in no 3- or 4-cycle";
      if (!pr.box.is_proper()) {
        ep.message = edge + ": no room for a connector touching both; add a part by hand";
      } else {
        ep.message = edge + (pr.inserted ? ": inserted a " : ": insert a ") + size_text(pr.box.size()) +
                     " mm connector at " + format_mm(pr.box) + " mm";
      }
      dd.extra_parts.push_back(std::move(ep));
    }
    dd.c3 = design_c3(problem, s, static_cast<int>(d));
    // The input's alignments come first in the list (pieces of cuts add theirs after them).
    dd.alignments_total = problem.initial().designs[d].planes.size();
    for (std::size_t gi = 0; gi < dd.alignments_total && gi < ds.planes.size(); ++gi) {
      if (ds.planes[gi].coplanar(ds.pieces)) ++dd.alignments_kept;
    }
    out.designs.push_back(std::move(dd));
  }

  // The pair graphs: input cages as nodes, the cuts replayed, an edge per shared part.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      DesignPairGraph pg;
      pg.left = DesignId(static_cast<DesignId::value_type>(i));
      pg.right = DesignId(static_cast<DesignId::value_type>(j));
      std::vector<std::vector<CorrespondenceNodeId>> node(2);
      for (int side = 0; side < 2; ++side) {
        const std::size_t d = side == 0 ? i : j;
        const DesignState& ds = s.designs[d];
        node[static_cast<std::size_t>(side)].assign(ds.pieces.size(), CorrespondenceNodeId());
        for (std::size_t p = 0; p < ds.pieces.size(); ++p) {
          const Piece& pc = ds.pieces[p];
          if (pc.parent >= 0 || pc.extra) continue;
          node[static_cast<std::size_t>(side)][p] =
              pg.graph.add_node(side == 0 ? Side::Left : Side::Right, pc.alive ? pc.box : pc.at_split,
                                CageId(static_cast<CageId::value_type>(pc.origin)));
        }
      }
      for (int side = 0; side < 2; ++side) {
        const std::size_t d = side == 0 ? i : j;
        const DesignState& ds = s.designs[d];
        auto& nodes = node[static_cast<std::size_t>(side)];
        for (int p : s.split_order[d]) {
          const Piece& pc = ds.pieces[static_cast<std::size_t>(p)];
          const CorrespondenceNodeId id = nodes[static_cast<std::size_t>(p)];
          if (!id.valid()) continue;
          const Box gb = pg.graph.box(id);
          const Length size = gb.max[pc.split_axis] - gb.min[pc.split_axis];
          if (size < 2) continue;
          const Length offset = std::clamp<Length>(pc.split_at - pc.at_split.min[pc.split_axis], 1, size - 1);
          const auto [lo, hi] = pg.graph.split(side == 0 ? Side::Left : Side::Right, id, pc.split_axis, offset);
          nodes[static_cast<std::size_t>(pc.lower)] = lo;
          nodes[static_cast<std::size_t>(pc.upper)] = hi;
        }
      }
      for (const auto& list : members) {
        int pi = -1;
        int pj = -1;
        for (const auto& [d, p] : list) {
          if (d == i) pi = p;
          if (d == j) pj = p;
        }
        if (pi < 0 || pj < 0) continue;
        const CorrespondenceNodeId li = node[0][static_cast<std::size_t>(pi)];
        const CorrespondenceNodeId rj = node[1][static_cast<std::size_t>(pj)];
        if (!li.valid() || !rj.valid()) continue;
        const auto rot =
            CorrespondenceGraph::aligning_rotation(s.designs[i].pieces[static_cast<std::size_t>(pi)].box.size(),
                                                   s.designs[j].pieces[static_cast<std::size_t>(pj)].box.size());
        if (rot) pg.graph.add_edge(li, rj, 1.0, *rot);
      }
      for (int p : f.order[i]) pg.left_nodes.push_back(node[0][static_cast<std::size_t>(p)]);
      for (int p : f.order[j]) pg.right_nodes.push_back(node[1][static_cast<std::size_t>(p)]);
      out.pairs.push_back(std::move(pg));
    }
  }

  // "the alignment of the +z faces of cage_1, cage_2 at 700 mm in cot", from the group's alive
  // pieces as they end (an enforced group is still co-planar).
  const auto describe_plane = [&](int d, int plane) -> std::string {
    if (d < 0 || plane < 0) return "an alignment";
    const DesignState& ds = s.designs[static_cast<std::size_t>(d)];
    const PlaneGroup& g = ds.planes[static_cast<std::size_t>(plane)];
    std::string names;
    std::optional<Length> at;
    for (int p : g.pieces) {
      const std::optional<Length> c = g.face_at(ds.pieces[static_cast<std::size_t>(p)]);
      if (!c) continue;
      if (!at) at = c;
      names += (names.empty() ? "" : ", ") + label(static_cast<std::size_t>(d), p);
    }
    const std::string where = at ? " at " + mm(*at) + " mm" : std::string();
    return std::string(g.flush ? "the flush plane" : "the alignment") + " of the " + std::string(to_string(g.normal)) +
           " faces of " + names + where + " in " + input.designs[static_cast<std::size_t>(d)].design;
  };

  // Unmatched cages and why (the failure cases of Fig. 19, told apart by what was tried).
  for (std::size_t d = 0; d < n; ++d) {
    const DesignState& ds = s.designs[d];
    for (std::size_t k = 0; k < f.order[d].size(); ++k) {
      const int p = f.order[d][k];
      const Piece& pc = ds.pieces[static_cast<std::size_t>(p)];
      if (pc.extra || s.classes[static_cast<std::size_t>(pc.cls)].members.size() != 1) continue;
      UnmatchedCage u;
      u.design = DesignId(static_cast<DesignId::value_type>(d));
      u.cage = CageId(static_cast<CageId::value_type>(k));
      u.label = label(d, p);
      for (std::size_t e = 0; e < n; ++e) {
        if (e == d) continue;
        for (int q : f.order[e]) {
          const Piece& qc = s.designs[e].pieces[static_cast<std::size_t>(q)];
          if (qc.extra) continue;
          const double sim = cage_similarity(pc.box.size(), qc.box.size());
          if (sim > u.closest_similarity) {
            u.closest_similarity = sim;
            u.closest_design = input.designs[e].design;
            u.closest_cage = label(e, q);
          }
        }
      }
      const Failure& fl = s.failures[d][static_cast<std::size_t>(p)];
      const std::string who = "cage '" + u.label + "' of " + input.designs[d].design;
      const std::string partner = fl.design >= 0
                                      ? "'" + label(static_cast<std::size_t>(fl.design), fl.piece) + "' of " +
                                            input.designs[static_cast<std::size_t>(fl.design)].design
                                      : std::string();
      const std::string closest = u.closest_design.empty() ? std::string("no cage")
                                                           : "'" + u.closest_cage + "' of " + u.closest_design +
                                                                 " (similarity " + fixed(u.closest_similarity, 3) + ")";
      if (n < 2) {
        u.reason = UnmatchedReason::NoOtherDesign;
        u.message = who + " has no other design to share a part with";
      } else {
        switch (fl.kind) {
          case FailKind::BreaksSemantics:
            u.reason = UnmatchedReason::BreaksSemantics;
            u.message = who + " is unmatched: resizing it to match " + partner +
                        " would break a contact, overlap a neighbour or move one too far (different substructure)";
            break;
          case FailKind::ResizeTooLarge:
            u.reason = UnmatchedReason::ResizeTooLarge;
            u.message = who + " is unmatched: matching " + partner + " needs a resize of " + percent(fl.value) +
                        ", more than alpha = " + percent(params.alpha);
            break;
          case FailKind::DifferentSubstructure:
            u.reason = UnmatchedReason::DifferentSubstructure;
            u.message = who + " is unmatched: a split into cages of " +
                        input.designs[static_cast<std::size_t>(fl.design)].design + " (similarity " +
                        fixed(fl.value, 3) + ") could not be matched piece by piece (different substructure)";
            break;
          case FailKind::BreaksAlignment:
            u.reason = UnmatchedReason::BreaksAlignment;
            u.message = who + " is unmatched: matching " + partner + " would break " +
                        describe_plane(fl.plane_design, fl.plane) + " (alignments are kept: keep_alignments)";
            break;
          case FailKind::PartnersTaken:
            u.reason = UnmatchedReason::PartnersTaken;
            u.message = who + " is unmatched: the similar cages (" + partner +
                        ") are used by other correspondences that it cannot join";
            break;
          case FailKind::None:
            u.reason = UnmatchedReason::SizeTooDifferent;
            u.message = who + " is unmatched: sizes too different; the most similar is " + closest +
                        ", not above sigma = " + fixed(params.sigma, 3) + ", and no split fits";
            break;
        }
      }
      out.unmatched.push_back(std::move(u));
    }
  }

  DecompositionStats& st = out.stats;
  st.objective = result.objective;
  st.c1 = result.c1;
  st.c2 = result.c2;
  st.c3 = result.c3;
  st.common_parts = out.parts.size();
  for (const DecompositionPart& p : out.parts) st.correspondences += p.designs.size() * (p.designs.size() - 1) / 2;
  for (const DecomposedDesign& d : out.designs) {
    for (const DecomposedCage& c : d.cages) {
      st.total_resize += c.resize;
      st.max_resize = std::max(st.max_resize, c.resize);
    }
    st.splits += d.splits.size();
  }
  st.run = result.run;

  const auto locations = joint_locations(out, params.joint_merge_iou);
  for (std::size_t p = 0; p < out.parts.size(); ++p) out.parts[p].joints = locations[p];
  return out;
}

}  // namespace rif::plugins::decomposers::engine
