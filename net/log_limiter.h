#pragma once
// Rate limit for log lines that peers without the pairing key can cause
// (failed handshakes, evictions, throttled sources): per category a token
// bucket; what it holds back is counted and reported with the next line let
// through, or on its own once the category has been quiet for a while.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "net/limits.h"

namespace classmate::net {

class LogLimiter {
 public:
  explicit LogLimiter(LogLimitConfig config = {}) : config_(config) {}

  /// Whether a line of `category` may be written at `now`. If so and lines
  /// were held back since the last one, *held_back says how many (else 0).
  bool Allow(const std::string& category, double now, std::uint64_t* held_back);

  /// One line per category whose held-back lines have waited summary_after
  /// seconds: "N more <category> lines held back"; resets their count.
  std::vector<std::string> Summaries(double now);

  std::uint64_t held_back_total() const { return held_back_total_; }

 private:
  struct Category {
    explicit Category(const LogLimitConfig& c) : bucket(c.lines_per_second, c.burst) {}
    TokenBucket bucket;
    std::uint64_t held_back = 0;
    double first_held_back = 0.0;
  };
  LogLimitConfig config_;
  std::map<std::string, Category> categories_;
  std::uint64_t held_back_total_ = 0;
};

}  // namespace classmate::net
