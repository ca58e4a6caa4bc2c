#include "engine/sim/diff_drive.h"

#include <algorithm>
#include <cmath>

namespace classmate::sim {

Rigid2 IntegrateArc(const Rigid2& pose, double linear, double angular, double dt) {
  const double dtheta = angular * dt;
  double dx, dy;
  if (std::abs(dtheta) < 1e-9) {
    dx = linear * dt * std::cos(pose.theta + 0.5 * dtheta);
    dy = linear * dt * std::sin(pose.theta + 0.5 * dtheta);
  } else {
    const double r = linear / angular;
    dx = r * (std::sin(pose.theta + dtheta) - std::sin(pose.theta));
    dy = -r * (std::cos(pose.theta + dtheta) - std::cos(pose.theta));
  }
  return {pose.x + dx, pose.y + dy, NormalizeAngle(pose.theta + dtheta)};
}

DiffDrive::DiffDrive(const DiffDriveParams& params, const Rigid2& start) : params_(params) {
  state_.map_from_base = start;
}

void DiffDrive::Place(const Rigid2& map_from_base) {
  state_.map_from_base = map_from_base;
  state_.linear_velocity = state_.angular_velocity = 0.0;
  state_.left_wheel_speed = state_.right_wheel_speed = 0.0;
  wheel_linear_ = wheel_angular_ = target_linear_ = target_angular_ = 0.0;
  queue_.clear();
}

void DiffDrive::SetCommand(double stamp, double linear, double angular) {
  linear = std::clamp(linear, -params_.max_linear_speed, params_.max_linear_speed);
  angular = std::clamp(angular, -params_.max_angular_speed, params_.max_angular_speed);
  if (!std::isfinite(linear) || !std::isfinite(angular)) linear = angular = 0.0;
  queue_.push_back({stamp + params_.command_latency, linear, angular, stamp});
}

namespace {
// Moves `current` towards `target`: towards zero (slowing down, or braking
// before reversing) at `decel`, away from zero at `accel`.
double Approach(double current, double target, double accel, double decel, double dt) {
  const bool reversing = target * current < 0.0;
  if (current != 0.0 && (reversing || std::abs(target) < std::abs(current))) {
    const double floor = reversing ? 0.0 : target;  // brake down to this
    const double step = decel * dt;
    return current > 0.0 ? std::max(floor, current - step) : std::min(floor, current + step);
  }
  return current + std::clamp(target - current, -accel * dt, accel * dt);
}
}  // namespace

void DiffDrive::Step(double now, double dt, const CollisionFn& collides) {
  // Commands whose latency has elapsed reach the wheel controller.
  while (!queue_.empty() && queue_.front().apply_at <= now + 1e-12) {
    target_linear_ = queue_.front().linear;
    target_angular_ = queue_.front().angular;
    last_command_ = queue_.front().issued;
    queue_.pop_front();
  }
  if (now - last_command_ > params_.command_timeout + params_.command_latency) {
    target_linear_ = target_angular_ = 0.0;
  }
  wheel_linear_ = Approach(wheel_linear_, target_linear_, params_.max_linear_accel,
                           params_.max_linear_decel, dt);
  wheel_angular_ = Approach(wheel_angular_, target_angular_, params_.max_angular_accel,
                            params_.max_angular_decel, dt);

  // Wheel speeds from the nominal geometry (what the motor controller does).
  const double r = params_.wheel_radius, b = params_.wheelbase;
  const double omega_left = (wheel_linear_ - 0.5 * b * wheel_angular_) / r;
  const double omega_right = (wheel_linear_ + 0.5 * b * wheel_angular_) / r;
  // Body motion from the true geometry.
  const double r_left = r * (1.0 + params_.left_wheel_radius_error);
  const double r_right = r * (1.0 + params_.right_wheel_radius_error);
  const double b_true = b * (1.0 + params_.wheelbase_error);
  const double v = 0.5 * (r_left * omega_left + r_right * omega_right);
  const double w = (r_right * omega_right - r_left * omega_left) / b_true;

  const Rigid2 next = IntegrateArc(state_.map_from_base, v, w, dt);
  if (collides && collides(next)) {
    // Bumper: the base stops where it is; the wheels do not turn.
    state_.bumped = true;
    state_.linear_velocity = state_.angular_velocity = 0.0;
    wheel_linear_ = wheel_angular_ = 0.0;
    state_.left_wheel_speed = state_.right_wheel_speed = 0.0;
    return;
  }
  state_.bumped = false;
  state_.map_from_base = next;
  state_.linear_velocity = v;
  state_.angular_velocity = w;
  state_.left_wheel_speed = omega_left;
  state_.right_wheel_speed = omega_right;
  state_.left_wheel_angle += omega_left * dt;
  state_.right_wheel_angle += omega_right * dt;
}

}  // namespace classmate::sim
