#pragma once
// Sensor readings as plain C++ types, shared by the simulator, the dataset
// readers, the SLAM engine and the wire protocol. Stamps are seconds (double)
// on the robot's clock. Conventions follow the ROS messages named below so
// that data converts one-to-one.

#include <cstdint>
#include <limits>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate {

/// sensor_msgs/LaserScan semantics, in the `laser` frame (x forward, z up).
/// Beam i points at angle_min + i * angle_increment. A reading is valid only
/// when range_min <= r <= range_max; a beam without a return holds +infinity
/// (REP 117), a reading rejected for any other reason holds NaN.
struct LaserScan {
  double stamp = 0.0;  ///< time of the first beam
  float angle_min = 0.0f;
  float angle_max = 0.0f;
  float angle_increment = 0.0f;
  float time_increment = 0.0f;  ///< seconds between beams
  float scan_time = 0.0f;       ///< seconds between scans
  float range_min = 0.0f;
  float range_max = 0.0f;
  std::vector<float> ranges;
  std::vector<float> intensities;  ///< empty or one per beam

  static constexpr float kNoReturn = std::numeric_limits<float>::infinity();

  bool IsValid(std::size_t i) const {
    const float r = ranges[i];
    return r >= range_min && r <= range_max;  // false for NaN and +inf
  }
  float AngleOf(std::size_t i) const { return angle_min + static_cast<float>(i) * angle_increment; }
};

/// Wheel odometry: the pose of base_link in the odom frame (nav_msgs/Odometry),
/// with the measured body velocities.
struct OdometryReading {
  double stamp = 0.0;
  Rigid2 odom_from_base;
  double linear_velocity = 0.0;   ///< m/s along base_link x
  double angular_velocity = 0.0;  ///< rad/s about z
};

/// Pinhole intrinsics (sensor_msgs/CameraInfo K without distortion).
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
};

/// One registered colour + depth frame in the `camera` frame (optical
/// convention: z forward, x right, y down).
struct RgbdFrame {
  double stamp = 0.0;
  CameraIntrinsics intrinsics;
  std::vector<std::uint8_t> rgb;       ///< width*height*3, row-major, R,G,B
  std::vector<std::uint16_t> depth;    ///< width*height, 0 = no depth
  double depth_scale = 1000.0;         ///< depth units per metre (1000: millimetres)
};

}  // namespace classmate
