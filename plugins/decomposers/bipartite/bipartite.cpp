#include "bipartite.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "engine.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::decomposers {

namespace {

// The design names of one `together` entry: separated by spaces or commas.
std::vector<std::string> group_names(const std::string& entry) {
  std::vector<std::string> names;
  std::string cur;
  for (char c : entry + " ") {
    if (c == ' ' || c == ',' || c == '\t') {
      if (!cur.empty()) names.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return names;
}

engine::Params to_params(const BipartiteDecomposer::Options& o, const CageSet& cages) {
  engine::Params p;
  for (const std::string& entry : o.together) {
    std::vector<int> group;
    for (const std::string& name : group_names(entry)) {
      int found = -1;
      for (std::size_t d = 0; d < cages.designs.size(); ++d) {
        if (cages.designs[d].design == name) found = static_cast<int>(d);
      }
      if (found < 0)
        throw std::invalid_argument("decomposers.bipartite: together names '" + name + "', which is not a design");
      group.push_back(found);
    }
    p.together.push_back(std::move(group));
  }
  p.alpha = o.alpha;
  p.sigma = o.sigma;
  p.beta = o.beta;
  p.gamma = o.gamma;
  if (o.weights.size() == 3) {
    p.w1 = o.weights[0];
    p.w2 = o.weights[1];
    p.w3 = o.weights[2];
  }
  p.neighbourhood = o.neighbourhood;
  p.max_move = o.max_move;
  p.split = o.split;
  p.max_split_pieces = o.max_split_pieces;
  p.partial_splits = o.partial_splits;
  p.remainder_splits = o.remainder_splits;
  p.keep_alignments = o.keep_alignments;
  p.selection_power = o.selection_power;
  p.keep_floor = o.keep_floor;
  p.merge_joints = o.merge_joints;
  p.joint_merge_iou = o.joint_merge_iou;
  p.joint_merge_distance = o.joint_merge_distance;
  p.propose_extra_parts = o.extra_parts;
  p.insert_extra_parts = o.insert_extra_parts;
  return p;
}

SemanticsOptions semantics_options(const BipartiteDecomposer::Options& o) {
  SemanticsOptions s;
  s.tolerance = std::llround(o.semantics_tolerance * static_cast<double>(kUnitsPerMm));
  s.alignment_tolerance = s.tolerance;
  return s;
}

// Runs `count` tasks on at most `threads` threads. Each task writes only its own slot, so the
// outcome does not depend on how TBB spreads them.
template <class F>
void parallel(std::size_t count, int threads, F&& f) {
  const int workers = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(std::max(1, workers));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
  });
}

}  // namespace

const config::Schema<BipartiteDecomposer::Options>& BipartiteDecomposer::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("decomposers.bipartite options");
    s.field("alpha", &Options::alpha, "largest relative volume change of a cage (1 - IoU with its reference)")
        .gt(0)
        .le(1);
    s.field("sigma", &Options::sigma, "Eq. 1 score a pair of cages must exceed to be a candidate (paper: 0.8 to 0.95)")
        .gt(0)
        .lt(1);
    s.field("beta", &Options::beta, "relative score raise of pairs near each other after aligning two designs").ge(0);
    s.field("gamma", &Options::gamma, "percent of the partner scores added per common partner in a third design").ge(0);
    s.field("weights", &Options::weights, "w1, w2, w3 of Eq. 2: reuse, number of parts, resizing").ge(0);
    s.field("runs", &Options::runs, "number of randomized runs").ge(1).le(1000000);
    s.field("keep", &Options::keep, "number of best distinct decompositions kept (the rest are alternatives)").ge(1);
    s.field("neighbourhood", &Options::neighbourhood,
            "nearby pairs: centroids within this fraction of the larger design size")
        .ge(0)
        .le(1);
    s.field("max_move", &Options::max_move,
            "largest translation of a cage, as a fraction of its design's largest extent")
        .ge(0)
        .le(1);
    s.field("split", &Options::split, "split cages to form correspondences (step 4)");
    s.field("max_split_pieces", &Options::max_split_pieces, "most pieces one cage may be cut into (2: one cut)")
        .ge(2)
        .le(8);
    s.field("partial_splits", &Options::partial_splits,
            "also split off part of a cage, the rest keeping a part of its own (kept when Eq. 2 improves)");
    s.field("remainder_splits", &Options::remainder_splits,
            "cut a length off an unmatched cage at least twice as long as a cage of another design with exactly "
            "its cross-section, the rest a piece of its own (kept when Eq. 2 improves without adding a part)");
    s.field("keep_alignments", &Options::keep_alignments,
            "refuse a resize or move that takes faces off a plane they share in the input (alignments, flush "
            "contacts); false: keep them only where possible");
    s.field("selection_power", &Options::selection_power,
            "draw candidates with probability ~ score^this (1: proportional)")
        .ge(0)
        .le(100);
    s.field("keep_floor", &Options::keep_floor, "cages on the floor stay on it");
    s.field("merge_joints", &Options::merge_joints,
            "choose poses and move cages slightly to merge nearby joint locations");
    s.field("joint_merge_iou", &Options::joint_merge_iou,
            "patches overlapping by this fraction of their union are one joint location")
        .gt(0)
        .le(1);
    s.field("joint_merge_distance", &Options::joint_merge_distance,
            "patches with centres this close (fraction of the part's largest side) may be brought together")
        .ge(0)
        .le(1);
    s.field("extra_parts", &Options::extra_parts, "propose a connector for every parts-graph edge in no 3- or 4-cycle");
    s.field("insert_extra_parts", &Options::insert_extra_parts, "insert the proposed connectors as extra parts");
    s.field("together", &Options::together,
            "groups of designs assembled at the same time (no shared parts): names separated by spaces or commas");
    s.field("semantics_tolerance", &Options::semantics_tolerance,
            "mm; symmetric boxes and co-planar faces this close count as such (0: exact)")
        .ge(0)
        .le(1000);
    return s;
  }();
  return schema;
}

BipartiteDecomposer::BipartiteDecomposer(Options options) : options_(std::move(options)) {}

std::vector<std::string> BipartiteDecomposer::needs() const { return {CageSet::kArtifact}; }

std::vector<std::string> BipartiteDecomposer::provides() const { return {Decomposition::kArtifact}; }

void BipartiteDecomposer::validate(const pipeline::ValidationContext& check) const {
  const config::SourceMark mark = check.spec.options_mark;
  if (options_.weights.size() != 3) {
    check.diags.error(
        mark, check.path,
        "options.weights has " + std::to_string(options_.weights.size()) + " entries, must have 3 (w1, w2, w3)");
  }
  for (const std::string& entry : options_.together) {
    for (const std::string& name : group_names(entry)) {
      if (!check.config.find_design(name)) {
        check.diags.error(mark, check.path,
                          "options.together names '" + name + "', which is not a design of the experiment");
      }
    }
  }
}

Decomposition decompose(const CageSet& cages, const SemanticsSet& semantics,
                        const BipartiteDecomposer::Options& options, std::uint64_t seed, int threads,
                        std::vector<std::string>* warnings, const std::function<void()>& on_run_done) {
  const auto start = std::chrono::steady_clock::now();
  const engine::Problem problem(cages, semantics, to_params(options, cages));
  const std::size_t runs = std::max<std::size_t>(1, options.runs);

  std::vector<engine::RunResult> results(runs);
  parallel(runs, threads, [&](std::size_t r) {
    results[r] = engine::run(problem, seed, r);
    if (on_run_done) on_run_done();
  });

  // The best first. Equal objectives (up to rounding) go to the geometrically more consistent
  // run, then to the lower run index, so the choice never depends on timing.
  std::vector<std::size_t> order(runs);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Keys rounded to 1e-9 so that sums taken in a different order cannot reorder equal runs.
  const auto key = [&](std::size_t r) {
    return std::make_tuple(-std::llround(results[r].objective * 1e9), std::llround(results[r].spread * 1e9), r);
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<std::size_t> kept;
  std::vector<std::vector<Length>> seen;
  for (std::size_t r : order) {
    // keep is at most the number of runs; more could never be filled.
    if (kept.size() >= std::clamp<std::size_t>(options.keep, 1, runs)) break;
    std::vector<Length> sig = engine::signature(results[r].state);
    if (std::find(seen.begin(), seen.end(), sig) != seen.end()) continue;
    seen.push_back(std::move(sig));
    kept.push_back(r);
  }

  std::vector<Decomposition> built(kept.size());
  parallel(kept.size(), threads, [&](std::size_t k) {
    engine::RunResult& res = results[kept[k]];
    engine::postprocess(problem, res.state);
    built[k] = engine::build(problem, res);
  });

  // The invariants hold by construction; a violation is a bug, reported as an internal error
  // rather than passed on to the stages after this one.
  for (const Decomposition& d : built) {
    const std::vector<std::string> problems = check_decomposition(d, cages, options.alpha);
    if (!problems.empty()) {
      throw std::logic_error("decomposers.bipartite: the decomposition of run " + std::to_string(d.stats.run) +
                             " is unsound: " + problems.front());
    }
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t k = 0; k < built.size(); ++k) {
    built[k].stats.rank = k;
    built[k].stats.runs = runs;
    built[k].stats.seed = seed;
    built[k].stats.seconds = seconds;
  }
  Decomposition best = std::move(built.front());
  for (std::size_t k = 1; k < built.size(); ++k) best.alternatives.push_back(std::move(built[k]));

  if (warnings) {
    if (cages.designs.size() < 2) {
      warnings->push_back("decomposers.bipartite: " + std::to_string(cages.designs.size()) +
                          " design(s): nothing to co-decompose, every cage keeps a part of its own");
    } else {
      for (const UnmatchedCage& u : best.unmatched) warnings->push_back("decomposers.bipartite: " + u.message);
    }
  }
  return best;
}

Decomposition decompose(const CageSet& cages, const BipartiteDecomposer::Options& options, std::uint64_t seed,
                        int threads, std::vector<std::string>* warnings, const std::function<void()>& on_run_done) {
  return decompose(cages, compute_semantics(cages, semantics_options(options)), options, seed, threads, warnings,
                   on_run_done);
}

void BipartiteDecomposer::run(pipeline::Context& ctx) {
  const CageSet& cages = ctx.get<CageSet>();
  // One draw from the stage's own stream is the base of every run's seed (the run index is the
  // other half), so the numbers do not depend on other stages' randomness or on the threads.
  std::mt19937_64 rng = ctx.rng("decomposers.bipartite");
  const std::uint64_t seed = rng();
  std::vector<std::string> warnings;
  pipeline::Progress runs = ctx.progress("runs", options_.runs);
  const auto run_done = [&runs] { runs.advance(); };
  Decomposition d = ctx.has<SemanticsSet>()
                        ? decompose(cages, ctx.get<SemanticsSet>(), options_, seed, ctx.threads(), &warnings, run_done)
                        : decompose(cages, options_, seed, ctx.threads(), &warnings, run_done);
  runs.finish();
  for (std::string& w : warnings) ctx.warn(std::move(w));
  std::size_t matched = 0;
  for (const DecomposedDesign& design : d.designs) matched += design.cages.size();
  ctx.info("decomposers.bipartite: " + std::to_string(d.stats.common_parts) + " common parts for " +
           std::to_string(matched) + " cages in " + std::to_string(d.designs.size()) + " designs, objective " +
           std::to_string(d.stats.objective) + ", " + std::to_string(d.unmatched.size()) + " unmatched");
  ctx.put_value(std::move(d));
}

}  // namespace rif::plugins::decomposers

namespace rif::plugins {

void register_decomposers_bipartite(Registry& registry) {
  registry.add_plugin<decomposers::BipartiteDecomposer>(
      PluginKind::Decomposer, "bipartite",
      "co-decomposes the designs' cages into common parts on dynamic bipartite graphs (paper section 4)");
}

}  // namespace rif::plugins
