#pragma once
// `classmate experiment navigation`: a navigator scored on random trials in
// a simulated room (docs/experiments.md). Three phases:
//   1. draw the trials on ground truth (TrialSampler);
//   2. map the room with SLAM (MapWorld), or take the map from the cache;
//   3. run each trial (TrialRunner) with the robot localized on that map by
//      slam::MapLocalizer (localization mode on the frozen map, started at
//      the pose the robot is placed at).

#include <functional>
#include <string>
#include <vector>

#include "engine/experiment/mapping_run.h"
#include "engine/experiment/trial_runner.h"
#include "engine/experiment/trial_sampler.h"
#include "engine/slam/slam_config.h"

namespace classmate::experiment {

struct NavigationExperiment {
  world::World world;      ///< the room as the trials see it (its children set as asked)
  std::string world_key;   ///< identifies the room for the map cache (the world file's bytes)
  sim::SimConfig sim;
  slam::SlamConfig slam;
  nav::NavigatorConfig navigator;
  nav::Polygon2 footprint;  ///< the robot's body in base_link
  SamplerOptions sampler;   ///< the number of trials, the seed, the zones
  MappingOptions mapping;
  RunnerOptions runner;
  /// Empty: map afresh and keep nothing on disk. Otherwise the map is kept
  /// there (map-HASH.cmap/.yaml/.pgm) and reused by a run with the same
  /// room, seed and mapping options.
  std::string cache_dir;
  /// Non-empty: run only these trials (0-based indices; a trial is the same
  /// whatever the others are), to look at one that failed.
  std::vector<int> only;
};

/// The classroom robot (the simulator's default base) in `world`: its body a
/// disc of the base's footprint radius, which the navigator is told too; the
/// mapping and the trials use the seed.
NavigationExperiment DefaultNavigationExperiment(const world::World& world, int trials, std::uint64_t seed);

struct NavigationReport {
  MappingResult mapping;
  double map_coverage = 0.0;  ///< MapCoverage of the map
  std::vector<TrialSpec> specs;
  std::vector<TrialResult> results;
  double success_rate = 0.0;  ///< successes / trials
};

using TrialCallback = std::function<void(const TrialSpec& spec, const TrialResult& result)>;
using LogCallback = std::function<void(const std::string& line)>;

/// @throws std::runtime_error (trials that cannot be drawn, a cache that cannot be written, an empty map).
NavigationReport RunNavigationExperiment(const NavigationExperiment& experiment, const NavigatorFactory& navigators,
                                         const GuardFactory& guards, const TrialCallback& on_trial = {},
                                         const LogCallback& log = {});

/// The file the map of `experiment` is cached in (under its cache_dir).
std::string MapCachePath(const NavigationExperiment& experiment);

}  // namespace classmate::experiment
