#include "net/sim_backend.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace classmate::net {

BaseDescription DescribeBase(const sim::DiffDriveParams& base) {
  BaseDescription d;
  d.footprint = DiscFootprint(base.footprint_radius);
  d.max_linear_speed = base.max_linear_speed;
  d.max_angular_speed = base.max_angular_speed;
  d.max_linear_decel = base.max_linear_decel;
  d.command_latency = base.command_latency;
  return d;
}

SafetyConfig SafetyConfigFor(const sim::DiffDriveParams& base, SafetyConfig safety) {
  return SafetyConfigFor(DescribeBase(base), std::move(safety));
}

SimBackend::SimBackend(const world::World& world, const sim::SimConfig& config, RgbdEncoding encoding)
    : sim_(world, config), encoding_(encoding) {}

std::string SimBackend::Describe() const {
  return "simulated robot in world '" + sim_.world().name + "' (seed " + std::to_string(sim_.config().seed) + ")";
}

void SimBackend::Advance(double dt, const Twist& wheels, std::vector<v1::RobotMessage>* out) {
  sim_.SetVelocityCommand(wheels.linear, wheels.angular);
  out_ = out;
  sim_.Advance(dt, this);
  out_ = nullptr;
  state_.battery_fraction =
      static_cast<float>(std::clamp(1.0 - sim_.now() / (battery_hours * 3600.0), 0.0, 1.0));
}

void SimBackend::OnState(const WorldState& state) {
  if (state.bumped && !bumped_) {
    v1::RobotMessage m;
    auto* e = m.mutable_event();
    e->set_stamp(state.stamp);
    e->set_severity(v1::Event::CRITICAL);
    e->set_code("collision");
    e->set_text("the base touched an obstacle");
    out_->push_back(std::move(m));
  }
  bumped_ = state.bumped;
}

void SimBackend::OnOdometry(const OdometryReading& odometry) {
  // Measured velocity is what the wheels report, not the simulator's truth.
  state_.linear_velocity = odometry.linear_velocity;
  state_.angular_velocity = odometry.angular_velocity;
  *out_->emplace_back().mutable_odometry() = ToProto(odometry);
}

void SimBackend::OnScan(const LaserScan& scan, const ScanTruth& truth) {
  {
    std::lock_guard<std::mutex> lock(truth_mutex_);
    scan_truth_.emplace_back(scan.stamp, truth.map_from_base);
    if (scan_truth_.size() > kTruthHistory) scan_truth_.pop_front();
  }
  *out_->emplace_back().mutable_scan() = ToProto(scan, sim_.config().base_from_laser);
}

void SimBackend::OnRgbd(const RgbdFrame& frame, const FrameTruth& /*truth*/) {
  auto encoded = EncodeRgbd(frame, sim_.LidarFromCamera(), encoding_);
  if (!encoded) {
    ++encode_failures_;
    return;
  }
  *out_->emplace_back().mutable_rgbd() = std::move(*encoded);
}

std::optional<Rigid2> SimBackend::TrueMapFromBaseAt(double stamp) const {
  std::lock_guard<std::mutex> lock(truth_mutex_);
  for (auto it = scan_truth_.rbegin(); it != scan_truth_.rend(); ++it) {
    if (std::abs(it->first - stamp) < 1e-3) return it->second;
  }
  return std::nullopt;
}

}  // namespace classmate::net
