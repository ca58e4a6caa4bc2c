#include "engine/slam/occupancy_map.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {

OccupancyGrid BuildOccupancyMap(const std::vector<PlacedScan>& scans, double resolution, double log_odds_hit,
                                double log_odds_miss) {
  OccupancyGrid map;
  map.limits.resolution = resolution;
  if (scans.empty()) return map;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const PlacedScan& s : scans) {
    lo = lo.cwiseMin(s.map_from_sensor.translation());
    hi = hi.cwiseMax(s.map_from_sensor.translation());
    for (const Eigen::Vector2d& p : *s.returns) {
      const Eigen::Vector2d q = s.map_from_sensor * p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  const int margin = 4;
  MapLimits& limits = map.limits;
  limits.origin = Eigen::Vector2d(std::floor(lo.x() / resolution - margin) * resolution,
                                  std::floor(lo.y() / resolution - margin) * resolution);
  limits.width = static_cast<int>(std::ceil((hi.x() - limits.origin.x()) / resolution)) + margin;
  limits.height = static_cast<int>(std::ceil((hi.y() - limits.origin.y()) / resolution)) + margin;
  const std::size_t n = limits.num_cells();
  std::vector<float> log_odds(n, 0.0f);
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::uint32_t> stamp(n, 0);
  std::uint32_t scan_id = 0;
  for (const PlacedScan& s : scans) {
    ++scan_id;
    const Eigen::Vector2d origin = s.map_from_sensor.translation();
    for (const Eigen::Vector2d& p : *s.returns) {
      const std::size_t hit = limits.Index(limits.CellOf(s.map_from_sensor * p));
      if (stamp[hit] != scan_id) {
        stamp[hit] = scan_id;
        seen[hit] = 1;
        log_odds[hit] = std::min(8.0f, log_odds[hit] + static_cast<float>(log_odds_hit));
      }
    }
    for (const Eigen::Vector2d& p : *s.returns) {
      TraverseRay(limits, origin, s.map_from_sensor * p, [&](const Eigen::Array2i& cell) {
        const std::size_t i = limits.Index(cell);
        if (stamp[i] == scan_id) return;
        stamp[i] = scan_id;
        seen[i] = 1;
        log_odds[i] = std::max(-8.0f, log_odds[i] + static_cast<float>(log_odds_miss));
      });
    }
  }
  map.cells.assign(n, OccupancyGrid::kUnknown);
  for (std::size_t i = 0; i < n; ++i) {
    if (!seen[i]) continue;
    const double p = 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(log_odds[i])));
    map.cells[i] = static_cast<std::int8_t>(std::lround(100.0 * p));
  }
  return map;
}

}  // namespace classmate::slam
