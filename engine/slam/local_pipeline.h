#pragma once
// The sensor path shared by the batch and the online engine: a collator
// that orders odometry and scans arriving on separate channels, then local
// SLAM. A scan is processed once the odometry reading at or after its stamp
// is in (or odometry has been silent for the collator's window, or the data
// ends), so its odometry pose
// is interpolated rather than extrapolated whenever the robot sends
// odometry. Not thread-safe: one thread calls it.

#include <functional>
#include <variant>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/sensor_collator.h"
#include "engine/slam/slam_config.h"

namespace classmate::slam {

/// A scan with the pose of the laser on the robot.
struct ScanInput {
  LaserScan scan;
  Rigid2 base_from_laser;
};

class LocalPipeline {
 public:
  using OnResult = std::function<void(LocalResult&& result)>;

  LocalPipeline(const SlamConfig& config, OnResult on_result);

  void AddOdometry(const OdometryReading& reading);
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser);
  /// Processes everything still queued (end of data).
  void Flush();

  const LocalSlam& local() const { return local_; }
  /// Readings dropped because they came later than the collator's window.
  std::uint64_t dropped() const { return collator_.dropped(); }

 private:
  using Reading = std::variant<OdometryReading, ScanInput>;
  void Dispatch(Reading&& reading);

  LocalSlam local_;
  OnResult on_result_;
  SensorCollator<Reading> collator_;
  int odometry_channel_ = -1, scan_channel_ = -1;
};

}  // namespace classmate::slam
