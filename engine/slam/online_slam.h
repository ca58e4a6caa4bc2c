#pragma once
// The online 2D SLAM engine the console runs (Cartographer's map builder
// shape): readings go in from any thread and never wait; three threads of
// the engine's own do the work.
//
//   local thread   collator -> local SLAM (bounded time per scan) -> snapshot
//   global worker  pose graph, loop-closure search, optimisation; publishes
//                  node and submap poses (never blocks the local thread)
//   map worker     composes the submaps into one occupancy grid, at most
//                  every `map_period_seconds`
//   visual worker  registers the camera's keyframes; their links join the
//                  pose graph (with a camera, OnlineSlamOptions::camera)
//
// The workers run at a lower priority, so on one core the sensor path keeps
// its latency while an optimisation runs. Global SLAM consumes local SLAM's
// results strictly in order and depends on nothing timed, so a log replayed
// as fast as possible ends in the same state as when it is streamed live
// (`classmate slam --online`) — without the camera: the camera's links join
// the graph when their registration finishes.

#include <memory>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/map_archive.h"
#include "engine/slam/scan_trajectory.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/slam_runtime.h"

namespace classmate::slam {

struct OnlineSlamOptions {
  /// Pose of the robot at the first scan in the map frame (the map's anchor).
  Rigid2 map_from_base_at_start;
  /// Wall-clock seconds between rebuilds of the composed occupancy grid.
  double map_period_seconds = 0.2;
  /// Run the global and map workers at a lower priority than the sensor path.
  bool lower_worker_priority = true;
  /// Continue mapping on this saved map (SlamMode::kContinueMapping): its
  /// graph and submaps are loaded, and the robot starts at
  /// map_from_base_at_start in its frame (the saved last pose, or where the
  /// teacher says it is); loop closure ties the new scans to the map, by the
  /// global search if that pose is wrong.
  std::shared_ptr<const MapArchive> resume;
  /// Register the camera's keyframes (AddRgbd) and join their relative
  /// poses to the pose graph (thread "slam-visual", visual_worker.h): the
  /// map then holds where the laser alone degenerates.
  bool camera = true;
};

class OnlineSlam : public SlamRuntime {
 public:
  OnlineSlam(const SlamConfig& config, SnapshotCallback on_snapshot, const OnlineSlamOptions& options = {});
  ~OnlineSlam() override;  ///< stops and joins the threads (queued work is dropped)
  OnlineSlam(const OnlineSlam&) = delete;
  OnlineSlam& operator=(const OnlineSlam&) = delete;

  void AddOdometry(const OdometryReading& reading) override;
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser) override;
  void AddRgbd(const std::shared_ptr<const RgbdFrame>& frame, const Eigen::Isometry3d& base_from_camera) override;
  /// Blocks until the frames local SLAM can already place are registered and
  /// the next frame has room (at most 10 s): a replay as fast as it can calls
  /// it before AddRgbd, so that none is dropped when local SLAM lags (live,
  /// the oldest waiting frame makes room for the newest).
  void WaitForCamera();
  void Flush() override;
  std::shared_ptr<const SlamSnapshot> LatestSnapshot() const override;
  SlamMode mode() const override;

  /// Flush, then the final optimisation a mapping session ends with (before
  /// a map is saved), and a snapshot of the result with a fresh map.
  void FinishTrajectory();

  /// FinishTrajectory, then the whole map as plain data (to save it:
  /// SaveMapFiles). Mapping goes on afterwards. Thread-safe; blocks.
  MapArchive ExportMap();

  /// One pose per scan processed, at its stamp, in the map frame (thread-safe).
  std::vector<TrajectoryPose> Trajectory() const;
  /// The submaps of the latest snapshot composed now (thread-safe).
  OccupancyGrid BuildMap() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::slam
