#pragma once
// A top-down raster of a world: which object covers each cell. The console's
// 2D view draws it as an occupancy image; tests use it as ground truth.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/world/world.h"

namespace classmate::world {

struct FloorPlan {
  static constexpr int kOutside = -2;  ///< not on the floor
  static constexpr int kFree = -1;     ///< floor, nothing on it

  double resolution = 0.05;                          ///< metres per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< map position of cell (0,0)'s lower-left corner
  int width = 0;
  int height = 0;
  /// Row-major, row 0 at the lowest y. kOutside, kFree, or the id of the
  /// tallest object covering the cell within the raster's height band.
  std::vector<int> cells;

  int at(int col, int row) const { return cells[static_cast<std::size_t>(row) * width + col]; }
  /// Cell holding a map point, or false when outside the raster.
  bool CellOf(const Eigen::Vector2d& p, int* col, int* row) const;
  Eigen::Vector2d CellCenter(int col, int row) const;
};

/// Rasterizes the static solids that overlap [z_min, z_max] (e.g. 0..2 m for a
/// floor plan, or a thin band at the laser height).
FloorPlan RasterizeFloorPlan(const World& world, double resolution, double z_min = 0.0,
                             double z_max = 10.0);

/// True when the map point lies inside the solid's footprint.
bool FootprintContains(const Solid& solid, const Eigen::Vector2d& p);

}  // namespace classmate::world
