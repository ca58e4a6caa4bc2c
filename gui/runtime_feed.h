#pragma once
// The controller's SensorSink (internal to gui/): the link's io thread hands
// readings straight to the runtime, whose Add* calls are thread-safe and
// never block. It keeps the newest odometry, so that a mode switch anchors
// the next runtime where the robot is now (the newest snapshot's
// map_from_odom times it), not where the last snapshot had it. The session's
// navigator, the live 3D map and perception, when there are, get the same readings.

#include <mutex>
#include <optional>

#include "engine/cloud/cloud_mapper.h"
#include "engine/nav/nav_runtime.h"
#include "engine/perception/live_perception.h"
#include "engine/slam/slam_runtime.h"
#include "gui/sensor_sink.h"

namespace classmate::gui {

class RuntimeFeed final : public SensorSink {
 public:
  RuntimeFeed(slam::SlamRuntime* runtime, nav::NavRuntime* navigation, cloud::CloudMapper* cloud,
              perception::LivePerception* perception)
      : runtime_(runtime), navigation_(navigation), cloud_(cloud), perception_(perception) {}

  void AddOdometry(const OdometryReading& reading) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      odom_from_base_ = reading.odom_from_base;
    }
    runtime_->AddOdometry(reading);
    if (navigation_ != nullptr) navigation_->AddOdometry(reading);
    if (cloud_ != nullptr) cloud_->AddOdometry(reading);
    if (perception_ != nullptr) perception_->AddOdometry(reading);
  }
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      base_from_laser_ = base_from_laser;
    }
    runtime_->AddScan(scan, base_from_laser);
    if (navigation_ != nullptr) navigation_->AddScan(scan, base_from_laser);
    if (cloud_ != nullptr) cloud_->AddScan(scan, base_from_laser);
    if (perception_ != nullptr) perception_->AddScan(scan, base_from_laser);
  }
  void AddDepth(const std::shared_ptr<const RgbdFrame>& frame, const Eigen::Isometry3d& laser_from_camera) override {
    // The localizer's camera on the base, on the LiDAR's mount of the newest scan.
    std::optional<Rigid2> base_from_laser;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      base_from_laser = base_from_laser_;
    }
    if (base_from_laser) runtime_->AddRgbd(frame, CameraOnBase(*base_from_laser, laser_from_camera));
    if (navigation_ != nullptr) navigation_->AddDepth(frame, laser_from_camera);
    if (cloud_ != nullptr) cloud_->AddFrame(frame, laser_from_camera);
    if (perception_ != nullptr) perception_->AddFrame(frame, laser_from_camera);
  }

  /// The newest odometry pose (none before the first reading). Thread-safe.
  std::optional<Rigid2> odom_from_base() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return odom_from_base_;
  }

 private:
  slam::SlamRuntime* runtime_;
  nav::NavRuntime* navigation_;
  cloud::CloudMapper* cloud_;
  perception::LivePerception* perception_;
  mutable std::mutex mutex_;
  std::optional<Rigid2> odom_from_base_;  // guarded by mutex_
  std::optional<Rigid2> base_from_laser_;  // guarded by mutex_
};

}  // namespace classmate::gui
