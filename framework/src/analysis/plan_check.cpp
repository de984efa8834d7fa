#include "rif/analysis/plan_check.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

namespace rif {

void assign_solution(const JointSubgraph& sub, std::size_t solution, std::span<DirectionCode> plan) {
  const std::vector<Direction>& dirs = sub.solutions.at(solution);
  for (std::size_t t = 0; t < sub.half_joints.size(); ++t) plan[sub.half_joints[t].value] = code_of(dirs[t]);
}

void clear_solution(const JointSubgraph& sub, std::span<DirectionCode> plan) {
  for (const HalfJointId h : sub.half_joints) plan[h.value] = kUnassigned;
}

std::string_view to_string(PlanVerdict verdict) {
  switch (verdict) {
    case PlanVerdict::Valid: return "valid";
    case PlanVerdict::NonCompatible: return "non_compatible";
    case PlanVerdict::NonAssemblable: return "non_assemblable";
    case PlanVerdict::NonInterlocking: return "non_interlocking";
    case PlanVerdict::Unstable: return "unstable";
  }
  return "valid";
}

namespace {

using Word = std::uint64_t;

constexpr DirectionCode opposite_code(DirectionCode c) {
  // kAllDirections is +x -x +y -y +z -z: opposites differ in the lowest bit.
  return static_cast<DirectionCode>(c ^ 1);
}
static_assert(opposite_code(0) == 1 && opposite_code(5) == 4);

const DirectionCode kNegZ = static_cast<DirectionCode>(index(Direction::NegZ));

// Bit rows of six graphs over n parts, [d][part][word], in a buffer reused per thread so that
// the baselines' millions of checks do not allocate. kWords is the row length when known at
// compile time (1: up to 64 parts, every furniture design, whose checks are the inner loop of
// the searches), 0 when given at run time.
template <std::size_t kWords>
struct RowsOf {
  std::size_t n = 0, dynamic_words = 0;
  std::vector<Word>* buffer = nullptr;
  constexpr std::size_t words() const { return kWords ? kWords : dynamic_words; }
  Word* row(int d, std::size_t a) { return buffer->data() + (static_cast<std::size_t>(d) * n + a) * words(); }
  const Word* row(int d, std::size_t a) const {
    return buffer->data() + (static_cast<std::size_t>(d) * n + a) * words();
  }
};

template <std::size_t kWords>
RowsOf<kWords> scratch(std::vector<Word>& buffer, std::size_t n, std::size_t words) {
  const std::size_t size = 6 * n * words;
  if (buffer.size() < size) buffer.resize(size);
  std::fill(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(size), Word{0});
  return RowsOf<kWords>{n, words, &buffer};
}

// The same, starting from a copy of `init` (6 * n * words words) instead of zeros.
template <std::size_t kWords>
RowsOf<kWords> scratch_from(std::vector<Word>& buffer, std::size_t n, std::size_t words, const std::vector<Word>& init) {
  const std::size_t size = 6 * n * words;
  if (buffer.size() < size) buffer.resize(size);
  std::copy(init.begin(), init.begin() + static_cast<std::ptrdiff_t>(size), buffer.begin());
  return RowsOf<kWords>{n, words, &buffer};
}

// The set {0, ..., n - 1} on `words` words, a word at a time.
void first_parts(Word* set, std::size_t n, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w) {
    const std::size_t in_word = n > w * 64 ? std::min<std::size_t>(64, n - w * 64) : 0;
    set[w] = in_word == 64 ? ~Word{0} : ((Word{1} << in_word) - 1);
  }
}

// out[i] = a[i] | b[i] over `cells` words, on plain pointers so that the loop vectorizes (through
// the rows' vector the compiler reloads the buffer pointer at every word). `out` may be `a`.
void unite_rows(Word* out, const Word* a, const Word* b, std::size_t cells) {
  for (std::size_t i = 0; i < cells; ++i) out[i] = a[i] | b[i];
}

void set_bit(Word* row, std::size_t b) { row[b >> 6] |= Word{1} << (b & 63); }
void clear_bit(Word* row, std::size_t b) { row[b >> 6] &= ~(Word{1} << (b & 63)); }

// At most one member (cheaper than a popcount, which without -mpopcnt is a library call).
bool at_most_one(const Word* set, std::size_t words) {
  bool seen = false;
  for (std::size_t w = 0; w < words; ++w) {
    if (!set[w]) continue;
    if (seen || (set[w] & (set[w] - 1))) return false;
    seen = true;
  }
  return true;
}
bool test_bit(const Word* bits, std::size_t b) { return (bits[b >> 6] >> (b & 63)) & 1U; }

// On rows where a and b block each other in every graph (the `joined` table): a becomes free of
// b along f, and b of a along -f.
template <std::size_t kWords>
void free_along(RowsOf<kWords>& g, std::size_t a, std::size_t b, DirectionCode f) {
  clear_bit(g.row(f, a), b);
  clear_bit(g.row(opposite_code(f), b), a);
}

// free_along for every direction in `also` (bit mask of world codes; the corrections of
// PlanCheckOptions::extra_free, nearly always none).
template <std::size_t kWords>
void free_also(RowsOf<kWords>& g, std::size_t a, std::size_t b, std::uint8_t also) {
  for (; also; also &= static_cast<std::uint8_t>(also - 1))
    free_along(g, a, b, static_cast<DirectionCode>(std::countr_zero(also)));
}

// a -> b in every G(d) but those of `free` (bit mask of world codes), b -> a in every G(d)
// but their opposites: a joint that leaves a free of b along `free`.
template <std::size_t kWords>
void add_joint_free(RowsOf<kWords>& g, std::size_t a, std::size_t b, std::uint8_t free) {
  for (int d = 0; d < 6; ++d) {
    if (!((free >> d) & 1U)) set_bit(g.row(d, a), b);
    if (!((free >> opposite_code(static_cast<DirectionCode>(d))) & 1U)) set_bit(g.row(d, b), a);
  }
}

template <std::size_t kWords>
void add_full_block(RowsOf<kWords>& g, std::size_t a, std::size_t b) {
  for (int d = 0; d < 6; ++d) {
    set_bit(g.row(d, a), b);
    set_bit(g.row(d, b), a);
  }
}

// What the plain contacts block, on rows that do not start from the `joined` table.
template <std::size_t kWords, class Plain>
void add_plain(RowsOf<kWords>& g, const std::vector<Plain>& plain) {
  for (const Plain& p : plain) {
    set_bit(g.row(p.normal, p.a), p.b);
    set_bit(g.row(opposite_code(p.normal), p.b), p.a);
  }
}

bool meets(const Word* row, const Word* set, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w)
    if (row[w] & set[w]) return true;
  return false;
}

// Parts reachable from `start` in G(d) within `within`, into `out` (words long).
template <std::size_t kWords>
void closure(const RowsOf<kWords>& g, int d, std::size_t start, const Word* within, Word* out, std::vector<std::uint32_t>& stack) {
  if (g.words() == 1) {
    // Up to 64 parts (all furniture): a breadth-first sweep on one word, frontier at a time,
    // without the stack; the baselines spend most of their time in here.
    const Word* rows = g.row(d, 0);
    const Word inside = within[0];
    Word seen = Word{1} << start, frontier = seen;
    while (frontier) {
      Word next = 0;
      do {
        next |= rows[std::countr_zero(frontier)];
        frontier &= frontier - 1;
      } while (frontier);
      frontier = next & inside & ~seen;
      seen |= frontier;
    }
    out[0] = seen;
    return;
  }
  std::fill(out, out + g.words(), Word{0});
  set_bit(out, start);
  stack.assign(1, static_cast<std::uint32_t>(start));
  while (!stack.empty()) {
    const std::size_t u = stack.back();
    stack.pop_back();
    const Word* row = g.row(d, u);
    for (std::size_t w = 0; w < g.words(); ++w) {
      Word fresh = row[w] & within[w] & ~out[w];
      out[w] |= fresh;
      while (fresh) {
        stack.push_back(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(fresh))));
        fresh &= fresh - 1;
      }
    }
  }
}

bool contains_all(const Word* set, const Word* subset, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w)
    if ((subset[w] & ~set[w]) != 0) return false;
  return true;
}

struct Scratch {
  std::vector<Word> g, r, masks;
  std::vector<Word> pending;  // removable(): groups that left whole and must come apart too
  std::vector<std::uint32_t> stack;
};

Scratch& thread_scratch() {
  thread_local Scratch s;
  return s;
}

// The movable singletons of g among `all` (each row holds only other parts), into `keys`.
template <std::size_t kWords>
void find_keys(const RowsOf<kWords>& g, const Word* all, Word* keys) {
  std::fill(keys, keys + g.words(), Word{0});
  for (std::size_t i = 0; i < g.n; ++i) {
    if (!test_bit(all, i)) continue;
    for (int d = 0; d < 6; ++d) {
      if (!meets(g.row(d, i), all, g.words())) {
        set_bit(keys, i);
        break;
      }
    }
  }
}

// Interlocking with `keys` among `all`: one non-key reaches every non-key in every G(d) (and,
// through G(-d) being the transpose, is reached by them).
template <std::size_t kWords>
bool interlocking(const RowsOf<kWords>& g, const Word* all, const Word* keys, Word* tmp, Word* reach,
                  std::vector<std::uint32_t>& stack) {
  std::size_t first = g.n, count = 0;
  for (std::size_t w = 0; w < g.words(); ++w) {
    tmp[w] = all[w] & ~keys[w];
    count += static_cast<std::size_t>(std::popcount(tmp[w]));
    if (first == g.n && tmp[w]) first = w * 64 + static_cast<std::size_t>(std::countr_zero(tmp[w]));
  }
  if (count <= 1) return true;
  for (int d = 0; d < 6; ++d) {
    closure(g, d, first, all, reach, stack);
    if (!contains_all(reach, tmp, g.words())) return false;
  }
  return true;
}

// Takes `group` out of `remaining`.
void take_out(Word* remaining, const Word* group, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w) remaining[w] &= ~group[w];
}

bool same_set(const Word* a, const Word* b, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w)
    if (a[w] != b[w]) return false;
  return true;
}

std::size_t lowest(const Word* set, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w)
    if (set[w]) return w * 64 + static_cast<std::size_t>(std::countr_zero(set[w]));
  return words * 64;
}

// Straight-line removal on removal rows r. A group that slides out whole must come apart as
// well, so every group taken out is put aside and taken apart in turn (continuing with the rest
// only would pass a design whose removed group is itself locked). Any movable split is as good
// as any other: a disassembly of a set, restricted to a subset, disassembles the subset (a set
// that can move away still can once other parts are gone), so if the whole comes apart, both
// sides of every split do. `transposed`: G_r(-d) is the transpose of G_r(d) (true for joints
// and swept paths alike), which lets a stuck set be tested with one closure per direction
// instead of one per part and direction: a proper subset can move along d exactly when G_r(d)
// on the set is not strongly connected, i.e. some part is not reached from `first` in G_r(d) or
// in G_r(-d). The baselines spend most of their time here, on plans that get stuck.
template <std::size_t kWords>
bool removable(const RowsOf<kWords>& r, bool transposed, Word* remaining, Word* group, Scratch& s) {
  const std::size_t words = r.words();
  // Put-aside groups are disjoint and hold two parts or more: at most n / 2 of them.
  if (s.pending.size() < (r.n / 2 + 1) * words) s.pending.resize((r.n / 2 + 1) * words);
  std::size_t pending = 0;
  for (;;) {
    if (at_most_one(remaining, words)) {
      if (pending == 0) return true;
      --pending;
      std::copy(s.pending.data() + pending * words, s.pending.data() + (pending + 1) * words, remaining);
      continue;
    }
    // Every part that can leave alone leaves, in one sweep.
    bool progress = false;
    for (std::size_t i = 0; i < r.n; ++i) {
      if (!test_bit(remaining, i)) continue;
      for (int d = 0; d < 6; ++d) {
        if (!meets(r.row(d, i), remaining, words)) {
          remaining[i >> 6] &= ~(Word{1} << (i & 63));
          progress = true;
          break;
        }
      }
    }
    if (progress) continue;
    bool found = false;
    if (transposed) {
      // Everyone reachable from `first` in G_r(d) and in G_r(-d) (= reaching it in G_r(d)), for
      // every d, means every graph is strongly connected on the set: nothing can move.
      const std::size_t first = lowest(remaining, words);
      for (int d = 0; d < 6 && !found; ++d) {
        closure(r, d, first, remaining, group, s.stack);
        found = !same_set(group, remaining, words);
      }
    } else {
      for (std::size_t i = 0; i < r.n && !found; ++i) {
        if (!test_bit(remaining, i)) continue;
        for (int d = 0; d < 6 && !found; ++d) {
          closure(r, d, i, remaining, group, s.stack);
          found = !same_set(group, remaining, words);
        }
      }
    }
    if (!found) return false;
    std::copy(group, group + words, s.pending.data() + pending * words);
    ++pending;
    take_out(remaining, group, words);
  }
}

}  // namespace

PlanChecker::PlanChecker(const Decomposition& d, const JointGraphModel& model, PlanCheckOptions options)
    : options_(std::move(options)) {
  half_joints_ = model.half_joints.size();
  // Where each half joint sits in its subgraph, to collect the directions its solutions give.
  std::vector<std::pair<std::size_t, std::size_t>> slot(half_joints_, {0, 0});
  for (std::size_t sg = 0; sg < model.subgraphs.size(); ++sg)
    for (std::size_t t = 0; t < model.subgraphs[sg].half_joints.size(); ++t)
      slot[model.subgraphs[sg].half_joints[t].value] = {sg, t};
  if (!options_.forbidden.empty() && options_.forbidden.size() != d.designs.size())
    throw std::invalid_argument("PlanChecker: forbidden directions given for " +
                                std::to_string(options_.forbidden.size()) + " designs, the decomposition has " +
                                std::to_string(d.designs.size()));
  designs_.resize(d.designs.size());
  for (std::size_t di = 0; di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    DesignTables& t = designs_[di];
    t.n = dd.cages.size();
    t.words = std::max<std::size_t>(1, (t.n + 63) / 64);
    t.incident.resize(t.n);
    t.swept.assign(6 * t.n * t.words, 0);
    std::vector<Box> boxes;
    boxes.reserve(t.n);
    for (const DecomposedCage& c : dd.cages) boxes.push_back(c.box);
    for (int ax = 0; ax < 3; ++ax) {
      for (const auto& [a, b] : overlapping_projections(boxes, ax)) {
        for (const Direction dir : {make_direction(ax, 1), make_direction(ax, -1)}) {
          if (in_swept_path(boxes[a], dir, boxes[b])) set_bit(t.swept.data() + (index(dir) * t.n + a) * t.words, b);
          if (in_swept_path(boxes[b], dir, boxes[a])) set_bit(t.swept.data() + (index(dir) * t.n + b) * t.words, a);
        }
      }
    }
    // Swept paths are symmetric (b lies ahead of a along d exactly when a lies ahead of b along
    // -d); removable() relies on it, so it is checked rather than assumed.
    t.transposed = true;
    for (int dir = 0; dir < 6 && t.transposed; ++dir)
      for (std::size_t a = 0; a < t.n && t.transposed; ++a)
        for (std::size_t b = 0; b < t.n; ++b)
          if (test_bit(t.swept.data() + (dir * t.n + a) * t.words, b) !=
              test_bit(t.swept.data() + ((dir ^ 1) * t.n + b) * t.words, a)) {
            t.transposed = false;
            break;
          }
    if (di < model.connections.size()) {
      for (const DesignConnection& c : model.connections[di]) {
        Connection k;
        k.a = c.cage_a.value;
        k.b = c.cage_b.value;
        k.half_a = c.half_a.value;
        k.half_b = c.half_b.value;
        for (Direction dir : kAllDirections) {
          k.rot_a[index(dir)] = code_of(dd.cages[k.a].pose.rotation.apply(dir));
          k.rot_b[index(dir)] = code_of(dd.cages[k.b].pose.rotation.apply(dir));
        }
        for (Direction dir : c.allowed) k.allowed |= static_cast<std::uint8_t>(1U << index(dir));
        if (k.half_a < half_joints_) {
          const auto [sg, t] = slot[k.half_a];
          for (const auto& solution : model.subgraphs[sg].solutions)
            k.possible |= static_cast<std::uint8_t>(1U << k.rot_a[index(solution[t])]);
        }
        k.possible &= k.allowed;
        k.freed = k.possible;
        const std::size_t ci = t.connections.size();
        if (di < options_.extra_free.size() && ci < options_.extra_free[di].size()) {
          for (int w = 0; w < 6; ++w) {
            k.extra[w] = static_cast<std::uint8_t>(options_.extra_free[di][ci][static_cast<std::size_t>(w)] & ~(1U << w));
            if ((k.possible >> w) & 1U) k.freed |= k.extra[w];
          }
        }
        t.incident[k.a].push_back(static_cast<std::uint32_t>(t.connections.size()));
        t.incident[k.b].push_back(static_cast<std::uint32_t>(t.connections.size()));
        t.connections.push_back(k);
      }
    }
    // A joint blocks its two cages in five graphs each, so the joint rows are the partners in
    // every graph less one bit per joint and side: judge() starts from this table and clears,
    // 2 writes per joint instead of 12. Only when each pair of cages has one joint at most.
    t.joined.assign(6 * t.n * t.words, 0);
    for (const Connection& k : t.connections) {
      for (int dir = 0; dir < 6; ++dir) {
        Word* row_a = t.joined.data() + (dir * t.n + k.a) * t.words;
        Word* row_b = t.joined.data() + (dir * t.n + k.b) * t.words;
        if (test_bit(row_a, k.b) || k.a == k.b) t.simple = false;
        set_bit(row_a, k.b);
        set_bit(row_b, k.a);
      }
    }
    // Plain contacts block along their normal only, whatever the plan: in the starting rows.
    if (di < model.plain.size()) {
      for (const DesignConnection& c : model.plain[di]) {
        const DesignTables::Plain p{c.cage_a.value, c.cage_b.value, code_of(c.normal)};
        t.plain.push_back(p);
        set_bit(t.joined.data() + (p.normal * t.n + p.a) * t.words, p.b);
        set_bit(t.joined.data() + (opposite_code(p.normal) * t.n + p.b) * t.words, p.a);
      }
    }
    t.forbidden.assign(t.n, 0);
    if (di < options_.extra_free.size() && !options_.extra_free[di].empty() &&
        options_.extra_free[di].size() != t.connections.size())
      throw std::invalid_argument("PlanChecker: extra free directions of design " + dd.design + " list " +
                                  std::to_string(options_.extra_free[di].size()) + " connections, it has " +
                                  std::to_string(t.connections.size()));
    if (!options_.forbidden.empty() && !options_.forbidden[di].empty()) {
      if (options_.forbidden[di].size() != t.n)
        throw std::invalid_argument("PlanChecker: forbidden directions of design " + dd.design + " list " +
                                    std::to_string(options_.forbidden[di].size()) + " cages, it has " +
                                    std::to_string(t.n));
      t.forbidden = options_.forbidden[di];
    }
  }
}

const PlanChecker::DesignTables& PlanChecker::tables(std::size_t design) const {
  if (design >= designs_.size()) throw std::out_of_range("PlanChecker: no design " + std::to_string(design));
  return designs_[design];
}

DirectionCode PlanChecker::joint_direction(std::size_t design, std::size_t c, std::span<const DirectionCode> plan) const {
  const DesignTables& t = tables(design);
  const Connection& k = t.connections.at(c);
  const DirectionCode ca = plan[k.half_a], cb = plan[k.half_b];
  if (ca < 0 || cb < 0) return kUnassigned;
  const DirectionCode wa = k.rot_a[ca];
  if (k.rot_b[cb] != opposite_code(wa) || !((k.allowed >> wa) & 1U)) return kUnassigned;
  return wa;
}

PlanVerdict PlanChecker::check(std::span<const DirectionCode> plan) const {
  if (plan.size() != half_joints_)
    throw std::invalid_argument("PlanChecker: a plan of " + std::to_string(plan.size()) + " codes for " +
                                std::to_string(half_joints_) + " half joints");
  // Without the keys, so that the baselines' inner loop never allocates.
  for (std::size_t di = 0; di < designs_.size(); ++di) {
    const PlanVerdict v = judge(designs_[di], plan, nullptr);
    if (v != PlanVerdict::Valid) return v;
  }
  return PlanVerdict::Valid;
}

DesignCheck PlanChecker::check_design(std::size_t design, std::span<const DirectionCode> plan) const {
  if (plan.size() != half_joints_)
    throw std::invalid_argument("PlanChecker: a plan of " + std::to_string(plan.size()) + " codes for " +
                                std::to_string(half_joints_) + " half joints");
  DesignCheck out;
  out.verdict = judge(tables(design), plan, &out.keys);
  return out;
}

PlanVerdict PlanChecker::judge(const DesignTables& t, std::span<const DirectionCode> plan,
                               std::vector<CageId>* key_list) const {
  return t.words == 1 ? judge_rows<1>(t, plan, key_list) : judge_rows<0>(t, plan, key_list);
}

template <std::size_t kWords>
PlanVerdict PlanChecker::judge_rows(const DesignTables& t, std::span<const DirectionCode> plan,
                                    std::vector<CageId>* key_list) const {
  const std::size_t words = kWords ? kWords : t.words;
  Scratch& s = thread_scratch();
  RowsOf<kWords> g =
      t.simple ? scratch_from<kWords>(s.g, t.n, words, t.joined) : scratch<kWords>(s.g, t.n, words);
  // Compatibility of each joint, and the joint rows.
  for (const Connection& k : t.connections) {
    const DirectionCode ca = plan[k.half_a], cb = plan[k.half_b];
    if (ca < 0 || cb < 0) throw std::invalid_argument("PlanChecker::check_design: the plan leaves a half joint unassigned");
    const DirectionCode wa = k.rot_a[ca];
    if (k.rot_b[cb] != opposite_code(wa) || !((k.allowed >> wa) & 1U)) {
      return PlanVerdict::NonCompatible;
    }
    if (t.simple) {
      free_along(g, k.a, k.b, wa);  // a is free of b along wa only, b of a along -wa only
      free_also(g, k.a, k.b, k.extra[wa]);
    } else {
      add_joint_free(g, k.a, k.b, static_cast<std::uint8_t>((1U << wa) | k.extra[wa]));
    }
  }
  if (!t.simple) add_plain(g, t.plain);
  // Removal rows: swept paths plus joints.
  RowsOf<kWords> r = scratch<kWords>(s.r, t.n, words);
  const std::size_t cells = 6 * t.n * words;
  unite_rows(r.buffer->data(), g.buffer->data(), t.swept.data(), cells);
  if (s.masks.size() < 4 * words) s.masks.resize(4 * words);
  Word* all = s.masks.data();
  Word* keys = all + words;
  Word* tmp = keys + words;
  Word* reach = tmp + words;
  first_parts(all, t.n, words);
  std::copy(all, all + words, tmp);
  if (!removable(r, t.transposed, tmp, reach, s)) {
    return PlanVerdict::NonAssemblable;
  }
  find_keys(g, all, keys);
  std::size_t key_count = 0;
  for (std::size_t w = 0; w < words; ++w) key_count += static_cast<std::size_t>(std::popcount(keys[w]));
  if (key_list)
    for (std::size_t i = 0; i < t.n; ++i)
      if (test_bit(keys, i)) key_list->push_back(CageId(static_cast<CageId::value_type>(i)));
  if (key_count == 0 || key_count > options_.max_keys || !interlocking(g, all, keys, tmp, reach, s.stack)) {
    return PlanVerdict::NonInterlocking;
  }
  for (const Connection& k : t.connections) {
    const DirectionCode wa = k.rot_a[plan[k.half_a]];
    if (((t.forbidden[k.a] >> wa) & 1U) || ((t.forbidden[k.b] >> opposite_code(wa)) & 1U)) {
      return PlanVerdict::Unstable;
    }
  }
  if (options_.keys_stay_put) {
    for (std::size_t i = 0; i < t.n; ++i) {
      if (!test_bit(keys, i)) continue;
      std::copy(all, all + words, tmp);
      tmp[i >> 6] &= ~(Word{1} << (i & 63));
      if (!meets(g.row(kNegZ, i), tmp, words)) {
        return PlanVerdict::Unstable;
      }
    }
  }
  return PlanVerdict::Valid;
}

GroupCheck PlanChecker::check_group(std::size_t design, std::span<const CageId> cages,
                                    std::span<const DirectionCode> plan) const {
  const DesignTables& t = tables(design);
  if (cages.size() > 64) throw std::invalid_argument("PlanChecker::check_group: more than 64 cages");
  GroupCheck out;
  Scratch& s = thread_scratch();
  RowsOf<1> g = scratch<1>(s.g, cages.size(), 1);
  // Local index of each cage of the group; connections with both ends inside count.
  auto local = [&](std::uint32_t cage) -> int {
    for (std::size_t i = 0; i < cages.size(); ++i)
      if (cages[i].value == cage) return static_cast<int>(i);
    return -1;
  };
  for (std::size_t i = 0; i < cages.size(); ++i) {
    if (!cages[i].valid() || cages[i].value >= t.n)
      throw std::invalid_argument("PlanChecker::check_group: no cage " + std::to_string(cages[i].value));
    for (const std::uint32_t ci : t.incident[cages[i].value]) {
      const Connection& k = t.connections[ci];
      if (k.a != cages[i].value) continue;  // each connection once, from its a end
      const int j = local(k.b);
      if (j < 0) continue;
      const DirectionCode ca = plan[k.half_a], cb = plan[k.half_b];
      if (ca < 0 || cb < 0) return out;
      const DirectionCode wa = k.rot_a[ca];
      if (k.rot_b[cb] != opposite_code(wa) || !((k.allowed >> wa) & 1U)) return out;
      add_joint_free(g, i, static_cast<std::size_t>(j), static_cast<std::uint8_t>((1U << wa) | k.extra[wa]));
    }
  }
  for (const DesignTables::Plain& p : t.plain) {
    const int i = local(p.a), j = local(p.b);
    if (i < 0 || j < 0) continue;
    set_bit(g.row(p.normal, static_cast<std::size_t>(i)), static_cast<std::size_t>(j));
    set_bit(g.row(opposite_code(p.normal), static_cast<std::size_t>(j)), static_cast<std::size_t>(i));
  }
  out.complete = true;
  Word all = cages.size() == 64 ? ~Word{0} : ((Word{1} << cages.size()) - 1);
  Word keys = 0, tmp = 0, reach = 0;
  find_keys(g, &all, &keys);
  out.keys = keys;
  out.interlocking = keys != 0 && interlocking(g, &all, &keys, &tmp, &reach, s.stack);
  return out;
}

bool PlanChecker::may_complete(std::size_t design, std::span<const DirectionCode> plan) const {
  const DesignTables& t = tables(design);
  return t.words == 1 ? may_complete_rows<1>(t, plan, nullptr) : may_complete_rows<0>(t, plan, nullptr);
}

bool PlanChecker::may_complete(std::size_t design, std::span<const DirectionCode> plan,
                               std::vector<std::uint32_t>& why) const {
  const DesignTables& t = tables(design);
  why.clear();
  return t.words == 1 ? may_complete_rows<1>(t, plan, &why) : may_complete_rows<0>(t, plan, &why);
}

void PlanChecker::explain_held(const DesignTables& t, std::size_t i, std::span<const DirectionCode> plan,
                               std::vector<std::uint32_t>& why) const {
  for (DirectionCode d = 0; d < 6; ++d) {
    // i is held along d by connection k when k leaves i free along another direction only.
    std::uint32_t assigned = static_cast<std::uint32_t>(-1);
    bool by_unassigned = false;
    for (const std::uint32_t ci : t.incident[i]) {
      const Connection& k = t.connections[ci];
      // The direction i would move along, seen from k's a end.
      const DirectionCode along = k.a == i ? d : opposite_code(d);
      if (plan[k.half_a] < 0 || plan[k.half_b] < 0) {
        if (!((k.freed >> along) & 1U)) {
          by_unassigned = true;
          break;
        }
        continue;
      }
      const DirectionCode wa = k.rot_a[plan[k.half_a]];
      if (wa != along && !((k.extra[wa] >> along) & 1U) && assigned == static_cast<std::uint32_t>(-1)) assigned = ci;
    }
    if (!by_unassigned && assigned != static_cast<std::uint32_t>(-1)) why.push_back(assigned);
  }
}

template <std::size_t kWords>
bool PlanChecker::may_complete_rows(const DesignTables& t, std::span<const DirectionCode> plan,
                                    std::vector<std::uint32_t>* why) const {
  const std::size_t words = kWords ? kWords : t.words;
  Scratch& s = thread_scratch();
  // Most-blocking and least-blocking rows. With one joint at most per pair of cages both start
  // from the joint partners blocking each other everywhere and clear what each joint frees (as
  // judge() does); otherwise from nothing, setting what each joint blocks.
  RowsOf<kWords> g =
      t.simple ? scratch_from<kWords>(s.g, t.n, words, t.joined) : scratch<kWords>(s.g, t.n, words);
  RowsOf<kWords> lo =
      t.simple ? scratch_from<kWords>(s.r, t.n, words, t.joined) : scratch<kWords>(s.r, t.n, words);
  if (s.masks.size() < 6 * words) s.masks.resize(6 * words);
  Word* all = s.masks.data();
  Word* decided = all + words;  // cages whose connections are all assigned
  Word* sure = decided + words;  // cages that cannot move alone in any completion
  Word* reach = sure + words;
  Word* remaining = reach + words;
  Word* group = remaining + words;
  first_parts(all, t.n, words);
  std::copy(all, all + words, decided);
  for (const Connection& k : t.connections) {
    const DirectionCode ca = plan[k.half_a], cb = plan[k.half_b];
    if (ca < 0 || cb < 0) {
      // Whatever its subgraph picks, the joint still blocks every direction it cannot free.
      if (t.simple) {
        free_also(lo, k.a, k.b, k.freed);
      } else {
        add_full_block(g, k.a, k.b);
        add_joint_free(lo, k.a, k.b, k.freed);
      }
      decided[k.a >> 6] &= ~(Word{1} << (k.a & 63));
      decided[k.b >> 6] &= ~(Word{1} << (k.b & 63));
      continue;
    }
    const DirectionCode wa = k.rot_a[ca];
    const bool incompatible = k.rot_b[cb] != opposite_code(wa) || !((k.allowed >> wa) & 1U);
    const bool unstable = ((t.forbidden[k.a] >> wa) & 1U) || ((t.forbidden[k.b] >> opposite_code(wa)) & 1U);
    if (incompatible || unstable) {
      if (why) why->push_back(static_cast<std::uint32_t>(&k - t.connections.data()));
      return false;
    }
    if (t.simple) {
      const std::uint8_t free = static_cast<std::uint8_t>((1U << wa) | k.extra[wa]);
      free_also(g, k.a, k.b, free);
      free_also(lo, k.a, k.b, free);
    } else {
      const std::uint8_t free = static_cast<std::uint8_t>((1U << wa) | k.extra[wa]);
      add_joint_free(g, k.a, k.b, free);
      add_joint_free(lo, k.a, k.b, free);
    }
  }
  if (!t.simple) {
    add_plain(g, t.plain);
    add_plain(lo, t.plain);
  }
  std::size_t keys = 0, maybe_keys = 0, non_keys = 0;
  std::size_t first = t.n;
  std::fill(sure, sure + words, Word{0});
  std::fill(group, group + words, Word{0});
  for (std::size_t i = 0; i < t.n; ++i) {
    bool movable_lo = false;
    for (int d = 0; d < 6 && !movable_lo; ++d)
      if (!meets(lo.row(d, i), all, words)) movable_lo = true;
    if (!movable_lo) {
      set_bit(sure, i);
      ++non_keys;
      if (first == t.n) first = i;
      continue;
    }
    ++maybe_keys;
    if (!test_bit(decided, i)) continue;
    // A decided cage's rows are final (they hold only its own joints), so it is a key in every
    // completion.
    set_bit(group, i);  // the sure keys so far, for the explanation
    const bool too_many = ++keys > options_.max_keys;
    if (too_many || (options_.keys_stay_put && !meets(g.row(kNegZ, i), all, words))) {
      // Rests on the joints of the sure keys (all of them for too many keys, i's alone for a
      // key that can fall).
      if (why)
        for (std::size_t c = 0; c < t.n; ++c)
          if (too_many ? test_bit(group, c) : c == i)
            for (const std::uint32_t ci : t.incident[c]) why->push_back(ci);
      return false;
    }
  }
  if (maybe_keys == 0 && t.n > 0) {
    if (why)
      for (std::size_t c = 0; c < t.n; ++c) explain_held(t, c, plan, *why);
    return false;
  }
  if (non_keys > 1) {
    // A closed set of the most-blocking graphs stays closed in every completion: if it holds one
    // sure non-key and misses another, every completion has a split with non-keys on both sides.
    for (int d = 0; d < 6; ++d) {
      closure(g, d, first, all, reach, s.stack);
      if (!contains_all(reach, sure, words)) {
        if (why) {
          // The joints across the closed set's border (all assigned: an unassigned one blocks
          // everywhere and would have carried the closure over), and what holds the two
          // non-keys on either side.
          for (const Connection& k : t.connections)
            if (test_bit(reach, k.a) != test_bit(reach, k.b))
              why->push_back(static_cast<std::uint32_t>(&k - t.connections.data()));
          std::size_t other = 0;
          while (other < t.n && !(test_bit(sure, other) && !test_bit(reach, other))) ++other;
          explain_held(t, first, plan, *why);
          explain_held(t, other, plan, *why);
        }
        return false;
      }
    }
  }
  // Removal in the least-blocking graphs: stuck there means stuck in every completion. Their
  // rows are transposes across opposite directions whenever the swept paths' are (an unassigned
  // joint blocks a in G(d) and b in G(-d) exactly when d is not among a's possible directions),
  // so a stuck set takes one closure per direction.
  unite_rows(lo.buffer->data(), lo.buffer->data(), t.swept.data(), 6 * t.n * words);
  std::copy(all, all + words, remaining);
  if (removable(lo, t.transposed, remaining, group, s)) return true;
  // `remaining` is the stuck set: stuck on the joints among its parts (and the swept paths).
  if (why)
    for (const Connection& k : t.connections)
      if (test_bit(remaining, k.a) && test_bit(remaining, k.b))
        why->push_back(static_cast<std::uint32_t>(&k - t.connections.data()));
  return false;
}

}  // namespace rif
