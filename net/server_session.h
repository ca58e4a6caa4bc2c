#pragma once
// One console connection of RobotServer: the handshake, then sealed
// ConsoleMessages in and RobotMessages out (docs/protocol.md). Private to
// net/server*.cc; everything runs on the server's io thread.

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <memory>
#include <set>
#include <string>

#include "net/connection.h"
#include "net/handshake.h"
#include "net/server.h"

namespace classmate::net {

class RobotServer::Session : public std::enable_shared_from_this<Session> {
 public:
  Session(RobotServer& server, boost::asio::ip::tcp::socket socket, std::uint32_t id);

  /// Starts reading and the handshake timeout.
  void Start();
  /// Refuses a connection before the handshake (limits): error, then close.
  void Reject(v1::ErrorCode code, const std::string& message, std::uint32_t retry_after_ms = 0);
  /// Tells the server, later: a close may happen while the server iterates its sessions.
  void NotifyClosed(const std::string& reason);
  void FailHandshake(v1::ErrorCode code, const std::string& message, std::uint32_t retry_after_ms = 0);
  /// Refuses a source that must wait after failed authentications (§5): RATE_LIMITED, close.
  void RejectThrottled(double wait);
  /// Sends an error; `fatal` closes after it went out.
  void SendError(v1::ErrorCode code, const std::string& message, bool fatal,
                 std::uint64_t ref_seq = 0);
  /// Stamps and sends; seq counts dropped messages too, so the console sees gaps.
  bool Send(v1::RobotMessage& m, bool droppable);
  /// Sends a sensor message if this console subscribed to it (and the rate allows).
  void SendSensor(v1::RobotMessage& m, double now);

  RobotServer& server_;
  std::shared_ptr<Connection> conn_;
  ServerHandshake handshake_;
  boost::asio::steady_timer handshake_timer_;
  TokenBucket bucket_;
  std::uint32_t id_;
  std::string source_;  // AuthSource() of the peer: what failed authentications count against
  bool authenticated_ = false, started_ = false;
  std::string name_;
  v1::SensorConfig sensors_;
  double last_scan_ = -1e9, last_rgbd_ = -1e9;
  std::uint64_t seq_ = 0;

 private:
  static bool RateAllows(float max_hz, double now, double* last);
  void OnPayload(std::string&& payload);
  /// Answers a message type this robot does not know with NOT_SUPPORTED; keeps the connection.
  void RefuseUnknown(int field);

  std::set<int> unknown_logged_;  // field numbers already logged
};

}  // namespace classmate::net
