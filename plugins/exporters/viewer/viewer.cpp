#include "viewer.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "rif/io/files.hpp"
#include "rif/io/xml.hpp"
#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/plugin/registry.hpp"
#include "viewer_assets.hpp"
#include "viewer_data.hpp"

namespace rif::plugins::exporters {

namespace {
namespace fs = std::filesystem;

std::string read_whole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("exporters.viewer: cannot read " + path.string());
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string page(const std::string& title) {
  std::string html(viewer_html());
  const std::string mark = "{{title}}";
  for (std::size_t at = html.find(mark); at != std::string::npos; at = html.find(mark, at))
    html.replace(at, mark.size(), io::xml_escape(title));
  return html;
}
}  // namespace

const config::Schema<ViewerExporter::Options>& ViewerExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.viewer options");
    s.field("title", &Options::title, "the page's title (empty: the experiment's name)");
    return s;
  }();
  return schema;
}

ViewerExporter::ViewerExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> ViewerExporter::needs() const { return {JointPlan::kArtifact}; }

void ViewerExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();
  const PartSolids* solids = ctx.has<PartSolids>() ? &ctx.get<PartSolids>() : nullptr;
  const fs::path out = fs::path(ctx.output_dir());
  const fs::path cutlist = out / "fabrication" / "cutlist.csv";
  const std::string csv = fs::exists(cutlist) ? read_whole(cutlist) : std::string();
  const std::string title = options_.title.empty() ? ctx.config().name : options_.title;
  const std::string data = viewer_data(plan, solids, title, csv).dump();
  io::write_file_atomically((out / "viewer" / "data.js").string(), "window.RIF_DATA = " + data + ";\n");
  io::write_file_atomically((out / "viewer" / "viewer.js").string(), std::string(viewer_script()));
  io::write_file_atomically((out / "viewer" / "index.html").string(), page(title));
  ctx.info("exporters.viewer: wrote viewer/index.html (" + std::to_string(plan.designs.size()) + " designs, " +
           std::to_string(plan.decomposition.parts.size()) + " parts" +
           (csv.empty() ? ", no cut list" : ", cut list rows") + "); open it in a browser or run `rif view OUT`");
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_viewer(Registry& registry) {
  registry.add_plugin<exporters::ViewerExporter>(
      PluginKind::Exporter, "viewer",
      "writes viewer/index.html: the designs in 3D in a browser, offline (three.js bundled): assembled, exploded, "
      "the disassembly played step by step, the common parts, the switch between designs");
}

}  // namespace rif::plugins
