#pragma once
// One navigation trial as the experiments define it (docs/experiments.md):
// what is asked (start, goal, zones, the time allowed) and what ground truth
// says happened.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/nav/zones.h"

namespace classmate::experiment {

/// The JSON's "outcome": the navigator's own word, or the harness's timeout.
enum class TrialOutcome { kReached, kCancelled, kBlocked, kUnreachable, kStopped, kTimeout };
const char* ToString(TrialOutcome outcome);

struct TrialSpec {
  int index = 0;
  std::uint64_t seed = 1;  ///< the simulator's seed for this trial (children, sensor noise)
  Rigid2 start;            ///< true map_from_base where the robot is placed
  Rigid2 goal;             ///< map_from_base asked for
  double xy_tolerance = 0.10;       ///< m
  double yaw_tolerance_deg = 10.0;  ///< degrees
  nav::ZoneSet zones;
  /// m: the shortest path on ground truth free space (for a robot placed in a
  /// zone: the shortest way out, then the shortest path on to the goal).
  double optimal_length = 0.0;
  double time_limit = 0.0;  ///< s: 2 x optimal_length / nominal speed + 10 s
  int start_zone = -1;      ///< index in zones.no_go of the zone the robot is placed in, or -1
  double shortest_exit = 0.0;  ///< m, the shortest way out of that zone
};

/// The time a trial may take: `factor` x the optimal path at `nominal_speed`, plus `slack` seconds.
inline double TimeLimit(double optimal_length, double nominal_speed = 0.45, double factor = 2.0, double slack = 10.0) {
  return factor * optimal_length / nominal_speed + slack;
}

struct TrialResult {
  TrialOutcome outcome = TrialOutcome::kTimeout;
  std::string reason;  ///< the navigator's reason (blocked, unreachable, stopped), or the harness's
  bool success = false;
  int child_collisions = 0;      ///< contact episodes with a child while the robot moved
  int furniture_collisions = 0;  ///< contact episodes with a static solid while the robot moved
  /// Of those, the ones only the simulator's bumper saw (the footprint was
  /// more than 1 cm from the solid: the bumper's grid is up to ~6 cm conservative).
  int bumper_only_collisions = 0;
  int zone_entries = 0;          ///< times the footprint entered a no-go zone
  double path_length = 0.0;      ///< m driven (true pose)
  double path_ratio = 0.0;       ///< path_length / optimal_length
  double time_s = 0.0;           ///< s from the start until the outcome
  std::optional<double> min_child_clearance;  ///< m between footprint and the nearest child; none without children
  double goal_distance = 0.0;    ///< m from the true final position to the goal
  double goal_yaw_error_deg = 0.0;
  bool within_tolerance = false;  ///< the true final pose within the goal's tolerances
  double localization_error = 0.0;  ///< m between where the robot was localized at the end and where it was
  int protective_stops = 0;       ///< times the robot's safety layer stopped it
  double min_furniture_clearance = 0.0;  ///< m between footprint and the nearest static solid
  // A robot placed inside a no-go zone: what it drove inside, against the shortest way out.
  bool left_zone = false;
  double inside_distance = 0.0;  ///< m driven before the footprint was out of the start zone
  std::vector<std::string> events;  ///< collisions and zone entries, with time and what was touched
  /// The navigator's work per 20 Hz control cycle (its Step and the scans
  /// and frames handed to it since the cycle before), ms: thread CPU time
  /// and wall clock. Timing, so not reproducible: reported apart (--timing).
  std::vector<float> cycle_cpu_ms, cycle_wall_ms;
  int replans = 0;  ///< global plans the navigator made (MissionStatus::replans)
};

}  // namespace classmate::experiment
