#pragma once
// Rooms, maps and navigators for the experiment tests.

#include <functional>
#include <memory>
#include <string>

#include "engine/experiment/navigation_experiment.h"
#include "engine/slam/map_localizer.h"
#include "engine/world/floor_plan.h"
#include "engine/world/world_loader.h"
#include "tests/experiment/tiny_navigator.h"

namespace classmate::experiment::testing {

/// A 6 m x 4 m room with a shelf in the middle of the long side and a drum;
/// `extra` YAML is appended (children:, ...).
inline std::string SmallRoomYaml(const std::string& extra = "") {
  return "version: 1\nname: small room\n"
         "floor: [[0, 0], [6, 0], [6, 4], [0, 4]]\n"
         "walls:\n  - {name: walls, points: [[0, 0], [6, 0], [6, 4], [0, 4], [0, 0]], height: 2.5}\n"
         "objects:\n"
         "  - {type: box, class: shelf, name: shelf, pose: [3.0, 1.3, 0], size: [0.4, 1.2, 1.0]}\n"
         "  - {type: cylinder, class: other, name: drum, pose: [4.8, 3.0], radius: 0.2, height: 0.6}\n"
         "robot: {start: [1.0, 2.0, 0]}\n" +
         extra;
}
inline world::World SmallRoom(const std::string& extra = "") { return world::ParseWorld(SmallRoomYaml(extra), "small.yaml"); }

/// The world's solids at the laser's height as an occupancy map (for tests
/// of the runner that need no SLAM: the CLI's experiments never do this).
inline std::shared_ptr<const OccupancyGrid> GroundTruthMap(const world::World& world) {
  const world::FloorPlan plan = world::RasterizeFloorPlan(world, 0.05, 0.15, 0.25);
  auto map = std::make_shared<OccupancyGrid>();
  map->limits = plan.limits;
  map->cells.reserve(plan.cells.size());
  for (const int c : plan.cells) {
    map->cells.push_back(c == world::FloorPlan::kOutside ? OccupancyGrid::kUnknown
                         : c == world::FloorPlan::kFree  ? std::int8_t{0}
                                                         : std::int8_t{100});
  }
  return map;
}

/// A runner's context for `world` with the classroom robot, localized on `map`.
inline TrialContext LocalizedContext(const world::World& world, std::shared_ptr<const OccupancyGrid> map) {
  const NavigationExperiment e = DefaultNavigationExperiment(world, 1, 1);
  TrialContext c;
  c.world = world;
  c.sim = e.sim;
  c.navigator = e.navigator;
  c.footprint = e.footprint;
  c.map = map;
  c.options = e.runner;
  c.pose_source = [map](const Rigid2& start) -> std::unique_ptr<slam::SlamRuntime> {
    slam::LocalizerOptions options;
    options.initial_map_from_base = start;
    return std::make_unique<slam::MapLocalizer>(slam::SlamConfig{}, map, nullptr, options);
  };
  return c;
}

inline NavigatorFactory TinyNavigators() { return MakeNavigatorFactory<TinyNavigator>(); }

/// A navigator that drives as told: `drive(t)` until `claim_at` seconds, when
/// it says "reached" (never if negative). Start may refuse with `refuse`.
class ScriptedNavigator : public NavigatorUnderTest {
 public:
  ScriptedNavigator(std::function<nav::Velocity2(double)> drive, double claim_at, std::string refuse = "")
      : drive_(std::move(drive)), claim_at_(claim_at), refuse_(std::move(refuse)) {}
  void SetMap(const OccupancyGrid&) override {}
  void SetZones(const nav::ZoneSet&) override {}
  void AddScan(double, const Rigid2&, const LaserScan&) override { ++scans; }
  void AddDepth(double, const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) override {
    ++frames;
    last_camera = map_from_camera;
    last_frame_pixels = frame.depth.size();
  }
  nav::MissionStatus Start(const nav::Mission&, const Rigid2&) override {
    status_.outcome = refuse_.empty() ? nav::Outcome::kActive : nav::Outcome::kUnreachable;
    status_.reason = refuse_;
    return status_;
  }
  void Cancel() override { End(nav::Outcome::kCancelled, "cancelled"); }
  void OnRobotStopped(const std::string& why) override { End(nav::Outcome::kStopped, why); }
  nav::Velocity2 Step(double stamp, const Rigid2&, const nav::Velocity2&) override {
    if (!status_.active()) return {};
    if (claim_at_ >= 0.0 && stamp >= claim_at_) {
      status_.outcome = nav::Outcome::kReached;
      return {};
    }
    return drive_(stamp);
  }
  const nav::MissionStatus& status() const override { return status_; }
  int scans = 0;
  int frames = 0;
  Eigen::Isometry3d last_camera = Eigen::Isometry3d::Identity();
  std::size_t last_frame_pixels = 0;

 private:
  void End(nav::Outcome o, const std::string& why) {
    if (!status_.active()) return;
    status_.outcome = o;
    status_.reason = why;
  }
  std::function<nav::Velocity2(double)> drive_;
  double claim_at_;
  std::string refuse_;
  nav::MissionStatus status_;
};

inline NavigatorFactory Scripted(std::function<nav::Velocity2(double)> drive, double claim_at = -1.0,
                                 std::string refuse = "") {
  return [=](const nav::NavigatorConfig&) -> std::unique_ptr<NavigatorUnderTest> {
    return std::make_unique<ScriptedNavigator>(drive, claim_at, refuse);
  };
}

}  // namespace classmate::experiment::testing
