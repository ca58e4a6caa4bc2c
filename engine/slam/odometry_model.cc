#include "engine/slam/odometry_model.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {

Rigid2 ExpSe2(double vx, double vy, double w) {
  if (std::abs(w) < 1e-9) return {vx, vy, w};
  const double a = std::sin(w) / w, b = (1.0 - std::cos(w)) / w;
  return {a * vx - b * vy, b * vx + a * vy, NormalizeAngle(w)};
}

Eigen::Vector3d LogSe2(const Rigid2& m) {
  const double w = m.theta;
  if (std::abs(w) < 1e-9) return {m.x, m.y, w};
  const double a = std::sin(w) / w, b = (1.0 - std::cos(w)) / w;
  const double det = a * a + b * b;  // inverse of V = [[a, -b], [b, a]]
  return {(a * m.x + b * m.y) / det, (-b * m.x + a * m.y) / det, w};
}

Rigid2 ArcMotion(double linear_velocity, double angular_velocity, double dt) {
  return ExpSe2(linear_velocity * dt, 0.0, angular_velocity * dt);
}

void OdometryBuffer::Add(const OdometryReading& reading) {
  if (!readings_.empty() && reading.stamp < readings_.back().stamp) return;  // out of order
  readings_.push_back(reading);
  // Scans arrive close to the newest odometry; keep a short history.
  while (readings_.size() > 2 && readings_[1].stamp < reading.stamp - 10.0) readings_.pop_front();
}

std::optional<Rigid2> OdometryBuffer::PoseAt(double stamp) const {
  if (readings_.empty()) return std::nullopt;
  const auto after = std::lower_bound(readings_.begin(), readings_.end(), stamp,
                                      [](const OdometryReading& r, double s) { return r.stamp < s; });
  if (after != readings_.end() && after->stamp == stamp) return after->odom_from_base;
  if (after != readings_.begin() && after != readings_.end()) {
    const OdometryReading& a = *(after - 1);
    const OdometryReading& b = *after;
    const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
    const Eigen::Vector3d xi = LogSe2(Between(a.odom_from_base, b.odom_from_base));
    return a.odom_from_base * ExpSe2(f * xi.x(), f * xi.y(), f * xi.z());
  }
  // Outside the buffered span: extrapolate from the nearest end on an arc
  // with the averaged velocities of the two end readings (seed 000).
  const bool before_all = after == readings_.begin();
  const OdometryReading& end = before_all ? readings_.front() : readings_.back();
  const OdometryReading& next = before_all ? readings_[std::min<std::size_t>(1, readings_.size() - 1)]
                                           : readings_[readings_.size() >= 2 ? readings_.size() - 2 : 0];
  const double v = 0.5 * (end.linear_velocity + next.linear_velocity);
  const double w = 0.5 * (end.angular_velocity + next.angular_velocity);
  return end.odom_from_base * ArcMotion(v, w, stamp - end.stamp);
}

}  // namespace classmate::slam
