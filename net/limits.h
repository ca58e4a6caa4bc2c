#pragma once
// Per-connection limits (docs/protocol.md §5).

#include <cstddef>
#include <cstdint>

namespace classmate::net {

/// Failed authentications per source (auth_throttle.h).
struct AuthThrottleConfig {
  int free_failures = 5;          ///< failures a source may have before it must wait
  double first_wait = 1.0;        ///< s, wait after the first failure beyond the free ones
  double max_wait = 60.0;         ///< s, the wait doubles up to this
  double forget_after = 600.0;    ///< s without a failure: the source starts afresh
  std::size_t max_sources = 4096; ///< sources remembered; beyond, the quietest is forgotten
};

/// Log lines that peers without the key can cause (log_limiter.h).
struct LogLimitConfig {
  double lines_per_second = 0.2;  ///< sustained, per category (one line in 5 s)
  double burst = 10.0;            ///< lines a category may write at once
  double summary_after = 10.0;    ///< s: lines held back are summed up after this long
};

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
  AuthThrottleConfig auth_throttle;               ///< failed authentications per source
  LogLimitConfig unauthenticated_log;             ///< log lines before authentication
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

/// A fixed schedule of ticks `period` apart: true at the first `now` at or after
/// the tick `*next`, which then advances by one period; a `now` a whole period
/// or more late restarts the schedule from `now` (no burst to catch up).
bool TickDue(double now, double period, double* next);

}  // namespace classmate::net
