#pragma once
// The local controller: a dynamic-window sampler (Fox, Burgard & Thrun
// 1997, as Nav2's DWB). Velocities reachable within one window from the
// measured one are rolled out over `horizon`; a rollout is admissible when
// the footprint never touches a lethal cell and never comes within
// `person_clearance` of a person's predicted position (constant velocity)
// in its first `person_horizon` seconds; nearness over the whole rollout is
// a cost. Among the admissible ones the lowest cost wins: distance of the
// rollout's end to a carrot on the path, distance to the path, heading to
// the carrot, the costmap's cost under the rollout, nearness to people, and
// a preference for speed. The speed is capped by the speed layer and, within
// `child_slow_radius` of a person (any tracked obstacle the size of one, or
// one seen moving), by `child_slow_speed`, with a braking profile before.

#include <string>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/nav/costmap.h"
#include "engine/nav/footprint.h"
#include "engine/nav/layered_costmap.h"
#include "engine/nav/navigator.h"
#include "engine/nav/tracked_obstacle.h"
#include "engine/nav/velocity.h"

namespace classmate::nav {

struct ControlRequest {
  Rigid2 map_from_base;
  Velocity2 measured;
  const std::vector<Eigen::Vector2d>* path = nullptr;  ///< map, the rest of the path to the goal
  const LayeredCostmap* costmap = nullptr;
  /// The grid rollouts are checked against; null: costmap->costmap() (a
  /// robot leaving a no-go zone drives on costmap->without_keepout()).
  const Costmap* grid = nullptr;
  const std::vector<TrackedObstacle>* obstacles = nullptr;
};

struct ControlResult {
  Velocity2 command;
  bool blocked = false;      ///< no admissible rollout moves the robot
  bool waiting_for_person = false;  ///< blocked, and people are near: they may pass
  std::string reason;
  double speed_cap = 0.0;    ///< m/s allowed this cycle
  double nearest_person = 1e9;  ///< m from base_link to the nearest person's surface
  int admissible = 0;        ///< rollouts that passed
};

/// Whether a tracked obstacle is treated as a person: recognised as one,
/// seen moving, or (not recognised) small enough to be one.
bool PersonLike(const TrackedObstacle& obstacle);

class DwaController {
 public:
  DwaController(ControllerConfig config, double control_period);
  ControlResult Compute(const ControlRequest& request) const;
  /// Whether the footprint at `pose` touches a lethal cell (fast path by the
  /// centre cell's inflated cost, the polygon where that cannot decide).
  bool Collides(const LayeredCostmap& layers, const Costmap& grid, const Rigid2& pose) const;
  const ControllerConfig& config() const { return config_; }

 private:
  double SpeedCap(const ControlRequest& request, double* nearest_person) const;

  ControllerConfig config_;
  double control_period_;
};

}  // namespace classmate::nav
