// rif: the command line (DESIGN.md section 5).
//   rif run CONFIG [-o OUT] [--seed N] [--threads N] [--set key=value ...] [--quiet] [--progress=auto|bar|json|none]
//   rif validate CONFIG
//   rif analyze FILE [--json] [--max-states N]
//   rif plugins [--json]
//   rif verify OUT [--json] [--clearance MM]
//   rif view OUT [--serve] [--port N]
// Exit codes: 0 done, 1 no solution under the constraints, 2 bad input or config, 3 internal error.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "rif/config/diagnostics.hpp"
#include "rif/config/experiment.hpp"
#include "rif/io/analysis_report.hpp"
#include "rif/io/assembly_yaml.hpp"
#include "rif/io/output_folder.hpp"
#include "rif/io/puz.hpp"
#include "rif/io/result_json.hpp"
#include "rif/io/result_write.hpp"
#include "rif/io/stats_table.hpp"
#include "rif/analysis/geometric_check.hpp"
#include "rif/model/joint_plan.hpp"
#include "interrupts.hpp"
#include "progress_view.hpp"
#include "verify_command.hpp"
#include "view_command.hpp"
#include "rif/pipeline/pipeline.hpp"
#include "rif/plugin/builtin.hpp"
#include "rif/plugin/registry.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kExitDone = 0;
constexpr int kExitNoSolution = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;

rif::Registry make_registry() {
  rif::Registry registry;
  rif::plugins::register_all(registry);
  return registry;
}

int report_config_error(const rif::config::ConfigError& e) {
  for (const auto& d : e.diagnostics()) std::cerr << d.format() << "\n";
  std::cerr << "rif: " << e.diagnostics().size() << (e.diagnostics().size() == 1 ? " problem" : " problems")
            << ", nothing was run\n";
  return kExitBadInput;
}

// ---------------------------------------------------------------------------------------------
// rif analyze

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

int cmd_analyze(const std::string& file, bool json, std::size_t max_states) {
  std::vector<rif::io::AnalysisReport> reports;
  const std::string ext = lower_extension(file);
  bool list_output = false;
  if (ext == ".puz") {
    reports.push_back(rif::io::analyze(rif::io::read_puz(file), rif::VoxelPlanOptions{max_states}));
    reports.back().name = fs::path(file).stem().string();
  } else if (ext == ".yaml" || ext == ".yml") {
    reports.push_back(rif::io::analyze(rif::io::read_assembly_yaml(file)));
  } else if (ext == ".json") {
    list_output = true;
    for (const rif::Assembly& design : rif::io::read_result_designs(file)) reports.push_back(rif::io::analyze(design));
  } else {
    rif::config::Diagnostics diags;
    diags.error({file, 0, 0}, "", "cannot tell what this is: expected a .puz voxel file, an assembly .yaml or a result.json");
    diags.throw_if_any();
  }
  if (json) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& r : reports) out.push_back(rif::io::to_json(r));
    std::cout << (list_output ? out : out[0]).dump(2) << "\n";
  } else {
    for (const auto& r : reports) std::cout << rif::io::to_text(r);
  }
  return kExitDone;
}

// ---------------------------------------------------------------------------------------------
// rif plugins

int cmd_plugins(bool json) {
  const rif::Registry registry = make_registry();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const rif::PluginInfo* p : registry.list()) {
      nlohmann::json options = nlohmann::json::array();
      for (const auto& o : p->options) {
        options.push_back({{"name", o.name}, {"type", o.type}, {"default", o.default_value},
                           {"required", o.required}, {"constraints", o.constraints}, {"doc", o.doc}});
      }
      out.push_back({{"name", p->full_name()}, {"kind", std::string(rif::to_string(p->kind))},
                     {"summary", p->summary}, {"options", options}});
    }
    std::cout << out.dump(2) << "\n";
    return kExitDone;
  }
  const auto all = registry.list();
  if (all.empty()) std::cout << "no plugins registered\n";
  for (const rif::PluginInfo* p : all) {
    std::cout << p->full_name() << " - " << p->summary << "\n";
    for (const auto& o : p->options) {
      std::cout << "    " << o.name << " (" << o.type << (o.required ? ", required" : ", default " + o.default_value)
                << (o.constraints.empty() ? "" : ", " + o.constraints) << "): " << o.doc << "\n";
    }
  }
  return kExitDone;
}

// ---------------------------------------------------------------------------------------------
// rif validate / rif run

int cmd_validate(const std::string& config_path, const std::vector<std::string>& overrides) {
  const rif::Registry registry = make_registry();
  const rif::pipeline::Prepared prepared = rif::pipeline::prepare(config_path, overrides, registry);
  const rif::config::ExperimentConfig& config = prepared.config;
  const rif::pipeline::Pipeline& pipeline = prepared.pipeline;
  std::cout << config_path << ": ok (" << config.designs.size() << " designs, " << pipeline.size() << " stages)\n";
  return kExitDone;
}

struct RunFlags {
  std::string config;
  std::string out = "out";
  std::optional<std::uint64_t> seed;
  int threads = 0;
  std::vector<std::string> overrides;
  bool quiet = false;
  std::string progress;
};

int cmd_run(const RunFlags& flags) {
  const rif::Registry registry = make_registry();
  // OUT is checked with the config, so that a run that could not write its output never starts.
  rif::config::Diagnostics out_problems;
  const std::optional<fs::path> out = rif::io::resolve_output_folder(flags.out, flags.config, out_problems);
  rif::pipeline::Prepared prepared = rif::pipeline::prepare(flags.config, flags.overrides, registry, out_problems);
  const rif::config::ExperimentConfig& config = prepared.config;
  rif::pipeline::Pipeline& pipeline = prepared.pipeline;

  // Nothing half-written: stages write into a staging folder beside OUT, which replaces OUT only
  // once every stage has finished (rif/io/output_folder.hpp).
  rif::io::OutputFolder output(*out);
  const rif::cli::RemoveStagingOnSignal interrupts(output);
  const fs::path& staging = output.staging();
  for (const std::string& note : output.cleaned()) std::cerr << "rif: " << note << "\n";

  rif::pipeline::RunOptions options;
  options.output_dir = staging.string();
  options.threads = flags.threads;
  options.seed = flags.seed;
  options.registry = &registry;
  rif::cli::ProgressView view(rif::cli::progress_mode(flags.quiet, flags.progress, ::isatty(STDERR_FILENO) != 0),
                              std::cerr);
  options.on_warning = [&](std::string_view w) { view.warning(w); };
  options.on_info = [&](std::string_view m) { view.info(m); };
  options.on_progress = [&](const rif::pipeline::ProgressUpdate& u) { view.progress(u); };
  rif::pipeline::Context ctx(config, options);
  const auto timings = pipeline.run(ctx, [&](const rif::pipeline::StageEvent& e) { view.stage(e); });

  nlohmann::json run;
  run["format"] = "rif-run/1";
  run["config"] = fs::absolute(flags.config).lexically_normal().string();
  run["name"] = config.name;
  run["seed"] = ctx.seed();
  nlohmann::json seconds = nlohmann::json::object();
  for (const auto& t : timings) seconds[t.id] = t.seconds;
  run["seconds"] = seconds;
  run["warnings"] = ctx.warnings();
  std::ofstream(staging / "run.json") << run.dump(2) << "\n";

  // The plan, when a strategy made one, as result.json (DESIGN.md section 5); part meshes are
  // named when an exporter wrote them.
  if (ctx.has<rif::JointPlan>()) {
    const rif::JointPlan& plan = ctx.get<rif::JointPlan>();
    rif::io::ResultInfo info;
    info.config = fs::absolute(flags.config).lexically_normal().string();
    info.seed = ctx.seed();
    info.timings = timings;
    bool meshes = !plan.decomposition.parts.empty();
    for (const rif::DecompositionPart& p : plan.decomposition.parts) {
      const std::string rel = "parts/" + p.name + ".stl";
      info.part_meshes.push_back(fs::exists(staging / rel) ? rel : "");
      if (info.part_meshes.back().empty()) meshes = false;
    }
    rif::io::write_result_json((staging / "result.json").string(), plan, info);
    // The paper's Table 1 for this run, beside the paper's own figures.
    const std::string table = rif::io::stats_markdown(plan, timings, config.name);
    std::ofstream(staging / "stats.md") << table << rif::io::pictures_markdown(plan, staging.string());
    view.text(table);
    // With the part solids written, the independent geometric check judges the output before
    // it replaces OUT: a plan whose geometry does not hold up is an error, not a result.
    if (meshes) {
      const rif::GeometricReport report = rif::check_output_dir(staging.string());
      std::ofstream(staging / "verification.txt") << rif::to_text(report);
      if (!report.ok) {
        fs::path failed = *out;
        failed += ".failed";
        output.commit_as(failed);
        std::cerr << rif::to_text(report);
        throw std::logic_error("the geometric verification of the output failed (kept in " + failed.string() + ")");
      }
      view.info("rif: geometric verification passed (" + std::to_string(report.designs.size()) + " designs)");
    }
  }

  output.commit();
  view.info("rif: wrote " + out->string());
  return kExitDone;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rif: reconfigurable interlocking furniture"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rif 0.1.0");

  RunFlags run_flags;
  CLI::App* run = app.add_subcommand("run", "run an experiment's pipeline");
  run->add_option("config", run_flags.config, "experiment YAML")->required();
  run->add_option("-o,--output", run_flags.out, "output folder (replaced only when the run succeeds)");
  run->add_option("--seed", run_flags.seed, "seed for all randomness (default: the config's)");
  run->add_option("--threads", run_flags.threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
  run->add_option("--set", run_flags.overrides, "override a config value: key.path=value")->take_all();
  run->add_flag("--quiet", run_flags.quiet, "print nothing but errors");
  run->add_option("--progress", run_flags.progress,
                  "auto (a bar on a terminal), bar, json (JSON lines on stderr) or none")
      ->check(CLI::IsMember({"auto", "bar", "json", "none"}));

  std::string validate_config;
  std::vector<std::string> validate_overrides;
  CLI::App* validate = app.add_subcommand("validate", "load and check a config; run nothing");
  validate->add_option("config", validate_config, "experiment YAML")->required();
  validate->add_option("--set", validate_overrides, "override a config value: key.path=value")->take_all();

  std::string analyze_file;
  bool analyze_json = false;
  std::size_t max_states = 1'000'000;
  CLI::App* analyze = app.add_subcommand("analyze", "keys, interlocking verdict and disassembly plan of an assembly");
  analyze->add_option("file", analyze_file, "a result.json, an assembly .yaml or a voxel .puz")->required();
  analyze->add_flag("--json", analyze_json, "print JSON");
  analyze->add_option("--max-states", max_states, "search bound for voxel disassembly")->check(CLI::PositiveNumber);

  std::string verify_dir;
  bool verify_json = false;
  double verify_clearance = 0.2;
  CLI::App* verify = app.add_subcommand("verify", "independent geometric check of a run's output (parts/*.stl + result.json)");
  verify->add_option("out", verify_dir, "an OUT folder written by rif run")->required();
  verify->add_flag("--json", verify_json, "print JSON");
  verify->add_option("--clearance", verify_clearance, "per-side clearance of the joints, mm")->check(CLI::NonNegativeNumber);

  std::string view_dir;
  bool view_serve = false;
  int view_port = 8017;
  CLI::App* view = app.add_subcommand("view", "the run's browser viewer: print its path, or serve OUT on localhost");
  view->add_option("out", view_dir, "an OUT folder written by rif run")->required();
  view->add_flag("--serve", view_serve, "serve OUT on http://127.0.0.1 until interrupted");
  view->add_option("--port", view_port, "port for --serve (0: any free one)")->check(CLI::Range(0, 65535));

  bool plugins_json = false;
  CLI::App* plugins = app.add_subcommand("plugins", "list the registered plugins and their options");
  plugins->add_flag("--json", plugins_json, "print JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitDone : kExitBadInput;
  }

  try {
    if (*run) return cmd_run(run_flags);
    if (*validate) return cmd_validate(validate_config, validate_overrides);
    if (*analyze) return cmd_analyze(analyze_file, analyze_json, max_states);
    if (*plugins) return cmd_plugins(plugins_json);
    if (*verify) return rif::cli::run_verify_command(verify_dir, verify_json, verify_clearance, std::cout, std::cerr);
    if (*view) return rif::cli::run_view_command(view_dir, view_serve, view_port, std::cout, std::cerr);
  } catch (const rif::config::ConfigError& e) {
    return report_config_error(e);
  } catch (const rif::pipeline::NoSolutionError& e) {
    std::cerr << "rif: no solution: " << e.what() << "\n";
    return kExitNoSolution;
  } catch (const std::exception& e) {
    std::cerr << "rif: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitInternal;
}
