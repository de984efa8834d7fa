#include "instructions.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "rif/io/png.hpp"
#include "rif/io/xml.hpp"
#include "rif/model/part_solids.hpp"
#include "rif/render/pictures.hpp"
#include "rif/analysis/disassembly.hpp"
#include "rif/io/files.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;

// Steps of the parts `ids` (indices into `whole`) whose disassembly is `plan`, computed on the
// sub-assembly made of those parts (plan indices are local: plan part i is ids[i]).
std::vector<AssemblyStep> steps_from(const Assembly& whole, const std::vector<std::size_t>& ids,
                                     const DisassemblyPlan& plan, const std::set<std::size_t>& keys);

std::vector<AssemblyStep> steps_of_group(const Assembly& whole, const std::vector<std::size_t>& ids,
                                         const std::set<std::size_t>& keys) {
  // A group leaves in one move, so nothing is known yet of its inside: plan its own straight-line
  // disassembly with only its own parts and the joints between them (the rest is gone by then
  // when taking apart, and not there yet when building).
  Assembly sub;
  sub.name = whole.name;
  std::map<std::size_t, std::size_t> local;
  for (const std::size_t id : ids) {
    local[id] = sub.parts.size();
    sub.parts.push_back(whole.parts[id]);
  }
  for (const AssemblyJoint& j : whole.joints) {
    const auto a = local.find(j.a), b = local.find(j.b);
    if (a != local.end() && b != local.end()) sub.joints.push_back({a->second, b->second, j.free_direction_of_a});
  }
  return steps_from(whole, ids, plan_disassembly(sub), keys);
}

std::vector<AssemblyStep> steps_from(const Assembly& whole, const std::vector<std::size_t>& ids,
                                     const DisassemblyPlan& plan, const std::set<std::size_t>& keys) {
  const auto is_key = [&](const std::vector<std::size_t>& parts) {
    return std::any_of(parts.begin(), parts.end(), [&](std::size_t p) { return keys.count(p) != 0; });
  };
  std::vector<bool> moved(ids.size(), false);
  for (const DisassemblyMove& m : plan.moves)
    for (const std::size_t p : m.parts)
      if (p < moved.size()) moved[p] = true;
  std::vector<AssemblyStep> steps;
  AssemblyStep base;
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (!moved[i]) base.parts.push_back(ids[i]);
  std::sort(base.parts.begin(), base.parts.end());
  base.stuck = base.parts.size() > 1;
  base.key = is_key(base.parts);
  if (!base.parts.empty()) steps.push_back(std::move(base));
  for (auto it = plan.moves.rbegin(); it != plan.moves.rend(); ++it) {
    AssemblyStep step;
    for (const std::size_t p : it->parts)
      if (p < ids.size()) step.parts.push_back(ids[p]);
    std::sort(step.parts.begin(), step.parts.end());
    step.direction = opposite(it->direction);
    step.key = is_key(step.parts);
    if (step.parts.size() > 1) step.substeps = steps_of_group(whole, step.parts, keys);
    steps.push_back(std::move(step));
  }
  return steps;
}

std::string direction_words(Direction d) {
  std::string out(to_string(d));
  if (d == Direction::PosZ) out += " (up)";
  if (d == Direction::NegZ) out += " (down)";
  return out;
}

struct Writer {
  const DesignPlan& design;
  const std::vector<std::string>& labels;
  bool markdown;
  std::set<std::size_t> keys;
  StepPicture picture;

  std::string bold(const std::string& s) const { return markdown ? "**" + s + "**" : s; }
  std::string code(const std::string& s) const { return markdown ? "`" + s + "`" : s; }
  std::string name(std::size_t part) const {
    return part < design.assembly.parts.size() ? design.assembly.parts[part].name : "?";
  }
  // The part as the subject of its step: its name, emphasised, with the cage it fills.
  std::string subject(std::size_t part) const {
    std::string out = (keys.count(part) ? "key " : "") + bold(name(part));
    if (part < labels.size() && !labels[part].empty()) out += " (" + code(labels[part]) + ")";
    return out;
  }
  std::string list(const std::vector<std::size_t>& parts, bool as_subjects) const {
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      out += i == 0 ? "" : (i + 1 == parts.size() ? " and " : ", ");
      out += as_subjects ? subject(parts[i]) : name(parts[i]);
    }
    return out;
  }

  // The picture of a step, on its own line inside the step's list item.
  void add_picture(const std::string& number, const AssemblyStep& s, const std::vector<std::size_t>& placed,
                   const std::string& indent, std::string& out) const {
    if (!picture) return;
    const std::string link = picture(number, s, placed);
    if (link.empty()) return;
    out += markdown ? "\n" + indent + "   ![Step " + number + "](" + link + ")\n\n"
                    : indent + "    (picture: " + link + ")\n";
  }

  void write(const std::vector<AssemblyStep>& steps, const std::string& number_prefix, int depth,
             std::string& out) const {
    const std::string indent(static_cast<std::size_t>(depth) * (markdown ? 3 : 4), ' ');
    std::vector<std::size_t> placed;  // the parts of this group's earlier steps
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const AssemblyStep& s = steps[i];
      const std::string number = number_prefix + std::to_string(i + 1);
      out += indent + (markdown ? std::to_string(i + 1) + ". " : number + ". ");
      if (!s.direction) {
        if (s.stuck) {
          out += "Start with " + list(s.parts, true) +
                 " put together: straight-line moves cannot separate them, so they go together in another way.\n";
        } else {
          out += "Place " + list(s.parts, true) + (depth == 0 ? " as the base.\n" : " first.\n");
        }
        add_picture(number, s, placed, indent, out);
        placed.insert(placed.end(), s.parts.begin(), s.parts.end());
        continue;
      }
      const std::string towards = bold(direction_words(*s.direction));
      if (s.substeps.empty()) {
        out += "Insert " + list(s.parts, true) + ": move " + (s.parts.size() == 1 ? "it" : "them") + " along " +
               towards + ".\n";
        add_picture(number, s, placed, indent, out);
        placed.insert(placed.end(), s.parts.begin(), s.parts.end());
        continue;
      }
      out += "Build a sub-assembly of " + list(s.parts, false) + ":\n";
      write(s.substeps, number + ".", depth + 1, out);
      // Markdown would take the line as a lazy continuation of the last sub-step without the
      // blank line; with it, the line is a paragraph of this step.
      if (markdown) out += "\n";
      out += indent + (markdown ? "   " : "    ") + "Then insert the sub-assembly (step " + number + "): move it along " +
             towards + ".\n";
      add_picture(number, s, placed, indent, out);
      placed.insert(placed.end(), s.parts.begin(), s.parts.end());
    }
  }
};

// Step number (top level, from 1) of each part.
void number_parts(const std::vector<AssemblyStep>& steps, std::map<std::size_t, std::size_t>& step_of) {
  for (std::size_t i = 0; i < steps.size(); ++i)
    for (const std::size_t p : steps[i].parts) step_of[p] = i + 1;
}

// ---- exploded view ---------------------------------------------------------------------------

struct P2 {
  double x = 0, y = 0;
};

// Isometric projection seen from +x +y +z with z up; SVG's y grows downwards.
P2 project(double x, double y, double z) {
  constexpr double c = 0.86602540378443865;  // cos 30 degrees
  return {(x - y) * c, -(z - (x + y) * 0.5)};
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3f", v);
  std::string s = buffer;
  // Trailing zeros say nothing and make files bigger.
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

using io::xml_escape;

// A colour per common part (shared by its instances), from the part's name.
std::array<int, 3> colour_of(const std::string& name) {
  static constexpr std::array<std::array<int, 3>, 10> palette = {{{230, 159, 0},
                                                                   {86, 180, 233},
                                                                   {0, 158, 115},
                                                                   {240, 228, 66},
                                                                   {0, 114, 178},
                                                                   {213, 94, 0},
                                                                   {204, 121, 167},
                                                                   {153, 153, 153},
                                                                   {170, 110, 40},
                                                                   {128, 0, 128}}};
  const std::string base = name.substr(0, name.find('#'));
  std::size_t h = 0;
  for (char c : base) h = h * 31 + static_cast<unsigned char>(c);
  return palette[h % palette.size()];
}

std::string rgb(const std::array<int, 3>& c, double shade) {
  char buffer[16];
  const auto f = [&](int v) { return std::clamp(static_cast<int>(std::lround(v * shade)), 0, 255); };
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", f(c[0]), f(c[1]), f(c[2]));
  return buffer;
}

void add_displacements(const std::vector<AssemblyStep>& steps, double step, std::vector<std::array<double, 3>>& disp) {
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const AssemblyStep& s = steps[k];
    if (s.direction) {
      const Vec3i u = unit(opposite(*s.direction));
      for (const std::size_t p : s.parts) {
        if (p >= disp.size()) continue;
        for (int a = 0; a < 3; ++a) disp[p][static_cast<std::size_t>(a)] += static_cast<double>(u[a]) * step * static_cast<double>(k);
      }
    }
    add_displacements(s.substeps, step, disp);
  }
}

// An XML name for a part: "P3#2" -> "part-P3-2" ('#' is no name character).
std::string svg_id(const std::string& name) {
  std::string out = "part-";
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '-';
  return out;
}

// One step picture to render.
struct StepPictureJob {
  std::size_t design = 0;
  fs::path file;
  std::vector<std::size_t> placed;
  std::vector<std::size_t> moving;
  std::optional<Direction> direction;
};

// Renders the pictures on the run's threads (each is independent) and writes them.
void render_step_pictures(pipeline::Context& ctx, const JointPlan& plan, const PartSolids* solids,
                          const std::vector<StepPictureJob>& jobs, int width) {
  render::View view;
  view.width = width;
  view.height = width * 3 / 4;
  view.supersample = 2;
  pipeline::Progress rendered = ctx.progress("step pictures", jobs.size());
  const auto one = [&](std::size_t i) {
    const StepPictureJob& j = jobs[i];
    const render::Image image = render::step_picture(plan, j.design, solids, j.placed, j.moving, j.direction, view);
    io::write_file_atomically(j.file.string(), io::png_bytes(image.width, image.height, image.rgb));
    rendered.advance();
  };
  tbb::task_arena arena(std::max(1, ctx.threads()));
  arena.execute([&] { tbb::parallel_for(std::size_t{0}, jobs.size(), one); });
}

std::string safe_file_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() || out == "." || out == ".." ? "design" : out;
}

}  // namespace

std::vector<AssemblyStep> assembly_steps(const DesignPlan& design) {
  std::vector<std::size_t> ids(design.assembly.parts.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  std::set<std::size_t> keys;
  for (const CageId k : design.keys) keys.insert(k.value);
  return steps_from(design.assembly, ids, design.disassembly, keys);
}

std::string instructions_text(const DesignPlan& design, const std::vector<std::string>& labels, bool markdown,
                              const StepPicture& picture) {
  Writer w{design, labels, markdown, {}, picture};
  for (const CageId k : design.keys) w.keys.insert(k.value);
  const std::vector<AssemblyStep> steps = assembly_steps(design);
  std::map<std::size_t, std::size_t> step_of;
  number_parts(steps, step_of);

  std::string out = markdown ? "# Assembly of " + design.design + "\n\n" : "Assembly of " + design.design + "\n\n";
  out += std::to_string(design.assembly.parts.size()) + " parts, " + std::to_string(design.joints.size()) +
         " joints. Each step slides the part(s) named into place along the direction given (world frame, z up); "
         "the joints only let each part in along that direction.\n\n";
  if (design.keys.empty()) {
    out += "Keys: none.\n\n";
  } else {
    // Latest step first: the keys that go in last are the ones the reader looks for.
    std::vector<std::pair<std::size_t, std::size_t>> by_step;  // (step, part)
    for (const CageId k : design.keys) by_step.push_back({step_of.count(k.value) ? step_of[k.value] : 0, k.value});
    std::sort(by_step.begin(), by_step.end(), std::greater<>());
    out += "Keys: ";
    for (std::size_t i = 0; i < by_step.size(); ++i)
      out += (i ? ", " : "") + w.name(by_step[i].second) + " (step " + std::to_string(by_step[i].first) + ")";
    out += ".";
    if (by_step.front().first == steps.size())
      out += " Keys go in last; the last one, " + w.name(by_step.front().second) + ", locks the design.";
    out += "\n\n";
  }
  if (design.disassembly.status != DisassemblyStatus::Disassembled) {
    out += (markdown ? "**Warning:** " : "WARNING: ") + std::string("the planned disassembly is ") +
           std::string(to_string(design.disassembly.status)) +
           ": the first step's parts cannot be separated by straight-line moves.\n\n";
  }
  out += markdown ? "## Steps\n\n" : "Steps\n\n";
  w.write(steps, "", 0, out);
  out += markdown ? "\n## Taking it apart\n\n" : "\nTaking it apart\n\n";
  out += "Go through the steps backwards, moving each part the opposite way";
  if (!design.disassembly.moves.empty()) {
    const DisassemblyMove& first = design.disassembly.moves.front();
    std::vector<std::size_t> parts(first.parts.begin(), first.parts.end());
    out += ": first " + w.list(parts, false) + " along " + std::string(to_string(first.direction));
  }
  out += ".\n";
  return out;
}

std::string exploded_svg(const DesignPlan& design, Length step_units) {
  const auto& parts = design.assembly.parts;
  const std::vector<AssemblyStep> steps = assembly_steps(design);
  double extent = 0;
  if (!parts.empty()) {
    Box all = parts.front().box;
    for (const AssemblyPart& p : parts) all = all.united(p.box);
    const Vec3i s = all.size();
    extent = static_cast<double>(std::max({s.x, s.y, s.z})) / kUnitsPerMm;
  }
  const double step = step_units > 0 ? static_cast<double>(step_units) / kUnitsPerMm : extent / 10.0;
  std::vector<std::array<double, 3>> disp(parts.size(), {0, 0, 0});
  add_displacements(steps, step, disp);

  struct Drawn {
    std::size_t part;
    double lo[3], hi[3];
    double depth;
  };
  std::vector<Drawn> boxes;
  double minx = 0, miny = 0, maxx = 0, maxy = 0;
  bool first = true;
  const auto grow = [&](const P2& p) {
    if (first) {
      minx = maxx = p.x;
      miny = maxy = p.y;
      first = false;
    }
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  };
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Drawn d{i, {}, {}, 0};
    for (int a = 0; a < 3; ++a) {
      d.lo[a] = static_cast<double>(parts[i].box.min[a]) / kUnitsPerMm + disp[i][static_cast<std::size_t>(a)];
      d.hi[a] = static_cast<double>(parts[i].box.max[a]) / kUnitsPerMm + disp[i][static_cast<std::size_t>(a)];
      d.depth += d.lo[a] + d.hi[a];
    }
    for (int c = 0; c < 8; ++c)
      grow(project((c & 1) ? d.hi[0] : d.lo[0], (c & 2) ? d.hi[1] : d.lo[1], (c & 4) ? d.hi[2] : d.lo[2]));
    boxes.push_back(d);
  }
  // Painter's order: the viewer looks from +x +y +z, so smaller x + y + z is farther away.
  std::stable_sort(boxes.begin(), boxes.end(), [](const Drawn& a, const Drawn& b) { return a.depth < b.depth; });

  const double span = std::max({maxx - minx, maxy - miny, 1.0});
  const double pad = 0.06 * span;
  const double font = std::max(0.02 * span, 1.0);
  const double line = std::max(0.0015 * span, 0.05);
  const double x0 = minx - pad, y0 = miny - pad - 2 * font;
  const double width = (maxx - minx) + 2 * pad, height = (maxy - miny) + 2 * pad + 2 * font;

  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width) + "mm\" height=\"" +
         num(height) + "mm\" viewBox=\"" + num(x0) + " " + num(y0) + " " + num(width) + " " + num(height) + "\">\n";
  out += "  <title>" + xml_escape(design.design + ": exploded view") + "</title>\n";
  out += "  <text x=\"" + num(x0 + pad) + "\" y=\"" + num(y0 + 1.5 * font) + "\" font-family=\"sans-serif\" font-size=\"" +
         num(1.2 * font) + "\" fill=\"#000000\">" + xml_escape(design.design + " (exploded, mm)") + "</text>\n";
  // Explosion lines first, so that the boxes hide them where they pass behind.
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (disp[i][0] == 0 && disp[i][1] == 0 && disp[i][2] == 0) continue;
    double c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<double>(parts[i].box.min[a] + parts[i].box.max[a]) / (2.0 * kUnitsPerMm);
    const P2 from = project(c[0], c[1], c[2]);
    const P2 to = project(c[0] + disp[i][0], c[1] + disp[i][1], c[2] + disp[i][2]);
    out += "  <line x1=\"" + num(from.x) + "\" y1=\"" + num(from.y) + "\" x2=\"" + num(to.x) + "\" y2=\"" + num(to.y) +
           "\" stroke=\"#777777\" stroke-width=\"" + num(line) + "\" stroke-dasharray=\"" + num(4 * line) + " " +
           num(3 * line) + "\"/>\n";
  }
  for (const Drawn& d : boxes) {
    const auto colour = colour_of(parts[d.part].name);
    const auto face = [&](const std::array<std::array<double, 3>, 4>& corners, double shade) {
      std::string pts;
      for (std::size_t k = 0; k < 4; ++k) {
        const P2 p = project(corners[k][0], corners[k][1], corners[k][2]);
        pts += (k ? " " : "") + num(p.x) + "," + num(p.y);
      }
      out += "    <polygon points=\"" + pts + "\" fill=\"" + rgb(colour, shade) + "\" stroke=\"#222222\" stroke-width=\"" +
             num(line) + "\" stroke-linejoin=\"round\"/>\n";
    };
    const double* l = d.lo;
    const double* h = d.hi;
    out += "  <g id=\"" + svg_id(parts[d.part].name) + "\">\n";
    face({{{l[0], l[1], h[2]}, {h[0], l[1], h[2]}, {h[0], h[1], h[2]}, {l[0], h[1], h[2]}}}, 1.0);   // +z
    face({{{h[0], l[1], l[2]}, {h[0], h[1], l[2]}, {h[0], h[1], h[2]}, {h[0], l[1], h[2]}}}, 0.8);   // +x
    face({{{l[0], h[1], l[2]}, {h[0], h[1], l[2]}, {h[0], h[1], h[2]}, {l[0], h[1], h[2]}}}, 0.65);  // +y
    out += "  </g>\n";
  }
  // Labels last, over everything.
  for (const Drawn& d : boxes) {
    const P2 c = project((d.lo[0] + d.hi[0]) / 2, (d.lo[1] + d.hi[1]) / 2, (d.lo[2] + d.hi[2]) / 2);
    out += "  <text x=\"" + num(c.x) + "\" y=\"" + num(c.y) + "\" font-family=\"sans-serif\" font-size=\"" + num(font) +
           "\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"" + num(font / 8) +
           "\" paint-order=\"stroke\" text-anchor=\"middle\" dominant-baseline=\"middle\">" +
           xml_escape(parts[d.part].name) + "</text>\n";
  }
  return out + "</svg>\n";
}

const config::Schema<InstructionsExporter::Options>& InstructionsExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.instructions options");
    s.field("format", &Options::format, "instructions as Markdown (md) or plain text (txt)").one_of({"md", "txt"});
    s.field("svg", &Options::svg, "also write an exploded view per design (instructions/<design>.svg)");
    s.field("explode_step", &Options::explode_step,
            "exploded view: displacement per assembly step (mm); 0 = a tenth of the design's largest extent")
        .ge(0);
    s.field("pictures", &Options::pictures, "also render a PNG picture per step (instructions/<design>/step_<n>.png)");
    s.field("picture_width", &Options::picture_width, "width of the step pictures (pixels; height 3/4 of it)")
        .ge(64)
        .le(4096);
    return s;
  }();
  return schema;
}

InstructionsExporter::InstructionsExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> InstructionsExporter::needs() const { return {JointPlan::kArtifact}; }

void InstructionsExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();
  const PartSolids* solids = ctx.has<PartSolids>() ? &ctx.get<PartSolids>() : nullptr;
  const fs::path folder = fs::path(ctx.output_dir()) / "instructions";
  const bool markdown = options_.format != "txt";
  const auto step = static_cast<Length>(std::llround(options_.explode_step * kUnitsPerMm));
  std::vector<StepPictureJob> jobs;
  for (std::size_t di = 0; di < plan.designs.size(); ++di) {
    const DesignPlan& design = plan.designs[di];
    std::vector<std::string> labels;
    if (di < plan.decomposition.designs.size())
      for (const DecomposedCage& c : plan.decomposition.designs[di].cages) labels.push_back(c.label);
    if (design.disassembly.status != DisassemblyStatus::Disassembled)
      ctx.warn("exporters.instructions: " + design.design + ": the planned disassembly is " +
               std::string(to_string(design.disassembly.status)) + "; its instructions start from the stuck parts");
    const std::string stem = safe_file_name(design.design);
    StepPicture picture;
    if (options_.pictures)
      picture = [&, di](const std::string& number, const AssemblyStep& s, const std::vector<std::size_t>& placed) {
        std::string n = number;
        std::replace(n.begin(), n.end(), '.', '_');
        const std::string file = "step_" + n + ".png";
        jobs.push_back({di, folder / stem / file, placed, s.parts, s.direction});
        return stem + "/" + file;
      };
    io::write_file_atomically((folder / (stem + (markdown ? ".md" : ".txt"))).string(),
                              instructions_text(design, labels, markdown, picture));
    if (options_.svg) io::write_file_atomically((folder / (stem + ".svg")).string(), exploded_svg(design, step));
  }
  render_step_pictures(ctx, plan, solids, jobs, options_.picture_width);
  ctx.info("exporters.instructions: wrote instructions for " + std::to_string(plan.designs.size()) + " design" +
           (plan.designs.size() == 1 ? "" : "s") +
           (jobs.empty() ? std::string() : " with " + std::to_string(jobs.size()) + " step pictures"));
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_instructions(Registry& registry) {
  registry.add_plugin<exporters::InstructionsExporter>(
      PluginKind::Exporter, "instructions",
      "writes per-design assembly instructions (the disassembly reversed) and an exploded view");
}

}  // namespace rif::plugins
