#include "rif/analysis/plan_check.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

namespace rif {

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
// the baselines' millions of checks do not allocate.
struct Rows {
  std::size_t n = 0, words = 0;
  std::vector<Word>* buffer = nullptr;
  Word* row(int d, std::size_t a) { return buffer->data() + (static_cast<std::size_t>(d) * n + a) * words; }
  const Word* row(int d, std::size_t a) const {
    return buffer->data() + (static_cast<std::size_t>(d) * n + a) * words;
  }
};

Rows scratch(std::vector<Word>& buffer, std::size_t n, std::size_t words) {
  const std::size_t size = 6 * n * words;
  if (buffer.size() < size) buffer.resize(size);
  std::fill(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(size), Word{0});
  return Rows{n, words, &buffer};
}

void set_bit(Word* row, std::size_t b) { row[b >> 6] |= Word{1} << (b & 63); }
bool test_bit(const Word* bits, std::size_t b) { return (bits[b >> 6] >> (b & 63)) & 1U; }

// a -> b in every G(d) but d = f (a's free direction), b -> a in every G(d) but -f.
void add_joint(Rows& g, std::size_t a, std::size_t b, DirectionCode f) {
  for (int d = 0; d < 6; ++d) {
    if (d != f) set_bit(g.row(d, a), b);
    if (d != opposite_code(f)) set_bit(g.row(d, b), a);
  }
}

void add_full_block(Rows& g, std::size_t a, std::size_t b) {
  for (int d = 0; d < 6; ++d) {
    set_bit(g.row(d, a), b);
    set_bit(g.row(d, b), a);
  }
}

bool meets(const Word* row, const Word* set, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w)
    if (row[w] & set[w]) return true;
  return false;
}

// Parts reachable from `start` in G(d) within `within`, into `out` (words long).
void closure(const Rows& g, int d, std::size_t start, const Word* within, Word* out, std::vector<std::uint32_t>& stack) {
  std::fill(out, out + g.words, Word{0});
  set_bit(out, start);
  stack.assign(1, static_cast<std::uint32_t>(start));
  while (!stack.empty()) {
    const std::size_t u = stack.back();
    stack.pop_back();
    const Word* row = g.row(d, u);
    for (std::size_t w = 0; w < g.words; ++w) {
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
  std::vector<std::uint32_t> stack;
};

Scratch& thread_scratch() {
  thread_local Scratch s;
  return s;
}

// The movable singletons of g among `all` (each row holds only other parts), into `keys`.
void find_keys(const Rows& g, const Word* all, Word* keys) {
  std::fill(keys, keys + g.words, Word{0});
  for (std::size_t i = 0; i < g.n; ++i) {
    if (!test_bit(all, i)) continue;
    for (int d = 0; d < 6; ++d) {
      if (!meets(g.row(d, i), all, g.words)) {
        set_bit(keys, i);
        break;
      }
    }
  }
}

// Interlocking with `keys` among `all`: one non-key reaches every non-key in every G(d) (and,
// through G(-d) being the transpose, is reached by them).
bool interlocking(const Rows& g, const Word* all, const Word* keys, Word* tmp, Word* reach,
                  std::vector<std::uint32_t>& stack) {
  std::size_t first = g.n, count = 0;
  for (std::size_t w = 0; w < g.words; ++w) {
    tmp[w] = all[w] & ~keys[w];
    count += static_cast<std::size_t>(std::popcount(tmp[w]));
    if (first == g.n && tmp[w]) first = w * 64 + static_cast<std::size_t>(std::countr_zero(tmp[w]));
  }
  if (count <= 1) return true;
  for (int d = 0; d < 6; ++d) {
    closure(g, d, first, all, reach, stack);
    if (!contains_all(reach, tmp, g.words)) return false;
  }
  return true;
}

// Straight-line removal on removal rows r: greedy is complete since removals only free others.
bool removable(const Rows& r, Word* remaining, Word* group, std::vector<std::uint32_t>& stack) {
  for (;;) {
    std::size_t left = 0;
    for (std::size_t w = 0; w < r.words; ++w) left += static_cast<std::size_t>(std::popcount(remaining[w]));
    if (left <= 1) return true;
    bool progress = false;
    for (std::size_t i = 0; i < r.n && !progress; ++i) {
      if (!test_bit(remaining, i)) continue;
      for (int d = 0; d < 6; ++d) {
        if (!meets(r.row(d, i), remaining, r.words)) {
          remaining[i >> 6] &= ~(Word{1} << (i & 63));
          progress = true;
          break;
        }
      }
    }
    if (progress) continue;
    for (std::size_t i = 0; i < r.n && !progress; ++i) {
      if (!test_bit(remaining, i)) continue;
      for (int d = 0; d < 6 && !progress; ++d) {
        closure(r, d, i, remaining, group, stack);
        bool whole = true;
        for (std::size_t w = 0; w < r.words; ++w)
          if (group[w] != remaining[w]) whole = false;
        if (whole) continue;
        for (std::size_t w = 0; w < r.words; ++w) remaining[w] &= ~group[w];
        progress = true;
      }
    }
    if (!progress) return false;
  }
}

}  // namespace

PlanChecker::PlanChecker(const Decomposition& d, const JointGraphModel& model, PlanCheckOptions options)
    : options_(std::move(options)) {
  half_joints_ = model.half_joints.size();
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
    for (std::size_t a = 0; a < t.n; ++a) {
      for (std::size_t b = 0; b < t.n; ++b) {
        if (a == b) continue;
        for (Direction dir : kAllDirections)
          if (in_swept_path(dd.cages[a].box, dir, dd.cages[b].box))
            set_bit(t.swept.data() + (index(dir) * t.n + a) * t.words, b);
      }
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
        t.incident[k.a].push_back(static_cast<std::uint32_t>(t.connections.size()));
        t.incident[k.b].push_back(static_cast<std::uint32_t>(t.connections.size()));
        t.connections.push_back(k);
      }
    }
    t.forbidden.assign(t.n, 0);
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
  for (std::size_t di = 0; di < designs_.size(); ++di) {
    const PlanVerdict v = check_design(di, plan).verdict;
    if (v != PlanVerdict::Valid) return v;
  }
  return PlanVerdict::Valid;
}

DesignCheck PlanChecker::check_design(std::size_t design, std::span<const DirectionCode> plan) const {
  if (plan.size() != half_joints_)
    throw std::invalid_argument("PlanChecker: a plan of " + std::to_string(plan.size()) + " codes for " +
                                std::to_string(half_joints_) + " half joints");
  const DesignTables& t = tables(design);
  DesignCheck out;
  Scratch& s = thread_scratch();
  Rows g = scratch(s.g, t.n, t.words);
  // Compatibility and stability of each joint, and the joint rows.
  for (const Connection& k : t.connections) {
    const DirectionCode ca = plan[k.half_a], cb = plan[k.half_b];
    if (ca < 0 || cb < 0) throw std::invalid_argument("PlanChecker::check_design: the plan leaves a half joint unassigned");
    const DirectionCode wa = k.rot_a[ca];
    if (k.rot_b[cb] != opposite_code(wa) || !((k.allowed >> wa) & 1U)) {
      out.verdict = PlanVerdict::NonCompatible;
      return out;
    }
    add_joint(g, k.a, k.b, wa);
  }
  // Removal rows: swept paths plus joints.
  Rows r = scratch(s.r, t.n, t.words);
  const std::size_t cells = 6 * t.n * t.words;
  for (std::size_t i = 0; i < cells; ++i) (*r.buffer)[i] = t.swept[i] | (*g.buffer)[i];
  if (s.masks.size() < 4 * t.words) s.masks.resize(4 * t.words);
  Word* all = s.masks.data();
  Word* keys = all + t.words;
  Word* tmp = keys + t.words;
  Word* reach = tmp + t.words;
  std::fill(all, all + t.words, Word{0});
  for (std::size_t i = 0; i < t.n; ++i) set_bit(all, i);
  std::copy(all, all + t.words, tmp);
  if (!removable(r, tmp, reach, s.stack)) {
    out.verdict = PlanVerdict::NonAssemblable;
    return out;
  }
  find_keys(g, all, keys);
  std::size_t key_count = 0;
  for (std::size_t w = 0; w < t.words; ++w) key_count += static_cast<std::size_t>(std::popcount(keys[w]));
  for (std::size_t i = 0; i < t.n; ++i)
    if (test_bit(keys, i)) out.keys.push_back(CageId(static_cast<CageId::value_type>(i)));
  if (key_count == 0 || key_count > options_.max_keys || !interlocking(g, all, keys, tmp, reach, s.stack)) {
    out.verdict = PlanVerdict::NonInterlocking;
    return out;
  }
  for (const Connection& k : t.connections) {
    const DirectionCode wa = k.rot_a[plan[k.half_a]];
    if (((t.forbidden[k.a] >> wa) & 1U) || ((t.forbidden[k.b] >> opposite_code(wa)) & 1U)) {
      out.verdict = PlanVerdict::Unstable;
      return out;
    }
  }
  if (options_.keys_stay_put) {
    for (std::size_t i = 0; i < t.n; ++i) {
      if (!test_bit(keys, i)) continue;
      std::copy(all, all + t.words, tmp);
      tmp[i >> 6] &= ~(Word{1} << (i & 63));
      if (!meets(g.row(kNegZ, i), tmp, t.words)) {
        out.verdict = PlanVerdict::Unstable;
        return out;
      }
    }
  }
  return out;
}

GroupCheck PlanChecker::check_group(std::size_t design, std::span<const CageId> cages,
                                    std::span<const DirectionCode> plan) const {
  const DesignTables& t = tables(design);
  if (cages.size() > 64) throw std::invalid_argument("PlanChecker::check_group: more than 64 cages");
  GroupCheck out;
  Scratch& s = thread_scratch();
  Rows g = scratch(s.g, cages.size(), 1);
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
      add_joint(g, i, static_cast<std::size_t>(j), wa);
    }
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
  Scratch& s = thread_scratch();
  Rows g = scratch(s.g, t.n, t.words);
  if (s.masks.size() < 4 * t.words) s.masks.resize(4 * t.words);
  Word* all = s.masks.data();
  Word* decided = all + t.words;  // cages whose connections are all assigned
  Word* tmp = decided + t.words;
  Word* reach = tmp + t.words;
  std::fill(all, all + t.words, Word{0});
  for (std::size_t i = 0; i < t.n; ++i) set_bit(all, i);
  std::copy(all, all + t.words, decided);
  // The most-blocking completion: an undecided joint blocks both ways in every direction. Any
  // real completion's graphs are subgraphs of these.
  for (const Connection& k : t.connections) {
    const DirectionCode ca = plan[k.half_a], cb = plan[k.half_b];
    if (ca < 0 || cb < 0) {
      add_full_block(g, k.a, k.b);
      decided[k.a >> 6] &= ~(Word{1} << (k.a & 63));
      decided[k.b >> 6] &= ~(Word{1} << (k.b & 63));
      continue;
    }
    const DirectionCode wa = k.rot_a[ca];
    if (k.rot_b[cb] != opposite_code(wa) || !((k.allowed >> wa) & 1U)) return false;
    if (((t.forbidden[k.a] >> wa) & 1U) || ((t.forbidden[k.b] >> opposite_code(wa)) & 1U)) return false;
    add_joint(g, k.a, k.b, wa);
  }
  // A decided cage's own rows are final, so whether it can move alone is final too.
  std::size_t keys = 0;
  std::fill(tmp, tmp + t.words, Word{0});  // the decided non-keys
  std::size_t first = t.n, non_keys = 0;
  for (std::size_t i = 0; i < t.n; ++i) {
    if (!test_bit(decided, i)) continue;
    bool key = false;
    for (int d = 0; d < 6 && !key; ++d) {
      // Its row never holds itself, so meeting `all` is meeting the rest.
      if (!meets(g.row(d, i), all, t.words)) key = true;
    }
    if (key) {
      if (++keys > options_.max_keys) return false;
      if (options_.keys_stay_put && !meets(g.row(kNegZ, i), all, t.words)) return false;
    } else {
      set_bit(tmp, i);
      ++non_keys;
      if (first == t.n) first = i;
    }
  }
  if (non_keys <= 1) return true;
  // A closed set of the most-blocking graphs stays closed in every completion: if it holds one
  // sure non-key and misses another, every completion has a split with non-keys on both sides.
  for (int d = 0; d < 6; ++d) {
    closure(g, d, first, all, reach, s.stack);
    if (!contains_all(reach, tmp, t.words)) return false;
  }
  return true;
}

}  // namespace rif
