// Pipeline building (needs/provides, plugin kinds, validate hook), running (order, timing,
// observer) and the Context (artifacts, rng determinism, warnings).

#include "rif/pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "rif/config/schema.hpp"
#include "support/paths.hpp"

namespace rif::pipeline {
namespace {

// ---- test-local artifacts and plugins ------------------------------------------------------

struct Cages {
  std::vector<int> boxes;
};
struct Parts {
  int count = 0;
};

// A stage whose needs/provides come from its options, so one plugin can play every role.
class Probe : public Stage {
 public:
  struct Options {
    std::vector<std::string> needs;     ///< artifact names read
    std::vector<std::string> provides;  ///< artifact names added
    int sleep_ms = 0;                   ///< time spent in run
    std::vector<std::string> joints;    ///< joint type names, checked by validate
  };
  static const config::Schema<Options>& schema() {
    static const config::Schema<Options> s = [] {
      config::Schema<Options> s("probe options");
      s.field("needs", &Options::needs, "artifacts read");
      s.field("provides", &Options::provides, "artifacts added");
      s.field("sleep_ms", &Options::sleep_ms, "time spent in run").ge(0);
      s.field("joints", &Options::joints, "joint types used");
      return s;
    }();
    return s;
  }
  explicit Probe(Options o) : options_(std::move(o)) {}
  void run(Context& ctx) override {
    if (options_.sleep_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(options_.sleep_ms));
    Trace trace = ctx.has<Trace>() ? ctx.get<Trace>() : Trace{};
    trace.order.push_back(ctx.config().pipeline[trace.order.size()].id);
    ctx.put<Trace>(std::make_shared<const Trace>(trace));
    for (const auto& p : options_.provides) {
      if (p == "cages") ctx.put_value(Cages{{1, 2, 3}});
      if (p == "parts") ctx.put_value(Parts{static_cast<int>(ctx.get<Cages>().boxes.size())});
    }
  }
  std::vector<std::string> needs() const override { return options_.needs; }
  std::vector<std::string> provides() const override { return options_.provides; }
  void validate(const ValidationContext& check) const override {
    const YAML::Node& cjoints = check.spec.options;
    for (std::size_t i = 0; i < options_.joints.size(); ++i) {
      const PluginInfo* info = check.registry.find(options_.joints[i]);
      if (!info || info->kind != PluginKind::Joint) {
        check.diags.error(config::mark_of(cjoints["joints"][i], check.config.file), check.path,
                          "options.joints[" + std::to_string(i) + "] = " + options_.joints[i] + ", not a joint type");
      }
    }
  }

  struct Trace {
    std::vector<std::string> order;
  };

 private:
  Options options_;
};

// A stage that needs a required option, so it cannot be made with defaults.
class Strict : public Stage {
 public:
  struct Options {
    std::string file;  ///< required
  };
  static const config::Schema<Options>& schema() {
    static const config::Schema<Options> s = [] {
      config::Schema<Options> s("strict options");
      s.field("file", &Options::file, "a file").required();
      return s;
    }();
    return s;
  }
  explicit Strict(Options) {}
  void run(Context&) override { throw NoSolutionError("no common parts within max_parts = 3"); }
  std::vector<std::string> provides() const override { return {"parts"}; }
};

class Halved : public Plugin {
 public:
  struct Options {};
  static const config::Schema<Options>& schema() {
    static const config::Schema<Options> s("joints.halved options");
    return s;
  }
  explicit Halved(Options) {}
};

Registry test_registry() {
  Registry r;
  r.add_plugin<Probe>(PluginKind::CageFitter, "probe", "test cage fitter");
  r.add_plugin<Probe>(PluginKind::Decomposer, "probe", "test decomposer");
  r.add_plugin<Probe>(PluginKind::Interlocking, "probe", "test planner");
  r.add_plugin<Probe>(PluginKind::Exporter, "probe", "test exporter");
  r.add_plugin<Strict>(PluginKind::Decomposer, "strict", "needs a file");
  r.add_plugin<Halved>(PluginKind::Joint, "halved", "test joint");
  r.add_plugin<Halved>(PluginKind::Connection, "recursive", "test connection");
  return r;
}

// Writes a config (with one real design file beside it) and returns its path.
std::string write_config(const std::string& tag, const std::string& pipeline_yaml, bool with_design = true) {
  const std::string dir = rif::test::scratch_dir(tag);
  std::ofstream(dir + "/d.obj") << "v 0 0 0\n";
  const std::string file = dir + "/x.yaml";
  std::ofstream out(file);
  out << "name: " << tag << "\nseed: 5\n";
  if (with_design) out << "designs:\n  - { name: d, mesh: d.obj }\n";
  out << "pipeline:\n" << pipeline_yaml;
  return file;
}

std::vector<std::string> build_problems(const std::string& file) {
  const Registry registry = test_registry();
  try {
    prepare(file, {}, registry);
  } catch (const config::ConfigError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.format());
    return out;
  }
  return {};
}

// ---- build ---------------------------------------------------------------------------------

TEST(Build, NeedsMustBeProvidedByAnEarlierStage) {
  const std::string f = write_config("needs",
                                     "  - { id: fit, type: cage_fitters.probe, options: { needs: [designs], provides: [cages] } }\n"
                                     "  - { id: dec, type: decomposers.probe, options: { needs: [cages, joints_plan] } }\n"
                                     "  - { id: cages, type: exporters.probe, options: { needs: [parts] } }\n");
  EXPECT_EQ(build_problems(f),
            (std::vector<std::string>{
                f + ":7:5: pipeline[1] (decomposers.probe): needs 'joints_plan', which no earlier stage provides",
                f + ":8:5: pipeline[2] (exporters.probe): needs 'parts', which no earlier stage provides",
            }));
}

TEST(Build, LaterProvidersDoNotCount) {
  const std::string f = write_config("order",
                                     "  - { id: out, type: exporters.probe, options: { needs: [cages] } }\n"
                                     "  - { id: fit, type: cage_fitters.probe, options: { provides: [cages] } }\n");
  EXPECT_EQ(build_problems(f), (std::vector<std::string>{
                                   f + ":6:5: pipeline[0] (exporters.probe): needs 'cages', which no earlier stage provides"}));
}

TEST(Build, DesignsComeFromTheConfig) {
  const std::string with = write_config("designs-yes", "  - { type: cage_fitters.probe, options: { needs: [designs] } }\n");
  EXPECT_TRUE(build_problems(with).empty());
  const std::string without =
      write_config("designs-no", "  - { type: cage_fitters.probe, options: { needs: [designs] } }\n", false);
  EXPECT_EQ(build_problems(without),
            (std::vector<std::string>{
                without + ":4:5: pipeline[0] (cage_fitters.probe): needs 'designs', but the config lists no designs"}));
}

TEST(Build, BadOptionsStillCountTheirProvidesWhenDefaultsWork) {
  // The probe with a bad option is re-made with defaults (which provide nothing), so the
  // exporter's need is still judged; the strict stage cannot be made even with defaults, so the
  // needs after it are not judged (no false alarm).
  const std::string f = write_config("fallback",
                                     "  - { id: a, type: cage_fitters.probe, options: { sleep_ms: -1, provides: [cages] } }\n"
                                     "  - { id: b, type: exporters.probe, options: { needs: [cages] } }\n"
                                     "  - { id: c, type: decomposers.strict }\n"
                                     "  - { id: d, type: exporters.probe, options: { needs: [whatever] } }\n");
  EXPECT_EQ(build_problems(f),
            (std::vector<std::string>{
                f + ":6:61: pipeline[0] (cage_fitters.probe): options.sleep_ms = -1, must be >= 0",
                f + ":7:5: pipeline[1] (exporters.probe): needs 'cages', which no earlier stage provides",
                f + ":8:5: pipeline[2] (decomposers.strict): options.file: missing required option",
            }));
}

TEST(Build, JointsAndConnectionsAreNotStages) {
  const std::string f = write_config("kinds",
                                     "  - { type: joints.halved }\n"
                                     "  - { type: connections.recursive }\n");
  EXPECT_EQ(build_problems(f),
            (std::vector<std::string>{
                f + ":6:13: pipeline[0] (joints.halved): joints.halved is a joint type, not a pipeline stage; list it "
                    "in an interlocking stage's options",
                f + ":7:13: pipeline[1] (connections.recursive): connections.recursive is a connection type, not a "
                    "pipeline stage; list it in an interlocking stage's options",
            }));
}

TEST(Build, ValidateHookReports) {
  const std::string f = write_config("validate",
                                     "  - type: interlocking.probe\n"
                                     "    options:\n"
                                     "      joints: [joints.halved, joints.dovetail, connections.recursive]\n");
  EXPECT_EQ(build_problems(f),
            (std::vector<std::string>{
                f + ":8:31: pipeline[0] (interlocking.probe): options.joints[1] = joints.dovetail, not a joint type",
                f + ":8:48: pipeline[0] (interlocking.probe): options.joints[2] = connections.recursive, not a joint type",
            }));
}

TEST(Build, MissingOptionsOfAnAbsentMapPointAtTheStage) {
  const std::string f = write_config("strict", "  - { id: s, type: decomposers.strict }\n");
  EXPECT_EQ(build_problems(f), (std::vector<std::string>{
                                   f + ":6:5: pipeline[0] (decomposers.strict): options.file: missing required option"}));
}

// ---- run -----------------------------------------------------------------------------------

TEST(Run, RunsInOrderAndTimesEachStage) {
  const std::string f = write_config("run",
                                     "  - { id: fit, type: cage_fitters.probe, options: { provides: [cages], sleep_ms: 30 } }\n"
                                     "  - { id: dec, type: decomposers.probe, options: { needs: [cages], provides: [parts] } }\n"
                                     "  - { id: out, type: exporters.probe, options: { needs: [parts] } }\n");
  const Registry registry = test_registry();
  Prepared prepared = prepare(f, {}, registry);
  ASSERT_EQ(prepared.pipeline.size(), 3u);
  EXPECT_EQ(prepared.pipeline.spec(1).id, "dec");
  EXPECT_EQ(prepared.pipeline.info(1).full_name(), "decomposers.probe");

  RunOptions options;
  options.output_dir = "out-dir";
  options.threads = 3;
  Context ctx(prepared.config, options);
  std::vector<std::string> events;
  const auto timings = prepared.pipeline.run(ctx, [&](const StageEvent& e) {
    events.push_back(std::string(e.phase == StageEvent::Phase::Started ? "start " : "end ") + e.id + " " +
                     std::to_string(e.index) + "/" + std::to_string(e.count));
  });
  ASSERT_EQ(timings.size(), 3u);
  EXPECT_EQ(timings[0].id, "fit");
  EXPECT_EQ(timings[0].type, "cage_fitters.probe");
  EXPECT_GE(timings[0].seconds, 0.025);
  EXPECT_EQ(timings[2].id, "out");
  for (const auto& t : timings) EXPECT_GE(t.seconds, 0.0);
  EXPECT_EQ(events, (std::vector<std::string>{"start fit 0/3", "end fit 0/3", "start dec 1/3", "end dec 1/3",
                                              "start out 2/3", "end out 2/3"}));
  EXPECT_EQ(ctx.get<Probe::Trace>().order, (std::vector<std::string>{"fit", "dec", "out"}));
  EXPECT_EQ(ctx.get<Parts>().count, 3);
  EXPECT_EQ(ctx.output_dir(), "out-dir");
  EXPECT_EQ(ctx.threads(), 3);
  EXPECT_EQ(ctx.seed(), 5u);
}

TEST(Run, NoSolutionPropagates) {
  const std::string f = write_config("nosolution", "  - { type: decomposers.strict, options: { file: x } }\n");
  const Registry registry = test_registry();
  Prepared prepared = prepare(f, {}, registry);
  Context ctx(prepared.config);
  EXPECT_THROW(prepared.pipeline.run(ctx), NoSolutionError);
}

// ---- context -------------------------------------------------------------------------------

config::ExperimentConfig config_with_seed(std::uint64_t seed) {
  config::ExperimentConfig c;
  c.name = "ctx";
  c.seed = seed;
  return c;
}

TEST(Context, ArtifactsByType) {
  Context ctx(config_with_seed(1));
  EXPECT_FALSE(ctx.has<Cages>());
  try {
    ctx.get<Cages>();
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("rif::pipeline::(anonymous namespace)::Cages"), std::string::npos) << e.what();
  }
  ctx.put<Cages>(std::make_shared<const Cages>(Cages{{1}}));
  EXPECT_TRUE(ctx.has<Cages>());
  auto kept = ctx.get_shared<Cages>();
  ctx.put_value(Cages{{4, 5}});  // replaces
  EXPECT_EQ(ctx.get<Cages>().boxes, (std::vector<int>{4, 5}));
  EXPECT_EQ(kept->boxes, (std::vector<int>{1}));  // the old one lives on while referenced
  EXPECT_FALSE(ctx.has<Parts>());
  ctx.put<Cages>(nullptr);
  EXPECT_FALSE(ctx.has<Cages>());
}

std::vector<std::uint64_t> draw(const Context& ctx, const std::string& stream) {
  auto rng = ctx.rng(stream);
  std::vector<std::uint64_t> out;
  for (int i = 0; i < 8; ++i) out.push_back(rng());
  return out;
}

TEST(Context, RngIsDeterministicPerSeedAndStream) {
  Context a(config_with_seed(42));
  Context b(config_with_seed(42));
  Context c(config_with_seed(43));
  EXPECT_EQ(draw(a, "decomp"), draw(b, "decomp"));
  EXPECT_EQ(draw(a, "decomp"), draw(a, "decomp"));  // asking again starts over
  EXPECT_NE(draw(a, "decomp"), draw(a, "plan"));
  EXPECT_NE(draw(a, "decomp"), draw(c, "decomp"));
  EXPECT_EQ(a.derive_seed("x"), b.derive_seed("x"));
  EXPECT_NE(a.derive_seed("x"), a.derive_seed("y"));
  // The --seed flag replaces the config's seed.
  RunOptions opts;
  opts.seed = 43;
  Context d(config_with_seed(42), opts);
  EXPECT_EQ(d.seed(), 43u);
  EXPECT_EQ(draw(d, "decomp"), draw(c, "decomp"));
}

TEST(Context, WarningsAndDefaults) {
  std::vector<std::string> seen;
  RunOptions opts;
  opts.on_warning = [&](std::string_view w) { seen.emplace_back(w); };
  Context ctx(config_with_seed(1), opts);
  ctx.warn("first");
  ctx.warn("second");
  ctx.info("ignored without on_info");
  EXPECT_EQ(ctx.warnings(), (std::vector<std::string>{"first", "second"}));
  EXPECT_EQ(seen, ctx.warnings());
  EXPECT_GE(ctx.threads(), 1);
  EXPECT_EQ(ctx.config().name, "ctx");
  EXPECT_THROW(ctx.registry(), std::logic_error);
}

}  // namespace
}  // namespace rif::pipeline
