#pragma once
// A synthetic 360-degree scan for the perception tests: a square room's
// walls (at 0 and `room` on both axes) and discs (legs, posts, children)
// inside it, seen from `origin` (the laser's frame is the map's, unturned).

#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/common/sensor_data.h"

namespace classmate::perception::testing {

inline LaserScan DiscScan(const Eigen::Vector2d& origin,
                          const std::vector<std::pair<Eigen::Vector2d, double>>& discs,
                          double room = 6.0) {
  LaserScan s;
  s.angle_min = static_cast<float>(-M_PI);
  s.angle_increment = static_cast<float>(M_PI / 360.0);
  s.angle_max = static_cast<float>(M_PI - M_PI / 360.0);
  s.range_min = 0.1f;
  s.range_max = 12.0f;
  for (int i = 0; i < 720; ++i) {
    const double a = s.angle_min + i * s.angle_increment;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double r = 1e9;  // the room's walls at 0 and `room`
    for (int k = 0; k < 2; ++k) {
      if (std::abs(d[k]) > 1e-9) {
        const double t0 = (0.0 - origin[k]) / d[k], t1 = (room - origin[k]) / d[k];
        r = std::min(r, t0 > 0 ? t0 : 1e9);
        r = std::min(r, t1 > 0 ? t1 : 1e9);
      }
    }
    for (const auto& [c, radius] : discs) {
      const Eigen::Vector2d oc = origin - c;
      const double b = oc.dot(d), q = oc.squaredNorm() - radius * radius, disc = b * b - q;
      if (disc >= 0 && -b - std::sqrt(disc) > 0) r = std::min(r, -b - std::sqrt(disc));
    }
    s.ranges.push_back(static_cast<float>(r));
  }
  return s;
}

}  // namespace classmate::perception::testing
