#pragma once
// A small navigator that lives in the tests only: the harness is built and
// tested with it before (and beside) engine/nav's Navigator. A* on the
// layered costmap (replanned every second with the scans' obstacles), pure
// pursuit along the path at up to 0.4 m/s, a turn on the spot to the goal's
// heading. No recovery, no prediction of children, no leaving zones: it
// exercises the harness, it is no benchmark.

#include <string>
#include <vector>

#include "engine/nav/astar_planner.h"
#include "engine/nav/layered_costmap.h"
#include "engine/nav/navigator.h"

namespace classmate::experiment::testing {

class TinyNavigator {
 public:
  explicit TinyNavigator(const nav::NavigatorConfig& config);
  void SetMap(const OccupancyGrid& map) { costmap_.SetStaticMap(map); }
  void SetZones(const nav::ZoneSet& zones) { costmap_.SetZones(zones); }
  void AddScan(double, const Rigid2& map_from_laser, const LaserScan& scan) { costmap_.AddScan(map_from_laser, scan); }
  void AddDepth(double, const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) {
    costmap_.AddDepth(map_from_camera, frame);
  }
  void AddDepthMarks(const std::vector<nav::DepthMark>& marks) { costmap_.AddDepthMarks(marks); }
  nav::MissionStatus Start(const nav::Mission& mission, const Rigid2& map_from_base);
  void Cancel() { End(nav::Outcome::kCancelled, "cancelled"); }
  void OnRobotStopped(const std::string& why) { End(nav::Outcome::kStopped, why); }
  nav::Velocity2 Step(double stamp, const Rigid2& map_from_base, const nav::Velocity2& measured);
  const nav::MissionStatus& status() const { return status_; }

 private:
  bool Plan(const Rigid2& from);
  void End(nav::Outcome outcome, const std::string& reason);

  nav::NavigatorConfig config_;
  nav::LayeredCostmap costmap_;
  nav::AStarPlanner planner_;
  nav::MissionStatus status_;
  nav::Goal goal_;
  std::vector<Eigen::Vector2d> path_;
  double last_plan_ = -1e9;
  bool turning_to_goal_ = false;
};

}  // namespace classmate::experiment::testing
