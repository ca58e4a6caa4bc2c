#pragma once
// The interface the console (and `classmate slam --online`) drives, whatever
// estimates the pose: live mapping (OnlineSlam), tracking on a frozen map
// (MapLocalizer), and seed 000's fused particle filter
// (localization::ParticleLocalizer). Readings go in
// from any thread and never block on processing; snapshots come out through
// the callback given at construction, on the runtime's own thread.

#include <Eigen/Geometry>
#include <functional>
#include <memory>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::slam {

using SnapshotCallback = std::function<void(const std::shared_ptr<const SlamSnapshot>& snapshot)>;

class SlamRuntime {
 public:
  virtual ~SlamRuntime() = default;

  /// Thread-safe; returns at once.
  virtual void AddOdometry(const OdometryReading& reading) = 0;
  /// Thread-safe; returns at once. `base_from_laser`: the LiDAR's mounting.
  virtual void AddScan(const LaserScan& scan, const Rigid2& base_from_laser) = 0;
  /// Thread-safe; returns at once. `base_from_camera`: the camera's mounting.
  /// Runtimes that use the camera override this (seed 000's fused
  /// localizer); the others ignore frames.
  virtual void AddRgbd(const std::shared_ptr<const RgbdFrame>& frame,
                       const Eigen::Isometry3d& base_from_camera) {
    (void)frame;
    (void)base_from_camera;
  }
  /// Blocks until everything added before the call is processed (global
  /// work included) and a snapshot of it was published.
  virtual void Flush() = 0;
  /// The newest snapshot (null before the first scan).
  virtual std::shared_ptr<const SlamSnapshot> LatestSnapshot() const = 0;
  virtual SlamMode mode() const = 0;
};

}  // namespace classmate::slam
