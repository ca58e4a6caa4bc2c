#include "engine/slam/occupancy_map.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {

OccupancyMap BuildOccupancyMap(const std::vector<PlacedScan>& scans, double resolution, double log_odds_hit,
                               double log_odds_miss) {
  OccupancyMap map;
  map.resolution = resolution;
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
  if (scans.empty()) return map;
  const int margin = 4;
  map.origin_x = std::floor(lo.x() / resolution - margin) * resolution;
  map.origin_y = std::floor(lo.y() / resolution - margin) * resolution;
  map.width = static_cast<int>(std::ceil((hi.x() - map.origin_x) / resolution)) + margin;
  map.height = static_cast<int>(std::ceil((hi.y() - map.origin_y) / resolution)) + margin;
  const std::size_t n = static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height);
  std::vector<float> log_odds(n, 0.0f);
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::uint32_t> stamp(n, 0);
  auto index = [&map](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(x);
  };
  const Eigen::Vector2d origin(map.origin_x, map.origin_y);
  std::uint32_t scan_id = 0;
  for (const PlacedScan& s : scans) {
    ++scan_id;
    const Eigen::Vector2d o = (s.map_from_sensor.translation() - origin) / resolution;
    for (const Eigen::Vector2d& p : *s.returns) {
      const Eigen::Vector2d e = (s.map_from_sensor * p - origin) / resolution;
      const int ex = static_cast<int>(std::floor(e.x())), ey = static_cast<int>(std::floor(e.y()));
      const std::size_t hit = index(ex, ey);
      if (stamp[hit] != scan_id) {
        stamp[hit] = scan_id;
        seen[hit] = 1;
        log_odds[hit] = std::min(8.0f, log_odds[hit] + static_cast<float>(log_odds_hit));
      }
    }
    for (const Eigen::Vector2d& p : *s.returns) {
      const Eigen::Vector2d e = (s.map_from_sensor * p - origin) / resolution;
      const Eigen::Vector2d d = e - o;
      int cx = static_cast<int>(std::floor(o.x())), cy = static_cast<int>(std::floor(o.y()));
      const int ex = static_cast<int>(std::floor(e.x())), ey = static_cast<int>(std::floor(e.y()));
      const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
      const double inf = 1e300;
      const double dtx = d.x() != 0 ? std::abs(1.0 / d.x()) : inf;
      const double dty = d.y() != 0 ? std::abs(1.0 / d.y()) : inf;
      double tx = d.x() != 0 ? (sx > 0 ? (cx + 1 - o.x()) : (o.x() - cx)) * dtx : inf;
      double ty = d.y() != 0 ? (sy > 0 ? (cy + 1 - o.y()) : (o.y() - cy)) * dty : inf;
      const int steps = std::abs(ex - cx) + std::abs(ey - cy);
      for (int k = 0; k < steps; ++k) {
        const std::size_t i = index(cx, cy);
        if (stamp[i] != scan_id) {
          stamp[i] = scan_id;
          seen[i] = 1;
          log_odds[i] = std::max(-8.0f, log_odds[i] + static_cast<float>(log_odds_miss));
        }
        if (tx < ty) {
          cx += sx;
          tx += dtx;
        } else {
          cy += sy;
          ty += dty;
        }
      }
    }
  }
  map.occupancy.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!seen[i]) continue;
    const double p = 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(log_odds[i])));
    map.occupancy[i] = static_cast<std::int8_t>(std::lround(100.0 * p));
  }
  return map;
}

}  // namespace classmate::slam
