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
//  - braking: every stop, and every command that asks for zero speed, ramps
//    the speed down at brake_deceleration, not at the normal acceleration;
//  - protective stop: an obstacle seen by the robot's LiDAR inside the
//    stopping distance in the direction of motion -> brake; forward/backward
//    motion towards it is refused until the path is clear. Only returns that
//    persist across neighbouring beams or consecutive scans count
//    (net/corridor_returns.h);
//  - e-stop: latched until released explicitly; latching brakes at once.

#include <cstdint>
#include <memory>
#include <string>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "net/corridor_returns.h"
#include "net/safety_config.h"

namespace classmate::net {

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
  /// @throws std::invalid_argument when the configuration is out of range.
  explicit SafetyLayer(SafetyConfig config = {});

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
  /// The robot's own LiDAR, mounted at base_from_laser; `now` on the same
  /// clock. A malformed scan is not used (false): it does not clear the path,
  /// so once scans are all malformed for scan_max_age the robot stops.
  bool OnScan(double now, const LaserScan& scan, const Rigid2& base_from_laser);
  /// The base's wheel odometry, received at `now`: how the robot really moved
  /// between scans (a blocked or slipping base does not follow its commands).
  /// Without recent odometry the commanded motion is used instead.
  void OnOdometry(double now, const OdometryReading& odometry);

  /// Advances by dt and returns the twist to send to the wheels.
  Twist Update(double now, double dt);

  bool estop_latched() const { return estop_; }
  const std::string& estop_reason() const { return estop_reason_; }
  bool protective_stop() const { return protective_; }
  StopCause stop_cause() const { return cause_; }
  const Twist& output() const { return output_; }
  /// The accepted command being followed (clamped; zero when none is valid).
  const Twist& target() const { return target_; }
  /// What the holder's valid command asks for (clamped), even where the
  /// protective stop refuses its linear part; zero when none is valid.
  const Twist& requested() const { return requested_; }
  std::uint64_t last_seq() const { return last_seq_; }
  /// When the lease holder's last valid command or heartbeat arrived (-1e9: never).
  double last_input() const { return last_feed_; }
  const SafetyConfig& config() const { return config_; }
  const FootprintBox& footprint_box() const { return box_; }
  /// Half width of the corridor checked for obstacles (m).
  double corridor_half_width() const { return half_width_; }

  /// Stopping distance from speed |v|: reaction + braking + margin (m).
  double StoppingDistance(double v) const;
  /// Free distance from the footprint edge in the direction of `direction`'s
  /// sign (m; +inf: nothing in reach; 0 with a stale scan).
  double FreeDistance(double direction) const;
  /// What the corridor check needs ahead of the footprint at speed v (m):
  /// the stopping distance at |v|, or at a creep of 0.05 m/s.
  double CorridorLength(double v) const;
  /// Returns in the corridor that did not count (isolated: no neighbour, not
  /// seen in the scans before), and scans refused as malformed.
  std::uint64_t ignored_returns() const { return returns_->ignored(); }
  std::uint64_t rejected_scans() const { return rejected_scans_; }

 private:
  bool PathBlocked(double v) const;

  SafetyConfig config_;
  Twist target_, output_, requested_;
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
  FootprintBox box_;
  double half_width_ = 0.0;
  std::unique_ptr<CorridorReturns> returns_;
  Rigid2 commanded_pose_;  // the commanded motion integrated: for scan-to-scan persistence
  Rigid2 odometry_pose_;   // the latest odometry, preferred while recent
  double odometry_time_ = -1e9;
  bool scans_on_odometry_ = false;  // which of the two the scans so far were matched in
  double scan_stamp_ = -1e9;
  double free_ahead_ = 0.0, free_behind_ = 0.0;
  bool have_scan_ = false;
  std::uint64_t rejected_scans_ = 0;
};

}  // namespace classmate::net
