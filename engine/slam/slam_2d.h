#pragma once
// 2D LiDAR graph SLAM in batch: the laser half of seed 001's Fusion SLAM for
// logs processed offline. The same local SLAM (engine/slam/local_slam) and
// global SLAM (global_slam) as the online engine, run inline in one thread,
// then a final optimisation and a scan-to-map refinement of every scan
// (Finish). The online engine (online_slam.h) is what the console runs.
//
// Readings may be added per channel in stamp order, the channels out of order
// with each other: a collator orders them. Batch has no latency budget, so a
// scan waits for the odometry reading after it however long odometry pauses
// (SlamConfig::collator_window bounds the wait in the online engines only);
// scans still waiting when the data ends are processed by Finish.
// Frames: `map` is the optimised frame, `local` local SLAM's, `odom` the
// wheel odometry frame; `base_from_laser` comes with each scan.

#include <memory>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/slam/scan_trajectory.h"
#include "engine/slam/slam_config.h"

namespace classmate::slam {

struct SlamStats {
  int scans = 0;
  int nodes = 0;
  int submaps = 0;
  int correlative_searches = 0;   ///< local matches that fell back to the correlative search
  int rejected_matches = 0;       ///< scans placed by odometry because no match was good enough
  int degenerate_matches = 0;     ///< matches whose translation along a degenerate axis came from odometry
  int recoveries_held_along_weak_axis = 0;  ///< recoveries whose jump along the scan's weak axis was undone
  int loop_searches = 0;          ///< windowed branch-and-bound searches run
  int loop_closures = 0;          ///< accepted loop-closure constraints
  int degenerate_nodes_unsearched = 0;  ///< degenerate scans' nodes that searched for no loop closure
  int global_searches = 0;        ///< whole-submap searches run
  int global_closures = 0;        ///< of which accepted
  int rejected_closures = 0;      ///< confirmed pairs of matches the graph did not agree with
  int tracking_breaks = 0;        ///< fresh submaps after a long stretch on odometry alone
  int optimizations = 0;
  int trimmed_submaps = 0;        ///< removed because newer ones cover them (online engine)
  std::uint64_t dropped_readings = 0;  ///< too late for the collator
};

class Slam2D {
 public:
  /// `map_from_base_at_start` anchors the map frame (the first scan's pose).
  explicit Slam2D(const SlamConfig& config = {}, const Rigid2& map_from_base_at_start = Rigid2());
  ~Slam2D();
  Slam2D(const Slam2D&) = delete;
  Slam2D& operator=(const Slam2D&) = delete;

  void AddOdometry(const OdometryReading& reading);
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser = Rigid2());

  /// Adds a relative-pose constraint between the poses at two processed
  /// stamps (e.g. from RGB-D registration): `relative` is the base pose at
  /// `stamp_to` in the frame of the base pose at `stamp_from`; it joins the
  /// graph between the nodes of the nearest scans
  /// (ScanTrajectory::BetweenNodes). Returns false if a stamp is not within
  /// 0.5 s of a processed scan or both fall on one node.
  bool AddRelativeConstraint(double stamp_from, double stamp_to, const Rigid2& relative,
                             double translation_sigma, double rotation_sigma, double huber_scale);

  /// Processes every reading still queued (the end of data; Finish does it
  /// too), so that relative constraints can reach the last scans.
  void Flush();

  /// Processes what is queued, optimises and refines. Call once after the
  /// last reading.
  void Finish();

  /// One pose per scan processed, at that scan's stamp, in the map frame.
  std::vector<TrajectoryPose> Trajectory() const;

  /// Occupancy grid from all graph nodes at their final poses (ray-cast).
  OccupancyGrid BuildMap() const;

  SlamStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::slam
