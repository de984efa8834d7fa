#include "rif/analysis/synthetic.hpp"

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "rif/analysis/assembly_analysis.hpp"

namespace rif::synthetic {

namespace {
constexpr Length kMm = 1000;
Box cube_at(Length x, Length y, Length z, Length side) {
  return {{x * side, y * side, z * side}, {(x + 1) * side, (y + 1) * side, (z + 1) * side}};
}
}  // namespace

Assembly lig3(bool flip_ab) {
  Assembly a;
  a.name = flip_ab ? "lig3_flipped" : "lig3";
  const Length s = 10 * kMm;
  a.parts = {{"K", {{0, 0, s}, {2 * s, s, 2 * s}}}, {"A", {{0, 0, 0}, {s, s, s}}}, {"B", {{s, 0, 0}, {2 * s, s, s}}}};
  a.joints = {{0, 1, Direction::PosZ}, {0, 2, Direction::PosZ},
              {1, 2, flip_ab ? Direction::NegZ : Direction::NegY}};
  return a;
}

Assembly locked_triangle() {
  Assembly a;
  a.name = "locked_triangle";
  const Length s = 10 * kMm;
  a.parts = {{"P0", {{0, 0, 0}, {s, s, s}}}, {"P1", {{s, 0, 0}, {2 * s, s, s}}}, {"P2", {{0, s, 0}, {2 * s, 2 * s, s}}}};
  a.joints = {{0, 1, Direction::PosZ}, {1, 2, Direction::PosZ}, {2, 0, Direction::PosZ}};
  return a;
}

Assembly locked_grid(int rows, int cols) {
  if (rows < 2 || cols < 2 || (rows * cols) % 2 != 0) {
    throw std::invalid_argument("locked_grid needs rows, cols >= 2 and an even number of cells");
  }
  if (rows % 2 != 0) std::swap(rows, cols);  // the cycle below walks an even number of rows
  Assembly a;
  a.name = "locked_grid_" + std::to_string(rows) + "x" + std::to_string(cols);
  const Length s = 10 * kMm;
  std::vector<std::vector<std::size_t>> id(static_cast<std::size_t>(rows), std::vector<std::size_t>(static_cast<std::size_t>(cols)));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      id[r][c] = a.parts.size();
      a.parts.push_back({"P" + std::to_string(a.parts.size()), cube_at(c, r, 0, s)});
    }
  }
  // Hamiltonian cycle: down column 0, then snake through columns 1..cols-1 row by row upwards.
  std::vector<std::size_t> cycle;
  for (int r = 0; r < rows; ++r) cycle.push_back(id[static_cast<std::size_t>(rows - 1 - r)][0]);
  for (int r = 0; r < rows; ++r) {
    if (r % 2 == 0) for (int c = 1; c < cols; ++c) cycle.push_back(id[r][c]);
    else for (int c = cols - 1; c >= 1; --c) cycle.push_back(id[r][c]);
  }
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    a.joints.push_back({cycle[i], cycle[(i + 1) % cycle.size()], Direction::PosZ});
  }
  return a;
}

Assembly random_joint_grid(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Assembly a;
  a.name = "random_joint_grid_" + std::to_string(n);
  const int side = std::max(1, static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n)))));
  const Length s = 10 * kMm;
  for (std::size_t i = 0; i < n; ++i) {
    const int x = static_cast<int>(i) % side, y = static_cast<int>(i) / side % side, z = static_cast<int>(i) / (side * side);
    a.parts.push_back({"P" + std::to_string(i), cube_at(x, y, z, s)});
  }
  for (const PartContact& c : find_contacts(a)) {
    // Allowed free directions for a: any but the one pointing into b.
    std::vector<Direction> allowed;
    for (Direction d : kAllDirections) {
      if (d != c.contact.normal) allowed.push_back(d);
    }
    a.joints.push_back({c.a, c.b, allowed[rng() % allowed.size()]});
  }
  return a;
}

VoxelAssembly random_voxel_assembly(int nx, int ny, int nz, int parts, std::uint64_t seed) {
  const int cells = nx * ny * nz;
  if (parts < 1 || parts > cells) throw std::invalid_argument("random_voxel_assembly: bad part count");
  std::mt19937_64 rng(seed);
  std::vector<int> label(static_cast<std::size_t>(cells), 0);
  std::vector<int> frontier;
  const auto neighbours = [&](int c, auto&& visit) {
    const int x = c % nx, y = c / nx % ny, z = c / (nx * ny);
    if (x > 0) visit(c - 1);
    if (x + 1 < nx) visit(c + 1);
    if (y > 0) visit(c - nx);
    if (y + 1 < ny) visit(c + nx);
    if (z > 0) visit(c - nx * ny);
    if (z + 1 < nz) visit(c + nx * ny);
  };
  for (int p = 1; p <= parts; ++p) {
    int c;
    do c = static_cast<int>(rng() % static_cast<std::uint64_t>(cells)); while (label[static_cast<std::size_t>(c)] != 0);
    label[static_cast<std::size_t>(c)] = p;
    frontier.push_back(c);
  }
  // Grow all pieces at random until the grid is full; each piece stays face-connected.
  std::vector<int> open;
  while (true) {
    open.clear();
    for (int c = 0; c < cells; ++c) {
      if (label[static_cast<std::size_t>(c)] != 0) continue;
      bool touches = false;
      neighbours(c, [&](int n) { touches |= label[static_cast<std::size_t>(n)] != 0; });
      if (touches) open.push_back(c);
    }
    if (open.empty()) break;
    const int c = open[rng() % open.size()];
    std::vector<int> owners;
    neighbours(c, [&](int n) { if (label[static_cast<std::size_t>(n)] != 0) owners.push_back(label[static_cast<std::size_t>(n)]); });
    label[static_cast<std::size_t>(c)] = owners[rng() % owners.size()];
  }
  return VoxelAssembly::from_labels(nx, ny, nz, label);
}

VoxelAssembly voxel_cabinet(int drawers) {
  if (drawers < 1) throw std::invalid_argument("voxel_cabinet needs at least one drawer");
  const int nx = 4, ny = 2 * drawers + 1, nz = 4;
  std::vector<int> label(static_cast<std::size_t>(nx * ny * nz), 1);  // 1: the frame
  const auto at = [&](int x, int y, int z) -> int& { return label[static_cast<std::size_t>((z * ny + y) * nx + x)]; };
  for (int i = 0; i < drawers; ++i) {
    const int y = 2 * i + 1;
    at(1, y, 1) = i + 2;  // the drawer
    at(2, y, 1) = 0;      // room to slide +x by one cell
    at(2, y, 2) = 0;      // then a chimney up and out
    at(2, y, 3) = 0;
  }
  return VoxelAssembly::from_labels(nx, ny, nz, label);
}

}  // namespace rif::synthetic
