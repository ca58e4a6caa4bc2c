#pragma once
// What every SlamRuntime's worker queue carries besides odometry: a scan
// with its mounting and the wall-clock time it reached the engine (for the
// arrival -> snapshot latency), and the barrier Flush() waits on.
// Internal to the runtimes (OnlineSlam, MapLocalizer, ParticleLocalizer).

#include <chrono>
#include <future>
#include <memory>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::slam {

struct TimedScan {
  LaserScan scan;
  Rigid2 base_from_laser;
  std::chrono::steady_clock::time_point arrival;
};

using Barrier = std::shared_ptr<std::promise<void>>;

/// Process what is queued before it, then complete (or pass on) the barrier.
struct FlushItem {
  Barrier done;
};

}  // namespace classmate::slam
