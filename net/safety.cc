#include "net/safety.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace classmate::net {
namespace {

double Approach(double current, double target, double max_step) {
  if (target > current) return std::min(target, current + max_step);
  return std::max(target, current - max_step);
}

}  // namespace

const char* ToString(CommandVerdict verdict) {
  switch (verdict) {
    case CommandVerdict::kAccepted: return "accepted";
    case CommandVerdict::kClamped: return "accepted, clamped to the speed limits";
    case CommandVerdict::kRejectedStale: return "sequence number not above the last accepted";
    case CommandVerdict::kRejectedInvalid: return "non-finite value or non-positive ttl";
    case CommandVerdict::kRejectedEstop: return "e-stop latched";
    case CommandVerdict::kRejectedObstacle: return "protective stop: obstacle in the direction of motion";
  }
  return "?";
}

const char* ToString(StopCause cause) {
  switch (cause) {
    case StopCause::kNone: return "driving";
    case StopCause::kIdle: return "idle";
    case StopCause::kWatchdog: return "watchdog";
    case StopCause::kEstop: return "e-stop";
    case StopCause::kProtective: return "protective stop";
  }
  return "?";
}

CommandVerdict SafetyLayer::OnCommand(double now, std::uint64_t seq, double linear, double angular,
                                      double ttl_s) {
  if (have_seq_ && seq <= last_seq_) return CommandVerdict::kRejectedStale;
  if (!std::isfinite(linear) || !std::isfinite(angular) || !std::isfinite(ttl_s) || ttl_s <= 0.0) {
    return CommandVerdict::kRejectedInvalid;
  }
  have_seq_ = true;
  last_seq_ = seq;
  if (estop_) return CommandVerdict::kRejectedEstop;
  const double v = std::clamp(linear, -config_.max_linear, config_.max_linear);
  const double w = std::clamp(angular, -config_.max_angular, config_.max_angular);
  last_feed_ = now;
  if (v != 0.0 && PathBlocked(v)) {
    // Turning on the spot stays allowed: it is how the robot gets out.
    target_ = {0.0, w};
    command_expiry_ = now + std::min(ttl_s, config_.max_command_ttl);
    refused_for_obstacle_until_ = command_expiry_;
    return CommandVerdict::kRejectedObstacle;
  }
  target_ = {v, w};
  command_expiry_ = now + std::min(ttl_s, config_.max_command_ttl);
  return (v != linear || w != angular) ? CommandVerdict::kClamped : CommandVerdict::kAccepted;
}

void SafetyLayer::OnHeartbeat(double now) { last_feed_ = std::max(last_feed_, now); }

void SafetyLayer::OnControllerLost() {
  have_seq_ = false;
  last_seq_ = 0;
  target_ = {};
  command_expiry_ = -1e9;
  last_feed_ = -1e9;
}

void SafetyLayer::EngageEstop(const std::string& reason) {
  if (!estop_) estop_reason_ = reason;
  estop_ = true;
  target_ = {};
  command_expiry_ = -1e9;
}

void SafetyLayer::ReleaseEstop() {
  estop_ = false;
  estop_reason_.clear();
  target_ = {};
  command_expiry_ = -1e9;
}

void SafetyLayer::OnScan(double now, const LaserScan& scan, const Rigid2& base_from_laser) {
  double ahead = std::numeric_limits<double>::infinity();
  double behind = ahead;
  const double half_width = config_.robot_half_width + config_.stop_margin / 2;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const double a = scan.AngleOf(i);
    const double r = scan.ranges[i];
    const Eigen::Vector2d p = base_from_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    if (std::abs(p.y()) > half_width) continue;  // outside the swept corridor
    if (p.x() >= 0.0) {
      ahead = std::min(ahead, p.x() - config_.robot_front);
    } else {
      behind = std::min(behind, -p.x() - config_.robot_back);
    }
  }
  free_ahead_ = ahead;
  free_behind_ = behind;
  scan_stamp_ = now;
  have_scan_ = true;
}

double SafetyLayer::StoppingDistance(double v) const {
  const double s = std::abs(v);
  return s * config_.reaction_time + s * s / (2.0 * std::min(config_.brake_deceleration, config_.base_deceleration)) +
         config_.stop_margin;
}

double SafetyLayer::FreeDistance(double direction) const {
  // No scan or a stale one: nothing proves the path is clear, but the robot
  // has no LiDAR-based veto either; treat as clear only without any scan so a
  // robot without LiDAR (replay) is not blocked, and as blocked once scans stop.
  if (!have_scan_) return std::numeric_limits<double>::infinity();
  if (now_ - scan_stamp_ > config_.scan_max_age) return 0.0;
  return direction >= 0.0 ? free_ahead_ : free_behind_;
}

bool SafetyLayer::PathBlocked(double v) const {
  // A slow creep still needs at least the margin plus what one reaction time covers.
  return FreeDistance(v) < StoppingDistance(std::max(std::abs(v), 0.05));
}

Twist SafetyLayer::Update(double now, double dt) {
  now_ = now;
  dt = std::max(0.0, dt);
  Twist goal = target_;
  StopCause cause = StopCause::kNone;
  bool braking = false;
  if (estop_) {
    goal = {};
    cause = StopCause::kEstop;
    braking = true;
  } else if (now - last_feed_ > config_.watchdog_timeout || now > command_expiry_) {
    // No valid command or heartbeat in time, or the command's ttl ran out.
    const bool moving = output_.linear != 0.0 || output_.angular != 0.0;
    goal = {};
    target_ = {};
    cause = moving ? StopCause::kWatchdog : StopCause::kIdle;
    braking = true;
  }
  // Protective stop: re-checked every cycle against the current speed.
  protective_ = false;
  if (!estop_ && output_.linear != 0.0 && PathBlocked(output_.linear)) {
    protective_ = true;
    goal.linear = 0.0;
    target_.linear = 0.0;
    cause = StopCause::kProtective;
    braking = true;
  } else if (!estop_ && goal.linear != 0.0 && PathBlocked(goal.linear)) {
    protective_ = true;
    goal.linear = 0.0;
    target_.linear = 0.0;
    cause = StopCause::kProtective;
  }
  if (!estop_ && now <= refused_for_obstacle_until_) {
    protective_ = true;  // the console keeps asking to drive into the obstacle
    cause = StopCause::kProtective;
  }
  if (cause == StopCause::kNone && goal.linear == 0.0 && goal.angular == 0.0 &&
      output_.linear == 0.0 && output_.angular == 0.0) {
    cause = StopCause::kIdle;
  }
  const double lin_rate = braking ? config_.brake_deceleration : config_.max_linear_acceleration;
  const double ang_rate = braking ? config_.brake_angular_deceleration : config_.max_angular_acceleration;
  output_.linear = Approach(output_.linear, goal.linear, lin_rate * dt);
  output_.angular = Approach(output_.angular, goal.angular, ang_rate * dt);
  cause_ = cause;
  return output_;
}

}  // namespace classmate::net
