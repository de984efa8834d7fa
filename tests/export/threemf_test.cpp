// exporters.3mf, read back with lib3mf's own reader: one named object per common part, as many
// pieces as the cut list asks (a part placed twice in a design is printed twice), every piece
// lying on the bed (z from 0) inside its plate without overlapping another; the layout turns
// parts flat; a part too big for the bed is an error naming it.

#include <gtest/gtest.h>

#include <Model/COM/NMR_DLLInterfaces.h>

#include <map>

#include "export_fixtures.hpp"
#include "plugins/exporters/3mf/3mf.hpp"
#include "plugins/exporters/3mf/plates.hpp"

namespace rif::export_test {
namespace {

using plugins::exporters::PlateOptions;
using plugins::exporters::PrintLayout;
using plugins::exporters::ThreeMfExporter;

struct Item {
  std::string object;
  std::string number;
  float min[3] = {1e30f, 1e30f, 1e30f}, max[3] = {-1e30f, -1e30f, -1e30f};
};

struct Read {
  std::map<std::string, std::size_t> objects;  // name -> triangles
  std::vector<Item> items;
  std::string description;
};

std::string utf8(NMR::PLib3MFBase* p, LIB3MFRESULT (*get)(NMR::PLib3MFBase*, LPSTR, ULONG, ULONG*)) {
  ULONG needed = 0;
  EXPECT_EQ(get(p, nullptr, 0, &needed), LIB3MF_OK);
  std::string s(needed + 1, '\0');
  EXPECT_EQ(get(p, s.data(), needed + 1, &needed), LIB3MF_OK);
  s.resize(needed);
  return s;
}

// The file as lib3mf reads it: objects by name, build items placed.
Read read_3mf(const std::string& path) {
  Read out;
  NMR::PLib3MFModel* model = nullptr;
  EXPECT_EQ(NMR::lib3mf_createmodel(&model), LIB3MF_OK);
  NMR::PLib3MFModelReader* reader = nullptr;
  EXPECT_EQ(NMR::lib3mf_model_queryreader(model, "3mf", &reader), LIB3MF_OK);
  EXPECT_EQ(NMR::lib3mf_reader_readfromfileutf8(reader, path.c_str()), LIB3MF_OK) << path;
  NMR::PLib3MFModelBuildItemIterator* it = nullptr;
  EXPECT_EQ(NMR::lib3mf_model_getbuilditems(model, &it), LIB3MF_OK);
  BOOL next = false;
  while (NMR::lib3mf_builditemiterator_movenext(it, &next) == LIB3MF_OK && next) {
    NMR::PLib3MFModelBuildItem* item = nullptr;
    EXPECT_EQ(NMR::lib3mf_builditemiterator_getcurrent(it, &item), LIB3MF_OK);
    NMR::PLib3MFModelObjectResource* object = nullptr;
    EXPECT_EQ(NMR::lib3mf_builditem_getobjectresource(item, &object), LIB3MF_OK);
    Item i;
    i.object = utf8(object, [](NMR::PLib3MFBase* p, LPSTR b, ULONG n, ULONG* k) { return NMR::lib3mf_object_getnameutf8(p, b, n, k); });
    i.number = utf8(item, [](NMR::PLib3MFBase* p, LPSTR b, ULONG n, ULONG* k) { return NMR::lib3mf_builditem_getpartnumberutf8(p, b, n, k); });
    NMR::MODELTRANSFORM t{};
    EXPECT_EQ(NMR::lib3mf_builditem_getobjecttransform(item, &t), LIB3MF_OK);
    DWORD vertices = 0, triangles = 0;
    EXPECT_EQ(NMR::lib3mf_meshobject_getvertexcount(object, &vertices), LIB3MF_OK);
    EXPECT_EQ(NMR::lib3mf_meshobject_gettrianglecount(object, &triangles), LIB3MF_OK);
    out.objects[i.object] = triangles;
    for (DWORD v = 0; v < vertices; ++v) {
      NMR::MODELMESHVERTEX p{};
      EXPECT_EQ(NMR::lib3mf_meshobject_getvertex(object, v, &p), LIB3MF_OK);
      for (int r = 0; r < 3; ++r) {
        const float w = t.m_fFields[r][0] * p.m_fPosition[0] + t.m_fFields[r][1] * p.m_fPosition[1] +
                        t.m_fFields[r][2] * p.m_fPosition[2] + t.m_fFields[r][3];
        i.min[r] = std::min(i.min[r], w);
        i.max[r] = std::max(i.max[r], w);
      }
    }
    out.items.push_back(i);
    NMR::lib3mf_release(object);
    NMR::lib3mf_release(item);
  }
  DWORD count = 0;
  EXPECT_EQ(NMR::lib3mf_model_getmetadatacount(model, &count), LIB3MF_OK);
  for (DWORD k = 0; k < count; ++k) {
    ULONG n = 0;
    char key[64];
    NMR::lib3mf_model_getmetadatakeyutf8(model, k, key, sizeof(key), &n);
    if (std::string(key) != "Description") continue;
    std::string value(4096, '\0');
    NMR::lib3mf_model_getmetadatavalueutf8(model, k, value.data(), static_cast<ULONG>(value.size()), &n);
    out.description = value.c_str();
  }
  NMR::lib3mf_release(it);
  NMR::lib3mf_release(reader);
  NMR::lib3mf_release(model);
  return out;
}

// Every piece on the bed, inside its plate (by the plate its part number names), apart.
void expect_on_plates(const Read& r, const ThreeMfExporter::Options& o) {
  for (std::size_t a = 0; a < r.items.size(); ++a) {
    const Item& i = r.items[a];
    EXPECT_NEAR(i.min[2], 0, 1e-3) << i.number;
    const std::size_t at = i.number.rfind("plate ");
    ASSERT_NE(at, std::string::npos) << i.number;
    const int plate = std::stoi(i.number.substr(at + 6)) - 1;
    const double x0 = plate * (o.bed_width + o.plate_gap);
    EXPECT_GE(i.min[0], x0 + o.spacing - 1e-3) << i.number;
    EXPECT_LE(i.max[0], x0 + o.bed_width - o.spacing + 1e-3) << i.number;
    EXPECT_GE(i.min[1], o.spacing - 1e-3) << i.number;
    EXPECT_LE(i.max[1], o.bed_depth - o.spacing + 1e-3) << i.number;
    for (std::size_t b = a + 1; b < r.items.size(); ++b) {
      const Item& j = r.items[b];
      const bool apart = i.max[0] <= j.min[0] || j.max[0] <= i.min[0] || i.max[1] <= j.min[1] || j.max[1] <= i.min[1];
      EXPECT_TRUE(apart) << i.number << " and " << j.number << " overlap";
    }
  }
}

TEST(ThreeMf, ObjectPerPartPiecesAsTheCutListOnTheBed) {
  const PlanWithSolids& p = bench_and_table();
  ThreeMfExporter::Options o;
  o.bed_width = 250;
  o.bed_depth = 210;
  ThreeMfExporter stage(o);
  std::vector<std::string> infos;
  const std::string dir = run_stage(stage, p, "3mf-bench", true, &infos);
  const Read r = read_3mf(dir + "/fabrication/parts.3mf");
  EXPECT_EQ(r.objects.size(), 2u);
  EXPECT_GT(r.objects.at("P1"), 12u);  // the leg with its joints, more than a box
  std::map<std::string, int> pieces;
  for (const Item& i : r.items) ++pieces[i.object];
  EXPECT_EQ(pieces["P1"], 2);  // the bench stands on two legs
  EXPECT_EQ(pieces["P2"], 1);
  expect_on_plates(r, o);
  // The 400 mm board needs 1:2 to fit a 250 mm bed; the reader sees what the run said.
  EXPECT_NE(r.description.find("scale 1:2"), std::string::npos) << r.description;
  ASSERT_FALSE(infos.empty());
  EXPECT_NE(infos.back().find("scale 1:2"), std::string::npos) << infos.back();
}

TEST(ThreeMf, MainJobFullSizeOnABigBed) {
  const PlanWithSolids& p = main_job();
  ThreeMfExporter::Options o;
  o.bed_width = 1200;
  o.bed_depth = 900;
  o.scale = 1;
  ThreeMfExporter stage(o);
  const Read r = read_3mf(run_stage(stage, p, "3mf-main") + "/fabrication/parts.3mf");
  EXPECT_EQ(r.objects.size(), p.plan.decomposition.parts.size());
  EXPECT_EQ(r.items.size(), p.plan.decomposition.parts.size());
  expect_on_plates(r, o);
  // Laid flat: each piece stands no higher than its solid's smallest extent.
  for (const Item& i : r.items) {
    const std::string part = i.number.substr(0, i.number.find(','));
    const auto& solid = *std::find_if(p.solids.parts.begin(), p.solids.parts.end(), [&](const PartSolid& s) { return s.name == part; });
    const Vec3i e = solid.solid.bounds().size();
    EXPECT_NEAR(i.max[2] - i.min[2], std::min({e.x, e.y, e.z}) / 1000.0, 0.01) << i.number;
  }
}

TEST(ThreeMf, LayFlatPutsTheLargestFaceDown) {
  // A tall thin board (20 x 300 x 500 mm) lies on its 300 x 500 face, its longer side along x.
  const TriangleMesh board = box_mesh(test::box(0, 0, 0, 20, 300, 500));
  const Rotation r = plugins::exporters::lay_flat(board);
  const Vec3i size = r.apply(Vec3i{20, 300, 500});
  EXPECT_EQ(std::abs(size.z), 20);
  EXPECT_EQ(std::abs(size.x), 500);
  EXPECT_EQ(std::abs(size.y), 300);
}

TEST(ThreeMf, PartTooBigForTheBedIsNamed) {
  PlateOptions o;
  o.bed_width = 100;
  o.bed_depth = 100;
  o.scale = 1;
  try {
    plugins::exporters::lay_out_parts(bench_and_table().plan, nullptr, o);
    FAIL() << "a 400 mm board fits no 100 mm bed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("P"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("does not fit a 100 x 100 mm bed"), std::string::npos) << e.what();
  }
  // In the pipeline it is a "no solution" (exit 1), saying which constraint.
  ThreeMfExporter::Options so;
  so.bed_width = 100;
  so.bed_depth = 100;
  so.scale = 1;
  ThreeMfExporter stage(so);
  EXPECT_THROW(run_stage(stage, bench_and_table(), "3mf-too-big"), pipeline::NoSolutionError);
}

TEST(ThreeMf, SameRunSameBytes) {
  const PlanWithSolids& p = main_job();
  const PrintLayout layout = plugins::exporters::lay_out_parts(p.plan, &p.solids, PlateOptions{});
  EXPECT_EQ(plugins::exporters::parts_3mf(layout, "x"), plugins::exporters::parts_3mf(layout, "x"));
  EXPECT_GE(layout.plates, 1u);
}

}  // namespace
}  // namespace rif::export_test
