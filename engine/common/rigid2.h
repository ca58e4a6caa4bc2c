#pragma once
// A rigid transform in the plane. Transforms are named after the frames they map
// between: `map_from_base` maps points in base_link to the map frame
// (see docs/architecture.md, "Frames of reference").

#include <Eigen/Core>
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

}  // namespace classmate
