#pragma once
// The robot side of the link: accepts consoles, authenticates them, runs the
// control loop (backend + safety layer) and streams sensors. Two threads: the
// io_context's thread runs every connection; a control thread of its own runs
// the loop every control_period. Start() and Stop() run on the io thread;
// Snapshot() may be called from any thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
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
#include "net/lease.h"
#include "net/log_limiter.h"
#include "net/navigation_router.h"
#include "net/limits.h"
#include "net/robot_backend.h"
#include "net/safety.h"

namespace classmate::net {

struct ServerConfig {
  std::string bind_address = "0.0.0.0";
  std::uint16_t port = 0;  ///< 0: an ephemeral port (see RobotServer::port())
  std::string pairing_key;
  std::string robot_name = "classmate-robot";
  ConnectionLimits limits;
  SafetyConfig safety;
  double control_period = 0.01;  ///< s, control loop
  double status_period = 0.1;    ///< s, RobotStatus to every console
  /// Do not advance the backend before the first console authenticated (replay).
  bool hold_backend_until_client = false;
  /// Log sink; default: stderr with a UTC timestamp.
  std::function<void(const std::string&)> log;
  /// A navigator of the robot's own (navigator.h), not owned; null: goals and
  /// zones are NOT_SUPPORTED (the console navigates).
  Navigator* navigator = nullptr;
};

/// What tests and the daemon's main may read from any thread.
struct ServerSnapshot {
  double now = 0.0;              ///< s, robot clock (monotonic since Start)
  Twist wheels;                  ///< last output of the safety layer
  bool estop_latched = false;
  bool protective_stop = false;
  bool lease_held = false;
  std::string lease_holder;
  int sessions = 0;              ///< authenticated
  int connections = 0;           ///< all
  double last_controller_input = -1.0;  ///< s, last accepted command/heartbeat of the holder
  double stopped_since = -1.0;          ///< s, wheels at zero since (-1 while moving)
  std::uint64_t accepted_commands = 0;
  std::uint64_t refused_commands = 0;
  std::uint64_t auth_failures = 0;
  std::uint64_t rejected_connections = 0;  ///< protocol errors, limits, timeouts
  std::uint64_t dropped_messages = 0;      ///< sensor messages skipped for slow consoles
  bool backend_finished = false;
  std::uint64_t control_cycles = 0;    ///< control loop cycles run
  std::uint64_t control_overruns = 0;  ///< cycles longer than control_period
  double max_control_cycle = 0.0;      ///< s, longest cycle (safety + backend)
};

class RobotServer {
 public:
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

 private:
  class Session;
  friend class Session;

  double Now() const;
  void Accept();
  void ControlLoop();
  void OnControlCycle(std::vector<v1::RobotMessage>& out, StopCause cause, bool finished, double now);
  void OnAuthenticated(const std::shared_ptr<Session>& session);
  void OnSessionClosed(Session* session, const std::string& reason);
  void OnConsoleMessage(Session& session, const v1::ConsoleMessage& message);
  void OnVelocity(Session& session, const v1::VelocityCommand& command);
  void OnNavigation(Session& session, const v1::ConsoleMessage& message);  // server_navigation.cc
  NavigationRouter::Hooks NavigationHooks();
  void RefuseCommand(Session& session, v1::ErrorCode code, const std::string& why, std::uint64_t seq);
  void Broadcast(v1::RobotMessage& message);
  void SendStatus();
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
  std::chrono::steady_clock::time_point start_;
  std::uint16_t port_ = 0;
  // The control thread and the io thread share these, under control_mutex_.
  std::recursive_mutex control_mutex_;
  SafetyLayer safety_;                 // guarded by control_mutex_
  BackendState backend_state_;         // guarded by control_mutex_
  double last_controller_input_ = -1.0, stopped_since_ = 0.0;  // guarded by control_mutex_
  std::thread control_thread_;
  std::atomic<bool> control_running_{false}, console_authenticated_{false};
  std::atomic<int> batches_in_flight_{0};
  std::atomic<std::uint64_t> control_dropped_{0}, control_cycles_{0}, control_overruns_{0};
  std::atomic<double> max_cycle_{0.0};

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
