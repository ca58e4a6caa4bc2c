#pragma once
// The one description of a regular 2D grid in the map frame (Cartographer's
// MapLimits), the occupancy grid every module exchanges (SLAM output, map
// files, the console's view, later the costmap's static layer), and the one
// ray traversal over grid cells.
//
// Cell (i, j) covers [origin.x + i*r, origin.x + (i+1)*r) x [origin.y + j*r,
// origin.y + (j+1)*r); row j = 0 is the lowest y (nav_msgs/OccupancyGrid).

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace classmate {

struct MapLimits {
  double resolution = 0.05;                          ///< metres per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< map position of cell (0, 0)'s lower-left corner
  int width = 0;
  int height = 0;

  MapLimits() = default;
  MapLimits(double resolution_in, const Eigen::Vector2d& origin_in, int width_in, int height_in)
      : resolution(resolution_in), origin(origin_in), width(width_in), height(height_in) {}

  std::size_t num_cells() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  /// Cell holding map point p (may lie outside the grid).
  Eigen::Array2i CellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - origin.x()) / resolution)),
            static_cast<int>(std::floor((p.y() - origin.y()) / resolution))};
  }
  Eigen::Vector2d CenterOf(const Eigen::Array2i& cell) const {
    return origin + resolution * Eigen::Vector2d(cell.x() + 0.5, cell.y() + 0.5);
  }
  bool Contains(const Eigen::Array2i& cell) const {
    return cell.x() >= 0 && cell.y() >= 0 && cell.x() < width && cell.y() < height;
  }
  /// Row-major index of a cell inside the grid.
  std::size_t Index(const Eigen::Array2i& cell) const {
    return static_cast<std::size_t>(cell.y()) * static_cast<std::size_t>(width) + static_cast<std::size_t>(cell.x());
  }
  /// Map coordinates of the far (upper-right) corner.
  Eigen::Vector2d max() const { return origin + resolution * Eigen::Vector2d(width, height); }
};

/// Occupancy in percent (0 free .. 100 occupied), -1 unknown: the
/// nav_msgs/OccupancyGrid convention, row 0 at the bottom.
struct OccupancyGrid {
  static constexpr std::int8_t kUnknown = -1;

  MapLimits limits;
  std::vector<std::int8_t> cells;  ///< limits.num_cells() values

  bool empty() const { return limits.width <= 0 || limits.height <= 0; }
  /// kUnknown outside the grid.
  std::int8_t at(const Eigen::Array2i& cell) const {
    return limits.Contains(cell) ? cells[limits.Index(cell)] : kUnknown;
  }
};

/// Visits the cells a beam from `from` to `to` (map points) crosses, in
/// order, excluding the cell that holds `to` (Amanatides-Woo traversal).
/// `visit(const Eigen::Array2i& cell)` is called once per cell; cells outside
/// the grid are visited too (callers check Contains).
template <typename Visit>
void TraverseRay(const MapLimits& limits, const Eigen::Vector2d& from, const Eigen::Vector2d& to, Visit&& visit) {
  const Eigen::Vector2d o = (from - limits.origin) / limits.resolution;
  const Eigen::Vector2d e = (to - limits.origin) / limits.resolution;
  const Eigen::Vector2d d = e - o;
  Eigen::Array2i cell(static_cast<int>(std::floor(o.x())), static_cast<int>(std::floor(o.y())));
  const Eigen::Array2i end(static_cast<int>(std::floor(e.x())), static_cast<int>(std::floor(e.y())));
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0 ? std::abs(1.0 / d.x()) : kInf;
  const double dty = d.y() != 0 ? std::abs(1.0 / d.y()) : kInf;
  double tx = d.x() != 0 ? (sx > 0 ? (cell.x() + 1 - o.x()) : (o.x() - cell.x())) * dtx : kInf;
  double ty = d.y() != 0 ? (sy > 0 ? (cell.y() + 1 - o.y()) : (o.y() - cell.y())) * dty : kInf;
  const int steps = std::abs(end.x() - cell.x()) + std::abs(end.y() - cell.y());
  for (int k = 0; k < steps; ++k) {
    visit(static_cast<const Eigen::Array2i&>(cell));
    if (tx < ty) {
      cell.x() += sx;
      tx += dtx;
    } else {
      cell.y() += sy;
      ty += dty;
    }
  }
}

}  // namespace classmate
