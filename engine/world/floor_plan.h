#pragma once
// A top-down raster of a world: which object covers each cell. The console's
// 2D view draws it as an occupancy image; tests and the map evaluation use it
// as ground truth.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/world/world.h"

namespace classmate::world {

struct FloorPlan {
  static constexpr int kOutside = -2;  ///< not on the floor
  static constexpr int kFree = -1;     ///< floor, nothing on it

  MapLimits limits;  ///< the cells, in the raster's frame (see RasterizeFloorPlan)
  /// Row-major, row 0 at the lowest y. kOutside, kFree, or the id of the
  /// tallest object covering the cell within the raster's height band.
  std::vector<int> cells;

  int at(int col, int row) const { return cells[limits.Index({col, row})]; }
  /// Cell holding a point of the raster's frame, or false when outside the raster.
  bool CellOf(const Eigen::Vector2d& p, int* col, int* row) const;
  Eigen::Vector2d CellCenter(int col, int row) const { return limits.CenterOf({col, row}); }
};

/// Cells of `resolution` covering the world's floor and solids with
/// `margin` metres to spare on every side, in the world's frame.
MapLimits CoveringLimits(const World& world, double resolution, double margin);

/// Rasterizes the static solids that overlap [z_min, z_max] (e.g. 0..2 m for a
/// floor plan, or a thin band at the laser height) on cells covering the
/// world, in the world's (map) frame.
FloorPlan RasterizeFloorPlan(const World& world, double resolution, double z_min = 0.0,
                             double z_max = 10.0);

/// The same on given cells of another frame, `grid`, that sits at
/// `world_from_grid` in the world (a SLAM map anchored at the robot's start,
/// say): a cell belongs to a solid when its centre, mapped into the world,
/// lies in the solid's footprint.
FloorPlan RasterizeFloorPlan(const World& world, const MapLimits& limits, const Rigid2& world_from_grid,
                             double z_min, double z_max);

/// True when the map point lies inside the solid's footprint.
bool FootprintContains(const Solid& solid, const Eigen::Vector2d& p);

}  // namespace classmate::world
