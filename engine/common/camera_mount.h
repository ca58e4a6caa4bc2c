#pragma once
// Where the RGB-D camera sits on the LiDAR (seed 001, eq. 2: a point S in
// the camera's optical frame is S_g = delta * S + epsilon in the laser
// frame), in the one convention the simulator's --camera-mount, the
// calibration and the robot description share: the camera body's position
// and roll, pitch, yaw in the laser frame (ROS: x forward, y left, z up;
// yaw * pitch * roll about z, y, x; positive pitch looks down), the optical
// frame (z forward, x right, y down) fixed to the body.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace classmate {

/// delta: the rotation optical -> laser for the body's roll, pitch, yaw
/// (radians). A template so that Ceres can differentiate it.
template <typename T>
Eigen::Matrix<T, 3, 3> LaserFromOpticalRotation(const T& roll, const T& pitch, const T& yaw) {
  using std::cos;
  using std::sin;
  const T cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw),
          sy = sin(yaw);
  Eigen::Matrix<T, 3, 3> body;  // Rz(yaw) * Ry(pitch) * Rx(roll)
  body << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,      //
      -sp, cp * sr, cp * cr;
  Eigen::Matrix<T, 3, 3> body_from_optical;
  body_from_optical << T(0), T(0), T(1), T(-1), T(0), T(0), T(0), T(-1), T(0);
  return body * body_from_optical;
}

/// The mount as six numbers: metres and degrees.
struct MountPose {
  double x = 0.0, y = 0.0, z = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;

  Eigen::Isometry3d LaserFromCamera() const {
    constexpr double kDeg = M_PI / 180.0;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = LaserFromOpticalRotation(roll_deg * kDeg, pitch_deg * kDeg, yaw_deg * kDeg);
    t.translation() = Eigen::Vector3d(x, y, z);
    return t;
  }
};

}  // namespace classmate
