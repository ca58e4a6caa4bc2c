#include "net/sim_backend.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/common/thread_util.h"

namespace classmate::net {
namespace {

sim::SimConfig Deferred(sim::SimConfig config) {
  config.defer_camera = true;  // rendering stays off the control thread
  return config;
}

}  // namespace

BaseDescription DescribeBase(const sim::DiffDriveParams& base) {
  BaseDescription d;
  d.footprint = DiscFootprint(base.footprint_radius);
  d.max_linear_speed = base.max_linear_speed;
  d.max_angular_speed = base.max_angular_speed;
  d.max_linear_decel = base.max_linear_decel;
  d.command_latency = base.command_latency;
  return d;
}

SimBackend::SimBackend(const world::World& world, const sim::SimConfig& config)
    : sim_(world, Deferred(config)) {
  if (config.camera_enabled) render_thread_ = std::thread([this] { RenderLoop(); });
}

SimBackend::~SimBackend() {
  {
    std::lock_guard<PriorityInheritingMutex> lock(render_mutex_);
    render_stop_ = true;
  }
  render_wake_.notify_all();
  if (render_thread_.joinable()) render_thread_.join();
}

std::string SimBackend::Describe() const {
  return "simulated robot in world '" + sim_.world().name + "' (seed " + std::to_string(sim_.config().seed) + ")";
}

void SimBackend::Advance(double dt, const Twist& wheels, BackendOutput* out) {
  sim_.SetVelocityCommand(wheels.linear, wheels.angular);
  out_ = out;
  sim_.Advance(dt, this);
  out_ = nullptr;
  state_.battery_fraction =
      static_cast<float>(std::clamp(1.0 - sim_.now() / (battery_hours * 3600.0), 0.0, 1.0));
}

void SimBackend::SetCameraSink(CameraSink* sink) {
  std::lock_guard<PriorityInheritingMutex> lock(sink_mutex_);
  sink_ = sink;
}

void SimBackend::OnState(const WorldState& state) {
  if (state.bumped && !bumped_) {
    out_->events.push_back({state.stamp, EventSeverity::kCritical, "collision", "the base touched an obstacle"});
  }
  bumped_ = state.bumped;
}

void SimBackend::OnOdometry(const OdometryReading& odometry) {
  // Measured velocity is what the wheels report, not the simulator's truth.
  state_.linear_velocity = odometry.linear_velocity;
  state_.angular_velocity = odometry.angular_velocity;
  out_->odometry.push_back(odometry);
}

void SimBackend::OnScan(const LaserScan& scan, const ScanTruth& truth) {
  {
    std::lock_guard<std::mutex> lock(truth_mutex_);
    scan_truth_.emplace_back(scan.stamp, truth.map_from_base);
    if (scan_truth_.size() > kTruthHistory) scan_truth_.pop_front();
  }
  out_->scans.push_back({scan, sim_.config().base_from_laser});
}

void SimBackend::OnCameraShot(const sim::CameraShot& shot) {
  {
    std::lock_guard<PriorityInheritingMutex> lock(sink_mutex_);
    if (!sink_ || !sink_->Wanted()) return;  // nobody watches: nothing to render
  }
  {
    std::lock_guard<PriorityInheritingMutex> lock(render_mutex_);
    if (pending_) ++skipped_shots_;
    pending_ = shot;
  }
  render_wake_.notify_one();
}

void SimBackend::RenderLoop() {
  NameCurrentThread("sim-camera");
  LowerCurrentThreadPriority(5);  // images are best effort; control goes first
  RgbdFrame frame;
  FrameTruth truth;
  for (;;) {
    sim::CameraShot shot;
    {
      std::unique_lock<PriorityInheritingMutex> lock(render_mutex_);
      render_wake_.wait(lock, [this] { return render_stop_ || pending_.has_value(); });
      if (render_stop_) return;
      shot = std::move(*pending_);
      pending_.reset();
    }
    if (!sim_.RenderShot(shot, &frame, &truth)) continue;
    CameraReading reading{frame, sim_.LidarFromCamera()};  // the copy outside the lock
    std::lock_guard<PriorityInheritingMutex> lock(sink_mutex_);
    if (sink_) sink_->OnFrame(std::move(reading));
  }
}

std::uint64_t SimBackend::skipped_shots() const {
  std::lock_guard<PriorityInheritingMutex> lock(render_mutex_);
  return skipped_shots_;
}

std::optional<Rigid2> SimBackend::TrueMapFromBaseAt(double stamp) const {
  std::lock_guard<std::mutex> lock(truth_mutex_);
  for (auto it = scan_truth_.rbegin(); it != scan_truth_.rend(); ++it) {
    if (std::abs(it->first - stamp) < 1e-3) return it->second;
  }
  return std::nullopt;
}

}  // namespace classmate::net
