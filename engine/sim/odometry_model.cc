#include "engine/sim/odometry_model.h"

#include <cmath>

#include "engine/sim/diff_drive.h"

namespace classmate::sim {

WheelOdometry::WheelOdometry(double wheel_radius, double wheelbase, const OdometryNoise& noise,
                             const Random& rng)
    : r_(wheel_radius), b_(wheelbase), noise_(noise), rng_(rng) {}

double WheelOdometry::Quantize(double angle) const {
  if (noise_.ticks_per_revolution <= 0) return angle;
  const double tick = 2.0 * M_PI / noise_.ticks_per_revolution;
  return std::floor(angle / tick) * tick;
}

OdometryReading WheelOdometry::Update(double stamp, double left_wheel_angle,
                                      double right_wheel_angle) {
  const double left = Quantize(left_wheel_angle), right = Quantize(right_wheel_angle);
  OdometryReading out;
  out.stamp = stamp;
  if (!started_ || stamp <= last_stamp_) {
    started_ = true;
    last_stamp_ = stamp;
    last_left_ = left;
    last_right_ = right;
    out.odom_from_base = odom_from_base_;
    return out;
  }
  const double dt = stamp - last_stamp_;
  // Wheel travel with random error (variance grows with the distance rolled).
  double ds_left = r_ * (left - last_left_);
  double ds_right = r_ * (right - last_right_);
  const double k = noise_.wheel_travel_noise;
  if (k > 0.0) {
    ds_left += k * std::sqrt(std::abs(ds_left)) * rng_.Gaussian();
    ds_right += k * std::sqrt(std::abs(ds_right)) * rng_.Gaussian();
  }
  const double v_t = 0.5 * (ds_left + ds_right) / dt;
  const double w_t = (ds_right - ds_left) / (b_ * dt);
  // Seed 000, odometry arc model: mean of the previous and current velocity.
  const double v = 0.5 * (last_v_ + v_t);
  const double w = 0.5 * (last_w_ + w_t);
  odom_from_base_ = IntegrateArc(odom_from_base_, v, w, dt);

  last_stamp_ = stamp;
  last_left_ = left;
  last_right_ = right;
  last_v_ = v_t;
  last_w_ = w_t;
  out.odom_from_base = odom_from_base_;
  out.linear_velocity = v_t;
  out.angular_velocity = w_t;
  return out;
}

}  // namespace classmate::sim
