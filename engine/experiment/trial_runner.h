#pragma once
// Runs one trial in simulated time, as the robot would live it: the
// simulator steps the robot's 100 Hz control cycle (the guard's output to
// the wheels, BaseGuard), the pose source (the localizer on SLAM's map, or
// live SLAM) takes every reading, and the navigator runs at 20 Hz on the
// localized pose (map_from_odom of the newest snapshot times the newest
// odometry, as the console computes it) with the measured velocity, its scans
// placed at the snapshot's map_from_laser. Ground truth (TrialMonitor) scores
// it. Deterministic for a TrialSpec: every scan is flushed through the pose
// source before the next control cycle, so the localizer's computing time is
// not simulated (docs/experiments.md).

#include <functional>
#include <memory>

#include "engine/common/grid.h"
#include "engine/experiment/base_guard.h"
#include "engine/experiment/navigator_under_test.h"
#include "engine/experiment/static_obstacles.h"
#include "engine/experiment/trial.h"
#include "engine/experiment/trial_monitor.h"
#include "engine/sim/simulator.h"
#include "engine/slam/slam_runtime.h"
#include "engine/world/world.h"

namespace classmate::experiment {

struct RunnerOptions {
  double control_period = 0.05;  ///< s: the navigator's cycle (20 Hz)
  double robot_period = 0.01;    ///< s: the robot's control cycle (safety layer to wheels)
  double settle_time = 0.5;      ///< s the robot may take to come to rest after the mission ended
  bool end_on_collision = false;     ///< BARN: a collision ends the run
  /// > 0: the run ends, reached, when the true position is this close to the
  /// goal, whatever the navigator says (BARN's referee).
  double referee_goal_radius = 0.0;
  bool clock_from_first_motion = false;  ///< BARN: time_s counts from the first 0.1 m driven
  /// The robot's RGB-D camera runs (its frames go to the navigator's depth
  /// layer); BARN's Jackal has a laser only.
  bool camera = true;
  /// The robot's e-stop ends the mission at once (Navigator::OnRobotStopped).
  /// A protective stop is the safety layer refusing motion towards an
  /// obstacle while it is there; it is reported to the navigator once it has
  /// held the robot this long (s), as the console does
  /// (gui::NavigationSession::protective_grace: a child stepping past must
  /// not end a trip). A briefer one is only counted. 0: report every one.
  double protective_stop_report_after = 5.0;
  MonitorOptions monitor;
  /// Set: a line every simulated second and whenever the navigator's
  /// recovery, zone escape or the robot's stop changes (true and localized
  /// pose, command, the navigator's state), to see why a trial went wrong.
  std::function<void(const std::string& line)> trace;
};

/// Makes the pose source of a trial whose robot starts at `start`.
using PoseSourceFactory = std::function<std::unique_ptr<slam::SlamRuntime>(const Rigid2& start)>;

struct TrialContext {
  world::World world;          ///< the room with its children; robot_start is set per trial
  sim::SimConfig sim;          ///< seed is set per trial; the camera is switched off
  nav::NavigatorConfig navigator;
  nav::Polygon2 footprint;     ///< the robot's body in base_link (ground truth)
  std::shared_ptr<const OccupancyGrid> map;  ///< the navigator's static layer
  /// What the camera saw while the room was mapped, handed to each trial's
  /// navigator after SetMap (MappingResult::depth_marks).
  std::shared_ptr<const std::vector<nav::DepthMark>> depth_marks;
  /// Where the world is in the map frame (MappingResult::world_from_map inverted):
  /// the navigator and the pose source get the start, the goal and the zones
  /// where the map has them; ground truth stays in the world frame.
  Rigid2 map_from_world;
  PoseSourceFactory pose_source;
  /// When set, the navigator's static layer is replaced every
  /// `live_map_period` seconds of simulated time by what this makes of the
  /// pose source (BARN: the map live SLAM has built so far).
  std::function<OccupancyGrid(slam::SlamRuntime& poses)> live_map;
  double live_map_period = 1.0;
  RunnerOptions options;
};

class TrialRunner {
 public:
  /// `guards` may be empty: DirectDrive.
  TrialRunner(TrialContext context, NavigatorFactory navigators, GuardFactory guards);
  TrialResult Run(const TrialSpec& spec) const;
  const TrialContext& context() const { return context_; }

 private:
  TrialContext context_;
  NavigatorFactory navigators_;
  GuardFactory guards_;
  StaticObstacles obstacles_;
};

/// The trial outcome for a navigator status that is no longer active.
TrialOutcome OutcomeOf(nav::Outcome outcome);

}  // namespace classmate::experiment
