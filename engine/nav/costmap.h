#pragma once
// The navigation cost grid: one byte per cell on the shared MapLimits, with
// Nav2's costmap_2d values so that a ROS user reads it the same way:
//   0 free .. 252 increasingly costly (proximity to obstacles, zones),
//   253 inscribed (the robot's footprint would touch an obstacle),
//   254 lethal (an obstacle, a no-go zone), 255 no information.
// Cells are indexed as MapLimits says (row 0 = lowest y). Layers
// (static, obstacle, inflation, keepout, speed) write into one of these.

#include <cstdint>
#include <vector>

#include "engine/common/grid.h"

namespace classmate::nav {

inline constexpr std::uint8_t kFreeSpace = 0;
inline constexpr std::uint8_t kMaxNonObstacle = 252;
inline constexpr std::uint8_t kInscribedObstacle = 253;
inline constexpr std::uint8_t kLethalObstacle = 254;
inline constexpr std::uint8_t kNoInformation = 255;

struct Costmap {
  MapLimits limits;
  std::vector<std::uint8_t> cost;  ///< limits.num_cells() values

  Costmap() = default;
  Costmap(const MapLimits& l, std::uint8_t fill) : limits(l), cost(l.num_cells(), fill) {}

  bool empty() const { return limits.width <= 0 || limits.height <= 0; }
  /// kNoInformation outside the grid.
  std::uint8_t at(const Eigen::Array2i& cell) const {
    return limits.Contains(cell) ? cost[limits.Index(cell)] : kNoInformation;
  }
  void set(const Eigen::Array2i& cell, std::uint8_t value) {
    if (limits.Contains(cell)) cost[limits.Index(cell)] = value;
  }
};

}  // namespace classmate::nav
