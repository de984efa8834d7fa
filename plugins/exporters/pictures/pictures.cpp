#include "pictures.hpp"

#include <algorithm>
#include <filesystem>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "rif/io/files.hpp"
#include "rif/io/png.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/plugin/registry.hpp"
#include "rif/render/pictures.hpp"

namespace rif::plugins::exporters {

namespace {
namespace fs = std::filesystem;

void write_png(const fs::path& path, const render::Image& image) {
  io::write_file_atomically(path.string(), io::png_bytes(image.width, image.height, image.rgb));
}
}  // namespace

const config::Schema<PicturesExporter::Options>& PicturesExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.pictures options");
    s.field("width", &Options::width, "picture width (pixels)").ge(16).le(8192);
    s.field("height", &Options::height, "picture height (pixels)").ge(16).le(8192);
    s.field("azimuth", &Options::azimuth, "camera direction about +z, degrees counter-clockwise from +x").ge(-360).le(360);
    s.field("elevation", &Options::elevation, "camera height above the floor, degrees").ge(-89).le(89);
    s.field("exploded", &Options::exploded, "also write designs/<name>/exploded.png");
    return s;
  }();
  return schema;
}

render::View picture_view(const PicturesExporter::Options& options) {
  render::View v;
  v.width = options.width;
  v.height = options.height;
  v.azimuth = options.azimuth;
  v.elevation = options.elevation;
  return v;
}

PicturesExporter::PicturesExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> PicturesExporter::needs() const { return {JointPlan::kArtifact}; }

void PicturesExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();
  const PartSolids* solids = ctx.has<PartSolids>() ? &ctx.get<PartSolids>() : nullptr;
  const render::View view = picture_view(options_);
  const std::size_t views = options_.exploded ? 2 : 1;
  pipeline::Progress rendered = ctx.progress("pictures rendered", plan.designs.size() * views);
  // Each picture on its own: in parallel on the run's threads.
  const auto one = [&](std::size_t job) {
    const std::size_t di = job / views;
    const bool exploded = job % views == 1;
    const fs::path folder = fs::path(ctx.output_dir()) / "designs" / plan.designs[di].design;
    write_png(folder / (exploded ? "exploded.png" : "assembled.png"),
              exploded ? render::exploded_picture(plan, di, solids, view) : render::design_picture(plan, di, solids, {}, view));
    rendered.advance();
  };
  tbb::task_arena arena(std::max(1, ctx.threads()));
  arena.execute([&] { tbb::parallel_for(std::size_t{0}, plan.designs.size() * views, one); });
  rendered.finish();
  ctx.info("exporters.pictures: wrote " + std::to_string(rendered.done()) + " pictures of " +
           std::to_string(plan.designs.size()) + " designs" + (solids ? "" : " (boxes: no part solids were made)"));
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_pictures(Registry& registry) {
  registry.add_plugin<exporters::PicturesExporter>(
      PluginKind::Exporter, "pictures",
      "renders a PNG picture of each design, assembled and exploded, with the parts' joints, coloured by common part");
}

}  // namespace rif::plugins
