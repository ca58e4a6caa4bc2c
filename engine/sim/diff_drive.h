#pragma once
// The robot's base: a differential drive that executes velocity commands
// after a small latency, within speed and acceleration limits. The base
// converts commands to wheel speeds with its NOMINAL wheel radius and
// wheelbase, while the wheels move with the TRUE ones: the difference is the
// systematic odometry error of seed 000's robot (see odometry_model.h).

#include <deque>
#include <functional>

#include "engine/common/rigid2.h"

namespace classmate::sim {

struct DiffDriveParams {
  double wheel_radius = 0.035;  ///< nominal, metres
  double wheelbase = 0.23;      ///< nominal distance between the wheels, metres
  /// True geometry relative to nominal: true = nominal * (1 + error).
  double left_wheel_radius_error = 0.0;
  double right_wheel_radius_error = 0.0;
  double wheelbase_error = 0.0;
  double max_linear_speed = 0.6;     ///< m/s
  double max_angular_speed = 2.0;    ///< rad/s
  double max_linear_accel = 1.0;     ///< m/s^2
  double max_angular_accel = 4.0;    ///< rad/s^2
  double max_linear_decel = 5.0;     ///< m/s^2 when slowing down (the motors brake harder than they speed up)
  double max_angular_decel = 15.0;   ///< rad/s^2 when slowing down
  double command_latency = 0.05;     ///< s from SetCommand to the wheels
  double command_timeout = 0.5;      ///< s without a command: stop (a watchdog)
  double footprint_radius = 0.2;     ///< m, for collisions
  double body_height = 0.7;          ///< m; what is lower than 0.04 m is driven over
};

/// The true state of the base.
struct BaseState {
  Rigid2 map_from_base;
  double linear_velocity = 0.0;   ///< m/s, true
  double angular_velocity = 0.0;  ///< rad/s, true
  double left_wheel_angle = 0.0;  ///< rad, accumulated (what the encoder counts)
  double right_wheel_angle = 0.0;
  double left_wheel_speed = 0.0;  ///< rad/s
  double right_wheel_speed = 0.0;
  bool bumped = false;  ///< the last step was stopped by a collision
};

class DiffDrive {
 public:
  /// Returns true when the footprint at this pose collides.
  using CollisionFn = std::function<bool(const Rigid2& map_from_base)>;

  DiffDrive(const DiffDriveParams& params, const Rigid2& start);

  /// A velocity command issued at time `stamp`; it reaches the wheels at
  /// stamp + command_latency. Values beyond the limits are clamped.
  void SetCommand(double stamp, double linear, double angular);
  /// Advances the base from `now` by dt seconds. A move that would collide is
  /// not made and the wheels stop (a bumper).
  void Step(double now, double dt, const CollisionFn& collides);

  /// The base is lifted and set down at `map_from_base`, standing: its
  /// wheels do not turn, so its odometry does not see the move.
  void Place(const Rigid2& map_from_base);

  const BaseState& state() const { return state_; }
  const DiffDriveParams& params() const { return params_; }

 private:
  struct Command {
    double apply_at, linear, angular, issued;
  };
  DiffDriveParams params_;
  BaseState state_;
  std::deque<Command> queue_;
  double target_linear_ = 0.0, target_angular_ = 0.0, last_command_ = -1e9;
  double wheel_linear_ = 0.0, wheel_angular_ = 0.0;  // nominal body velocity the wheels run at
};

/// Exact integration of a constant body velocity over dt (circular arc).
Rigid2 IntegrateArc(const Rigid2& pose, double linear, double angular, double dt);

}  // namespace classmate::sim
