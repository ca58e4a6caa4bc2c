#pragma once
// `classmate experiment barn`: one run of a BARN course (barn_course.h) with
// the challenge's rules: the Jackal's footprint and speed limit, success
// within 0.3 m of the goal, failure at the first collision or after 100 s,
// the time counted from the robot's first 0.1 m, and the challenge's metric.
//
// BARN is unknown terrain: the navigator gets no prior map. Its static layer
// is an unknown grid over the course (CostmapConfig::unknown_is_free); by
// default (BarnMap::kLiveSlam) live SLAM's map is pasted into that grid
// every second of simulated time, so cylinders seen once stay in the static
// layer and the tracker's map test knows them; with kUnknown only the
// obstacle layer, marked and cleared by every scan, holds them. The pose
// comes from live SLAM (OnlineSlam, anchored at the start, flushed per scan).

#include <cstdint>
#include <string>

#include "engine/experiment/barn_course.h"
#include "engine/experiment/base_guard.h"
#include "engine/experiment/navigator_under_test.h"
#include "engine/experiment/trial.h"
#include "engine/experiment/trial_runner.h"
#include "engine/slam/slam_config.h"

namespace classmate::experiment {

/// What the navigator's static layer holds (it has no prior map either way).
enum class BarnMap {
  kUnknown,   ///< an unknown grid over the course (unknown is free); the obstacle layer does the rest
  kLiveSlam,  ///< that grid with live SLAM's map pasted in, every second of simulated time
};
const char* ToString(BarnMap map);

struct BarnResult {
  std::string source;
  bool success = false;
  bool collision = false;
  double time_s = 0.0;  ///< from the first 0.1 m to the end of the run
  double metric = 0.0;
  double optimal_time = 0.0;
  double reference_path_length = 0.0;
  BarnMap map = BarnMap::kLiveSlam;
  TrialResult trial;
};

/// The Jackal in `course`: the simulator's base, the navigator's
/// configuration and the runner's rules as BARN has them.
TrialContext BarnContext(const BarnCourse& course, std::uint64_t seed, const slam::SlamConfig& slam = {},
                         BarnMap map = BarnMap::kLiveSlam);
/// The trial BARN asks for: from the start to within 0.3 m of the goal in 100 s.
TrialSpec BarnTrial(const BarnCourse& course, std::uint64_t seed);

BarnResult RunBarn(const BarnCourse& course, const NavigatorFactory& navigators, const GuardFactory& guards,
                   std::uint64_t seed = 1, const slam::SlamConfig& slam = {}, BarnMap map = BarnMap::kLiveSlam);

}  // namespace classmate::experiment
