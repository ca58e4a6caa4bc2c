#pragma once
// The 3D map of issue 13: a coloured point cloud of the room, one point per
// voxel (the mean of what fell in it, position and colour), bounded in
// memory: once `max_voxels` are held, points that would open a new voxel are
// dropped and counted, never the process's memory grown without bound.
// Frames are placed through `map_from_camera` (the optical frame in the map,
// z up), so the cloud follows whatever poses the caller has (SLAM's
// optimised trajectory, or a simulator's ground truth).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/common/coloured_point.h"
#include "engine/common/sensor_data.h"

namespace classmate::rgbd {

struct VoxelCloudConfig {
  double voxel = 0.02;                 ///< m, edge of a voxel
  int stride = 2;                      ///< every stride-th pixel in each direction
  double min_depth = 0.3;              ///< m
  double max_depth = 4.0;              ///< m: the D455's noise, 0.005 z^2, is 8 cm at 4 m
  std::size_t max_voxels = 4'000'000;  ///< about 120 bytes each (measured): 0.5 GB at most
};

/// A vertical cylinder whose points are left out (a person the laser tracker
/// follows: the map keeps the room, not the children walking through it).
struct ExcludedDisc {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

class VoxelCloud {
 public:
  explicit VoxelCloud(VoxelCloudConfig config = {}) : config_(config) {}

  /// Adds the frame's valid depth pixels (0 = none; outside [min, max]
  /// depth dropped), coloured by its image (grey when it has none).
  void AddFrame(const RgbdFrame& frame, const Eigen::Isometry3d& map_from_camera,
                const std::vector<ExcludedDisc>& exclude = {});

  /// Adds points (already filtered) placed by `map_from_points`.
  void AddPoints(const std::vector<ColouredPoint>& points, const Eigen::Isometry3d& map_from_points);
  /// Takes back points added by AddPoints with the same placement (a voxel
  /// they alone filled is gone). Only exact when none of them was dropped.
  void RemovePoints(const std::vector<ColouredPoint>& points, const Eigen::Isometry3d& map_from_points);
  /// How many of `points`, placed by `map_from_points`, fall in no voxel held yet.
  std::size_t CountNew(const std::vector<ColouredPoint>& points, const Eigen::Isometry3d& map_from_points) const;
  void Clear() {
    voxels_.clear();
    dropped_ = 0;
  }

  /// One point per voxel: the mean position and colour of what fell in it,
  /// in the voxels' order (the same run after run).
  std::vector<ColouredPoint> Points() const;
  std::size_t size() const { return voxels_.size(); }
  std::uint64_t dropped() const { return dropped_; }  ///< points refused for want of room

 private:
  struct Sum {
    float x = 0, y = 0, z = 0;
    std::uint32_t r = 0, g = 0, b = 0, n = 0;
  };
  void Accumulate(const Eigen::Vector3d& p, std::uint32_t r, std::uint32_t g, std::uint32_t b);

  VoxelCloudConfig config_;
  std::unordered_map<std::uint64_t, Sum> voxels_;
  std::uint64_t dropped_ = 0;
};

}  // namespace classmate::rgbd
