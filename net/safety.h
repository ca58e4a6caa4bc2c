#pragma once
// The robot's own safety layer, independent of the link: whatever the console
// sends, the wheels get only what this class lets through. Plain C++ so that it
// is tested without sockets (tests/net/safety_test.cc). Times are seconds on
// the robot's monotonic clock.
//
// Rules (docs/protocol.md §7):
//  - watchdog: no valid command or heartbeat for `watchdog_timeout`, or the
//    last command's ttl ran out -> target speed 0, braking at
//    `brake_deceleration`; from top speed the robot is still within 300 ms;
//  - clamping: |v| <= max_linear, |w| <= max_angular, and the change per
//    second <= max_linear_acceleration / max_angular_acceleration;
//  - protective stop: an obstacle seen by the robot's LiDAR inside the
//    stopping distance in the direction of motion -> brake; forward/backward
//    motion towards it is refused until the path is clear;
//  - e-stop: latched until released explicitly; latching brakes at once.

#include <cstdint>
#include <string>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::net {

struct SafetyConfig {
  double watchdog_timeout = 0.15;        ///< s without command/heartbeat -> stop
  double max_command_ttl = 0.15;         ///< s, cap on VelocityCommand.ttl
  double max_linear = 0.5;               ///< m/s
  double max_angular = 1.5;              ///< rad/s
  double max_linear_acceleration = 0.8;  ///< m/s^2 for normal driving
  double max_angular_acceleration = 4.0; ///< rad/s^2
  double brake_deceleration = 5.0;       ///< m/s^2, ramp of the commanded speed in stops (watchdog, e-stop, protective)
  /// m/s^2 the base really achieves when commanded to stop; sets the
  /// stopping distance of the protective stop (a base that brakes slower than
  /// it is commanded to needs more room).
  double base_deceleration = 5.0;
  double brake_angular_deceleration = 15.0;  ///< rad/s^2 for stops
  double robot_half_width = 0.18;        ///< m, footprint half width (y)
  double robot_front = 0.18;             ///< m, base_link to front edge (x)
  double robot_back = 0.18;              ///< m, base_link to rear edge (-x)
  double stop_margin = 0.10;             ///< m, kept free beyond the stopping distance
  double reaction_time = 0.1;            ///< s, assumed scan age + control latency + base latency
  double scan_max_age = 0.5;             ///< s; an older scan does not clear the path
};

struct Twist {
  double linear = 0.0;   ///< m/s
  double angular = 0.0;  ///< rad/s
};

enum class CommandVerdict {
  kAccepted,
  kClamped,        ///< accepted, but speed limited
  kRejectedStale,  ///< sequence number not above the last accepted
  kRejectedInvalid,
  kRejectedEstop,
  kRejectedObstacle,  ///< protective stop: motion towards an obstacle
};
const char* ToString(CommandVerdict verdict);

enum class StopCause { kNone, kIdle, kWatchdog, kEstop, kProtective };
const char* ToString(StopCause cause);

class SafetyLayer {
 public:
  explicit SafetyLayer(SafetyConfig config = {}) : config_(config) {}

  /// A velocity command from the lease holder, received at `now`.
  CommandVerdict OnCommand(double now, std::uint64_t seq, double linear, double angular,
                           double ttl_s);
  /// A heartbeat from the lease holder: keeps the watchdog fed (not the command).
  void OnHeartbeat(double now);
  /// The lease holder went away: the current command is dropped at once.
  void OnControllerLost();
  /// Latches the e-stop.
  void EngageEstop(const std::string& reason);
  /// Releases the e-stop; the robot stays still until a new command arrives.
  void ReleaseEstop();
  /// The robot's own LiDAR, mounted at base_from_laser; `now` on the same clock.
  void OnScan(double now, const LaserScan& scan, const Rigid2& base_from_laser);

  /// Advances by dt and returns the twist to send to the wheels.
  Twist Update(double now, double dt);

  bool estop_latched() const { return estop_; }
  const std::string& estop_reason() const { return estop_reason_; }
  bool protective_stop() const { return protective_; }
  StopCause stop_cause() const { return cause_; }
  const Twist& output() const { return output_; }
  std::uint64_t last_seq() const { return last_seq_; }
  const SafetyConfig& config() const { return config_; }

  /// Stopping distance from speed |v|: reaction + braking (m).
  double StoppingDistance(double v) const;

 private:
  /// Free distance along the direction of `sign(v)` from the footprint edge.
  double FreeDistance(double direction) const;
  bool PathBlocked(double v) const;

  SafetyConfig config_;
  Twist target_, output_;
  double last_feed_ = -1e9;
  double command_expiry_ = -1e9;
  double refused_for_obstacle_until_ = -1e9;
  std::uint64_t last_seq_ = 0;
  bool have_seq_ = false;
  bool estop_ = false;
  std::string estop_reason_;
  bool protective_ = false;
  StopCause cause_ = StopCause::kIdle;
  double now_ = 0.0;
  // Latest scan as free distances ahead/behind the footprint.
  double scan_stamp_ = -1e9;
  double free_ahead_ = 0.0, free_behind_ = 0.0;
  bool have_scan_ = false;
};

}  // namespace classmate::net
