#pragma once
// The simulator (engine/sim) as the daemon's robot: the safety layer's twist
// goes to the simulated base, the simulated sensors go out on the link. The
// control thread runs physics, odometry and the LiDAR; camera frames are
// rendered on a thread of the backend's own (newest shot first) and handed to
// the daemon's image coder.

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "engine/sim/simulator.h"
#include "net/realtime.h"
#include "net/robot_backend.h"

namespace classmate::net {

/// The simulated base as the safety layer sees it: top speeds, how hard it
/// really brakes, its command latency and its (disc) footprint.
BaseDescription DescribeBase(const sim::DiffDriveParams& base);

class SimBackend : public RobotBackend, private sim::SensorSink {
 public:
  /// @throws std::invalid_argument on a bad simulator configuration.
  SimBackend(const world::World& world, const sim::SimConfig& config);
  ~SimBackend() override;
  SimBackend(const SimBackend&) = delete;
  SimBackend& operator=(const SimBackend&) = delete;

  std::string Describe() const override;
  bool CanMove() const override { return true; }
  void Advance(double dt, const Twist& wheels, BackendOutput* out) override;
  void SetCameraSink(CameraSink* sink) override;
  std::optional<BaseDescription> Base() const override { return DescribeBase(sim_.config().base); }
  BackendState State() const override { return state_; }

  /// Simulated battery: drains linearly over this many hours of operation.
  double battery_hours = 4.0;

  /// The simulator's ground truth: the robot's true pose at the scan stamped
  /// `stamp` (within a millisecond), one of the last kTruthHistory scans; for
  /// tests and evaluation, never sent on the link. Thread-safe.
  std::optional<Rigid2> TrueMapFromBaseAt(double stamp) const;
  static constexpr std::size_t kTruthHistory = 600;  ///< a minute of scans at 10 Hz

  /// Camera shots skipped because the renderer was still busy with an older one.
  std::uint64_t skipped_shots() const;

 private:
  void OnState(const WorldState& state) override;
  void OnOdometry(const OdometryReading& odometry) override;
  void OnScan(const LaserScan& scan, const ScanTruth& truth) override;
  void OnCameraShot(const sim::CameraShot& shot) override;
  void RenderLoop();

  sim::Simulator sim_;
  BackendOutput* out_ = nullptr;
  BackendState state_;
  bool bumped_ = false;
  mutable std::mutex truth_mutex_;
  std::deque<std::pair<double, Rigid2>> scan_truth_;  // (stamp, map_from_base), guarded by truth_mutex_

  // The render thread: the newest shot waits in pending_; frames go to sink_.
  // The control thread takes both locks, the render thread (at a lower
  // priority) holds them for moments: priority inheritance keeps a preempted
  // render thread from holding up a cycle.
  mutable PriorityInheritingMutex render_mutex_;
  std::condition_variable_any render_wake_;
  std::optional<sim::CameraShot> pending_;  // guarded by render_mutex_
  bool render_stop_ = false;                // guarded by render_mutex_
  std::uint64_t skipped_shots_ = 0;         // guarded by render_mutex_
  PriorityInheritingMutex sink_mutex_;      // held while the render thread calls the sink
  CameraSink* sink_ = nullptr;              // guarded by sink_mutex_
  std::thread render_thread_;
};

}  // namespace classmate::net
