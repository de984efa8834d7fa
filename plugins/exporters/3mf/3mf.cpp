#include "3mf.hpp"

#include <Model/COM/NMR_DLLInterfaces.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <stdexcept>

#include "rif/io/files.hpp"
#include "rif/plugin/registry.hpp"

namespace rif::plugins::exporters {

namespace {

namespace fs = std::filesystem;

// lib3mf's handles are released when they go out of scope; every call is checked.
class Handle {
 public:
  Handle() = default;
  explicit Handle(NMR::PLib3MFBase* p) : p_(p) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (p_) NMR::lib3mf_release(p_);
  }
  NMR::PLib3MFBase** out() { return &p_; }
  NMR::PLib3MFBase* get() const { return p_; }

 private:
  NMR::PLib3MFBase* p_ = nullptr;
};

void check(LIB3MFRESULT result, const char* what, NMR::PLib3MFBase* instance = nullptr) {
  if (result == LIB3MF_OK) return;
  std::string detail;
  if (instance) {
    DWORD code = 0;
    LPCSTR message = nullptr;
    if (NMR::lib3mf_getlasterror(instance, &code, &message) == LIB3MF_OK && message) detail = std::string(": ") + message;
  }
  throw std::runtime_error(std::string("exporters.3mf: lib3mf failed to ") + what + detail);
}

// A UUID made from `name` (FNV-1a, 128 bits from two seeds, version 4 and variant bits set), so
// that the same run writes the same file: lib3mf would draw random ones.
std::string uuid_of(const std::string& name) {
  const auto fnv = [&](std::uint64_t h) {
    for (const unsigned char c : name) {
      h ^= c;
      h *= 0x100000001b3ULL;
    }
    return h;
  };
  const std::uint64_t hi = fnv(0xcbf29ce484222325ULL), lo = fnv(0x84222325cbf29ce4ULL);
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%08x-%04x-4%03x-%04x-%012llx", static_cast<unsigned>(hi >> 32),
                static_cast<unsigned>((hi >> 16) & 0xffff), static_cast<unsigned>(hi & 0xfff),
                static_cast<unsigned>(((lo >> 48) & 0x3fff) | 0x8000), static_cast<unsigned long long>(lo & 0xffffffffffffULL));
  return buffer;
}

void add_object(NMR::PLib3MFModel* model, const PrintLayout& layout, std::size_t index,
                std::vector<NMR::PLib3MFModelMeshObject*>& objects, std::deque<Handle>& keep) {
  const PrintObject& o = layout.objects[index];
  keep.emplace_back();
  check(NMR::lib3mf_model_addmeshobject(model, keep.back().out()), "add a mesh object", model);
  NMR::PLib3MFModelMeshObject* mesh = keep.back().get();
  std::vector<NMR::MODELMESHVERTEX> vertices(o.mesh.vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (int a = 0; a < 3; ++a) vertices[i].m_fPosition[a] = static_cast<float>(o.mesh.vertices[i][static_cast<std::size_t>(a)]);
  std::vector<NMR::MODELMESHTRIANGLE> triangles(o.mesh.triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) triangles[i].m_nIndices[k] = o.mesh.triangles[i][static_cast<std::size_t>(k)];
  check(NMR::lib3mf_meshobject_setgeometry(mesh, vertices.data(), static_cast<DWORD>(vertices.size()), triangles.data(),
                                           static_cast<DWORD>(triangles.size())),
        "set a mesh", mesh);
  check(NMR::lib3mf_object_setnameutf8(mesh, o.name.c_str()), "name an object", mesh);
  check(NMR::lib3mf_object_setpartnumberutf8(mesh, o.name.c_str()), "number an object", mesh);
  check(NMR::lib3mf_object_setuuidutf8(mesh, uuid_of("object " + o.name).c_str()), "set an object's UUID", mesh);
  objects.push_back(mesh);
}

void add_piece(NMR::PLib3MFModel* model, const PrintLayout& layout, const PrintPiece& piece,
               NMR::PLib3MFModelMeshObject* object) {
  NMR::MODELTRANSFORM t{};
  for (int r = 0; r < 3; ++r) t.m_fFields[r][r] = 1.0f;
  t.m_fFields[0][3] = static_cast<float>(layout.plate_x(piece.plate) + piece.x);
  t.m_fFields[1][3] = static_cast<float>(piece.y);
  Handle item;
  check(NMR::lib3mf_model_addbuilditem(model, object, &t, item.out()), "add a build item", model);
  const std::string number = layout.objects[piece.object].name + ", piece " + std::to_string(piece.copy) + " of " +
                             std::to_string(piece.copies) + ", plate " + std::to_string(piece.plate + 1);
  check(NMR::lib3mf_builditem_setpartnumberutf8(item.get(), number.c_str()), "number a build item", item.get());
  check(NMR::lib3mf_builditem_setuuidutf8(item.get(), uuid_of("item " + number).c_str()), "set an item's UUID", item.get());
}

}  // namespace

std::string parts_3mf(const PrintLayout& layout, const std::string& title) {
  Handle model;
  check(NMR::lib3mf_createmodel(model.out()), "make a model");
  check(NMR::lib3mf_model_setunit(model.get(), NMR::MODELUNIT_MILLIMETER), "set millimetres", model.get());
  check(NMR::lib3mf_model_setbuilduuidutf8(model.get(), uuid_of("build " + title).c_str()), "set the build's UUID",
        model.get());
  std::vector<NMR::PLib3MFModelMeshObject*> objects;
  std::deque<Handle> keep;  // a deque: handles stay where they are as it grows
  for (std::size_t i = 0; i < layout.objects.size(); ++i) add_object(model.get(), layout, i, objects, keep);
  for (const PrintPiece& piece : layout.pieces) add_piece(model.get(), layout, piece, objects[piece.object]);
  check(NMR::lib3mf_model_addmetadatautf8(model.get(), "Title", title.c_str()), "add metadata", model.get());
  check(NMR::lib3mf_model_addmetadatautf8(model.get(), "Designer", "rif"), "add metadata", model.get());
  check(NMR::lib3mf_model_addmetadatautf8(model.get(), "Description", layout.description().c_str()), "add metadata",
        model.get());

  Handle writer;
  check(NMR::lib3mf_model_querywriter(model.get(), "3mf", writer.out()), "make a writer", model.get());
  ULONG64 size = 0;
  check(NMR::lib3mf_writer_getstreamsize(writer.get(), &size), "size the file", writer.get());
  std::string bytes(static_cast<std::size_t>(size), '\0');
  check(NMR::lib3mf_writer_writetobuffer(writer.get(), reinterpret_cast<BYTE*>(bytes.data()), size), "write the file",
        writer.get());
  return bytes;
}

const config::Schema<ThreeMfExporter::Options>& ThreeMfExporter::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("exporters.3mf options");
    s.field("bed_width", &Options::bed_width, "print bed width (x), mm").gt(0).le(10000);
    s.field("bed_depth", &Options::bed_depth, "print bed depth (y), mm").gt(0).le(10000);
    s.field("spacing", &Options::spacing, "gap between pieces and to the plate's edge, mm").ge(0).le(1000);
    s.field("plate_gap", &Options::plate_gap, "gap between plates along x in the file, mm").ge(0).le(10000);
    s.field("scale", &Options::scale, "print scale (1: full size); 0: the largest model scale at which every part fits")
        .ge(0)
        .le(10);
    return s;
  }();
  return schema;
}

ThreeMfExporter::ThreeMfExporter(Options options) : options_(std::move(options)) {}

std::vector<std::string> ThreeMfExporter::needs() const { return {JointPlan::kArtifact}; }

void ThreeMfExporter::run(pipeline::Context& ctx) {
  const JointPlan& plan = ctx.get<JointPlan>();
  const PartSolids* solids = ctx.has<PartSolids>() ? &ctx.get<PartSolids>() : nullptr;
  PlateOptions p;
  p.bed_width = options_.bed_width;
  p.bed_depth = options_.bed_depth;
  p.spacing = options_.spacing;
  p.plate_gap = options_.plate_gap;
  p.scale = options_.scale;
  PrintLayout layout;
  try {
    layout = lay_out_parts(plan, solids, p);
  } catch (const std::invalid_argument& e) {
    throw pipeline::NoSolutionError(std::string("exporters.3mf: ") + e.what());
  }
  const fs::path file = fs::path(ctx.output_dir()) / "fabrication" / "parts.3mf";
  io::write_file_atomically(file.string(), parts_3mf(layout, ctx.config().name));
  ctx.info("exporters.3mf: wrote fabrication/parts.3mf: " + layout.description().substr(5));
}

}  // namespace rif::plugins::exporters

namespace rif::plugins {

void register_exporters_3mf(Registry& registry) {
  registry.add_plugin<exporters::ThreeMfExporter>(
      PluginKind::Exporter, "3mf",
      "writes the common set of parts as 3MF for a slicer: one named object per part, every piece laid flat on "
      "print plates of the bed's size");
}

}  // namespace rif::plugins
