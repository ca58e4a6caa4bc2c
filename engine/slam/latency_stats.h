#pragma once
// Running figures the engine reports about itself: a latency percentile over
// the last N samples, an event rate over a sliding wall-clock window, and
// when each scan reached the engine (its arrival -> snapshot latency).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

namespace classmate::slam {

class LatencyWindow {
 public:
  explicit LatencyWindow(std::size_t capacity) : capacity_(capacity) {}
  void Add(double value) {
    samples_.push_back(value);
    if (samples_.size() > capacity_) samples_.pop_front();
  }
  /// The q-quantile (0..1) of the kept samples (nearest rank); 0 when empty.
  double Percentile(double q) const {
    if (samples_.empty()) return 0.0;
    std::vector<double> sorted(samples_.begin(), samples_.end());
    const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1) + 0.5);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
    return sorted[k];
  }
  std::size_t size() const { return samples_.size(); }

 private:
  std::size_t capacity_;
  std::deque<double> samples_;
};

class RateMeter {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RateMeter(Clock::duration window) : window_(window) {}
  /// Records an event now; returns events per second over the window.
  double Tick(Clock::time_point now) {
    ticks_.push_back(now);
    while (ticks_.size() > 1 && now - ticks_.front() > window_) ticks_.pop_front();
    if (ticks_.size() < 2) return 0.0;
    const double span = std::chrono::duration<double>(ticks_.back() - ticks_.front()).count();
    return span > 0.0 ? static_cast<double>(ticks_.size() - 1) / span : 0.0;
  }

 private:
  Clock::duration window_;
  std::deque<Clock::time_point> ticks_;
};

/// Arrival times of the scans queued for processing, in stamp order.
class ScanArrivals {
 public:
  using Clock = std::chrono::steady_clock;
  void Add(double stamp, Clock::time_point arrival) { arrivals_.emplace_back(stamp, arrival); }
  /// Milliseconds from the arrival of the scan stamped `stamp` to `now`, and
  /// forgets it and every older one; nullopt if it was not recorded.
  std::optional<double> Take(double stamp, Clock::time_point now) {
    while (!arrivals_.empty() && arrivals_.front().first < stamp) arrivals_.pop_front();
    if (arrivals_.empty() || arrivals_.front().first != stamp) return std::nullopt;
    const double ms = std::chrono::duration<double, std::milli>(now - arrivals_.front().second).count();
    arrivals_.pop_front();
    return ms;
  }

 private:
  std::deque<std::pair<double, Clock::time_point>> arrivals_;
};

}  // namespace classmate::slam
