#pragma once
// The simulator (engine/sim) as the daemon's robot: the safety layer's twist
// goes to the simulated base, the simulated sensors go out on the link.

#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "engine/sim/simulator.h"
#include "net/convert.h"
#include "net/robot_backend.h"

namespace classmate::net {

/// The simulated base as the safety layer sees it: top speeds, how hard it
/// really brakes, its command latency and its (disc) footprint.
BaseDescription DescribeBase(const sim::DiffDriveParams& base);
/// The safety layer adapted to a simulated base (SafetyConfigFor(DescribeBase(base))).
SafetyConfig SafetyConfigFor(const sim::DiffDriveParams& base, SafetyConfig safety = {});

class SimBackend : public RobotBackend, private sim::SensorSink {
 public:
  /// @throws std::invalid_argument on a bad simulator configuration.
  SimBackend(const world::World& world, const sim::SimConfig& config, RgbdEncoding encoding = {});

  std::string Describe() const override;
  bool CanMove() const override { return true; }
  void Advance(double dt, const Twist& wheels, std::vector<v1::RobotMessage>* out) override;
  BackendState State() const override { return state_; }

  /// Simulated battery: drains linearly over this many hours of operation.
  double battery_hours = 4.0;

  /// The simulator's ground truth: the robot's true pose at the scan stamped
  /// `stamp` (within a millisecond), one of the last kTruthHistory scans; for
  /// tests and evaluation, never sent on the link. Thread-safe.
  std::optional<Rigid2> TrueMapFromBaseAt(double stamp) const;
  static constexpr std::size_t kTruthHistory = 600;  ///< a minute of scans at 10 Hz

 private:
  void OnState(const WorldState& state) override;
  void OnOdometry(const OdometryReading& odometry) override;
  void OnScan(const LaserScan& scan, const ScanTruth& truth) override;
  void OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) override;

  sim::Simulator sim_;
  RgbdEncoding encoding_;
  std::vector<v1::RobotMessage>* out_ = nullptr;
  BackendState state_;
  bool bumped_ = false;
  std::uint64_t encode_failures_ = 0;
  mutable std::mutex truth_mutex_;
  std::deque<std::pair<double, Rigid2>> scan_truth_;  // (stamp, map_from_base), guarded by truth_mutex_
};

}  // namespace classmate::net
