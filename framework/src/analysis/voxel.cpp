#include "rif/analysis/voxel.hpp"

#include <map>
#include <stdexcept>

namespace rif {

VoxelAssembly::VoxelAssembly(int nx, int ny, int nz) : nx_(nx), ny_(ny), nz_(nz) {
  if (nx <= 0 || ny <= 0 || nz <= 0) throw std::invalid_argument("voxel grid dimensions must be positive");
  grid_.assign(static_cast<std::size_t>(nx) * ny * nz, -1);
}

VoxelAssembly VoxelAssembly::from_labels(int nx, int ny, int nz, const std::vector<int>& labels) {
  VoxelAssembly v(nx, ny, nz);
  if (labels.size() != v.grid_.size()) {
    throw std::invalid_argument("voxel grid has " + std::to_string(labels.size()) + " cells, expected " +
                                std::to_string(v.grid_.size()) + " (" + std::to_string(nx) + " x " +
                                std::to_string(ny) + " x " + std::to_string(nz) + ")");
  }
  std::map<int, int> index_of;
  for (int label : labels) {
    if (label < 0) throw std::invalid_argument("voxel labels must be 0 (empty) or positive, got " + std::to_string(label));
    if (label > 0) index_of.emplace(label, 0);
  }
  if (index_of.empty()) throw std::invalid_argument("voxel grid has no parts");
  int next = 0;
  for (auto& [label, idx] : index_of) {
    idx = next++;
    v.names_.push_back(std::to_string(label));
  }
  v.cells_.resize(v.names_.size());
  std::size_t i = 0;
  for (int z = 0; z < nz; ++z) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x, ++i) {
        if (labels[i] == 0) continue;
        const int p = index_of[labels[i]];
        v.grid_[i] = p;
        v.cells_[static_cast<std::size_t>(p)].push_back(Vec3i{x, y, z});
      }
    }
  }
  return v;
}

int VoxelAssembly::at(int x, int y, int z) const {
  if (x < 0 || y < 0 || z < 0 || x >= nx_ || y >= ny_ || z >= nz_) return -1;
  return grid_[(static_cast<std::size_t>(z) * ny_ + y) * nx_ + x];
}

BlockingGraphs blocking_graphs(const VoxelAssembly& v) {
  BlockingGraphs g(v.part_count());
  // Only the three positive directions need a look: add_block(a, b, +d) also records b -> a in
  // G(-d), which is exactly "a cell of a is the -d neighbour of a cell of b".
  for (std::size_t a = 0; a < v.part_count(); ++a) {
    for (const Vec3i& c : v.cells()[a]) {
      for (Direction d : {Direction::PosX, Direction::PosY, Direction::PosZ}) {
        const Vec3i n = c + unit(d);
        const int b = v.at(static_cast<int>(n.x), static_cast<int>(n.y), static_cast<int>(n.z));
        if (b >= 0 && static_cast<std::size_t>(b) != a) g.add_block(a, static_cast<std::size_t>(b), d);
      }
    }
  }
  return g;
}

}  // namespace rif
