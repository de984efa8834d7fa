#pragma once
/// @file Voxel assemblies (the .puz model of the DESIA line of work): a grid of cells, each empty
/// or owned by one part.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rif/analysis/blocking_graph.hpp"
#include "rif/geometry/vec.hpp"

namespace rif {

/// A voxel assembly. Parts are numbered 0..part_count()-1 internally; `labels` keeps the names
/// they had in their file (for a .puz file, the file's positive integers as strings).
class VoxelAssembly {
 public:
  /// An empty grid of nx * ny * nz cells.
  VoxelAssembly(int nx, int ny, int nz);
  /// From a grid of file labels (0 empty, positive = part label), x fastest, then y, then z.
  /// Parts are numbered in increasing label order. Throws std::invalid_argument on a size
  /// mismatch, a negative label or a grid without parts.
  static VoxelAssembly from_labels(int nx, int ny, int nz, const std::vector<int>& labels);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  std::size_t part_count() const { return names_.size(); }
  /// The part's name (its file label).
  const std::string& name(std::size_t part) const { return names_[part]; }
  /// Part index at a cell, or -1 for empty / outside the grid.
  int at(int x, int y, int z) const;
  /// Cells of each part.
  const std::vector<std::vector<Vec3i>>& cells() const { return cells_; }

 private:
  int nx_, ny_, nz_;
  std::vector<int> grid_;  // part index or -1
  std::vector<std::string> names_;
  std::vector<std::vector<Vec3i>> cells_;
};

/// G(d) from voxels: a -> b when a cell of b is the d-neighbour of a cell of a.
BlockingGraphs blocking_graphs(const VoxelAssembly& assembly);

}  // namespace rif
