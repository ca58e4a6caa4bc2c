#pragma once
// The simulated robot in its world: the base, the wheel odometry, the LiDAR,
// the RGB-D camera and the children, stepped deterministically in simulated
// time. Physics runs at a fixed rate; each sensor fires at its own rate and
// samples the state at its exact stamp. Every reading comes with ground
// truth, and a WorldState (robot and agents) is reported at every sensor
// stamp before the readings of that stamp.
//
// A Simulator is not thread-safe: drive it from one thread.
// Use in-process (classmate sim, tests) or from a daemon in real time:
//   Simulator sim(world, config);
//   sim.SetVelocityCommand(0.3, 0.0);     // any time
//   sim.AdvanceTo(wall_clock_now, &sink); // sink receives the readings

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/common/ground_truth.h"
#include "engine/common/sensor_data.h"
#include "engine/sim/children.h"
#include "engine/sim/clearance_map.h"
#include "engine/sim/diff_drive.h"
#include "engine/sim/lidar.h"
#include "engine/sim/odometry_model.h"
#include "engine/sim/rgbd_camera.h"
#include "engine/sim/solid_distance.h"
#include "engine/world/world.h"

namespace classmate::sim {

struct SimConfig {
  std::uint64_t seed = 1;
  double physics_rate_hz = 200.0;
  DiffDriveParams base;
  OdometryNoise odometry;
  double odometry_rate_hz = 50.0;
  LidarProfile lidar = LidarProfile::RplidarA1();
  bool lidar_enabled = true;
  Rigid2 base_from_laser;          ///< laser position on the base (plane)
  double lidar_height = 0.2;       ///< m above the floor
  CameraProfile camera = CameraProfile::RealsenseD455();
  bool camera_enabled = true;
  CameraMount camera_mount;        ///< lidar_from_camera (seed 001: delta, epsilon)
  /// False: AdvanceTo() renders each camera frame itself (OnRgbd). True: it
  /// only hands the sink what to render (OnCameraShot) and RenderShot()
  /// renders it, on another thread if the caller likes (a real-time daemon
  /// keeps its control loop free of rendering).
  bool defer_camera = false;
};

/// What the camera sees at one stamp: enough to render the frame later.
struct CameraShot {
  double stamp = 0.0;
  Eigen::Isometry3d map_from_camera = Eigen::Isometry3d::Identity();
  std::vector<ChildBody> children;
  Rigid2 map_from_base;  ///< ground truth, copied into the frame's truth
};

/// Receives the simulator's output. Calls come in stamp order; for one stamp
/// OnState comes first.
/// The camera's optical frame on the base, z up from the floor: the LiDAR's
/// planar mounting lifted to its height, times the camera's on the LiDAR.
Eigen::Isometry3d BaseFromCamera(const SimConfig& config);

class SensorSink {
 public:
  virtual ~SensorSink() = default;
  virtual void OnState(const WorldState& state) { (void)state; }
  virtual void OnOdometry(const OdometryReading& odom) { (void)odom; }
  virtual void OnScan(const LaserScan& scan, const ScanTruth& truth) { (void)scan; (void)truth; }
  virtual void OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) { (void)frame; (void)truth; }
  /// With SimConfig::defer_camera, instead of OnRgbd.
  virtual void OnCameraShot(const CameraShot& shot) { (void)shot; }
};

class Simulator {
 public:
  /// The world is copied. Throws std::invalid_argument on a bad configuration.
  Simulator(const world::World& world, const SimConfig& config);
  ~Simulator();

  /// Velocity command (base_link, m/s and rad/s) issued now; it takes effect
  /// after the base's command latency.
  void SetVelocityCommand(double linear, double angular);
  /// Someone picks the robot up and sets it down at `map_from_base` (the
  /// kidnapped robot): the wheels do not see it, nor does the odometry.
  void Carry(const Rigid2& map_from_base) { base_->Place(map_from_base); }
  /// Runs physics and sensors up to time t (seconds since start).
  void AdvanceTo(double t, SensorSink* sink);
  void Advance(double dt, SensorSink* sink) { AdvanceTo(now() + dt, sink); }
  /// Renders a deferred shot (SimConfig::defer_camera). Shots render in the
  /// order given (the camera's noise stream follows them). May run on one
  /// other thread at a time, concurrently with AdvanceTo: it touches only the
  /// camera and the world, which AdvanceTo does not change. Without a camera
  /// it does nothing and returns false.
  bool RenderShot(const CameraShot& shot, RgbdFrame* frame, FrameTruth* truth);

  double now() const { return static_cast<double>(now_ns_) * 1e-9; }
  /// Ground truth at the current time.
  WorldState State() const;
  const world::World& world() const { return world_; }
  const SimConfig& config() const { return config_; }
  const ClearanceMap& clearance() const { return *clearance_; }
  const DiffDrive& base() const { return *base_; }
  const Children& children() const { return *children_; }
  /// lidar_from_camera, as configured.
  Eigen::Isometry3d LidarFromCamera() const { return config_.camera_mount.LidarFromCamera(); }

 private:
  void PhysicsStep();
  WorldState StateAt(std::int64_t t_ns) const;
  void EmitSensors(std::int64_t t_ns, SensorSink* sink);

  world::World world_;
  SimConfig config_;
  std::unique_ptr<ClearanceMap> clearance_;
  std::unique_ptr<SolidDistance> solids_;  ///< exact, for the bumper
  std::unique_ptr<DiffDrive> base_;
  std::unique_ptr<WheelOdometry> odometry_;
  std::unique_ptr<Children> children_;
  std::unique_ptr<Lidar> lidar_;
  std::unique_ptr<RgbdCamera> camera_;

  std::int64_t now_ns_ = 0;        // time of the last emitted event / AdvanceTo
  std::int64_t physics_ns_ = 0;    // time the physics state describes
  std::int64_t physics_period_ns_;
  // Sensor k fires at round(k * 1e9 / rate) ns: no drift from rounded periods.
  struct Schedule {
    double rate_hz = 1.0;
    std::int64_t count = 0;  // readings emitted so far
    std::int64_t next_ns = 0;
    void Advance() { next_ns = static_cast<std::int64_t>(std::llround(static_cast<double>(++count) * 1e9 / rate_hz)); }
  };
  Schedule odom_schedule_, scan_schedule_, frame_schedule_;

  // Scratch buffers reused between readings.
  LaserScan scan_;
  ScanTruth scan_truth_;
  RgbdFrame frame_;
  FrameTruth frame_truth_;
};

}  // namespace classmate::sim
