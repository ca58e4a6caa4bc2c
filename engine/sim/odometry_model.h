#pragma once
// Wheel odometry with seed 000's odometry arc model: the pose is integrated
// with the mean of the previous and the current velocities,
//   v = (v_1 + v_t) / 2,  w = (w_1 + w_t) / 2,
// along a circular arc. The encoders count the true wheel rotation; random
// error is added to each wheel's increment, and the odometry converts wheel
// angles to motion with the NOMINAL radius and wheelbase, so a wrong true
// geometry (DiffDriveParams::*_error) gives a systematic drift.

#include "engine/common/sensor_data.h"
#include "engine/sim/random.h"

namespace classmate::sim {

struct OdometryNoise {
  /// Standard deviation of a wheel's travel error per metre travelled by that
  /// wheel (random error, e.g. 0.01 = 1 %): sigma^2 = k^2 * |ds|.
  double wheel_travel_noise = 0.01;
  /// Encoder resolution in ticks per wheel revolution (0: exact).
  int ticks_per_revolution = 1440;
};

class WheelOdometry {
 public:
  WheelOdometry(double wheel_radius, double wheelbase, const OdometryNoise& noise,
                const Random& rng);

  /// Encoders read at `stamp` (accumulated true wheel angles, radians).
  /// The first call only sets the reference.
  OdometryReading Update(double stamp, double left_wheel_angle, double right_wheel_angle);

 private:
  double Quantize(double angle) const;
  double r_, b_;
  OdometryNoise noise_;
  Random rng_;
  bool started_ = false;
  double last_stamp_ = 0.0, last_left_ = 0.0, last_right_ = 0.0;
  double last_v_ = 0.0, last_w_ = 0.0;
  Rigid2 odom_from_base_;
};

}  // namespace classmate::sim
