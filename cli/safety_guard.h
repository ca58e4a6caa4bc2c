#pragma once
// The robot's safety layer (net/safety.h) as the experiments' BaseGuard:
// every navigator command becomes a sequence-numbered, expiring velocity
// command, as on the link; the robot's LiDAR feeds the protective stop; the
// wheels get what the layer lets through. classmate_safety is plain C++ (no
// sockets), so the command-line tool may use it.

#include <cstdint>
#include <string>

#include "engine/experiment/base_guard.h"
#include "net/safety.h"
#include "net/safety_config.h"

namespace classmate::cli {

class SafetyGuard : public experiment::BaseGuard {
 public:
  /// `ttl`: each command's time to live (the console sends 0.15 s).
  explicit SafetyGuard(const net::SafetyConfig& config, double ttl = 0.15) : safety_(config), ttl_(ttl) {}
  void OnCommand(double now, const nav::Velocity2& command) override {
    safety_.OnCommand(now, ++sequence_, command.linear, command.angular, ttl_);
  }
  void OnScan(double now, const LaserScan& scan, const Rigid2& base_from_laser) override {
    safety_.OnScan(now, scan, base_from_laser);
  }
  nav::Velocity2 Update(double now, double dt) override {
    const net::Twist t = safety_.Update(now, dt);
    return {t.linear, t.angular};
  }
  experiment::RobotStop Stop() const override;
  const net::SafetyLayer& layer() const { return safety_; }

 private:
  net::SafetyLayer safety_;
  double ttl_;
  std::uint64_t sequence_ = 0;
};

/// A factory of SafetyGuards for `base`, configured as the robot daemon
/// configures its safety layer: net::SafetyConfigFor(base, policy), the one
/// factory (net/safety_config.h). For the simulated base,
/// net::DescribeBase(sim base) (net/sim_base.h) describes it as the daemon's
/// SimBackend does.
experiment::GuardFactory SafetyGuards(const net::BaseDescription& base, const net::SafetyConfig& policy = {});

}  // namespace classmate::cli
