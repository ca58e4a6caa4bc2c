#pragma once
// Orders sensor readings that arrive on separate channels, each roughly in
// stamp order and slightly out of order with the others (Cartographer's
// OrderedMultiQueue). A reading is dispatched once every other channel has
// delivered a reading at least as new, so nothing older can still come — or
// once the newest stamp seen anywhere is `latency_window` seconds past it (a
// channel fell silent). Time is sensor time only, never the wall clock, so a
// log replayed as fast as possible is ordered exactly as it is live.
//
// An *interpolation* channel (odometry) is not held back: its readings are
// dispatched as they arrive, in their own stamp order, so that when a scan
// is dispatched the odometry just after it is already there to interpolate
// from. The ordered channels are dispatched in stamp order among themselves.
//
// A channel that has never delivered does not hold the others back (a robot
// without odometry still maps). Readings older than what their channel (or,
// for ordered channels, any ordered channel) already dispatched are dropped
// and counted. Not thread-safe: the owner serialises calls.

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace classmate::slam {

template <typename T>
class SensorCollator {
 public:
  using Dispatch = std::function<void(int channel, T&& reading)>;

  SensorCollator(double latency_window, Dispatch dispatch)
      : window_(latency_window), dispatch_(std::move(dispatch)) {}

  /// Registers a channel; returns its id.
  int AddChannel(std::string name, bool interpolation = false) {
    Channel c;
    c.name = std::move(name);
    c.interpolation = interpolation;
    channels_.push_back(std::move(c));
    return static_cast<int>(channels_.size()) - 1;
  }

  /// Queues a reading and dispatches whatever is ready.
  void Add(int channel, double stamp, T reading) {
    Channel& c = channels_.at(static_cast<std::size_t>(channel));
    if (c.interpolation) {
      if (stamp < c.newest) {
        ++dropped_;
        return;
      }
      c.active = true;
      c.newest = stamp;
      newest_ = std::max(newest_, stamp);
      dispatch_(channel, std::move(reading));
      DispatchReady(false);
      return;
    }
    if (stamp < last_dispatched_) {
      ++dropped_;
      return;
    }
    c.active = true;
    c.newest = std::max(c.newest, stamp);
    // Keep the channel's queue sorted: readings within a channel may also
    // arrive slightly out of order.
    auto at = c.queue.end();
    while (at != c.queue.begin() && std::prev(at)->first > stamp) --at;
    c.queue.emplace(at, stamp, std::move(reading));
    newest_ = std::max(newest_, stamp);
    DispatchReady(false);
  }

  /// Dispatches everything queued, in stamp order (end of a log, or a
  /// channel known to be gone).
  void Flush() { DispatchReady(true); }

  std::uint64_t dropped() const { return dropped_; }
  std::size_t queued() const {
    std::size_t n = 0;
    for (const Channel& c : channels_) n += c.queue.size();
    return n;
  }
  const std::string& channel_name(int channel) const { return channels_.at(static_cast<std::size_t>(channel)).name; }

 private:
  struct Channel {
    std::string name;
    bool interpolation = false;
    std::deque<std::pair<double, T>> queue;  // sorted by stamp
    bool active = false;                     // has delivered at least once
    double newest = -std::numeric_limits<double>::infinity();  // newest stamp delivered
  };

  void DispatchReady(bool flush) {
    for (;;) {
      int next = -1;
      for (std::size_t i = 0; i < channels_.size(); ++i) {
        const Channel& c = channels_[i];
        if (c.queue.empty()) continue;
        if (next < 0 || c.queue.front().first < channels_[static_cast<std::size_t>(next)].queue.front().first) {
          next = static_cast<int>(i);
        }
      }
      if (next < 0) return;
      Channel& from = channels_[static_cast<std::size_t>(next)];
      const double stamp = from.queue.front().first;
      if (!flush && newest_ - stamp <= window_) {
        // Wait while an active channel could still deliver something older.
        bool wait = false;
        for (const Channel& c : channels_) wait = wait || (c.active && c.newest < stamp);
        if (wait) return;
      }
      std::pair<double, T> item = std::move(from.queue.front());
      from.queue.pop_front();
      last_dispatched_ = item.first;
      dispatch_(next, std::move(item.second));
    }
  }

  double window_;
  Dispatch dispatch_;
  std::vector<Channel> channels_;
  double newest_ = -std::numeric_limits<double>::infinity();
  double last_dispatched_ = -std::numeric_limits<double>::infinity();
  std::uint64_t dropped_ = 0;
};

}  // namespace classmate::slam
