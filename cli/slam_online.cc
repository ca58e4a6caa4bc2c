#include "cli/slam_online.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

#include "engine/io/log_replay.h"
#include "engine/slam/online_slam.h"

namespace classmate::cli {

OnlineRunResult RunOnline(const io::LogData& log, const slam::SlamConfig& config, const Rigid2& base_from_laser,
                          const OnlineRunOptions& options) {
  OnlineRunResult result;
  std::mutex mutex;
  std::vector<double> latencies;
  slam::OnlineSlamOptions online;
  online.map_from_base_at_start = options.map_from_base_at_start;
  slam::OnlineSlam engine(
      config,
      [&](const std::shared_ptr<const slam::SlamSnapshot>& s) {
        std::lock_guard<std::mutex> lock(mutex);
        ++result.snapshots;
        if (s->stats.latency_ms > 0.0) latencies.push_back(s->stats.latency_ms);
      },
      online);

  const auto start = std::chrono::steady_clock::now();
  const double first = std::min(log.scans.empty() ? 0.0 : log.scans.front().stamp,
                                log.odometry.empty() ? 1e300 : log.odometry.front().stamp);
  // Paced: each reading is handed over when its stamp falls due.
  auto wait_for = [&](double stamp) {
    if (options.realtime_factor <= 0.0) return;
    const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>((stamp - first) / options.realtime_factor));
    std::this_thread::sleep_until(due);
  };
  io::ReplayInStampOrder(
      log,
      [&](const OdometryReading& o) {
        wait_for(o.stamp);
        engine.AddOdometry(o);
        return true;
      },
      [&](const LaserScan& scan) {
        wait_for(scan.stamp);
        engine.AddScan(scan, base_from_laser);
        return true;
      });
  engine.FinishTrajectory();
  result.trajectory = engine.Trajectory();
  result.map = engine.BuildMap();
  if (const auto last = engine.LatestSnapshot()) result.stats = last->stats;
  std::lock_guard<std::mutex> lock(mutex);
  if (!latencies.empty()) {
    std::sort(latencies.begin(), latencies.end());
    auto at = [&](double q) { return latencies[static_cast<std::size_t>(q * static_cast<double>(latencies.size() - 1))]; };
    result.latency_p50_ms = at(0.5);
    result.latency_p99_ms = at(0.99);
    result.latency_max_ms = latencies.back();
  }
  return result;
}

}  // namespace classmate::cli
