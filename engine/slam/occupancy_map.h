#pragma once
// The final occupancy grid: log-odds accumulation of scans at their optimised
// poses, exported as percent occupancy (nav_msgs/OccupancyGrid convention:
// 0..100, -1 unknown, row 0 at the bottom).

#include <cstdint>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/slam/submap.h"

namespace classmate::slam {

struct OccupancyMap {
  int width = 0;
  int height = 0;
  double resolution = 0.05;
  double origin_x = 0.0;  ///< lower-left corner of cell (0, 0)
  double origin_y = 0.0;
  std::vector<std::int8_t> occupancy;
};

struct PlacedScan {
  Rigid2 map_from_sensor;
  const PointCloud* returns = nullptr;  ///< in the sensor frame
};

/// Each return adds `log_odds_hit` to its cell and `log_odds_miss` to the
/// cells its beam crossed (each cell at most once per scan); log-odds are
/// clamped to +-8.
OccupancyMap BuildOccupancyMap(const std::vector<PlacedScan>& scans, double resolution, double log_odds_hit,
                               double log_odds_miss);

}  // namespace classmate::slam
