#pragma once
// `classmate slam --online`: a log through exactly the console's engine path
// (OnlineSlam: collator, local thread, global and map workers, snapshots),
// as fast as it can or paced at a multiple of real time.

#include <string>
#include <vector>

#include "engine/common/grid.h"
#include "engine/io/log_data.h"
#include "engine/slam/scan_trajectory.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::cli {

struct OnlineRunOptions {
  double realtime_factor = 0.0;  ///< > 0: stream the log at this multiple of real time
  Rigid2 map_from_base_at_start;
};

struct OnlineRunResult {
  std::vector<slam::TrajectoryPose> trajectory;
  OccupancyGrid map;
  slam::SnapshotStats stats;  ///< of the final snapshot
  std::size_t snapshots = 0;
  double latency_p50_ms = 0.0, latency_p99_ms = 0.0, latency_max_ms = 0.0;  ///< scan -> snapshot, every scan
};

OnlineRunResult RunOnline(const io::LogData& log, const slam::SlamConfig& config, const Rigid2& base_from_laser,
                          const OnlineRunOptions& options);

}  // namespace classmate::cli
