#include "cli/safety_guard.h"

#include <memory>

namespace classmate::cli {

experiment::RobotStop SafetyGuard::Stop() const {
  using Kind = experiment::RobotStop::Kind;
  if (safety_.estop_latched()) return {Kind::kEstop, "e-stop: " + safety_.estop_reason()};
  if (safety_.protective_stop()) return {Kind::kProtective, "protective stop: obstacle in the direction of motion"};
  return {};
}

experiment::GuardFactory SafetyGuards(const net::BaseDescription& base, const net::SafetyConfig& policy) {
  const net::SafetyConfig config = net::SafetyConfigFor(base, policy);
  return [config]() -> std::unique_ptr<experiment::BaseGuard> { return std::make_unique<SafetyGuard>(config); };
}

}  // namespace classmate::cli
