#pragma once
// The safety layer's configuration (docs/protocol.md §7) and the one factory
// that adapts it to the base it protects. Every way of building a robot goes
// through RobotServer, and RobotServer calls SafetyConfigFor() with its
// backend's BaseDescription: the daemon and the console's built-in robot
// cannot end up with different safety settings for the same base.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace classmate::net {

/// What the safety layer must know of the base it protects. A robot base
/// driver (or the simulator) describes itself with this; plain data.
struct BaseDescription {
  /// The footprint in base_link (x forward, y left), counter-clockwise, m.
  std::vector<Eigen::Vector2d> footprint;
  double max_linear_speed = 0.5;   ///< m/s the base can do
  double max_angular_speed = 1.5;  ///< rad/s
  /// m/s^2 the base really achieves when commanded to stop (sets the
  /// protective stop's stopping distance).
  double max_linear_decel = 5.0;
  double command_latency = 0.0;    ///< s from a command to the wheels
};

/// A square footprint of half side `half` m, counter-clockwise.
std::vector<Eigen::Vector2d> SquareFootprint(double half);
/// A 16-gon around a disc of radius `radius` m whose bounding box is the
/// disc's (edges, not corners, touch the circle at the four axes).
std::vector<Eigen::Vector2d> DiscFootprint(double radius);

struct SafetyConfig {
  double watchdog_timeout = 0.15;        ///< s without command/heartbeat -> stop
  double max_command_ttl = 0.15;         ///< s, cap on VelocityCommand.ttl
  double max_linear = 0.5;               ///< m/s
  double max_angular = 1.5;              ///< rad/s
  double max_linear_acceleration = 0.8;  ///< m/s^2 for normal driving
  double max_angular_acceleration = 4.0; ///< rad/s^2
  /// m/s^2, ramp of the commanded speed in stops: watchdog, e-stop,
  /// protective stop, and every command that asks for zero.
  double brake_deceleration = 5.0;
  double brake_angular_deceleration = 15.0;  ///< rad/s^2, as brake_deceleration
  /// m/s^2 the base really achieves when commanded to stop; sets the
  /// stopping distance of the protective stop (a base that brakes slower than
  /// it is commanded to needs more room).
  double base_deceleration = 5.0;
  /// The robot's outline in base_link, counter-clockwise (m). The corridor
  /// is its bounding box, widened by corridor_side_margin each side.
  std::vector<Eigen::Vector2d> footprint = SquareFootprint(0.18);
  double corridor_side_margin = 0.05;    ///< m each side of the footprint
  double stop_margin = 0.10;             ///< m, kept free beyond the stopping distance
  double reaction_time = 0.1;            ///< s, assumed scan age + control latency + base latency
  double scan_max_age = 0.5;             ///< s; an older scan does not clear the path
  double control_period = 0.01;          ///< s, the control loop's cycle (for the watchdog bound)

  // Which returns count (a certified safety scanner's minimum object size
  // and "multiple evaluation"): a return counts when a neighbouring beam of
  // the same scan has a return within neighbour_gap, or three beam spacings
  // at its range if that is more, of it (an object of two beams or more),
  // or when each of the confirm_scans - 1 scans before had a
  // return near it after the robot's own motion: within persistence_gap +
  // max_thin_obstacle_speed * (time since that scan) + motion_lag * (the
  // change of the commanded speed since, with the angular part times the
  // return's distance: how far the base's motion can differ from the
  // commands it lags). An isolated return that does not come back (seed
  // 000's U2 and U4) does not count.
  double neighbour_gap = 0.03;           ///< m, at least
  int confirm_scans = 3;                 ///< consecutive scans, >= 1 (1: every return counts)
  double persistence_gap = 0.02;         ///< m: range noise and what the motion estimate misses
  double max_thin_obstacle_speed = 0.2;  ///< m/s of a thin object that one beam sees
  double motion_lag = 0.05;              ///< s the base lags its commands (its command latency)
};

/// The corridor's geometry: the footprint's bounding box.
struct FootprintBox {
  double front = 0.0;       ///< m, base_link to the front edge (x)
  double back = 0.0;        ///< m, base_link to the rear edge (-x)
  double half_width = 0.0;  ///< m, largest |y|
};
FootprintBox BoundingBox(const std::vector<Eigen::Vector2d>& polygon);

/// Throws std::invalid_argument naming the first field that is out of range
/// (not finite, not positive, a footprint of fewer than 3 points or not
/// around base_link).
void Validate(const SafetyConfig& config);
/// As Validate, for a base.
void Validate(const BaseDescription& base);

/// The one factory: `policy` adapted to `base` — top speeds never above the
/// base's, its braking and command latency in the stopping distance, its
/// footprint. Validates both; throws std::invalid_argument.
SafetyConfig SafetyConfigFor(const BaseDescription& base, SafetyConfig policy = {});

/// s from the last valid input to a commanded speed of zero, from top speed,
/// at the worst, while the control loop keeps its period: watchdog (or ttl)
/// + braking + two control cycles (one to notice, one for the discrete ramp).
double WatchdogStopBound(const SafetyConfig& config);

}  // namespace classmate::net
