#include "rif/pipeline/pipeline.hpp"

#include <chrono>
#include <set>
#include <stdexcept>

#include "rif/config/constraints.hpp"

namespace rif::pipeline {

bool is_stage_kind(PluginKind kind) { return kind != PluginKind::Joint && kind != PluginKind::Connection; }

Pipeline Pipeline::build(const config::ExperimentConfig& config, const Registry& registry) {
  config::Diagnostics diags;
  Pipeline pipeline = build(config, registry, diags);
  diags.throw_if_any();
  return pipeline;
}

Prepared prepare(const std::string& config_path, const std::vector<std::string>& overrides,
                 const Registry& registry) {
  return prepare(config_path, overrides, registry, config::Diagnostics{});
}

Prepared prepare(const std::string& config_path, const std::vector<std::string>& overrides,
                 const Registry& registry, config::Diagnostics diags) {
  config::ExperimentConfig config = config::load_experiment(config_path, overrides, diags);
  Pipeline pipeline = Pipeline::build(config, registry, diags);
  diags.throw_if_any();
  return Prepared{std::move(config), std::move(pipeline)};
}

Pipeline Pipeline::build(const config::ExperimentConfig& config, const Registry& registry,
                         config::Diagnostics& diags) {
  Pipeline pipeline;
  // The constraints are checked here, for every experiment, so that a mistake in them is an
  // error even when no stage reads them yet.
  (void)config::load_functional_stability(config, diags);

  // What is available to the next stage. The designs come from the config itself.
  std::set<std::string> available;
  if (!config.designs.empty()) available.insert(kDesignsArtifact);
  // Once a stage's provides cannot be known, a later "needs X" error could be a false alarm.
  bool provides_known = true;

  for (const config::StageSpec& spec : config.pipeline) {
    if (spec.broken) {
      provides_known = false;
      continue;
    }
    const std::string path = spec.path();
    const PluginInfo* info = registry.find(spec.type);
    if (!info) {
      diags.error(spec.type_mark, path, registry.unknown_message(spec.type));
      provides_known = false;
      continue;
    }
    if (!is_stage_kind(info->kind)) {
      const char* what = info->kind == PluginKind::Joint ? "a joint type" : "a connection type";
      diags.error(spec.type_mark, path,
                  spec.type + " is " + what + ", not a pipeline stage; list it in an interlocking stage's options");
      provides_known = false;
      continue;
    }

    const std::size_t before = diags.size();
    std::unique_ptr<Plugin> made = info->create(spec.options, config.file, path, diags);
    // Values that came from `--set`, and keys missing from an absent options map, have no mark
    // of their own; the stage's options (or the stage) is the nearest place in the file.
    for (std::size_t i = before; i < diags.size(); ++i) {
      config::Diagnostic& d = diags.all_mutable()[i];
      if (!d.mark.known()) {
        d.mark.line = spec.options_mark.line;
        d.mark.column = spec.options_mark.column;
        if (d.mark.file.empty()) d.mark.file = config.file;
      }
    }

    std::unique_ptr<Stage> stage;
    if (made) {
      Stage* as_stage = dynamic_cast<Stage*>(made.get());
      if (!as_stage) throw std::logic_error("plugin '" + spec.type + "' is of a stage kind but does not derive from rif::pipeline::Stage");
      made.release();
      stage.reset(as_stage);
      ValidationContext check{registry, config, spec, path, diags};
      stage->validate(check);
    }

    // Needs and provides, from the real instance or, when the options were bad, one made with
    // defaults (the options rarely change what a stage reads and writes).
    const Stage* probe = stage.get();
    std::unique_ptr<Plugin> fallback;
    if (!probe) {
      config::Diagnostics scratch;
      fallback = info->create(YAML::Node(), config.file, path, scratch);
      probe = dynamic_cast<const Stage*>(fallback.get());
    }
    if (probe) {
      if (provides_known) {
        for (const std::string& need : probe->needs()) {
          if (available.count(need)) continue;
          if (need == kDesignsArtifact) {
            diags.error(spec.mark, path, "needs 'designs', but the config lists no designs");
          } else {
            diags.error(spec.mark, path, "needs '" + need + "', which no earlier stage provides");
          }
        }
      }
      for (const std::string& p : probe->provides()) available.insert(p);
    } else {
      provides_known = false;
    }

    if (stage) pipeline.stages_.push_back(Entry{spec, info, std::move(stage)});
  }

  return pipeline;
}

std::vector<StageTiming> Pipeline::run(Context& ctx) { return run(ctx, StageObserver{}); }

std::vector<StageTiming> Pipeline::run(Context& ctx, const StageObserver& observer) {
  std::vector<StageTiming> timings;
  timings.reserve(stages_.size());
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    Entry& e = stages_[i];
    if (observer) observer(StageEvent{StageEvent::Phase::Started, i, stages_.size(), e.spec.id, e.spec.type, 0.0});
    const auto start = std::chrono::steady_clock::now();
    ctx.set_stage(e.spec.id);
    e.stage->run(ctx);
    ctx.set_stage("");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    timings.push_back(StageTiming{e.spec.id, e.spec.type, seconds});
    if (observer) observer(StageEvent{StageEvent::Phase::Finished, i, stages_.size(), e.spec.id, e.spec.type, seconds});
  }
  return timings;
}

ExperimentRun run_experiment(const std::string& config_path, const std::vector<std::string>& overrides,
                             const Registry& registry, RunOptions options, const std::string& stop_after) {
  Prepared prepared = prepare(config_path, overrides, registry);
  if (!options.registry) options.registry = &registry;
  ExperimentRun out;
  out.config = prepared.config;
  out.context = std::make_unique<Context>(prepared.config, options);
  Pipeline& p = prepared.pipeline;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    out.context->set_stage(p.spec(i).id);
    p.stage(i).run(*out.context);
    out.context->set_stage("");
    out.timings.push_back(StageTiming{p.spec(i).id, p.spec(i).type,
                                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    if (!stop_after.empty() && p.spec(i).id == stop_after) break;
  }
  return out;
}

}  // namespace rif::pipeline
