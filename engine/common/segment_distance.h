#pragma once
// Distance from a point to a segment in the plane: shared by the navigator's
// polygons and the simulator's exact bumper.

#include <algorithm>

#include <Eigen/Core>

namespace classmate {

/// Metres from p to the nearest point of the segment ab (a point when a == b).
inline double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace classmate
