#pragma once
// Where the robot link hands sensor readings on its own io thread, before
// anything is queued to the GUI thread: the SLAM runtime (and later the
// localizer, the recorder of engine inputs, perception). Implementations must
// be thread-safe and must not block: the link thread also carries heartbeats.

#include <memory>

#include <Eigen/Geometry>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::gui {

class SensorSink {
 public:
  virtual ~SensorSink() = default;
  virtual void AddOdometry(const OdometryReading& reading) = 0;
  /// `base_from_laser`: the LiDAR's mounting, as the robot sent it with the scan.
  virtual void AddScan(const LaserScan& scan, const Rigid2& base_from_laser) = 0;
  /// An RGB-D frame and the camera's mounting on the LiDAR, as the robot sent
  /// them (decoded on the link's decode thread). Default: not wanted.
  virtual void AddDepth(const std::shared_ptr<const RgbdFrame>& /*frame*/,
                        const Eigen::Isometry3d& /*laser_from_camera*/) {}
};

}  // namespace classmate::gui
