#include "cupboard.hpp"

#include <memory>

#include "rif/plugin/registry.hpp"

namespace rif::plugins::generators {

namespace {

// The certificate windows apply to the unit cell's parts: only when some layout uses a unit
// cell are those parts in the set (so that they can be certified without adding parts).
bool uses_unit_cells(const std::vector<CupboardLayout>& layouts) {
  for (const CupboardLayout& l : layouts)
    for (const CupboardCell& c : l.cells)
      if (c.columns == 1 && c.rows == 1) return true;
  return false;
}

}  // namespace

const config::Schema<Cupboard::Options>& Cupboard::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("generators.cupboard options");
    s.field("unit", &Options::unit, "[width, height] of a unit cell: its pitch along x and z (experiment units)").gt(0);
    s.field("depth", &Options::depth, "depth of shelves and sides (experiment units)").gt(0);
    s.field("thickness", &Options::thickness, "thickness of every board (experiment units)").gt(0);
    s.field("open", &Options::open, "faces left open: front (always), back (no back panels)")
        .one_of({"front", "back"});
    s.field("connections", &Options::connections,
            "recursive connections allowed: connections.* plugins, by name or {type, options} (default: "
            "connections.side_by_side and connections.stacked)");
    s.field("designs", &Options::designs,
            "the designs: a list of {name, layout} or {name, grid: [columns, rows]}; a layout is a list of rows "
            "(top row first) or a block of text, each letter or digit a unit of the cell it names (a cell is a "
            "filled rectangle), '+' a unit cell of its own, '.' empty");
    s.field("certify", &Options::certify,
            "also plan the windows that certify every rectangular grid of unit cells (when the layouts use "
            "unit cells)");
    return s;
  }();
  return schema;
}

std::vector<std::string> Cupboard::provides() const {
  return {CageSet::kArtifact, Decomposition::kArtifact, TilingWindows::kArtifact};
}

void Cupboard::validate(const pipeline::ValidationContext& check) const {
  (void)read_cupboard_input(options_, check.config.units, check.registry, check.spec.options_mark, check.path,
                            check.diags);
}

void Cupboard::run(pipeline::Context& ctx) {
  config::Diagnostics diags;
  const config::StageSpec* spec = nullptr;
  for (const config::StageSpec& s : ctx.config().pipeline)
    if (s.type == "generators.cupboard" && !spec) spec = &s;
  const config::SourceMark at = spec ? spec->options_mark : config::SourceMark{ctx.config().file, 0, 0};
  const std::string path = spec ? spec->path() : std::string("generators.cupboard");
  CupboardInput in = read_cupboard_input(options_, ctx.config().units, ctx.registry(), at, path, diags);
  diags.throw_if_any();
  const std::vector<CupboardLayout> windows =
      options_.certify && uses_unit_cells(in.layouts) ? certificate_windows(in.rules) : std::vector<CupboardLayout>{};
  TiledCupboards set = make_cupboards(in.unit, in.layouts, in.rules, windows);
  std::size_t boards = 0;
  for (const DecomposedDesign& d : set.decomposition.designs) boards += d.cages.size();
  ctx.info("generators.cupboard: " + std::to_string(set.decomposition.designs.size()) + " designs (" +
           std::to_string(windows.size()) + " of them certificate windows), " + std::to_string(boards) + " boards, " +
           std::to_string(set.decomposition.parts.size()) + " unique parts");
  ctx.put_value(std::move(set.cages));
  ctx.put_value(std::move(set.decomposition));
  ctx.put_value(std::move(set.windows));
}

}  // namespace rif::plugins::generators

namespace rif::plugins {

void register_generators_cupboard(Registry& registry) {
  registry.add_plugin<generators::Cupboard>(PluginKind::Generator, "cupboard",
                                            "extensible cupboards from tileable boards, laid out as rows of cells");
}

}  // namespace rif::plugins
