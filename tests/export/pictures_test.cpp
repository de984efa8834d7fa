// exporters.pictures and the step pictures of exporters.instructions: the files exist, read
// back as PNG of the size asked, are not blank, and the instructions show one picture per step
// that exists on disk; stats.md's Pictures section links what was written.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

#include "export_fixtures.hpp"
#include "plugins/exporters/instructions/instructions.hpp"
#include "plugins/exporters/pictures/pictures.hpp"
#include "rif/io/png.hpp"
#include "rif/io/stats_table.hpp"

namespace rif::export_test {
namespace {

namespace fs = std::filesystem;
using plugins::exporters::InstructionsExporter;
using plugins::exporters::PicturesExporter;

// Distinct colours in a picture (a blank one has one).
std::size_t colours(const io::RgbPicture& p) {
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i < p.rgb.size(); i += 3)
    seen.insert(std::uint32_t(p.rgb[i]) << 16 | std::uint32_t(p.rgb[i + 1]) << 8 | p.rgb[i + 2]);
  return seen.size();
}

io::RgbPicture read_png(const std::string& path) { return io::decode_png(test::read_text(path), path); }

TEST(PicturesExporter, AssembledAndExplodedPerDesign) {
  PicturesExporter::Options o;
  o.width = 300;
  o.height = 200;
  PicturesExporter stage(o);
  const PlanWithSolids& p = bench_and_table();
  const std::string dir = run_stage(stage, p, "pictures-bench");
  for (const char* design : {"bench", "table"})
    for (const char* view : {"assembled", "exploded"}) {
      const io::RgbPicture pic = read_png(dir + "/designs/" + design + "/" + view + ".png");
      EXPECT_EQ(pic.width, 300);
      EXPECT_EQ(pic.height, 200);
      EXPECT_GT(colours(pic), 10u) << design << " " << view;
    }
  EXPECT_NE(test::read_text(dir + "/designs/bench/assembled.png"), test::read_text(dir + "/designs/bench/exploded.png"));
  const std::string md = io::pictures_markdown(p.plan, dir);
  EXPECT_NE(md.find("![bench, assembled](designs/bench/assembled.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("![table, exploded](designs/table/exploded.png)"), std::string::npos) << md;
  EXPECT_EQ(io::pictures_markdown(p.plan, test::scratch_dir("no-pictures")), "");
}

TEST(InstructionsPictures, OnePerStepOnDisk) {
  const PlanWithSolids& p = main_job();
  InstructionsExporter::Options o;
  o.picture_width = 200;
  InstructionsExporter stage(o);
  const std::string dir = run_stage(stage, p, "instructions-pictures");
  for (const DesignPlan& d : p.plan.designs) {
    const std::string md = test::read_text(dir + "/instructions/" + d.design + ".md");
    const std::regex image(R"(!\[Step ([0-9.]+)\]\(([^)]+)\))");
    std::size_t images = 0;
    for (auto it = std::sregex_iterator(md.begin(), md.end(), image); it != std::sregex_iterator(); ++it, ++images) {
      const std::string file = dir + "/instructions/" + (*it)[2].str();
      ASSERT_TRUE(fs::exists(file)) << file;
      const io::RgbPicture pic = read_png(file);
      EXPECT_EQ(pic.width, 200);
      EXPECT_EQ(pic.height, 150);
      EXPECT_GT(colours(pic), 5u) << file;
    }
    // A picture for every numbered step line.
    std::size_t steps = 0;
    const std::regex step(R"((^|\n) *[0-9]+\. )");
    for (auto it = std::sregex_iterator(md.begin(), md.end(), step); it != std::sregex_iterator(); ++it) ++steps;
    EXPECT_EQ(images, steps) << md;
    EXPECT_GT(images, d.assembly.parts.size() / 2);
  }
  // Without pictures, none.
  o.pictures = false;
  InstructionsExporter plain(o);
  const std::string none = run_stage(plain, p, "instructions-no-pictures");
  EXPECT_EQ(test::read_text(none + "/instructions/chair.md").find("!["), std::string::npos);
}

}  // namespace
}  // namespace rif::export_test
