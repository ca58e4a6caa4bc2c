#pragma once
// The console side of the link. Free of Qt: it runs its own io thread, calls
// the handlers on that thread (a Qt console forwards them with a queued
// signal), and its commands may be called from any thread.
//
//   RobotClient client({.host = "10.0.0.7", .port = 7447, .pairing_key = key});
//   client.SetMessageHandler([](const v1::RobotMessage& m) { ... });
//   client.Start();             // connects, authenticates, reconnects with back-off
//   client.AcquireLease();      // to drive; watchers skip this
//   client.SendVelocity(0.2, 0.0);   // repeat at ~20 Hz while driving
//   LinkStats s = client.Stats();

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "net/proto/classmate.pb.h"

namespace classmate::net {

struct ClientConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 7447;
  std::string pairing_key;
  std::string name = "console";
  bool acquire_lease = false;        ///< request the control lease after every (re)connect
  double heartbeat_period = 0.1;     ///< s
  double reconnect_initial = 0.2;    ///< s, first back-off
  double reconnect_max = 5.0;        ///< s, back-off cap (doubling, +-20 % jitter)
  double handshake_timeout = 5.0;    ///< s from connect to AuthOk
  double link_timeout = 1.0;         ///< s without any message from the robot: reconnect
  std::size_t max_robot_frame = 16 * 1024 * 1024;
  std::uint32_t min_version = 1, max_version = 1;  ///< offered protocol versions
  /// Sent after every (re)connect, over DefaultSensorConfig(): unset fields stay on / unlimited.
  std::optional<v1::SensorConfig> sensors;
};

enum class LinkState {
  kStopped,        ///< Start() not called, or Stop()
  kConnecting,     ///< TCP connect or handshake in progress
  kConnected,      ///< authenticated; messages flow
  kBackingOff,     ///< lost; waiting before the next attempt
  kFailed,         ///< permanent: wrong pairing key or no common version; no retry
};
const char* ToString(LinkState state);

struct LinkStats {
  LinkState state = LinkState::kStopped;
  double rtt_ms = 0.0;            ///< last heartbeat round trip
  double rtt_ms_mean = 0.0;       ///< exponential mean (alpha 0.1)
  double latency_ms_p50 = 0.0;    ///< one-way, robot send -> console decode (same-host clocks only)
  std::uint64_t messages = 0;     ///< received since Start()
  std::uint64_t dropped = 0;      ///< gaps in RobotMessage.seq (skipped by the robot for a slow link)
  std::uint64_t bytes = 0;        ///< received since Start()
  double receive_bps = 0.0;       ///< bytes per second over the last second
  std::uint64_t connects = 0;     ///< successful authentications
  double since_last_message = 0.0;  ///< s
  std::string last_error;
  std::string robot_name;
};

class RobotClient {
 public:
  using MessageHandler = std::function<void(const v1::RobotMessage&)>;
  using StateHandler = std::function<void(LinkState, const std::string& reason)>;

  explicit RobotClient(ClientConfig config);
  ~RobotClient();  ///< Stop()s
  RobotClient(const RobotClient&) = delete;
  RobotClient& operator=(const RobotClient&) = delete;

  /// Set before Start(). Called on the client's io thread.
  void SetMessageHandler(MessageHandler handler);
  void SetStateHandler(StateHandler handler);

  /// Starts the io thread; connects and keeps reconnecting until Stop().
  void Start();
  /// Closes the link and joins the io thread. Idempotent. Not from a handler
  /// (it runs on the io thread that Stop() joins).
  void Stop();

  // Commands: thread-safe, queued to the io thread; dropped while not connected
  // (the return value says whether the link was up when queued).
  bool SendVelocity(double linear, double angular, std::uint32_t ttl_ms = 150);
  bool EngageEstop(const std::string& reason);
  bool ReleaseEstop();
  bool AcquireLease();
  bool ReleaseLease();
  /// Changes the fields `sensors` sets (unset: unchanged) and sends the whole
  /// subscription, every field set, so that robots of 1.0 read it the same.
  bool Configure(const v1::SensorConfig& sensors);

  /// Records every received RobotMessage to `path` (recording.h); replaces a
  /// running recording. False if the file cannot be created.
  bool StartRecording(const std::string& path);
  /// Finishes the recording file. False on an I/O error.
  bool StopRecording();

  LinkState state() const { return state_.load(); }
  LinkStats Stats() const;

 private:
  class Impl;
  std::atomic<LinkState> state_{LinkState::kStopped};
  std::shared_ptr<Impl> impl_;
  bool started_ = false, stopped_ = false;
};

}  // namespace classmate::net
