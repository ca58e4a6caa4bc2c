#pragma once
// How a RobotServer is set up, and what tests, benchmarks and a daemon's main
// may read of a running one from any thread (Snapshot()). Plain data: no
// Boost.Asio here, so that code composing a robot (net/robot_host.h) does not
// pull it in.

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "net/image_coder.h"
#include "net/limits.h"
#include "net/navigator.h"
#include "net/safety.h"

namespace classmate::net {

struct ServerConfig {
  std::string bind_address = "0.0.0.0";
  std::uint16_t port = 0;  ///< 0: an ephemeral port (see RobotServer::port())
  std::string pairing_key;
  std::string robot_name = "classmate-robot";
  ConnectionLimits limits;
  /// The safety policy; the server adapts it to its backend's base with
  /// SafetyConfigFor() (RobotServer::safety_config() is the result).
  SafetyConfig safety;
  double control_period = 0.01;  ///< s, control loop
  /// Run the control loop in SCHED_FIFO at realtime_priority when the
  /// process may (root, CAP_SYS_NICE or RLIMIT_RTPRIO); else it is logged
  /// and the loop runs at normal priority.
  bool realtime_control = true;
  int realtime_priority = 10;
  double status_period = 0.1;    ///< s, RobotStatus to every console
  /// Do not advance the backend before the first console authenticated (replay).
  bool hold_backend_until_client = false;
  /// Compresses camera frames on the image thread (default: EncodeCamera
  /// with RgbdEncoding{}).
  ImageCoder::Encoder image_encoder;
  /// Log sink; default: stderr with a UTC timestamp.
  std::function<void(const std::string&)> log;
  /// A navigator of the robot's own (navigator.h), not owned; null: goals and
  /// zones are NOT_SUPPORTED (the console navigates).
  Navigator* navigator = nullptr;
};

/// The control loop's cycle times in 1 ms bins; the last bin holds the rest.
constexpr std::size_t kCycleHistogramBins = 21;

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
  double max_control_cycle = 0.0;      ///< s, longest cycle (safety + backend), wall time
  double max_control_cycle_cpu = 0.0;  ///< s, most CPU time the control thread spent in one cycle
  std::array<std::uint64_t, kCycleHistogramBins> control_cycle_ms{};  ///< cycles by wall time, 1 ms bins
  std::uint64_t ignored_returns = 0;   ///< corridor returns that did not count (isolated)
  std::uint64_t rejected_scans = 0;    ///< malformed scans the safety layer refused
  std::uint64_t images_coded = 0;      ///< camera frames compressed and sent on
  std::uint64_t images_skipped = 0;    ///< replaced by a newer frame before coding
  std::uint64_t images_failed = 0;     ///< frames that could not be coded
};

}  // namespace classmate::net
