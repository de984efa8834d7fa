#include "rif/analysis/random_trials.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace rif {

std::string_view to_string(BaselineMode mode) { return mode == BaselineMode::B1 ? "B1" : "B2"; }

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// xoshiro256**: std::mt19937_64 is several times slower per draw, and the baselines draw one
// number per half joint (B1) or subgraph (B2) per trial, millions of times per second. The
// algorithm is fixed here, so the draws are the same on every platform.
class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) {
    // Mix the stream into the seed first so that neighbouring (seed, chunk) pairs do not give
    // overlapping splitmix sequences.
    std::uint64_t sm = seed;
    const std::uint64_t base = splitmix64(sm);
    std::uint64_t state = base ^ (stream * 0xd1b54a32d192ed03ULL + 0x8bb84b93962eacc9ULL);
    for (std::uint64_t& w : s_) w = splitmix64(state);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, m), 1 <= m < 2^32, without bias (Lemire's multiply-and-reject on the high
  // 32 bits, which are xoshiro's best).
  std::uint32_t below(std::uint32_t m) {
    std::uint64_t p = (next() >> 32) * m;
    std::uint32_t low = static_cast<std::uint32_t>(p);
    if (low < m) {
      const std::uint32_t threshold = (0U - m) % m;
      while (low < threshold) {
        p = (next() >> 32) * m;
        low = static_cast<std::uint32_t>(p);
      }
    }
    return static_cast<std::uint32_t>(p >> 32);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

// Flat tables for drawing plans: everything a trial reads is contiguous and nothing allocates.
struct Sampler {
  struct Free {  // a half joint drawn on its own (B1, or B2 where a subgraph has no solution)
    std::uint32_t half = 0;
    std::uint8_t count = 0;
    DirectionCode codes[6]{};
  };
  struct Group {  // a subgraph drawn as a whole (B2)
    std::size_t first_half = 0;    // into halves
    std::uint32_t size = 0;        // half joints
    std::size_t first_code = 0;    // into codes: solution s at first_code + s * size
    std::uint32_t solutions = 0;
  };
  std::vector<Free> free;
  std::vector<Group> groups;
  std::vector<std::uint32_t> halves;
  std::vector<DirectionCode> codes;

  void draw(Rng& rng, DirectionCode* plan) const {
    for (const Free& f : free) plan[f.half] = f.codes[f.count == 1 ? 0 : rng.below(f.count)];
    for (const Group& g : groups) {
      const std::uint32_t s = g.solutions == 1 ? 0 : rng.below(g.solutions);
      const DirectionCode* src = codes.data() + g.first_code + static_cast<std::size_t>(s) * g.size;
      const std::uint32_t* dst = halves.data() + g.first_half;
      for (std::uint32_t t = 0; t < g.size; ++t) plan[dst[t]] = src[t];
    }
  }
};

Sampler::Free free_draw(std::uint32_t half, std::uint8_t mask) {
  Sampler::Free f;
  f.half = half;
  for (int d = 0; d < 6; ++d)
    if ((mask >> d) & 1U) f.codes[f.count++] = static_cast<DirectionCode>(d);
  return f;
}

Sampler make_sampler(const Decomposition& d, const JointGraphModel& model, BaselineMode mode) {
  const std::vector<std::uint8_t> candidates = b1_candidates(d, model);
  Sampler s;
  std::vector<bool> covered(model.half_joints.size(), mode == BaselineMode::B1);
  if (mode == BaselineMode::B2) {
    for (const JointSubgraph& sub : model.subgraphs) {
      if (sub.solutions.empty()) continue;  // drawn B1-style below: no compatible choice exists
      Sampler::Group g;
      g.first_half = s.halves.size();
      g.size = static_cast<std::uint32_t>(sub.half_joints.size());
      g.first_code = s.codes.size();
      if (sub.solutions.size() >= (std::size_t{1} << 32))
        throw std::invalid_argument("run_random_trials: a subgraph has 2^32 solutions or more");
      g.solutions = static_cast<std::uint32_t>(sub.solutions.size());
      for (const HalfJointId h : sub.half_joints) {
        s.halves.push_back(h.value);
        covered[h.value] = true;
      }
      for (const std::vector<Direction>& sol : sub.solutions) {
        if (sol.size() != sub.half_joints.size())
          throw std::invalid_argument("run_random_trials: a subgraph solution does not match its half joints");
        for (const Direction dir : sol) s.codes.push_back(code_of(dir));
      }
      s.groups.push_back(g);
    }
  }
  for (std::size_t h = 0; h < model.half_joints.size(); ++h)
    if (mode == BaselineMode::B1 || !covered[h])
      s.free.push_back(free_draw(static_cast<std::uint32_t>(h), candidates[h]));
  return s;
}

constexpr std::size_t kVerdicts = 5;

struct ChunkResult {
  std::size_t counts[kVerdicts]{};
  std::size_t trials = 0;                             // judged in this chunk
  std::size_t first_valid = RandomTrialResult::npos;  // offset in the chunk
  bool finished = false;                              // not cut short (budget, or not needed)
};

// The best (lowest-index) valid plan one worker saw.
struct WorkerBest {
  std::size_t trial = RandomTrialResult::npos;
  double seconds = 0.0;
  std::vector<DirectionCode> plan;
};

}  // namespace

std::vector<std::uint8_t> b1_candidates(const Decomposition& d, const JointGraphModel& model) {
  const std::size_t n = model.half_joints.size();
  std::vector<std::uint8_t> meet(n, 0x3F), join(n, 0);
  std::vector<bool> seen(n, false);
  for (std::size_t di = 0; di < model.connections.size() && di < d.designs.size(); ++di) {
    const DecomposedDesign& dd = d.designs[di];
    for (const DesignConnection& c : model.connections[di]) {
      if (!c.half_a.valid() || !c.half_b.valid()) continue;
      const Rotation inv_a = dd.cages.at(c.cage_a.value).pose.rotation.inverse();
      const Rotation inv_b = dd.cages.at(c.cage_b.value).pose.rotation.inverse();
      std::uint8_t mask_a = 0, mask_b = 0;
      for (const Direction w : c.allowed) {
        mask_a |= static_cast<std::uint8_t>(1U << index(inv_a.apply(w)));
        // cage_b leaves cage_a along -w.
        mask_b |= static_cast<std::uint8_t>(1U << index(inv_b.apply(opposite(w))));
      }
      const auto add = [&](HalfJointId h, std::uint8_t mask) {
        meet.at(h.value) &= mask;
        join[h.value] |= mask;
        seen[h.value] = true;
      };
      add(c.half_a, mask_a);
      add(c.half_b, mask_b);
    }
  }
  std::vector<std::uint8_t> out(n);
  for (std::size_t h = 0; h < n; ++h) {
    if (!seen[h]) out[h] = 0x3F;
    else out[h] = meet[h] != 0 ? meet[h] : (join[h] != 0 ? join[h] : std::uint8_t{0x3F});
  }
  return out;
}

RandomTrialResult run_random_trials(const Decomposition& d, const JointGraphModel& model, const PlanChecker& checker,
                                    BaselineMode mode, const RandomTrialOptions& options) {
  if (checker.half_joint_count() != model.half_joints.size())
    throw std::invalid_argument("run_random_trials: the checker has " + std::to_string(checker.half_joint_count()) +
                                " half joints, the model " + std::to_string(model.half_joints.size()));
  RandomTrialResult result;
  result.mode = mode;
  const Sampler sampler = make_sampler(d, model, mode);
  const std::size_t halves = model.half_joints.size();
  const std::size_t chunks = options.trials / kRandomTrialChunk + (options.trials % kRandomTrialChunk != 0 ? 1 : 0);
  if (chunks == 0) return result;

  int threads = options.threads > 0 ? options.threads
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), chunks));

  std::vector<WorkerBest> best(static_cast<std::size_t>(threads));
  std::atomic<std::size_t> next_chunk{0};
  // Chunks from this index on are not needed (a valid plan was found in an earlier one).
  std::atomic<std::size_t> stop_chunk{chunks};
  std::atomic<bool> out_of_time{false};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  const auto start = Clock::now();
  const bool timed = options.time_budget > 0.0;
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(timed ? options.time_budget : 0.0));

  // Finished chunks are combined in index order as they come in (at most one per thread waits
  // for an earlier one), so memory does not grow with the number of trials. The prefix ends at
  // the first chunk that was cut short by the budget, or at the one holding the first valid plan
  // when stopping there.
  std::mutex combine_mutex;
  std::map<std::size_t, ChunkResult> waiting;
  std::size_t next_combined = 0;
  bool prefix_closed = false;
  std::size_t counts[kVerdicts]{};
  const auto combine = [&](std::size_t c, const ChunkResult& r) {
    const std::lock_guard<std::mutex> lock(combine_mutex);
    if (prefix_closed) return;
    waiting.emplace(c, r);
    for (auto it = waiting.find(next_combined); it != waiting.end() && !prefix_closed;
         it = waiting.find(next_combined)) {
      const ChunkResult& done = it->second;
      if (!done.finished) {
        result.budget_exhausted = true;
        prefix_closed = true;
        break;
      }
      for (std::size_t v = 0; v < kVerdicts; ++v) counts[v] += done.counts[v];
      result.trials += done.trials;
      if (done.first_valid != RandomTrialResult::npos && result.first_valid_trial == RandomTrialResult::npos)
        result.first_valid_trial = next_combined * kRandomTrialChunk + done.first_valid;
      if (options.stop_at_first_valid && done.first_valid != RandomTrialResult::npos) {
        result.stopped_at_valid = result.trials < options.trials;
        prefix_closed = true;
      }
      waiting.erase(it);
      ++next_combined;
    }
    if (prefix_closed) waiting.clear();
  };

  const auto worker = [&](std::size_t w) {
    try {
      WorkerBest& mine = best[w];
      mine.plan.assign(halves, kUnassigned);
      std::vector<DirectionCode> plan(halves, kUnassigned);
      for (;;) {
        const std::size_t c = next_chunk.fetch_add(1, std::memory_order_relaxed);
        if (c >= stop_chunk.load(std::memory_order_acquire) || out_of_time.load(std::memory_order_relaxed) ||
            failed.load(std::memory_order_relaxed))
          break;
        // Counted on the stack: chunks of different threads would share cache lines.
        ChunkResult out;
        const std::size_t begin = c * kRandomTrialChunk;
        const std::size_t count = std::min(kRandomTrialChunk, options.trials - begin);
        Rng rng(options.seed, c);
        bool abandoned = false;
        std::size_t i = 0;
        for (; i < count; ++i) {
          // Polling the clock and the stop index every 256 trials costs nothing measurable and
          // bounds the overshoot of a budget to a fraction of a millisecond.
          if ((i & 255) == 255) {
            if (timed && Clock::now() >= deadline) out_of_time.store(true, std::memory_order_relaxed);
            if (out_of_time.load(std::memory_order_relaxed) || c >= stop_chunk.load(std::memory_order_acquire)) {
              abandoned = true;
              break;
            }
          }
          sampler.draw(rng, plan.data());
          const PlanVerdict v = checker.check(plan);
          ++out.counts[static_cast<std::size_t>(v)];
          if (v == PlanVerdict::Valid && out.first_valid == RandomTrialResult::npos) {
            out.first_valid = i;
            if (begin + i < mine.trial) {
              mine.trial = begin + i;
              mine.seconds = since(start);
              std::copy(plan.begin(), plan.end(), mine.plan.begin());
            }
            if (options.stop_at_first_valid) {
              std::size_t expected = stop_chunk.load(std::memory_order_relaxed);
              while (c + 1 < expected &&
                     !stop_chunk.compare_exchange_weak(expected, c + 1, std::memory_order_acq_rel)) {
              }
              ++i;
              break;
            }
          }
        }
        out.trials = i;
        out.finished = !abandoned;
        combine(c, out);
        if (timed && Clock::now() >= deadline) out_of_time.store(true, std::memory_order_relaxed);
      }
    } catch (...) {
      if (!failed.exchange(true)) error = std::current_exception();
    }
  };

  if (threads == 1) {
    worker(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int w = 0; w < threads; ++w) pool.emplace_back(worker, static_cast<std::size_t>(w));
    for (std::thread& t : pool) t.join();
  }
  result.seconds = since(start);
  if (error) std::rethrow_exception(error);
  // Chunks never started (the budget ran out between chunks) end the prefix too.
  if (!prefix_closed && next_combined < chunks) result.budget_exhausted = true;

  result.valid = counts[static_cast<std::size_t>(PlanVerdict::Valid)];
  result.non_compatible = counts[static_cast<std::size_t>(PlanVerdict::NonCompatible)];
  result.non_assemblable = counts[static_cast<std::size_t>(PlanVerdict::NonAssemblable)];
  result.non_interlocking = counts[static_cast<std::size_t>(PlanVerdict::NonInterlocking)];
  result.unstable = counts[static_cast<std::size_t>(PlanVerdict::Unstable)];
  result.trials_per_second = result.seconds > 0.0 ? static_cast<double>(result.trials) / result.seconds : 0.0;
  if (result.first_valid_trial != RandomTrialResult::npos) {
    // The lowest valid index of the prefix is the lowest any worker saw: every chunk before it
    // was finished, without a valid plan.
    for (const WorkerBest& b : best) {
      if (b.trial == result.first_valid_trial) {
        result.first_valid = b.plan;
        result.first_valid_seconds = b.seconds;
      }
    }
  }
  return result;
}

}  // namespace rif
