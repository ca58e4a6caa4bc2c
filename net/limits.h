#pragma once
// Per-connection limits (docs/protocol.md §5).

#include <cstddef>
#include <cstdint>

namespace classmate::net {

struct ConnectionLimits {
  std::size_t max_handshake_frame = 1024;         ///< bytes, before authentication
  std::size_t max_console_frame = 64 * 1024;      ///< bytes, console -> robot after authentication
  std::size_t max_robot_frame = 16 * 1024 * 1024; ///< bytes, robot -> console
  double max_messages_per_second = 200.0;         ///< console -> robot, sustained
  double message_burst = 400.0;                   ///< console -> robot, burst
  std::size_t soft_pending_bytes = 4 * 1024 * 1024;   ///< above: sensor messages are dropped
  std::size_t hard_pending_bytes = 32 * 1024 * 1024;  ///< above: the connection is closed
  double handshake_timeout = 5.0;                 ///< s from accept to AuthOk
  int max_connections = 16;                       ///< authenticated or not
  int max_unauthenticated = 8;                    ///< connections still in the handshake
};

/// Token bucket: `rate` tokens per second, at most `burst` stored.
class TokenBucket {
 public:
  TokenBucket(double rate, double burst) : rate_(rate), burst_(burst), tokens_(burst) {}
  /// Takes one token at time `now` (s); false if none is left.
  bool Take(double now);

 private:
  double rate_, burst_, tokens_;
  double last_ = -1.0;
};

}  // namespace classmate::net
