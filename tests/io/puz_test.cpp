#include <gtest/gtest.h>

#include "rif/config/diagnostics.hpp"
#include "rif/io/puz.hpp"

namespace rif {
namespace {

std::string error_of(const std::string& text) {
  try {
    io::parse_puz(text, "p.puz");
  } catch (const config::ConfigError& e) {
    return e.diagnostics().at(0).format();
  }
  return "";
}

TEST(Puz, ParsesGridXFastest) {
  const VoxelAssembly v = io::parse_puz("# two parts\n2 1 2\n1 0\n\n7 7\n", "p.puz");
  EXPECT_EQ(v.part_count(), 2u);
  EXPECT_EQ(v.name(0), "1");
  EXPECT_EQ(v.name(1), "7");
  EXPECT_EQ(v.at(0, 0, 0), 0);
  EXPECT_EQ(v.at(1, 0, 0), -1);
  EXPECT_EQ(v.at(0, 0, 1), 1);
  EXPECT_EQ(v.at(1, 0, 1), 1);
  EXPECT_EQ(v.cells()[1].size(), 2u);
}

TEST(Puz, RoundTrips) {
  const VoxelAssembly v = io::parse_puz("3 2 1\n1 2 2\n0 3 1\n", "p.puz");
  const VoxelAssembly w = io::parse_puz(io::format_puz(v), "q.puz");
  EXPECT_EQ(io::format_puz(w), io::format_puz(v));
  EXPECT_EQ(w.part_count(), 3u);
}

TEST(Puz, ErrorsSayWhere) {
  EXPECT_EQ(error_of("2 1 1\n1 x\n"), "p.puz:2:3: expected an integer, found 'x'");
  EXPECT_EQ(error_of("2 1 1\n1\n"), "p.puz:3:1: the 2 x 1 x 1 grid needs 2 cells, found 1");
  EXPECT_EQ(error_of("2 1 1\n1 2 3\n"), "p.puz:2:5: extra value after the 2 cells of the grid");
  EXPECT_EQ(error_of("2 0 1\n"), "p.puz:1:3: grid size must be between 1 and 4096, got 0");
  EXPECT_EQ(error_of("1 1 2\n-1 1\n"), "p.puz:2:1: cell value must be 0 (empty) or a positive part id, got -1");
  EXPECT_EQ(error_of("1 1 1\n0\n"), "p.puz:1:1: voxel grid has no parts");
  EXPECT_EQ(error_of(""), "p.puz:1:1: expected the grid size Nx Ny Nz");
}

TEST(Puz, MissingFile) {
  try {
    io::read_puz("/nonexistent/x.puz");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.diagnostics().at(0).format(), "/nonexistent/x.puz: cannot open file");
  }
}

}  // namespace
}  // namespace rif
