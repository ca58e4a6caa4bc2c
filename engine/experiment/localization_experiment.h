#pragma once
// Seed 000's localization table, measured our way (docs/localization.md):
// the room is mapped by SLAM first (laser map and visual landmarks, no
// children), then each run drives the simulated robot among moving children
// from a random start through random goals, with the LiDAR's four error
// sources raised, and feeds the very same odometry, scans and frames to one
// filter per observation model (fused, laser, visual, AMCL-equivalent) and
// per question:
//   - tracking: started at the true pose, updated at every scan (and frame);
//   - observation time h = 1..4 s: started at the true pose, observing only
//     once every h seconds, odometry alone in between (the seed's table);
//   - global localization: started with the pose unknown;
//   - kidnapping: after `duration` s the robot is carried >= 2 m away and set
//     down facing anywhere (its odometry does not see it); the tracking
//     filters must find it again within `recover_within` s.
// Every error is against the simulator's ground truth, in the map frame.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/experiment/mapping_run.h"
#include "engine/localization/mcl.h"
#include "engine/sim/simulator.h"
#include "engine/slam/slam_config.h"
#include "engine/world/world.h"

namespace classmate::experiment {

struct LocalizationOptions {
  std::uint64_t seed = 1;
  int runs = 10;
  double duration = 30.0;         ///< s of driving per run
  double recover_within = 15.0;   ///< s after the kidnapping
  double global_within = 2.0;     ///< s: the table's "converged in <= 2 s"
  double global_horizon = 8.0;    ///< s a global filter runs at most
  double correct_position = 0.3;  ///< m: converged *and* this near the truth ...
  double correct_heading = 10.0;  ///< deg: ... and this, counts as localized
  double settle = 1.0;            ///< s of tracking not scored (the start's spread settles)
  bool raise_errors = true;       ///< the LiDAR's U2-U4 sources raised (docs/localization.md)
  double speed = 0.35;            ///< m/s of the route driver
  std::vector<localization::ObservationModel> models = {
      localization::ObservationModel::kFused, localization::ObservationModel::kLaser,
      localization::ObservationModel::kVisual, localization::ObservationModel::kAmcl};
  std::array<double, 4> horizons = {1.0, 2.0, 3.0, 4.0};
  localization::MclConfig mcl;
  MappingOptions mapping;
};

struct ModelReport {
  std::array<double, 4> rmse_pct{};  ///< per horizon
  std::array<double, 4> rmse_m{};    ///< per horizon
  double median_error_m = 0.0, p95_error_m = 0.0;
  double median_heading_deg = 0.0, p95_heading_deg = 0.0;
  double global_converged = 0.0;   ///< share of runs, within global_within
  double median_converge_s = 0.0;  ///< of the runs that converged within global_horizon
  double kidnap_recovered = 0.0;   ///< share of runs
  double median_update_ms = 0.0, p95_update_ms = 0.0;  ///< tracking, wall clock
  double lost_share = 0.0;      ///< tracking scans farther than correct_position
  int tracking_restarts = 0;    ///< global restarts of the tracking filters (all runs)
  double mean_particles = 0.0;  ///< tracking
};

struct LocalizationReport {
  std::map<std::string, ModelReport> models;  ///< by ModelName
  int runs = 0;
  double mean_distance_m = 0.0;  ///< driven per run
  double mean_children = 0.0;
  std::size_t landmarks = 0;
  std::size_t keyframes = 0;     ///< mapping frames the landmarks come from
  double mapping_seconds = 0.0;  ///< wall clock
  double map_alignment_rms = 0.0;
  double median_features_ms = 0.0;
  double wall_seconds = 0.0;
};

/// @throws std::invalid_argument for bad options, std::runtime_error when mapping fails.
LocalizationReport RunLocalizationExperiment(const world::World& world, const sim::SimConfig& sim,
                                             const slam::SlamConfig& slam,
                                             const LocalizationOptions& options);

}  // namespace classmate::experiment
