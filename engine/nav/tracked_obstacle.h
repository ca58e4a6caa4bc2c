#pragma once
// An obstacle the laser sees that the map does not hold (a child, a moved
// chair), tracked from scan to scan with a velocity, in the map frame.

#include <Eigen/Core>

namespace classmate::nav {

struct TrackedObstacle {
  int id = -1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< map, m (cluster centre)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< map, m/s
  double radius = 0.1;  ///< m, half the cluster's extent
  double age = 0.0;     ///< s since first seen
  int hits = 0;         ///< scans that saw it
  /// Moving now, or seen moving: treated as a person (a child) by the
  /// controller until the detection issue adds recognition.
  bool dynamic = false;
  /// Where it will be after `dt` seconds (constant velocity).
  Eigen::Vector2d PredictedAt(double dt) const { return position + dt * velocity; }
};

}  // namespace classmate::nav
