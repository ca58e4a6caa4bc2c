#pragma once
// Obstacles from geometry alone (seed 001's LiDAR and RGB-D detection):
//  - the laser: returns split into clusters where consecutive returns are
//    more than `cluster_gap` apart (scan order); a cluster longer than
//    `max_extent` is structure (a wall), not an obstacle;
//  - the depth camera: every `stride`-th pixel in range becomes a map
//    point, voxel-filtered (PCL's VoxelGrid); the floor is removed with a
//    plane fitted by RANSAC (PCL's SACSegmentation, perpendicular to z) so
//    a camera whose pitch is off by a degree still loses its floor; what is
//    left below `max_height` is clustered (PCL's EuclideanClusterExtraction).
//    A cluster that reaches the height cut and spans more than
//    `structure_width` is structure (walls, wardrobes);
//  - both: laser clusters inside a depth obstacle's footprint join it.
// Boxes are axis-aligned in the map frame. Plain data in and out; not
// thread-safe (one instance per thread).

#include <Eigen/Geometry>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/perception/obstacle.h"

namespace classmate::perception {

struct GeometryConfig {
  // laser
  double cluster_gap = 0.12;  ///< m between consecutive returns of one cluster
  int min_laser_points = 2;
  double laser_max_range = 8.0;  ///< m
  double laser_height = 0.2;     ///< m: a laser cluster's box reaches from the floor to here
  double max_extent = 2.0;       ///< m: a longer cluster (either sensor) is structure
  // depth
  int stride = 2;                ///< every stride-th pixel in each direction
  double depth_max_range = 4.0;  ///< m along the optical axis
  double voxel = 0.04;           ///< m
  double floor_margin = 0.03;    ///< m above the floor plane
  /// The camera's depth noise, sigma = coefficient x z^2: a point belongs to
  /// the floor within floor_margin + `noise_sigmas` of what it moves at its range.
  double depth_noise_coefficient = 0.005;
  double noise_sigmas = 2.0;
  double max_height = 1.8;          ///< m: points above are dropped
  double structure_width = 0.6;     ///< m: wider clusters reaching max_height are structure
  double cluster_tolerance = 0.08;  ///< m between voxels of one cluster
  int min_cluster_voxels = 6;
  bool fit_floor_plane = true;  ///< false: the floor is z = 0 of the map
  // fusion
  double join_margin = 0.15;  ///< m around a depth box that takes laser clusters in
};

class GeometricDetector {
 public:
  explicit GeometricDetector(GeometryConfig config = {}) : config_(config) {}

  std::vector<Obstacle> FromScan(const Rigid2& map_from_laser, const LaserScan& scan) const;
  /// `map_from_camera`: the optical frame (z forward, x right, y down) in the map.
  std::vector<Obstacle> FromDepth(const Eigen::Isometry3d& map_from_camera,
                                  const RgbdFrame& frame) const;
  /// Depth obstacles absorb the laser clusters in their footprint; the
  /// rest of either stays as it is.
  std::vector<Obstacle> Fuse(const std::vector<Obstacle>& laser,
                             const std::vector<Obstacle>& depth) const;

  /// The floor plane the last FromDepth found, n . p + d = 0 with n up
  /// (n = z, d = 0 when none was fitted).
  const Eigen::Vector4d& floor_plane() const { return floor_; }
  const GeometryConfig& config() const { return config_; }

 private:
  GeometryConfig config_;
  mutable Eigen::Vector4d floor_ = Eigen::Vector4d(0, 0, 1, 0);
};

}  // namespace classmate::perception
