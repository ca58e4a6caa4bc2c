#pragma once
// A rigid transform in the plane. Transforms are named after the frames they map
// between: `map_from_base` maps points in base_link to the map frame
// (see docs/architecture.md, "Frames of reference").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace classmate {

/// Wraps an angle to (-pi, pi].
double NormalizeAngle(double radians);

struct Rigid2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  ///< radians, counter-clockwise

  Rigid2() = default;
  Rigid2(double x_in, double y_in, double theta_in) : x(x_in), y(y_in), theta(theta_in) {}

  Eigen::Vector2d translation() const { return {x, y}; }

  /// Applies the transform to a point.
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {c * p.x() - s * p.y() + x, s * p.x() + c * p.y() + y};
  }

  /// Composition: (a_from_b * b_from_c) = a_from_c.
  Rigid2 operator*(const Rigid2& b) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {c * b.x - s * b.y + x, s * b.x + c * b.y + y, NormalizeAngle(theta + b.theta)};
  }

  Rigid2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-(c * x + s * y), -(-s * x + c * y), NormalizeAngle(-theta)};
  }
};

/// Relative motion b expressed in a: inverse(a) * b.
inline Rigid2 Between(const Rigid2& a, const Rigid2& b) { return a.inverse() * b; }

/// The base's motion over `dt` seconds at constant velocities (v m/s along
/// its x, w rad/s), as the chord of the arc: where it is then, seen from
/// where it is now (dt < 0: where it was).
inline Rigid2 ArcMotion(double v, double w, double dt) {
  const double dtheta = w * dt, d = v * dt;
  return {d * std::cos(0.5 * dtheta), d * std::sin(0.5 * dtheta), dtheta};
}

/// The planar transform in 3D (z up), lifted by `z`.
inline Eigen::Isometry3d Lift(const Rigid2& p, double z = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x, p.y, z);
  return t;
}

/// m: the LiDAR's height above the floor. The protocol's LiDAR mount is
/// planar (base_from_laser is a Rigid2), so its height is this: the
/// simulator's and the robots' 0.2 m.
constexpr double kLaserHeight = 0.2;

/// Where the camera sits on the base: the LiDAR's planar mount, `laser_height`
/// up, times the camera's mount on the LiDAR (as the robot sends both).
inline Eigen::Isometry3d CameraOnBase(const Rigid2& base_from_laser,
                                      const Eigen::Isometry3d& laser_from_camera,
                                      double laser_height = kLaserHeight) {
  return Lift(base_from_laser, laser_height) * laser_from_camera;
}

}  // namespace classmate
