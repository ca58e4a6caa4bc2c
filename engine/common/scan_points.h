#pragma once
// Laser scan -> points, the one place it is written: the end points of the
// valid beams (LaserScan::IsValid) within [min_range, max_range], in the frame
// `frame_from_laser` maps to (the laser frame itself by default).

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate {

inline std::vector<Eigen::Vector2d> ScanPoints(const LaserScan& scan, const Rigid2& frame_from_laser = Rigid2(),
                                               double min_range = 0.0,
                                               double max_range = std::numeric_limits<double>::infinity()) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const double r = scan.ranges[i];
    if (r < min_range || r > max_range) continue;
    const double a = scan.AngleOf(i);
    points.push_back(frame_from_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
  }
  return points;
}

}  // namespace classmate
