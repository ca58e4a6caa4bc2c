#pragma once
// Odometry arc model (seed 000): between two odometry readings the robot is
// taken to move on a circular arc at constant linear and angular velocity,
// so the pose at an intermediate stamp is the SE(2) geodesic
// exp(f * log(delta)). Past the newest reading the motion is extrapolated on
// an arc with the averaged velocities v = (v_1 + v_t)/2, w = (w_1 + w_t)/2.

#include <deque>
#include <optional>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::slam {

/// Exponential and logarithm of SE(2) with (v_x, v_y, w) tangent vectors.
Rigid2 ExpSe2(double vx, double vy, double w);
Eigen::Vector3d LogSe2(const Rigid2& motion);

/// The pose reached after moving for `dt` seconds on an arc.
Rigid2 ArcMotion(double linear_velocity, double angular_velocity, double dt);

class OdometryBuffer {
 public:
  /// Readings must come in stamp order; older ones are dropped as needed.
  void Add(const OdometryReading& reading);
  bool empty() const { return readings_.empty(); }
  /// odom_from_base at `stamp`: arc interpolation between the two readings
  /// around it, arc extrapolation past the ends. nullopt without readings.
  std::optional<Rigid2> PoseAt(double stamp) const;

 private:
  std::deque<OdometryReading> readings_;
};

}  // namespace classmate::slam
