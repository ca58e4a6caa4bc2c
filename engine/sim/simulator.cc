#include "engine/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace classmate::sim {
namespace {

std::int64_t PeriodNs(double rate_hz, const char* what) {
  if (!(rate_hz > 0.0) || rate_hz > 10000.0) {
    throw std::invalid_argument(std::string(what) + " rate must be in (0, 10000] Hz");
  }
  return static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
}

// Sub-streams of the seed, one per consumer.
enum Stream : std::uint64_t { kOdometry = 1, kLidar = 2, kCamera = 3, kChildren = 4 };

}  // namespace

Simulator::Simulator(const world::World& world, const SimConfig& config)
    : world_(world), config_(config) {
  physics_period_ns_ = PeriodNs(config.physics_rate_hz, "physics");
  PeriodNs(config.odometry_rate_hz, "odometry");  // validates the rates
  PeriodNs(config.lidar.rate_hz, "lidar");
  PeriodNs(config.camera.rate_hz, "camera");
  odom_schedule_.rate_hz = config.odometry_rate_hz;
  scan_schedule_.rate_hz = config.lidar.rate_hz;
  frame_schedule_.rate_hz = config.camera.rate_hz;
  if (config.lidar.beams < 3 || config.lidar.beams > 100000) throw std::invalid_argument("lidar beams out of range");
  if (!(config.lidar.range_min > 0.0) || !(config.lidar.range_max > config.lidar.range_min)) {
    throw std::invalid_argument("lidar range_min must be positive and below range_max");
  }
  if (config.camera.width < 8 || config.camera.height < 8 || config.camera.width > 4096 ||
      config.camera.height > 4096) {
    throw std::invalid_argument("camera resolution out of range");
  }
  if (world.objects.size() >= 0xFFFF) {
    throw std::invalid_argument("too many objects for 16-bit ground-truth ids");
  }
  if (!(config.base.wheel_radius > 0.0) || !(config.base.wheelbase > 0.0)) {
    throw std::invalid_argument("wheel radius and wheelbase must be positive");
  }

  const Random root(config.seed);
  // Obstacles for the base: everything between 4 cm and the body height.
  clearance_ = std::make_unique<ClearanceMap>(world_, 0.05, 0.04, config.base.body_height);
  solids_ = std::make_unique<SolidDistance>(world_, 0.04, config.base.body_height);
  base_ = std::make_unique<DiffDrive>(config.base, world_.robot_start);
  odometry_ = std::make_unique<WheelOdometry>(config.base.wheel_radius, config.base.wheelbase,
                                              config.odometry, root.Fork(kOdometry));
  children_ = std::make_unique<Children>(world_, *clearance_, root.Fork(kChildren));
  if (config.lidar_enabled) {
    lidar_ = std::make_unique<Lidar>(world_, config.lidar, config.lidar_height, root.Fork(kLidar));
  }
  if (config.camera_enabled) {
    camera_ = std::make_unique<RgbdCamera>(world_, config.camera, root.Fork(kCamera));
  }
}

Simulator::~Simulator() = default;

Eigen::Isometry3d BaseFromCamera(const SimConfig& config) {
  Eigen::Isometry3d base_from_laser = Eigen::Isometry3d::Identity();
  base_from_laser.translation() =
      Eigen::Vector3d(config.base_from_laser.x, config.base_from_laser.y, config.lidar_height);
  base_from_laser.linear() =
      Eigen::AngleAxisd(config.base_from_laser.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return base_from_laser * config.camera_mount.LidarFromCamera();
}

void Simulator::SetVelocityCommand(double linear, double angular) {
  base_->SetCommand(now(), linear, angular);
}

void Simulator::PhysicsStep() {
  const double t = static_cast<double>(physics_ns_) * 1e-9;
  const double dt = static_cast<double>(physics_period_ns_) * 1e-9;
  const double radius = config_.base.footprint_radius;
  const auto& agents = children_->agents();
  const auto& specs = children_->specs();
  // The bumper: touching a solid blocks the move, unless it leads away from
  // it (a robot placed too close to a wall can still drive off). Exact
  // geometry; the clearance grid (its solids up to a cell too large) only
  // rules out what is far.
  const double search = radius + 0.05;
  const Eigen::Vector2d here = base_->state().map_from_base.translation();
  double clearance_here = -1.0;  // computed when needed
  base_->Step(t, dt, [&](const Rigid2& pose) {
    if (clearance_->Clearance(pose.translation()) < radius + 2.0 * clearance_->resolution()) {
      const double clearance_next = solids_->Distance(pose.translation(), search);
      if (clearance_next < radius) {
        if (clearance_here < 0.0) clearance_here = solids_->Distance(here, search);
        if (clearance_next < clearance_here) return true;
      }
    }
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const double d = (agents[i].position - pose.translation()).norm();
      // Only a move that brings the robot closer to an overlapping child is blocked.
      if (d < radius + specs[i].radius &&
          d < (agents[i].position - base_->state().map_from_base.translation()).norm()) {
        return true;
      }
    }
    return false;
  });
  children_->Step(dt, base_->state().map_from_base, radius);
  physics_ns_ += physics_period_ns_;
}

WorldState Simulator::StateAt(std::int64_t t_ns) const {
  // The physics state is at physics_ns_ <= t_ns; extrapolate the last
  // velocities over the remainder so that stamps need not be on physics ticks.
  const double dt = static_cast<double>(t_ns - physics_ns_) * 1e-9;
  const BaseState& b = base_->state();
  WorldState s;
  s.stamp = static_cast<double>(t_ns) * 1e-9;
  s.map_from_base = IntegrateArc(b.map_from_base, b.linear_velocity, b.angular_velocity, dt);
  s.linear_velocity = b.linear_velocity;
  s.angular_velocity = b.angular_velocity;
  s.bumped = b.bumped;
  const auto& agents = children_->agents();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    AgentTruth a;
    a.object_id = agents[i].object_id;
    const Eigen::Vector2d p = agents[i].position + dt * agents[i].velocity;
    a.map_from_agent = Rigid2(p.x(), p.y(), agents[i].heading);
    a.velocity = agents[i].velocity;
    a.radius = children_->specs()[i].radius;
    a.height = children_->specs()[i].height;
    s.agents.push_back(a);
  }
  return s;
}

void Simulator::EmitSensors(std::int64_t t_ns, SensorSink* sink) {
  const bool odom = t_ns == odom_schedule_.next_ns;
  const bool scan = lidar_ && t_ns == scan_schedule_.next_ns;
  const bool frame = camera_ && t_ns == frame_schedule_.next_ns;
  if (!odom && !scan && !frame) return;
  const WorldState state = StateAt(t_ns);
  if (sink) sink->OnState(state);
  const double stamp = state.stamp;
  const double dt = static_cast<double>(t_ns - physics_ns_) * 1e-9;

  if (odom) {
    odom_schedule_.Advance();
    const BaseState& b = base_->state();
    // Encoders between physics ticks: the wheels keep their current speeds.
    const OdometryReading reading =
        odometry_->Update(stamp, b.left_wheel_angle + dt * b.left_wheel_speed,
                          b.right_wheel_angle + dt * b.right_wheel_speed);
    if (sink) sink->OnOdometry(reading);
  }
  std::vector<MovingDisc> discs;
  std::vector<ChildBody> bodies;
  for (std::size_t i = 0; i < state.agents.size(); ++i) {
    const AgentTruth& a = state.agents[i];
    if (a.height >= config_.lidar_height) discs.push_back({a.map_from_agent.translation(), a.radius, a.object_id});
    bodies.push_back({a.map_from_agent.translation(), a.radius, a.height, children_->specs()[i].color, a.object_id});
  }
  const Rigid2 map_from_laser = state.map_from_base * config_.base_from_laser;
  if (scan) {
    scan_schedule_.Advance();
    lidar_->Scan(stamp, map_from_laser, discs, &scan_, &scan_truth_);
    scan_truth_.map_from_base = state.map_from_base;
    if (sink) sink->OnScan(scan_, scan_truth_);
  }
  if (frame) {
    frame_schedule_.Advance();
    Eigen::Isometry3d map_from_laser3 = Eigen::Isometry3d::Identity();
    map_from_laser3.linear() = Eigen::AngleAxisd(map_from_laser.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    map_from_laser3.translation() = Eigen::Vector3d(map_from_laser.x, map_from_laser.y, config_.lidar_height);
    CameraShot shot{stamp, map_from_laser3 * LidarFromCamera(), std::move(bodies), state.map_from_base};
    if (config_.defer_camera) {
      if (sink) sink->OnCameraShot(shot);
    } else {
      RenderShot(shot, &frame_, &frame_truth_);
      if (sink) sink->OnRgbd(frame_, frame_truth_);
    }
  }
}

bool Simulator::RenderShot(const CameraShot& shot, RgbdFrame* frame, FrameTruth* truth) {
  if (!camera_) return false;
  camera_->Render(shot.stamp, shot.map_from_camera, shot.children, frame, truth);
  truth->map_from_base = shot.map_from_base;
  return true;
}

void Simulator::AdvanceTo(double t, SensorSink* sink) {
  const auto end_ns = static_cast<std::int64_t>(std::llround(t * 1e9));
  while (true) {
    std::int64_t next_sensor = odom_schedule_.next_ns;
    if (lidar_) next_sensor = std::min(next_sensor, scan_schedule_.next_ns);
    if (camera_) next_sensor = std::min(next_sensor, frame_schedule_.next_ns);
    // Physics first up to the next sensor stamp (or the end), then the sensors.
    const std::int64_t until = std::min(next_sensor, end_ns);
    while (physics_ns_ + physics_period_ns_ <= until) PhysicsStep();
    if (next_sensor > end_ns) break;
    EmitSensors(next_sensor, sink);
    now_ns_ = next_sensor;
  }
  now_ns_ = std::max(now_ns_, end_ns);
}

WorldState Simulator::State() const { return StateAt(std::max(now_ns_, physics_ns_)); }

}  // namespace classmate::sim
