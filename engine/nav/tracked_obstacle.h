#pragma once
// An obstacle the laser sees that the map does not hold (a child, a moved
// chair), tracked from scan to scan with a velocity, in the map frame; and
// what recognition (engine/perception: the camera's detector fused with the
// LiDAR and depth) says about the obstacles it tracks.

#include <Eigen/Core>
#include <cstdint>

namespace classmate::nav {

/// What the camera's recognition says a track is.
enum class Recognition : std::uint8_t {
  kUnknown,  ///< not recognised: judged by its size and motion
  kPerson,   ///< a child (or a grown-up)
  kObject,   ///< furniture or a toy: not a person, unless it moves
};

struct TrackedObstacle {
  int id = -1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< map, m (cluster centre)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< map, m/s
  double radius = 0.1;  ///< m, half the cluster's extent
  double age = 0.0;     ///< s since first seen
  int hits = 0;         ///< scans that saw it
  /// Moving now, or seen moving: treated as a person (a child) by the
  /// controller whatever recognition says.
  bool dynamic = false;
  Recognition recognition = Recognition::kUnknown;
  /// Where it will be after `dt` seconds (constant velocity).
  Eigen::Vector2d PredictedAt(double dt) const { return position + dt * velocity; }
};

/// An obstacle perception recognised and tracked, handed to the navigator
/// (map frame, at `stamp` on the sensors' clock).
struct RecognisedObstacle {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, footprint centre
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s
  double radius = 0.1;  ///< m, half the footprint's larger side
  bool person = false;
  double stamp = 0.0;
};

}  // namespace classmate::nav
