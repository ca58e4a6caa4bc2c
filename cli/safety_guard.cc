#include "cli/safety_guard.h"

#include <algorithm>
#include <memory>

namespace classmate::cli {

experiment::RobotStop SafetyGuard::Stop() const {
  using Kind = experiment::RobotStop::Kind;
  if (safety_.estop_latched()) return {Kind::kEstop, "e-stop: " + safety_.estop_reason()};
  if (safety_.protective_stop()) return {Kind::kProtective, "protective stop: obstacle in the direction of motion"};
  return {};
}

net::SafetyConfig SafetyConfigForBase(const sim::DiffDriveParams& base, net::SafetyConfig safety) {
  safety.max_linear = std::min(safety.max_linear, base.max_linear_speed);
  safety.max_angular = std::min(safety.max_angular, base.max_angular_speed);
  safety.base_deceleration = base.max_linear_decel;
  safety.reaction_time += base.command_latency;
  safety.robot_half_width = safety.robot_front = safety.robot_back = base.footprint_radius;
  return safety;
}

experiment::GuardFactory SafetyGuards(const sim::DiffDriveParams& base, const net::SafetyConfig& safety) {
  const net::SafetyConfig config = SafetyConfigForBase(base, safety);
  return [config]() -> std::unique_ptr<experiment::BaseGuard> { return std::make_unique<SafetyGuard>(config); };
}

}  // namespace classmate::cli
