#pragma once
// Draws the trials of an experiment, deterministically for a seed (trial i
// uses a random stream of its own, so it is the same whatever the number of
// trials): start and goal poses on ground-truth free space, reachable from
// each other for the robot's footprint (FreeSpace), and optionally no-go
// zones: fixed ones, or random polygons that keep start and goal reachable,
// some of them drawn around the robot's start (it must leave by the
// shortest way).

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/experiment/trial.h"
#include "engine/nav/zones.h"
#include "engine/sim/clearance_map.h"
#include "engine/world/world.h"

namespace classmate::experiment {

enum class ZoneMode { kNone, kRandom, kFixed };

struct SamplerOptions {
  int trials = 10;
  std::uint64_t seed = 1;
  double robot_radius = 0.2;    ///< m, the footprint's circumscribed radius
  double place_margin = 0.2;    ///< m: start and goal at least radius + this from any static solid
  double min_separation = 1.0;  ///< m in a straight line between start and goal
  double child_margin = 0.3;    ///< m between the robot placed and where any child starts
  ZoneMode zones = ZoneMode::kNone;
  nav::ZoneSet fixed_zones;     ///< kFixed: the zones of every trial
  /// kRandom: every `inside_every`-th trial (the last of each group) draws a
  /// zone around the robot's start; 0 never.
  int inside_every = 10;
  int max_random_zones = 3;     ///< kRandom: 1 to this many zones a trial (besides one around the start)
  double zone_margin = 0.3;     ///< m between a random zone and the footprint at start or goal
  double nominal_speed = 0.45;  ///< m/s, for the time limit
  int max_attempts = 5000;      ///< draws per trial before giving up
};

/// The trials. @throws std::runtime_error when a trial cannot be drawn
/// (a world with no two free places far enough apart, zones that block everything).
std::vector<TrialSpec> SampleTrials(const sim::ClearanceMap& clearance, const world::World& world,
                                    const SamplerOptions& options);

/// A trial from given poses and zones, its optimal length and time limit
/// filled in from ground truth (`start_zone` >= 0: the robot starts in that
/// zone). @throws std::runtime_error when the goal is not reachable.
TrialSpec MakeTrial(const sim::ClearanceMap& clearance, double robot_radius, const Rigid2& start, const Rigid2& goal,
                    const nav::ZoneSet& zones, int start_zone = -1, double nominal_speed = 0.45);

}  // namespace classmate::experiment
