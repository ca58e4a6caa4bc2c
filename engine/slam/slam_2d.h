#pragma once
// 2D LiDAR graph SLAM: the laser half of seed 001's Fusion SLAM.
//
// Local SLAM matches every scan against the current submap (multi-resolution
// Gauss-Newton on bilinear grids, seeded by the odometry arc model, with a
// correlative search when the match is poor or the motion large). Scans that
// pass the motion filter become graph nodes and are inserted into the two
// active submaps. Global SLAM keeps a pose graph of nodes and submaps,
// searches loop closures with a branch-and-bound matcher, and optimises with
// Ceres during the run and at the end.
//
// Frames: `local` is the frame local SLAM works in (drifts), `global` the
// optimised frame of the pose graph; `odom` is the wheel odometry frame.

#include <memory>
#include <optional>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/slam/occupancy_map.h"
#include "engine/slam/slam_config.h"

namespace classmate::slam {

struct TrajectoryPose {
  double stamp = 0.0;
  Rigid2 global_from_base;
};

struct SlamStats {
  int scans = 0;
  int nodes = 0;
  int submaps = 0;
  int correlative_searches = 0;   ///< local matches that fell back to the correlative search
  int rejected_matches = 0;       ///< scans placed by odometry because no match was good enough
  int loop_searches = 0;          ///< branch-and-bound searches run
  int loop_closures = 0;          ///< accepted loop-closure constraints
  int optimizations = 0;
};

class Slam2D {
 public:
  explicit Slam2D(const SlamConfig& config = {});
  ~Slam2D();
  Slam2D(const Slam2D&) = delete;
  Slam2D& operator=(const Slam2D&) = delete;

  /// Odometry in stamp order. For best results add the readings up to the
  /// first one at or after a scan's stamp before that scan.
  void AddOdometry(const OdometryReading& reading);

  /// Processes one scan (stamps increasing). Returns the scan's pose in the
  /// global frame as currently estimated.
  Rigid2 AddScan(const LaserScan& scan);

  /// Adds a relative-pose constraint between the poses at two scan stamps
  /// (e.g. from RGB-D registration): `relative` is the pose at `stamp_to` in
  /// the frame of the pose at `stamp_from`. Returns false if a stamp is not
  /// within 0.5 s of a processed scan.
  bool AddRelativeConstraint(double stamp_from, double stamp_to, const Rigid2& relative,
                             double translation_sigma, double rotation_sigma, double huber_scale);

  /// Final optimisation. Call once after the last scan.
  void Finish();

  /// One pose per scan added, at that scan's stamp, in the global frame.
  std::vector<TrajectoryPose> Trajectory() const;

  /// Occupancy grid from all graph nodes at their optimised poses.
  OccupancyGrid BuildMap() const;

  SlamStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::slam
