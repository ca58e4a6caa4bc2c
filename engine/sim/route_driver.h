#pragma once
// Drives the simulated robot for recorded sessions: along a route of goals
// (e.g. named places) or on a random walk to free, reachable goals. Plans with
// A* on the clearance map, follows the path with pure pursuit, and waits for
// children in front of it. It reads the TRUE state: it is a test driver, not
// a navigation stack.

#include <Eigen/Core>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/sim/clearance_map.h"
#include "engine/sim/random.h"
#include "engine/sim/simulator.h"

namespace classmate::sim {

/// A* over clearance-map cells whose clearance is at least `radius` and that
/// are farther than `obstacle_radius` from every point of `obstacles` (e.g.
/// children). Returns the cell-centre path from start to goal, empty when
/// there is none.
std::vector<Eigen::Vector2d> PlanPath(const ClearanceMap& map, const Eigen::Vector2d& start,
                                      const Eigen::Vector2d& goal, double radius,
                                      const std::vector<Eigen::Vector2d>& obstacles = {},
                                      double obstacle_radius = 0.0);

struct DriveCommand {
  double linear = 0.0, angular = 0.0;
};

class RouteDriver {
 public:
  RouteDriver(const ClearanceMap& map, double robot_radius, double max_speed, const Random& rng);

  /// Goals visited in order, then again from the first. Empty: random walk.
  void SetRoute(const std::vector<Eigen::Vector2d>& goals) { route_ = goals; next_goal_ = 0; }

  /// The command for now, from the robot's true pose and the children's positions.
  DriveCommand Update(double now, const Rigid2& map_from_base,
                      const std::vector<Eigen::Vector2d>& children);

  int goals_reached() const { return goals_reached_; }

 private:
  bool PickGoal(const Eigen::Vector2d& from);
  const ClearanceMap& map_;
  double radius_, max_speed_;
  Random rng_;
  std::vector<Eigen::Vector2d> route_;
  std::size_t next_goal_ = 0;
  std::vector<Eigen::Vector2d> path_;
  std::size_t progress_ = 0;
  double last_progress_time_ = 0.0;
  double best_remaining_ = 1e9;
  double blocked_since_ = -1.0;  // a child has been in the way since then
  double backing_until_ = -1.0;  // reversing away from children until then
  int goals_reached_ = 0;
};

/// One control step of a driven run: the driver's command for the
/// simulator's true state now (the robot's pose, the children as obstacles),
/// issued to the simulated base and returned.
DriveCommand Steer(RouteDriver* driver, Simulator* simulator);

}  // namespace classmate::sim
