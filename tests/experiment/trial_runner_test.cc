#include "engine/experiment/trial_runner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cli/safety_guard.h"
#include "engine/experiment/trial_sampler.h"
#include "net/sim_base.h"
#include "tests/experiment/experiment_test_util.h"

namespace classmate::experiment {
namespace {

using testing::GroundTruthMap;
using testing::LocalizedContext;
using testing::Scripted;
using testing::SmallRoom;

nav::Velocity2 Forward(double) { return {0.3, 0.0}; }

struct Room {
  explicit Room(const std::string& extra = "") : world(SmallRoom(extra)), clearance(world, 0.05, 0.04, 0.7) {}
  TrialSpec Trial(const Rigid2& start, const Rigid2& goal, const nav::ZoneSet& zones = {}) const {
    return MakeTrial(clearance, 0.2017, start, goal, zones);
  }
  TrialRunner Runner(const NavigatorFactory& navigators, const GuardFactory& guards = {}) const {
    return TrialRunner(LocalizedContext(world, GroundTruthMap(world)), navigators, guards);
  }
  world::World world;
  sim::ClearanceMap clearance;
};

TEST(TrialRunner, DrivingIntoAWallIsOneFurnitureCollision) {
  const Room room;
  // Facing the east wall (inner face x = 5.95) from 0.95 m, at 0.3 m/s for 8 s, straight to the wall.
  const TrialSpec spec = room.Trial({5.0, 1.0, 0.0}, {1.0, 3.0, 0.0});
  const TrialResult r = room.Runner(Scripted(Forward, 8.0)).Run(spec);
  EXPECT_EQ(r.furniture_collisions, 1) << ::testing::PrintToString(r.events);
  EXPECT_EQ(r.child_collisions, 0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, TrialOutcome::kReached);  // what the navigator claimed
  EXPECT_FALSE(r.within_tolerance);
  EXPECT_LT(r.min_furniture_clearance, 0.06);
}

TEST(TrialRunner, TheSafetyLayerStopsTheRobotBeforeTheWallAndTheMissionEndsStopped) {
  const Room room;
  const TrialSpec spec = room.Trial({5.0, 1.0, 0.0}, {1.0, 3.0, 0.0});
  const sim::SimConfig sim;
  // It keeps asking to drive on: after 5 s of protective stop the mission ends (as in the console).
  const TrialResult r = room.Runner(Scripted(Forward, 15.0), cli::SafetyGuards(net::DescribeBase(sim.base))).Run(spec);
  EXPECT_EQ(r.furniture_collisions, 0) << ::testing::PrintToString(r.events);
  EXPECT_EQ(r.outcome, TrialOutcome::kStopped);
  EXPECT_NE(r.reason.find("protective stop"), std::string::npos) << r.reason;
  // At least that one; the simulated LiDAR's spurious short returns (seed 000's U2) stop
  // the robot for a moment now and then too: briefer than 5 s, they are only counted.
  EXPECT_GE(r.protective_stops, 1);
  EXPECT_GT(r.min_furniture_clearance, 0.05);
  EXPECT_LT(r.time_s, 10.0);
}

TEST(TrialRunner, DrivingIntoAChildIsAChildCollision) {
  // Pip barely moves (1 cm/s) 1.2 m ahead of the robot.
  const Room room("children:\n  - {name: Pip, radius: 0.2, speed: [0.01, 0.01], cross_robot_path: 0, "
                  "waypoints: [[2.0, 3.0]]}\n");
  const TrialSpec spec = room.Trial({0.8, 3.0, 0.0}, {1.0, 1.0, 0.0});
  const TrialResult r = room.Runner(Scripted(Forward, 6.0)).Run(spec);
  EXPECT_EQ(r.child_collisions, 1) << ::testing::PrintToString(r.events);
  EXPECT_EQ(r.furniture_collisions, 0) << ::testing::PrintToString(r.events);
  ASSERT_TRUE(r.min_child_clearance.has_value());
  EXPECT_LT(*r.min_child_clearance, 0.01);
}

TEST(TrialRunner, DrivingThroughANoGoZoneIsAnEntry) {
  const Room room;
  nav::ZoneSet zones;
  zones.no_go.push_back({"paint corner", {{1.8, 2.6}, {2.2, 2.6}, {2.2, 3.4}, {1.8, 3.4}}});
  const TrialSpec spec = room.Trial({1.0, 3.0, 0.0}, {1.0, 1.0, 0.0}, zones);
  const TrialResult r = room.Runner(Scripted(Forward, 6.0)).Run(spec);
  EXPECT_EQ(r.zone_entries, 1) << ::testing::PrintToString(r.events);
  EXPECT_FALSE(r.success);
}

TEST(TrialRunner, ANavigatorThatNeverArrivesTimesOutAtTheLimit) {
  const Room room;
  const TrialSpec spec = room.Trial({1.0, 2.0, 0.0}, {1.0, 3.2, 0.0});
  EXPECT_NEAR(spec.optimal_length, 1.2, 1e-9);
  EXPECT_NEAR(spec.time_limit, 2 * 1.2 / 0.45 + 10, 1e-9);
  const TrialResult r = room.Runner(Scripted([](double) { return nav::Velocity2{}; })).Run(spec);
  EXPECT_EQ(r.outcome, TrialOutcome::kTimeout);
  EXPECT_GE(r.time_s, spec.time_limit);
  EXPECT_LT(r.time_s, spec.time_limit + 0.05 + 1e-9);  // the first control cycle at or past the limit
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.path_length, 0.0);
}

TEST(TrialRunner, AGoalRefusedAtTheStartEndsTheTrialThere) {
  const Room room;
  const TrialSpec spec = room.Trial({1.0, 2.0, 0.0}, {5.0, 2.0, 0.0});
  const TrialResult r = room.Runner(Scripted(Forward, -1.0, "goal in a wall")).Run(spec);
  EXPECT_EQ(r.outcome, TrialOutcome::kUnreachable);
  EXPECT_EQ(r.reason, "goal in a wall");
  EXPECT_EQ(r.time_s, 0.0);
  EXPECT_EQ(r.path_length, 0.0);
}

TEST(TrialRunner, AClaimOfReachedFarFromTheGoalIsNoSuccess) {
  const Room room;
  const TrialSpec spec = room.Trial({1.0, 2.0, 0.0}, {5.0, 2.0, 0.0});
  const TrialResult r = room.Runner(Scripted(Forward, 0.0)).Run(spec);
  EXPECT_EQ(r.outcome, TrialOutcome::kReached);
  EXPECT_FALSE(r.within_tolerance);
  EXPECT_FALSE(r.success);
  EXPECT_NEAR(r.goal_distance, 4.0, 0.01);
}

TEST(TrialRunner, TheCamerasFramesReachTheNavigatorAtTheCamerasPose) {
  struct Seen {
    int frames = 0;
    std::size_t pixels = 0;
    Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
    Rigid2 base;
  };
  struct Watcher : testing::ScriptedNavigator {
    explicit Watcher(std::shared_ptr<Seen> s) : ScriptedNavigator(Forward, 2.0), seen(std::move(s)) {}
    void AddDepth(double, const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) override {
      ++seen->frames;
      seen->pixels = frame.depth.size();
      seen->camera = map_from_camera;
    }
    nav::Velocity2 Step(double stamp, const Rigid2& pose, const nav::Velocity2& v) override {
      seen->base = pose;
      return ScriptedNavigator::Step(stamp, pose, v);
    }
    std::shared_ptr<Seen> seen;
  };
  const Room room;
  auto seen = std::make_shared<Seen>();
  const NavigatorFactory watchers = [seen](const nav::NavigatorConfig&) -> std::unique_ptr<NavigatorUnderTest> {
    return std::make_unique<Watcher>(seen);
  };
  const TrialResult r = room.Runner(watchers).Run(room.Trial({1.0, 2.0, 0.0}, {5.0, 2.0, 0.0}));
  // The navigator's work is timed for each of its control cycles (t = 0 to 2 s at 20 Hz).
  EXPECT_EQ(r.cycle_cpu_ms.size(), 41u);
  EXPECT_EQ(r.cycle_wall_ms.size(), r.cycle_cpu_ms.size());
  const sim::SimConfig sim;
  EXPECT_NEAR(seen->frames, 2.0 * sim.camera.rate_hz, 3);  // 15 Hz for the 2 s it drove (and a little settling)
  EXPECT_EQ(seen->pixels, static_cast<std::size_t>(sim.camera.width * sim.camera.height));
  // The optical axis looks ahead along the robot's heading, 5 degrees down,
  // from 0.65 m above the floor (LiDAR 0.2 m + mount 0.45 m).
  const Eigen::Vector3d axis = seen->camera.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(seen->camera.translation().z(), sim.lidar_height + sim.camera_mount.epsilon.z(), 1e-9);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), seen->base.theta, 0.05);
  EXPECT_NEAR(std::asin(-axis.z()), 5.0 * M_PI / 180.0, 1e-6);
}

TEST(TrialRunner, TheTestNavigatorReachesAGoalBehindTheShelfRepeatably) {
  const Room room;
  const TrialSpec spec = room.Trial({1.0, 1.0, 0.0}, {5.0, 1.0, M_PI / 2});
  const sim::SimConfig sim;
  const TrialRunner runner = room.Runner(testing::TinyNavigators(), cli::SafetyGuards(net::DescribeBase(sim.base)));
  const TrialResult r = runner.Run(spec);
  EXPECT_TRUE(r.success) << ToString(r.outcome) << " " << r.reason << " " << ::testing::PrintToString(r.events)
                         << " at " << r.goal_distance << " m, " << r.goal_yaw_error_deg << " deg";
  EXPECT_GE(r.path_ratio, 0.99);
  EXPECT_LT(r.path_ratio, 1.4);
  EXPECT_LT(r.time_s, spec.time_limit);
  const TrialResult again = runner.Run(spec);
  EXPECT_EQ(again.path_length, r.path_length);
  EXPECT_EQ(again.time_s, r.time_s);
}

}  // namespace
}  // namespace classmate::experiment
