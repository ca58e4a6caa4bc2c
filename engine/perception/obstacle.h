#pragma once
// What perception reports: an obstacle in the map frame (z up from the
// floor), with the sensors that saw it, and once recognised and tracked its
// class, confidence, identity and velocity.

#include <Eigen/Core>
#include <cstdint>

#include "engine/perception/image_truth.h"

namespace classmate::perception {

/// Which sensors saw an obstacle (bits).
enum Source : std::uint8_t {
  kSourceLidar = 1,
  kSourceDepth = 2,
  kSourceDetector = 4,
};

struct Obstacle {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< axis-aligned box in the map, m
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::uint8_t sources = 0;
  int points = 0;           ///< laser returns or depth voxels behind it
  int cls = -1;             ///< DetectedClass, -1: not recognised
  float confidence = 0.0f;  ///< the detector's score (0 when not recognised)
  int track_id = -1;        ///< -1: not tracked (yet)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< map, m/s (tracked obstacles)
  bool has_image_box = false;
  ImageBox image_box;  ///< the detector's box, in the frame that recognised it

  Eigen::Vector3d centre() const { return 0.5 * (min + max); }
  Eigen::Vector3d size() const { return max - min; }
  Eigen::Vector2d centre2d() const { return centre().head<2>(); }
};

}  // namespace classmate::perception
