#pragma once
// Failed authentications throttled per source (docs/protocol.md §5): after a
// few free failures, a source must wait before its next try, twice as long
// after every further failure. Plain state, times passed in (no clock, no
// sockets), so that it is tested without waiting.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>

#include "net/limits.h"

namespace classmate::net {

/// The source an address counts as: an IPv4 address, or an IPv6 address's /64
/// (a host on a network usually owns a whole /64). IPv4-mapped IPv6 is IPv4.
std::string AuthSource(std::string_view address);

class AuthThrottle {
 public:
  explicit AuthThrottle(AuthThrottleConfig config = {}) : config_(config) {}

  /// Seconds `source` must still wait at `now` before it may try again; 0: it may.
  double WaitFor(const std::string& source, double now) const;
  /// A failed authentication from `source` at `now`.
  void OnFailure(const std::string& source, double now);
  /// A successful authentication: the source starts afresh.
  void OnSuccess(const std::string& source);

  std::size_t sources() const { return sources_.size(); }

 private:
  struct Record {
    int failures = 0;
    double last_failure = 0.0;
    double blocked_until = 0.0;
  };
  void ForgetQuietest();

  AuthThrottleConfig config_;
  std::unordered_map<std::string, Record> sources_;
};

}  // namespace classmate::net
