#pragma once
// What stands between the navigator's velocity commands and the simulated
// wheels: on the robot, its safety layer (net/safety.h: watchdog, clamps,
// protective stop, e-stop). The engine cannot use net/, so the harness takes
// this interface; the CLI gives it the real safety layer (cli/safety_guard.h).
// Times are the simulation's seconds.

#include <functional>
#include <memory>
#include <string>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/nav/velocity.h"

namespace classmate::experiment {

/// A stop of the robot's own: the safety layer's protective stop (motion
/// towards an obstacle refused while it is there) or the latched e-stop.
struct RobotStop {
  enum class Kind { kNone, kProtective, kEstop };
  Kind kind = Kind::kNone;
  std::string why;
};

class BaseGuard {
 public:
  virtual ~BaseGuard() = default;
  /// A command from the navigator, sent at `now` (expiring, as on the link).
  virtual void OnCommand(double now, const nav::Velocity2& command) = 0;
  /// The robot's own LiDAR scan, received at `now`.
  virtual void OnScan(double now, const LaserScan& scan, const Rigid2& base_from_laser) = 0;
  /// What the wheels get for the next `dt` seconds (the robot's control cycle).
  virtual nav::Velocity2 Update(double now, double dt) = 0;
  /// The stop the robot holds of its own now, if any.
  virtual RobotStop Stop() const = 0;
};

using GuardFactory = std::function<std::unique_ptr<BaseGuard>()>;

/// No safety layer: the navigator's command goes to the wheels as it is
/// (the simulated base still has its own limits and 0.5 s command timeout).
class DirectDrive : public BaseGuard {
 public:
  void OnCommand(double, const nav::Velocity2& command) override { command_ = command; }
  void OnScan(double, const LaserScan&, const Rigid2&) override {}
  nav::Velocity2 Update(double, double) override { return command_; }
  RobotStop Stop() const override { return {}; }

 private:
  nav::Velocity2 command_;
};

}  // namespace classmate::experiment
