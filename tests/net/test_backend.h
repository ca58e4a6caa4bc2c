#pragma once
// A kinematic test robot for the link tests: a unicycle that integrates the
// wheel twist exactly, odometry at 50 Hz, and (optionally) a LiDAR that sees
// one wall across the x axis. Readable from the test thread.

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "net/robot_backend.h"

namespace classmate::net::testing {

class KinematicBackend : public RobotBackend {
 public:
  struct Options {
    double odometry_rate = 50.0;
    double scan_rate = 10.0;
    std::optional<double> wall_x;  ///< world x of a wall perpendicular to x; none: no scans
    double camera_rate = 0.0;      ///< Hz of 64x48 camera frames handed to the camera sink; 0: none
    std::optional<BaseDescription> base;  ///< what Base() says; none: SafetyConfig's defaults
  };
  explicit KinematicBackend(Options options) : options_(options) {}
  KinematicBackend() : KinematicBackend(Options{}) {}

  std::string Describe() const override { return "kinematic test robot"; }
  bool CanMove() const override { return true; }
  void Advance(double dt, const Twist& wheels, BackendOutput* out) override;
  BackendState State() const override;
  void SetCameraSink(CameraSink* sink) override;
  std::optional<BaseDescription> Base() const override { return options_.base; }

  bool EverMoved() const;
  Rigid2 Pose() const;
  Twist Wheels() const;

 private:
  Options options_;
  mutable std::mutex mutex_;
  double time_ = 0.0, next_odometry_ = 0.0, next_scan_ = 0.0, next_frame_ = 0.0;
  CameraSink* sink_ = nullptr;  // guarded by mutex_
  Rigid2 pose_;
  Twist wheels_;
  bool ever_moved_ = false;
};

}  // namespace classmate::net::testing

#include <boost/asio/io_context.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "net/client.h"
#include "net/server.h"

namespace classmate::net::testing {

inline const std::string kTestKey = "test pairing key, 32 bytes long";

/// Polls `pred` every 5 ms until it holds or `timeout_s` passed.
bool WaitFor(const std::function<bool()>& pred, double timeout_s);

/// A RobotServer on its own io thread, on 127.0.0.1 and an ephemeral port.
class TestRobot {
 public:
  explicit TestRobot(RobotBackend& backend, std::uint16_t port = 0,
                     std::function<void(ServerConfig&)> adjust = nullptr);
  ~TestRobot();
  std::uint16_t port() const { return port_; }
  ServerSnapshot Snapshot() const { return server_->Snapshot(); }
  std::vector<std::string> Logs() const;
  bool LogContains(const std::string& text) const;

 private:
  boost::asio::io_context io_;
  std::unique_ptr<RobotServer> server_;
  std::thread thread_;
  std::uint16_t port_ = 0;
  mutable std::mutex log_mutex_;
  std::vector<std::string> logs_;
};

/// Collects what a RobotClient receives.
class Inbox {
 public:
  void Attach(RobotClient& client);
  int Count(v1::RobotMessage::MsgCase kind) const;
  bool HasError(v1::ErrorCode code) const;
  std::optional<v1::RobotStatus> LastStatus() const;
  std::optional<v1::LeaseState> LastLease() const;

 private:
  mutable std::mutex mutex_;
  std::map<int, int> counts_;
  std::vector<v1::Error> errors_;
  std::optional<v1::RobotStatus> status_;
  std::optional<v1::LeaseState> lease_;
};

ClientConfig TestClientConfig(std::uint16_t port, const std::string& name, bool acquire_lease);

}  // namespace classmate::net::testing
