#pragma once
// Seed 000's localizer behind the console's SlamRuntime interface:
// localization mode on a saved map with the particle filter of mcl.h
// instead of scan matching (slam::MapLocalizer). Readings go in from any
// thread and return at once; one thread ("loc-mcl") orders them (the
// sensor collator), runs the filter and publishes snapshots: the estimate
// as map_from_base, the tracking state from the belief (initializing while
// global localization has not converged, tracking while it holds one mode,
// lost when it spreads again), and the particle statistics.

#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "engine/common/grid.h"
#include "engine/localization/mcl.h"
#include "engine/slam/slam_runtime.h"

namespace classmate::localization {

struct ParticleLocalizerOptions {
  ParticleLocalizerOptions() { mcl.model = ObservationModel::kLaser; }
  /// Laser (the beam model U) unless told otherwise: the fused and visual
  /// models need `landmarks`.
  MclConfig mcl;
  /// Where the robot is at the first scan, if known; otherwise it localizes globally.
  std::optional<Rigid2> initial_map_from_base;
  double collator_window = 0.5;  ///< s the sensor collator waits (slam::SlamConfig's default)
  /// A given pose (initial_map_from_base, SetPose) is checked against the
  /// first scan after it within this window (MonteCarloLocalizer::CheckPoseAtNextScan).
  double check_linear = 1.0;                  ///< m
  double check_angular = 45.0 * M_PI / 180.0;  ///< rad
  /// The visual landmarks (needed by the fused and visual models) and where the camera sits.
  std::shared_ptr<const LandmarkMap> landmarks;
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
};

/// Particle-filter statistics a view shows beside the pose.
struct ParticleStats {
  int particles = 0;
  double confidence = 0.0;
  double likelihood_ratio = 1.0;  ///< w_fast / w_slow
  int global_restarts = 0;
  double update_ms = 0.0;
};

class ParticleLocalizer : public slam::SlamRuntime {
 public:
  /// @throws std::invalid_argument (empty map, bad configuration, a camera model without
  /// landmarks).
  ParticleLocalizer(std::shared_ptr<const OccupancyGrid> map, slam::SnapshotCallback on_snapshot,
                    const ParticleLocalizerOptions& options = {});
  ~ParticleLocalizer() override;
  ParticleLocalizer(const ParticleLocalizer&) = delete;
  ParticleLocalizer& operator=(const ParticleLocalizer&) = delete;

  void AddOdometry(const OdometryReading& reading) override;
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser) override;
  /// Thread-safe; returns at once. Used by the fused and visual models; a
  /// mounting other than the one the localizer has moves its camera.
  void AddRgbd(const std::shared_ptr<const RgbdFrame>& frame,
               const Eigen::Isometry3d& base_from_camera) override;
  void Flush() override;
  std::shared_ptr<const slam::SlamSnapshot> LatestSnapshot() const override;
  slam::SlamMode mode() const override { return slam::SlamMode::kLocalization; }

  /// The robot is at `map_from_base` now (thread-safe).
  void SetPose(const Rigid2& map_from_base);
  /// The robot's pose is unknown: localize globally (thread-safe).
  void StartGlobal();
  ParticleStats LatestParticleStats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::localization
