#pragma once
// The children: agents that walk between waypoints or at random, pause, and
// now and then head across the robot's path. They slide around walls and
// furniture using the clearance map and wait when the robot or another child
// is in the way.

#include <Eigen/Core>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/sim/clearance_map.h"
#include "engine/sim/random.h"
#include "engine/world/world.h"

namespace classmate::sim {

struct AgentState {
  int object_id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0.0;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, zero while pausing
  bool pausing = true;
  bool crossing = false;  ///< this leg heads across the robot's path
};

class Children {
 public:
  Children(const world::World& world, const ClearanceMap& clearance, const Random& rng);

  /// Advances every child by dt given the robot's true pose.
  void Step(double dt, const Rigid2& map_from_robot, double robot_radius);

  const std::vector<AgentState>& agents() const { return agents_; }
  const std::vector<world::ChildSpec>& specs() const { return specs_; }

 private:
  struct Plan {
    Eigen::Vector2d target = Eigen::Vector2d::Zero();
    double speed = 0.5, pause_left = 0.0, blocked_for = 0.0;
    std::size_t next_waypoint = 1;
  };
  void NewLeg(std::size_t i, const Rigid2& robot);
  bool LegClear(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double r) const;
  bool Free(std::size_t i, const Eigen::Vector2d& p, const Rigid2& robot, double robot_radius) const;

  const ClearanceMap& clearance_;
  std::vector<world::ChildSpec> specs_;
  std::vector<AgentState> agents_;
  std::vector<Plan> plans_;
  Random rng_;
  Eigen::AlignedBox2d bounds_;
};

/// Adds or removes children so that the world has exactly `count`; new ones
/// walk at random from free places chosen with `seed`.
void SetChildCount(world::World* world, const ClearanceMap& clearance, int count, std::uint64_t seed);

}  // namespace classmate::sim
