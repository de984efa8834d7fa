// Writes an OUT folder for a set of designs that no config ships: "bench", whose two legs are
// one part placed twice ("P1" and "P1#2"), and "table". It runs the exporters of a shipped
// config on a hand-made plan, and writes result.json as `rif run` does, so that the browser
// test and the file checks see a part placed several times in one design.
//   rif_write_bench_out OUT

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iostream>

#include "export/export_fixtures.hpp"
#include "rif/config/diagnostics.hpp"
#include "rif/io/result_write.hpp"

int main(int argc, char** argv) {
  using namespace rif;
  if (argc != 2) {
    std::cerr << "usage: rif_write_bench_out OUT\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::remove_all(out);
  const export_test::PlanWithSolids& p = export_test::bench_and_table();
  config::ExperimentConfig config;
  config.name = "bench_and_table";
  pipeline::RunOptions run;
  run.output_dir = out.string();
  run.registry = &test::shared_registry();
  pipeline::Context ctx(config, run);
  ctx.put_value(p.plan);
  for (const char* type : {"exporters.meshes", "exporters.cutlist", "exporters.instructions", "exporters.pictures",
                           "exporters.gltf", "exporters.3mf", "exporters.viewer"}) {
    config::Diagnostics diags;
    auto plugin = test::shared_registry().get(type).create(YAML::Node(), "bench", type, diags);
    auto* stage = dynamic_cast<pipeline::Stage*>(plugin.get());
    if (!stage) {
      std::cerr << type << ": " << diags.format() << "\n";
      return 3;
    }
    stage->run(ctx);
  }
  io::ResultInfo info;
  info.config = "(made by tests/browser/write_bench_out.cpp)";
  for (const DecompositionPart& part : p.plan.decomposition.parts) info.part_meshes.push_back("parts/" + part.name + ".stl");
  io::write_result_json((out / "result.json").string(), p.plan, info);
  std::cout << "wrote " << out.string() << "\n";
  return 0;
}
