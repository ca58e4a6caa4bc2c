#pragma once
// A small, asymmetric room as an occupancy grid, and scans cast in it: what
// the localization tests localize in, with the truth known exactly.

#include <cmath>
#include <random>

#include "engine/common/grid.h"
#include "engine/common/sensor_data.h"
#include "engine/localization/range_field.h"

namespace classmate::testing {

/// 8 x 6 m, 5 cm cells: outer walls, a pillar, an L-shaped shelf; free inside, unknown outside.
inline OccupancyGrid SyntheticRoom() {
  OccupancyGrid g;
  g.limits = MapLimits(0.05, Eigen::Vector2d(-0.5, -0.5), 180, 140);
  g.cells.assign(g.limits.num_cells(), OccupancyGrid::kUnknown);
  for (int j = 0; j < g.limits.height; ++j) {
    for (int i = 0; i < g.limits.width; ++i) {
      const Eigen::Vector2d p = g.limits.CenterOf({i, j});
      const bool inside = p.x() > 0 && p.x() < 8 && p.y() > 0 && p.y() < 6;
      const bool wall = inside && (p.x() < 0.1 || p.x() > 7.9 || p.y() < 0.1 || p.y() > 5.9);
      const bool pillar = (p - Eigen::Vector2d(5.5, 2.0)).norm() < 0.25;
      const bool shelf = (p.x() > 1.5 && p.x() < 3.5 && p.y() > 4.0 && p.y() < 4.2) ||
                         (p.x() > 1.5 && p.x() < 1.7 && p.y() > 2.5 && p.y() < 4.2);
      if (!inside) continue;
      g.cells[g.limits.Index({i, j})] = wall || pillar || shelf ? 100 : 0;
    }
  }
  return g;
}

/// A 360-beam scan from `map_from_laser`, Gaussian noise `sigma`, on the grid.
inline LaserScan CastScan(const localization::RangeField& field, const Rigid2& map_from_laser,
                          double sigma, std::mt19937_64* rng, double stamp = 0.0) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = static_cast<float>(-M_PI);
  scan.angle_increment = static_cast<float>(2.0 * M_PI / 360.0);
  scan.angle_max = scan.angle_min + 359.0f * scan.angle_increment;
  scan.range_min = 0.1f;
  scan.range_max = 12.0f;
  std::normal_distribution<double> noise(0.0, sigma);
  for (int k = 0; k < 360; ++k) {
    const double a = map_from_laser.theta + scan.AngleOf(static_cast<std::size_t>(k));
    const double z =
        field.ExpectedRange({map_from_laser.x, map_from_laser.y}, {std::cos(a), std::sin(a)}, 12.0);
    scan.ranges.push_back(z >= 12.0 ? LaserScan::kNoReturn : static_cast<float>(z + noise(*rng)));
  }
  return scan;
}

}  // namespace classmate::testing
