#include "engine/nav/nav_runtime.h"

#include <chrono>

namespace classmate::nav {

NavRuntime::NavRuntime(NavigatorConfig config, SendCommand send, PublishStatus publish, NavRuntimeOptions options)
    : options_(options),
      laser_height_(config.costmap.depth.laser_height),
      send_(std::move(send)), publish_(std::move(publish)), navigator_(std::move(config)) {
  if (options_.start_thread) thread_ = std::thread([this] { Loop(); });
}

NavRuntime::~NavRuntime() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    if (navigator_.status().active()) navigator_.Cancel();
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (!sent_stop_ && send_) send_({});
}

void NavRuntime::SetMap(std::shared_ptr<const OccupancyGrid> map, const Rigid2& map_from_odom) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_map_ = std::move(map);
  map_from_odom_ = map_from_odom;
}

void NavRuntime::SetMapFromOdom(const Rigid2& map_from_odom) {
  std::lock_guard<std::mutex> lock(mutex_);
  map_from_odom_ = map_from_odom;
}

void NavRuntime::SetZones(const ZoneSet& zones) {
  std::lock_guard<std::mutex> lock(mutex_);
  navigator_.SetZones(zones);
}

void NavRuntime::AddOdometry(const OdometryReading& reading) {
  std::lock_guard<std::mutex> lock(mutex_);
  odometry_ = reading;
}

void NavRuntime::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Scans wait for the control thread, which places them with the pose it
  // has; at most a few are kept (the newest matter).
  if (pending_scans_.size() >= 4) pending_scans_.erase(pending_scans_.begin());
  pending_scans_.emplace_back(scan, base_from_laser);
  base_from_laser_ = base_from_laser;
}

void NavRuntime::AddDepth(std::shared_ptr<const RgbdFrame> frame, const Eigen::Isometry3d& laser_from_camera) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_depth_ = std::move(frame);
  laser_from_camera_ = laser_from_camera;
}

void NavRuntime::SetRecognised(const std::vector<RecognisedObstacle>& recognised) {
  std::lock_guard<std::mutex> lock(mutex_);
  navigator_.SetRecognised(recognised);
}

void NavRuntime::SetLinkUp(bool up) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (up == link_up_) return;
  link_up_ = up;
  link_lost_at_ = -1.0;  // the control thread stamps the loss on its clock
}

std::optional<Rigid2> NavRuntime::PoseLocked() const {
  if (!odometry_) return std::nullopt;
  return map_from_odom_ * odometry_->odom_from_base;
}

MissionStatus NavRuntime::Start(const Mission& mission) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_map_) {
    navigator_.SetMap(*pending_map_);
    pending_map_.reset();
  }
  const std::optional<Rigid2> pose = PoseLocked();
  MissionStatus status;
  if (!pose) {
    status.outcome = Outcome::kUnreachable;
    status.reason = "the robot's pose is not known yet (no odometry)";
    return status;
  }
  status = navigator_.Start(mission, *pose);
  PublishLocked();
  return status;
}

void NavRuntime::Cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  navigator_.Cancel();
  PublishLocked();
}

void NavRuntime::OnRobotStopped(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  navigator_.OnRobotStopped(why);
  PublishLocked();
}

MissionStatus NavRuntime::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return navigator_.status();
}

std::vector<DepthMark> NavRuntime::CameraObstacles() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return navigator_.costmap().depth().Marks();
}

std::vector<TrackedObstacle> NavRuntime::Obstacles() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return navigator_.obstacles();
}

void NavRuntime::PublishLocked() {
  if (publish_) publish_(navigator_.status());
}

void NavRuntime::StepOnce(double now) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (pending_map_) {
    navigator_.SetMap(*pending_map_);
    pending_map_.reset();
  }
  const std::optional<Rigid2> pose = PoseLocked();
  if (pose) {
    for (const auto& [scan, base_from_laser] : pending_scans_) navigator_.AddScan(scan.stamp, *pose * base_from_laser, scan);
  }
  pending_scans_.clear();
  if (pose && pending_depth_) {
    const Rigid2 map_from_laser = *pose * base_from_laser_;
    Eigen::Isometry3d lifted = Eigen::Isometry3d::Identity();
    lifted.translation() = Eigen::Vector3d(map_from_laser.x, map_from_laser.y, laser_height_);
    lifted.linear() = Eigen::AngleAxisd(map_from_laser.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    navigator_.AddDepth(pending_depth_->stamp, lifted * laser_from_camera_, *pending_depth_);
  }
  pending_depth_.reset();
  const Outcome before = navigator_.status().outcome;
  Velocity2 command;
  bool send = false;
  if (!link_up_ && link_lost_at_ < 0.0) link_lost_at_ = now;
  if (pose && navigator_.status().active()) {
    if (!link_up_) {
      if (now - link_lost_at_ > options_.link_grace) navigator_.OnRobotStopped("link lost");
    } else {
      command = navigator_.Step(now, *pose, {odometry_->linear_velocity, odometry_->angular_velocity});
      send = true;
    }
  }
  // One zero command when a mission ends, then silence (the lease's
  // watchdog does the rest).
  if (!send && !sent_stop_ && link_up_) send = true;
  const bool active = navigator_.status().active();
  const bool changed = navigator_.status().outcome != before;
  if (changed || now - last_publish_ >= 0.5) {
    last_publish_ = now;
    PublishLocked();
  }
  if (send) sent_stop_ = !active && command.linear == 0.0 && command.angular == 0.0;
  lock.unlock();
  if (send && send_) send_(command);
}

void NavRuntime::Loop() {
  // The navigator's timers run on this thread's monotonic clock.
  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / options_.control_rate_hz);
  auto next = start;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (wake_.wait_until(lock, next, [this] { return stop_; })) return;
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    StepOnce(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

}  // namespace classmate::nav
