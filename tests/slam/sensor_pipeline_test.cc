#include "engine/slam/sensor_pipeline.h"

#include "engine/slam/local_slam.h"
#include "engine/slam/slam_2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace classmate::slam {
namespace {

// A straight wall 2 m ahead seen by a 90-beam scan over +-45 degrees.
LaserScan WallScan(double stamp, double distance) {
  LaserScan s;
  s.stamp = stamp;
  s.angle_min = static_cast<float>(-M_PI / 4);
  s.angle_increment = static_cast<float>(M_PI / 2 / 89);
  s.angle_max = s.angle_min + 89 * s.angle_increment;
  s.range_min = 0.1f;
  s.range_max = 10.0f;
  for (int i = 0; i < 90; ++i) s.ranges.push_back(static_cast<float>(distance / std::cos(s.AngleOf(i))));
  return s;
}

OdometryReading Odom(double stamp, double x) {
  OdometryReading o;
  o.stamp = stamp;
  o.odom_from_base = Rigid2(x, 0.0, 0.0);
  o.linear_velocity = 1.0;
  return o;
}

TEST(SensorPipeline, AScanWaitsForTheOdometryAfterItAndIsInterpolated) {
  std::vector<LocalResult> results;
  LocalSlam local{SlamConfig{}};
  SensorPipeline p(
      0.3, [&](const OdometryReading& o) { local.AddOdometry(o); },
      [&](const LaserScan& s, const Rigid2& b) { results.push_back(local.AddScan(s, b)); });
  p.AddOdometry(Odom(0.0, 0.0));
  p.AddScan(WallScan(0.5, 2.0), Rigid2());
  EXPECT_TRUE(results.empty()) << "the odometry after the scan has not arrived";
  p.AddOdometry(Odom(1.0, 1.0));
  ASSERT_EQ(results.size(), 1u) << "processed as soon as the odometry after it is in";
  EXPECT_NEAR(results[0].odom_from_base.x, 0.5, 1e-9);
}

TEST(SensorPipeline, ScansOfARobotWithoutOdometryAreProcessedAtOnce) {
  std::vector<LocalResult> results;
  LocalSlam local{SlamConfig{}};
  SensorPipeline p(
      0.3, [&](const OdometryReading& o) { local.AddOdometry(o); },
      [&](const LaserScan& s, const Rigid2& b) { results.push_back(local.AddScan(s, b)); });
  p.AddScan(WallScan(0.0, 2.0), Rigid2());
  p.AddScan(WallScan(0.1, 2.0), Rigid2());
  EXPECT_EQ(results.size(), 2u);
}

TEST(SensorPipeline, TheLaserMountingMovesTheScanIntoTheBaseFrame) {
  // The laser sits 0.3 m ahead of base_link: a wall 2 m from the laser is
  // 2.3 m from the base. Two robots, one with the mounting declared, map
  // the same wall; the base poses agree, the scan points differ by 0.3 m.
  std::vector<LocalResult> results;
  LocalSlam local{SlamConfig{}};
  SensorPipeline p(
      0.3, [&](const OdometryReading& o) { local.AddOdometry(o); },
      [&](const LaserScan& s, const Rigid2& b) { results.push_back(local.AddScan(s, b)); });
  const Rigid2 base_from_laser(0.3, 0.0, 0.0);
  for (int k = 0; k < 5; ++k) {
    p.AddOdometry(Odom(0.1 * k, 0.05 * k));
    p.AddScan(WallScan(0.1 * k + 0.05, 2.0 - 0.05 * k - 0.025), base_from_laser);
  }
  p.Flush();
  ASSERT_EQ(results.size(), 5u);
  ASSERT_TRUE(results[0].insertion.has_value());
  const NodeData& node = *results[0].insertion->node;
  EXPECT_EQ(node.base_from_laser.x, 0.3);
  // The first scan sees the wall 1.975 m from the laser. Matching points are
  // in the base frame (0.3 m further), the map keeps the laser frame.
  double nearest = 1e9;
  for (const Eigen::Vector2d& q : node.filtered) nearest = std::min(nearest, q.x());
  EXPECT_NEAR(nearest, 2.275, 1e-4);
  nearest = 1e9;
  for (const Eigen::Vector2d& q : node.returns) nearest = std::min(nearest, q.x());
  EXPECT_NEAR(nearest, 1.975, 1e-4);
  // Local SLAM tracks base_link: the wall stays put, so the base moved 0.2 m.
  EXPECT_NEAR(results.back().local_from_base.x, 0.2, 0.01);
}

// Three returns: too few to match, so a scan's pose is its odometry prediction.
LaserScan SparseScan(double stamp) {
  LaserScan s = WallScan(stamp, 1.0);
  for (std::size_t i = 3; i < s.ranges.size(); ++i) s.ranges[i] = LaserScan::kNoReturn;
  return s;
}

// Odometry that pauses for longer than the online latency window (logs do:
// intel's pauses up to 3.1 s) while the robot has stopped.
void FeedAPause(Slam2D* slam) {
  OdometryReading moving = Odom(0.0, 0.0);
  moving.linear_velocity = 0.5;
  slam->AddOdometry(moving);
  slam->AddScan(SparseScan(0.05));
  moving.stamp = 0.1;
  moving.odom_from_base = Rigid2(0.05, 0.0, 0.0);
  slam->AddOdometry(moving);
  slam->AddScan(SparseScan(1.0));  // in the pause
  slam->AddScan(SparseScan(2.4));
  OdometryReading stopped = Odom(2.5, 0.05);
  stopped.linear_velocity = 0.0;
  slam->AddOdometry(stopped);
  slam->AddScan(SparseScan(2.6));
  stopped.stamp = 2.7;
  slam->AddOdometry(stopped);
  slam->Finish();
}

TEST(SensorPipeline, TheBatchEngineWaitsForOdometryThroughAPauseLongerThanTheWindow) {
  SlamConfig config;
  ASSERT_LT(config.collator_window, 2.4) << "the pause must outlast the online window";
  Slam2D slam(config);
  FeedAPause(&slam);
  const std::vector<TrajectoryPose> poses = slam.Trajectory();
  ASSERT_EQ(poses.size(), 4u);
  // Interpolated between the readings around the pause: the robot stood at
  // 0.05 m (0.025 m from the first scan's pose). Extrapolated at 0.5 m/s it
  // would have been put about 0.45 m further.
  EXPECT_NEAR(poses[1].map_from_base.x, 0.025, 1e-6);
  EXPECT_NEAR(poses[2].map_from_base.x, 0.025, 1e-6);
  EXPECT_NEAR(poses[3].map_from_base.x, 0.025, 1e-6);
}

}  // namespace
}  // namespace classmate::slam
