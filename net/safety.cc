#include "net/safety.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace classmate::net {
namespace {

double Approach(double current, double target, double max_step) {
  if (target > current) return std::min(target, current + max_step);
  return std::max(target, current - max_step);
}

// What a creeping robot still needs ahead of it.
constexpr double kCreepSpeed = 0.05;  // m/s

}  // namespace

SafetyLayer::SafetyLayer(SafetyConfig config) : config_(std::move(config)) {
  Validate(config_);
  box_ = BoundingBox(config_.footprint);
  half_width_ = box_.half_width + config_.corridor_side_margin;
  // Beyond the stopping distance at top speed (and a metre for the widened
  // search of CorridorReturns) nothing in a scan matters.
  const double reach = std::max(box_.front, box_.back) + StoppingDistance(config_.max_linear) + 1.0;
  returns_ = std::make_unique<CorridorReturns>(config_, half_width_, reach);
}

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
  requested_ = {v, w};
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
  requested_ = {};
  command_expiry_ = -1e9;
  last_feed_ = -1e9;
}

void SafetyLayer::EngageEstop(const std::string& reason) {
  if (!estop_) estop_reason_ = reason;
  estop_ = true;
  target_ = {};
  requested_ = {};
  command_expiry_ = -1e9;
}

void SafetyLayer::ReleaseEstop() {
  estop_ = false;
  estop_reason_.clear();
  target_ = {};
  requested_ = {};
  command_expiry_ = -1e9;
}

bool SafetyLayer::OnScan(double now, const LaserScan& scan, const Rigid2& base_from_laser) {
  // Match from scan to scan in the odometry frame while odometry comes (it
  // is what the base did), else in the commanded motion; never across both.
  constexpr double kOdometryMaxAge = 0.2;  // s
  const bool on_odometry = now - odometry_time_ <= kOdometryMaxAge;
  if (on_odometry != scans_on_odometry_) returns_->ForgetPast();
  scans_on_odometry_ = on_odometry;
  const Rigid2& pose = on_odometry ? odometry_pose_ : commanded_pose_;
  if (!returns_->Add(now, scan, base_from_laser, pose, output_.linear, output_.angular)) {
    ++rejected_scans_;
    return false;
  }
  double ahead = std::numeric_limits<double>::infinity();
  double behind = ahead;
  for (const Eigen::Vector2d& p : returns_->confirmed()) {
    if (p.x() >= 0.0) {
      ahead = std::min(ahead, p.x() - box_.front);
    } else {
      behind = std::min(behind, -p.x() - box_.back);
    }
  }
  free_ahead_ = ahead;
  free_behind_ = behind;
  scan_stamp_ = now;
  have_scan_ = true;
  return true;
}

void SafetyLayer::OnOdometry(double now, const OdometryReading& odometry) {
  odometry_pose_ = odometry.odom_from_base;
  odometry_time_ = now;
}

double SafetyLayer::StoppingDistance(double v) const {
  const double s = std::abs(v);
  return s * config_.reaction_time + s * s / (2.0 * std::min(config_.brake_deceleration, config_.base_deceleration)) +
         config_.stop_margin;
}

double SafetyLayer::CorridorLength(double v) const { return StoppingDistance(std::max(std::abs(v), kCreepSpeed)); }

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
  return FreeDistance(v) < CorridorLength(v);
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
    requested_ = {};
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
  // A stop brakes hard, and so does a command that asks for zero: the way
  // §7 tells a console to stop must not be the slowest one.
  const bool lin_brake = braking || goal.linear == 0.0;
  const bool ang_brake = braking || goal.angular == 0.0;
  const double lin_rate = lin_brake ? config_.brake_deceleration : config_.max_linear_acceleration;
  const double ang_rate = ang_brake ? config_.brake_angular_deceleration : config_.max_angular_acceleration;
  const Twist before = output_;
  output_.linear = Approach(output_.linear, goal.linear, lin_rate * dt);
  output_.angular = Approach(output_.angular, goal.angular, ang_rate * dt);
  // The robot's own motion, for matching returns from scan to scan (the
  // mean of the cycle's speeds: the ramp is linear).
  const double v = 0.5 * (before.linear + output_.linear), w = 0.5 * (before.angular + output_.angular);
  const double heading = commanded_pose_.theta + 0.5 * w * dt;
  commanded_pose_ = Rigid2(commanded_pose_.x + v * dt * std::cos(heading), commanded_pose_.y + v * dt * std::sin(heading),
                           NormalizeAngle(commanded_pose_.theta + w * dt));
  cause_ = cause;
  return output_;
}

}  // namespace classmate::net
