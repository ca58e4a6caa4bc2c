#include "test_backend.h"

#include <cmath>

#include "net/convert.h"

namespace classmate::net::testing {

void KinematicBackend::Advance(double dt, const Twist& wheels, BackendOutput* out) {
  std::lock_guard<std::mutex> lock(mutex_);
  time_ += dt;
  wheels_ = wheels;
  ever_moved_ |= wheels.linear != 0.0 || wheels.angular != 0.0;
  pose_.x += wheels.linear * std::cos(pose_.theta) * dt;
  pose_.y += wheels.linear * std::sin(pose_.theta) * dt;
  pose_.theta = NormalizeAngle(pose_.theta + wheels.angular * dt);
  while (time_ >= next_odometry_) {
    next_odometry_ += 1.0 / options_.odometry_rate;
    OdometryReading odometry;
    odometry.stamp = time_;
    odometry.odom_from_base = pose_;
    odometry.linear_velocity = wheels.linear;
    odometry.angular_velocity = wheels.angular;
    out->odometry.push_back(odometry);
  }
  while (options_.wall_x && time_ >= next_scan_) {
    next_scan_ += 1.0 / options_.scan_rate;
    LaserScan scan;
    scan.stamp = time_;
    scan.angle_min = static_cast<float>(-M_PI);
    scan.angle_increment = static_cast<float>(M_PI / 180);
    scan.angle_max = scan.angle_min + 359 * scan.angle_increment;
    scan.range_min = 0.05f;
    scan.range_max = 12.0f;
    for (int i = 0; i < 360; ++i) {
      const double a = pose_.theta + scan.AngleOf(static_cast<std::size_t>(i));
      const double c = std::cos(a);
      const double r = c > 1e-3 ? (*options_.wall_x - pose_.x) / c : -1.0;
      scan.ranges.push_back(r > 0.0 && r < 12.0 ? static_cast<float>(r) : LaserScan::kNoReturn);
    }
    out->scans.push_back({scan, Rigid2()});
  }
  // A camera that hands its frames over at once (the sink only queues them).
  while (options_.camera_rate > 0.0 && sink_ && time_ >= next_frame_) {
    next_frame_ += 1.0 / options_.camera_rate;
    CameraReading reading;
    reading.frame.stamp = time_;
    reading.frame.intrinsics = {64, 48, 60.0, 60.0, 32.0, 24.0};
    reading.frame.rgb.assign(64 * 48 * 3, 128);
    reading.frame.depth.assign(64 * 48, 1000);
    if (sink_->Wanted()) sink_->OnFrame(std::move(reading));
  }
}

void KinematicBackend::SetCameraSink(CameraSink* sink) {
  std::lock_guard<std::mutex> lock(mutex_);
  sink_ = sink;
}

BackendState KinematicBackend::State() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {wheels_.linear, wheels_.angular, 0.8f};
}

bool KinematicBackend::EverMoved() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ever_moved_;
}

Rigid2 KinematicBackend::Pose() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pose_;
}

Twist KinematicBackend::Wheels() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return wheels_;
}

}  // namespace classmate::net::testing

#include <boost/asio/post.hpp>

#include <future>

namespace classmate::net::testing {

bool WaitFor(const std::function<bool()>& pred, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

TestRobot::TestRobot(RobotBackend& backend, std::uint16_t port, std::function<void(ServerConfig&)> adjust) {
  ServerConfig config;
  config.bind_address = "127.0.0.1";
  config.port = port;
  config.pairing_key = kTestKey;
  config.robot_name = "test robot";
  config.log = [this](const std::string& line) {
    std::lock_guard<std::mutex> lock(log_mutex_);
    logs_.push_back(line);
  };
  if (adjust) adjust(config);
  server_ = std::make_unique<RobotServer>(io_, config, backend);
  server_->Start();
  port_ = server_->port();
  thread_ = std::thread([this] { io_.run(); });
}

TestRobot::~TestRobot() {
  std::promise<void> stopped;
  boost::asio::post(io_, [&] {
    server_->Stop();
    stopped.set_value();
  });
  stopped.get_future().wait();
  io_.stop();
  thread_.join();
  server_.reset();
}

std::vector<std::string> TestRobot::Logs() const {
  std::lock_guard<std::mutex> lock(log_mutex_);
  return logs_;
}

bool TestRobot::LogContains(const std::string& text) const {
  for (const auto& line : Logs()) {
    if (line.find(text) != std::string::npos) return true;
  }
  return false;
}

void Inbox::Attach(RobotClient& client) {
  client.SetMessageHandler([this](const v1::RobotMessage& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    counts_[m.msg_case()]++;
    if (m.has_error()) errors_.push_back(m.error());
    if (m.has_status()) status_ = m.status();
    if (m.has_lease()) lease_ = m.lease();
  });
}

int Inbox::Count(v1::RobotMessage::MsgCase kind) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = counts_.find(kind);
  return it == counts_.end() ? 0 : it->second;
}

bool Inbox::HasError(v1::ErrorCode code) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& e : errors_) {
    if (e.code() == code) return true;
  }
  return false;
}

std::optional<v1::RobotStatus> Inbox::LastStatus() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

std::optional<v1::LeaseState> Inbox::LastLease() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lease_;
}

ClientConfig TestClientConfig(std::uint16_t port, const std::string& name, bool acquire_lease) {
  ClientConfig config;
  config.host = "127.0.0.1";
  config.port = port;
  config.pairing_key = kTestKey;
  config.name = name;
  config.acquire_lease = acquire_lease;
  config.reconnect_initial = 0.05;
  config.reconnect_max = 0.5;
  return config;
}

}  // namespace classmate::net::testing
