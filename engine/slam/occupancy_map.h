#pragma once
// The final occupancy grid from scans: log-odds accumulation of scans at their
// optimised poses, exported as percent occupancy (OccupancyGrid).

#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/slam/submap.h"

namespace classmate::slam {

struct PlacedScan {
  Rigid2 map_from_sensor;
  const PointCloud* returns = nullptr;  ///< in the sensor frame
};

/// Each return adds `log_odds_hit` to its cell and `log_odds_miss` to the
/// cells its beam crossed (each cell at most once per scan); log-odds are
/// clamped to +-8.
OccupancyGrid BuildOccupancyMap(const std::vector<PlacedScan>& scans, double resolution, double log_odds_hit,
                                double log_odds_miss);

}  // namespace classmate::slam
