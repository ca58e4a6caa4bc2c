#pragma once
// The navigator: missions in, velocity commands out, on the map that SLAM or
// localization publishes (never a world file). It owns the layered costmap,
// the global planner, the obstacle tracker and the local controller, and
// runs the behaviour: replanning, recovery (wait, rotate, back up, replan)
// and the outcomes a teacher reads. Plain C++; the console calls it on its
// engine thread and sends its commands as expiring velocity commands under
// the control lease, so the robot's safety layer keeps the last word; a
// robot that runs its own navigator calls the same class (docs/navigation.md).
//
// Frames: `map` (the SLAM map's frame), `base` (base_link), `laser`.
// Not thread-safe: one thread calls every method.

#include <memory>
#include <string>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/nav/global_planner.h"
#include "engine/nav/layered_costmap.h"
#include "engine/nav/tracked_obstacle.h"
#include "engine/nav/velocity.h"

namespace classmate::nav {

struct Goal {
  Rigid2 pose;                    ///< map_from_base wanted at the goal
  std::string name;               ///< a named place, or empty
  double xy_tolerance = 0.10;     ///< m
  double yaw_tolerance_deg = 10;  ///< degrees
};

struct Mission {
  enum class Kind { kPose, kPlace, kRoute, kPatrol, kDock };
  Kind kind = Kind::kPose;
  /// Resolved goals in order (a named place is resolved by the caller from
  /// the map's places). A patrol loops over them until cancelled.
  std::vector<Goal> goals;
};
const char* ToString(Mission::Kind kind);

enum class Outcome {
  kActive,       ///< under way (or leaving a no-go zone first)
  kIdle,         ///< no mission yet
  kReached,
  kCancelled,
  kBlocked,      ///< no way on after every recovery; `where` and `reason` say why
  kUnreachable,  ///< refused before moving: goal in a wall or zone, or no path
  kStopped,      ///< the robot stopped it (e-stop or protective stop)
};
const char* ToString(Outcome outcome);

struct MissionStatus {
  Outcome outcome = Outcome::kIdle;
  std::string reason;                           ///< for blocked, unreachable, stopped
  Eigen::Vector2d where = Eigen::Vector2d::Zero();  ///< map: the robot when it ended
  int goal_index = 0;                           ///< goal being driven to
  int goals_reached = 0;
  double distance_remaining = 0.0;              ///< m along the current path
  std::vector<Eigen::Vector2d> path;            ///< map: the current global path
  bool leaving_no_go_zone = false;              ///< found inside a zone: leaving by the shortest way
  std::string recovery;                         ///< empty, or the recovery under way (wait, rotate, back up)
  int replans = 0;
  std::string plan_problem;                     ///< why the last replanning found no path; empty when it found one
  double speed_cap = 0.0;                       ///< m/s the controller allowed in the last cycle
  bool active() const { return outcome == Outcome::kActive; }
};

struct ControllerConfig {
  double max_linear = 0.45;          ///< m/s (below the robot's clamp)
  double min_linear = -0.15;         ///< m/s, backing allowed this fast
  double max_angular = 1.4;          ///< rad/s
  double linear_acceleration = 0.7;  ///< m/s^2
  double angular_acceleration = 3.0; ///< rad/s^2
  double horizon = 1.6;              ///< s simulated per candidate
  double time_step = 0.1;            ///< s
  int linear_samples = 9;
  int angular_samples = 21;
  double child_slow_radius = 1.0;    ///< m: within this of a person (dynamic track) ...
  double child_slow_speed = 0.3;     ///< ... the speed is at most this
  /// m kept between the padded footprint and a person's predicted disc ...
  /// (0.25 m held the robot standing before every child in a 1 m passage;
  /// at the 0.3 m/s it may drive near one it stops in 8 cm)
  double person_clearance = 0.15;
  /// ... over this much of a rollout (s): a child walking at the robot is
  /// not predicted to walk through it for the whole horizon (children stop
  /// and step aside); nearness further on is a cost.
  double person_horizon = 1.0;
  double lookahead = 0.6;            ///< m along the path the controller aims for
};

struct NavigatorConfig {
  CostmapConfig costmap;
  ControllerConfig controller;
  PlannerOptions planner = [] {
    PlannerOptions o;
    o.cost_weight = 3.0;  // keep away from walls where there is room
    return o;
  }();
  std::string planner_name = "astar";
  double replan_period = 0.2;        ///< s (>= 5 Hz)
  double blocked_wait = 2.0;         ///< s waiting before the first recovery
  double recovery_rotate = 1.57;     ///< rad turned in a rotate recovery
  double recovery_backup = 0.25;     ///< m backed in a back-up recovery
  int max_recoveries = 4;            ///< cycles of wait/rotate/back up/replan before "blocked"
  /// s the robot stands and waits for people to pass before the recoveries
  /// begin (rotating or backing up while a child walks by helps nobody).
  double person_patience = 20.0;
};

class Navigator {
 public:
  explicit Navigator(NavigatorConfig config = {});
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// The static layer (a new SLAM snapshot's map, or the frozen map).
  void SetMap(const OccupancyGrid& map);
  void SetZones(const ZoneSet& zones);
  /// A scan for the obstacle layer and the tracker.
  void AddScan(double stamp, const Rigid2& map_from_laser, const LaserScan& scan);
  /// An RGB-D frame for the depth layer (table tops, seats and toys the laser
  /// passes over or under), taken at `map_from_camera` (optical frame in the
  /// map, z up from the floor). Points by the people the tracker follows are left out.
  void AddDepth(double stamp, const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame);
  /// Perception's newest recognised obstacles: they label the laser's
  /// tracks (person or not) and add the people the laser does not track
  /// (MergeRecognition). Used until they are older than 0.5 s.
  void SetRecognised(const std::vector<RecognisedObstacle>& recognised);
  /// What the camera saw before, in this map (the depth layer of the drive
  /// that mapped the room): low toys near the robot are below the camera's
  /// view, and a navigator that starts there knows them only so. After SetMap.
  void AddDepthMarks(const std::vector<DepthMark>& marks);

  /// Starts a mission, replacing any. Returns its status: kUnreachable with
  /// the reason (goal in a wall or a no-go zone, outside the map, no path)
  /// and nothing moves; otherwise kActive.
  MissionStatus Start(const Mission& mission, const Rigid2& map_from_base);
  void Cancel();
  /// The robot stopped for a reason of its own (e-stop, protective stop):
  /// the mission ends as kStopped with `why`.
  void OnRobotStopped(const std::string& why);

  /// One control cycle at `stamp` (s) with the robot's pose and measured
  /// velocity; returns the velocity to command (zero when idle or done).
  Velocity2 Step(double stamp, const Rigid2& map_from_base, const Velocity2& measured);

  const MissionStatus& status() const;
  const LayeredCostmap& costmap() const;
  /// The laser tracker's obstacles labelled by recognition, and the people
  /// only recognition sees.
  const std::vector<TrackedObstacle>& obstacles() const;
  const NavigatorConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::nav
