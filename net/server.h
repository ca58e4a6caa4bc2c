#pragma once
// The robot side of the link: accepts consoles, authenticates them, runs the
// control loop (backend + safety layer) and streams sensors. Three threads:
// the io_context's thread runs every connection and serialises what goes
// out; a control thread of its own runs the loop every control_period and
// carries only control (safety layer, backend physics, LiDAR); an image
// thread compresses camera frames (net/image_coder.h). Start() and Stop() run
// on the io thread; Snapshot() may be called from any thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>

#include <array>
#include <chrono>
#include <deque>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>
#include <string>

#include "net/auth_throttle.h"
#include "net/convert.h"
#include "net/image_coder.h"
#include "net/lease.h"
#include "net/log_limiter.h"
#include "net/navigation_router.h"
#include "net/limits.h"
#include "net/realtime.h"
#include "net/robot_backend.h"
#include "net/safety.h"
#include "net/server_config.h"

namespace classmate::net {

class RobotServer {
 public:
  /// @throws std::invalid_argument when the safety configuration for the
  /// backend's base is out of range.
  RobotServer(boost::asio::io_context& io, ServerConfig config, RobotBackend& backend);
  ~RobotServer();
  RobotServer(const RobotServer&) = delete;
  RobotServer& operator=(const RobotServer&) = delete;

  /// Binds, listens, starts the control loop. Throws boost::system::system_error.
  void Start();
  /// Closes every connection and stops the loop; the io_context may then run out.
  void Stop();
  /// The bound port (after Start()).
  std::uint16_t port() const { return port_; }
  ServerSnapshot Snapshot() const;
  /// The safety layer's configuration: the policy adapted to the backend's base.
  const SafetyConfig& safety_config() const { return safety_.config(); }

 private:
  class Session;
  friend class Session;

  double Now() const;
  void Accept();
  void ControlLoop();
  void WaitForBatches();
  void OnControlCycle(BackendOutput& out, StopCause cause, bool finished, double now);
  void OnCodedFrame(const EncodedCameraReading& frame);
  void UpdateCameraWanted();
  void OnAuthenticated(const std::shared_ptr<Session>& session);
  void OnSessionClosed(Session* session, const std::string& reason);
  void OnConsoleMessage(Session& session, const v1::ConsoleMessage& message);
  void OnVelocity(Session& session, const v1::VelocityCommand& command);
  void OnNavigation(Session& session, const v1::ConsoleMessage& message);  // server_navigation.cc
  NavigationRouter::Hooks NavigationHooks();
  void RefuseCommand(Session& session, v1::ErrorCode code, const std::string& why, std::uint64_t seq);
  void Broadcast(v1::RobotMessage& message);
  void SendStatus();
  void SendSafetyProfile(Session& session);
  void SendEvent(v1::Event::Severity severity, const std::string& code, const std::string& text);
  void BroadcastLease();
  void Log(const std::string& line) const;
  /// Logs what a peer without the key caused, rate-limited per category (§5).
  void LogUnauthenticated(const std::string& category, const std::string& line);
  void UpdateSnapshot();

  boost::asio::io_context& io_;
  ServerConfig config_;
  RobotBackend& backend_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer accept_retry_timer_;
  // The control thread hands each cycle's output over through batches_ and
  // wakes the io thread with an eventfd (wake_fd_, read by wake_).
  boost::asio::posix::stream_descriptor wake_;
  int wake_fd_ = -1;
  std::uint64_t wake_count_ = 0;
  struct Batch {
    BackendOutput out;
    StopCause cause;
    bool finished;
    double now;
  };
  PriorityInheritingMutex batches_mutex_;
  std::deque<Batch> batches_;  // guarded by batches_mutex_
  std::chrono::steady_clock::time_point start_;
  std::uint16_t port_ = 0;
  // The control thread and the io thread share these, under control_mutex_.
  PriorityInheritingMutex control_mutex_;
  SafetyLayer safety_;                 // guarded by control_mutex_
  BackendState backend_state_;         // guarded by control_mutex_
  double last_controller_input_ = -1.0, stopped_since_ = 0.0;  // guarded by control_mutex_
  std::unique_ptr<ImageCoder> images_;
  std::thread control_thread_;
  std::atomic<bool> control_running_{false}, console_authenticated_{false};
  std::atomic<int> batches_in_flight_{0}, frames_in_flight_{0};
  std::atomic<std::uint64_t> control_dropped_{0}, control_cycles_{0}, control_overruns_{0};
  std::atomic<double> max_cycle_{0.0}, max_cycle_cpu_{0.0};
  std::array<std::atomic<std::uint64_t>, kCycleHistogramBins> cycle_histogram_{};

  // The rest belongs to the io thread.
  LeaseManager lease_;
  std::map<Session*, std::shared_ptr<Session>> connections_;
  std::uint32_t next_session_id_ = 1;
  double next_status_ = 0.0;
  std::atomic<bool> running_{false};
  StopCause last_cause_ = StopCause::kIdle;
  ServerSnapshot counters_;  // the counter fields, updated in place
  AuthThrottle auth_throttle_;
  LogLimiter unauthenticated_log_;

  std::shared_ptr<int> alive_ = std::make_shared<int>(0);  // expires with the server
  NavigationRouter navigation_;  // io thread; after alive_, which its hooks use

  mutable std::mutex snapshot_mutex_;
  ServerSnapshot snapshot_;  // guarded by snapshot_mutex_
};

}  // namespace classmate::net
