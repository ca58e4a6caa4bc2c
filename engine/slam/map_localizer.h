#pragma once
// Localization on a saved, frozen map: the robot is tracked by matching each
// scan against the map (multi-resolution Gauss-Newton seeded by the odometry
// arc model, with the correlative search when the match is poor), and when
// the match is lost — or the pose was never known — a global relocalization
// searches the whole map over the full circle (branch and bound) on a worker
// of its own, confirmed by the scans that follow before it is trusted.
// Seed 000's fused particle filter is the other localizer behind the same
// SlamRuntime interface (localization::ParticleLocalizer).
//
// Threads: the tracking thread ("loc-track": collator, matching, snapshots)
// and the relocalization worker ("loc-reloc", lower priority), so tracking
// snapshots keep coming while a relocalization runs.

#include <memory>
#include <optional>

#include "engine/common/grid.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/slam_runtime.h"

namespace classmate::slam {

struct LocalizerOptions {
  /// Where the robot is at the first scan, if known (a saved last pose, or
  /// the teacher's "the robot is here"); without it the robot localizes
  /// itself globally.
  std::optional<Rigid2> initial_map_from_base;
  bool lower_worker_priority = true;
};

class MapLocalizer : public SlamRuntime {
 public:
  /// @throws ConfigError for a bad configuration, std::invalid_argument for an empty map.
  MapLocalizer(const SlamConfig& config, std::shared_ptr<const OccupancyGrid> map, SnapshotCallback on_snapshot,
               const LocalizerOptions& options = {});
  ~MapLocalizer() override;
  MapLocalizer(const MapLocalizer&) = delete;
  MapLocalizer& operator=(const MapLocalizer&) = delete;

  void AddOdometry(const OdometryReading& reading) override;
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser) override;
  void Flush() override;
  std::shared_ptr<const SlamSnapshot> LatestSnapshot() const override;
  SlamMode mode() const override { return SlamMode::kLocalization; }

  /// The robot is at `map_from_base` now (thread-safe): tracking restarts there.
  void SetPose(const Rigid2& map_from_base);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::slam
