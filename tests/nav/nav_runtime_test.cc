#include "engine/nav/nav_runtime.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "tests/nav/depth_test_util.h"

namespace classmate::nav {
namespace {

std::shared_ptr<const OccupancyGrid> EmptyRoom() {
  auto map = std::make_shared<OccupancyGrid>();
  map->limits = MapLimits(0.05, Eigen::Vector2d(0, 0), 100, 100);
  map->cells.assign(map->limits.num_cells(), 0);
  for (int i = 0; i < 100; ++i) {
    map->cells[map->limits.Index({i, 0})] = map->cells[map->limits.Index({i, 99})] = 100;
    map->cells[map->limits.Index({0, i})] = map->cells[map->limits.Index({99, i})] = 100;
  }
  return map;
}

Mission GoTo(double x, double y) {
  Mission m;
  m.goals.push_back({Rigid2(x, y, 0.0), "", 0.1, 10});
  return m;
}

OdometryReading Odom(double stamp, double x, double y) {
  OdometryReading r;
  r.stamp = stamp;
  r.odom_from_base = Rigid2(x, y, 0.0);
  return r;
}

struct Recorder {
  std::vector<Velocity2> sent;
  std::vector<Outcome> published;
};

TEST(NavRuntime, DrivesOnMapFromOdomTimesOdometryAndWaitsOutALinkLoss) {
  Recorder rec;
  NavRuntimeOptions options;
  options.start_thread = false;
  options.link_grace = 3.0;
  NavRuntime runtime({}, [&](const Velocity2& v) { rec.sent.push_back(v); },
                     [&](const MissionStatus& s) { rec.published.push_back(s.outcome); }, options);
  // Without odometry the pose is unknown: refused with the reason.
  runtime.SetMap(EmptyRoom(), Rigid2(1.0, 0.0, 0.0));
  MissionStatus s = runtime.Start(GoTo(4.0, 1.0));
  EXPECT_EQ(s.outcome, Outcome::kUnreachable);
  EXPECT_NE(s.reason.find("pose is not known"), std::string::npos);
  // The robot is at odom (0, 1) = map (1, 1).
  runtime.AddOdometry(Odom(0.0, 0.0, 1.0));
  ASSERT_EQ(runtime.Start(GoTo(4.0, 1.0)).outcome, Outcome::kActive);
  for (int k = 0; k < 10; ++k) runtime.StepOnce(0.05 * k);
  ASSERT_EQ(rec.sent.size(), 10u);
  EXPECT_GT(rec.sent.back().linear, 0.0);  // towards +x in the map
  // The link drops: nothing is sent, the mission waits ...
  runtime.SetLinkUp(false);
  for (int k = 10; k < 40; ++k) runtime.StepOnce(0.05 * k);
  EXPECT_EQ(rec.sent.size(), 10u);
  EXPECT_TRUE(runtime.status().active());
  // ... and resumes when it returns within the grace.
  runtime.SetLinkUp(true);
  runtime.StepOnce(2.05);
  EXPECT_EQ(rec.sent.size(), 11u);
  // Lost for longer than the grace: stopped, with the reason.
  runtime.SetLinkUp(false);
  runtime.StepOnce(2.1);
  runtime.StepOnce(5.2);
  EXPECT_EQ(runtime.status().outcome, Outcome::kStopped);
  EXPECT_EQ(runtime.status().reason, "link lost");
  EXPECT_EQ(rec.published.back(), Outcome::kStopped);
}

TEST(NavRuntime, AFrameFromTheCameraClosesWhatTheLaserPassesOver) {
  // A box of toys 10 cm high, below the LiDAR's plane, 1.5 m ahead: only the
  // camera sees it. The frame comes as the link hands it on, with the
  // camera's mounting on the LiDAR; the runtime places it at the next cycle.
  const std::vector<testing::Box3> toys = {{{2.85, 0.85, 0.0}, {3.15, 1.15, 0.10}}};
  const Rigid2 base(1.5, 1.0, 0.0);
  Eigen::Isometry3d lidar_up = Eigen::Isometry3d::Identity();
  lidar_up.translation().z() = 0.2;  // the depth layer's laser_height
  const Eigen::Isometry3d laser_from_camera = lidar_up.inverse() * testing::CameraOnRobot(Rigid2(0.0, 0.0, 0.0));
  for (const bool camera : {false, true}) {
    NavRuntimeOptions options;
    options.start_thread = false;
    NavRuntime runtime({}, [](const Velocity2&) {}, [](const MissionStatus&) {}, options);
    runtime.SetMap(EmptyRoom(), Rigid2(0.0, 0.0, 0.0));
    runtime.AddOdometry(Odom(0.0, base.x, base.y));
    if (camera) {
      runtime.AddDepth(std::make_shared<const RgbdFrame>(testing::RenderDepth(testing::CameraOnRobot(base), toys)),
                       laser_from_camera);
    }
    runtime.StepOnce(0.0);
    const MissionStatus s = runtime.Start(GoTo(3.0, 1.0));
    EXPECT_EQ(s.outcome, camera ? Outcome::kUnreachable : Outcome::kActive) << s.reason;
  }
}

TEST(NavRuntime, SendsOneStopWhenAMissionEndsThenNothing) {
  Recorder rec;
  NavRuntimeOptions options;
  options.start_thread = false;
  NavRuntime runtime({}, [&](const Velocity2& v) { rec.sent.push_back(v); }, nullptr, options);
  runtime.SetMap(EmptyRoom(), Rigid2());
  runtime.AddOdometry(Odom(0.0, 1.0, 1.0));
  ASSERT_EQ(runtime.Start(GoTo(4.0, 4.0)).outcome, Outcome::kActive);
  runtime.StepOnce(0.0);
  runtime.StepOnce(0.05);
  runtime.Cancel();
  runtime.StepOnce(0.10);
  runtime.StepOnce(0.15);
  runtime.StepOnce(0.20);
  ASSERT_EQ(rec.sent.size(), 3u);
  EXPECT_EQ(rec.sent.back().linear, 0.0);
  EXPECT_EQ(rec.sent.back().angular, 0.0);
}

TEST(NavRuntime, ItsThreadStepsTheNavigator) {
  std::atomic<int> sent{0};
  NavRuntime runtime({}, [&](const Velocity2&) { ++sent; }, nullptr);
  runtime.SetMap(EmptyRoom(), Rigid2());
  runtime.AddOdometry(Odom(0.0, 1.0, 1.0));
  ASSERT_EQ(runtime.Start(GoTo(4.0, 4.0)).outcome, Outcome::kActive);
  for (int i = 0; i < 200 && sent < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_GE(sent.load(), 3);
}

}  // namespace
}  // namespace classmate::nav
