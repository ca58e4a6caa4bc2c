// The live 3D map: keyframes only where the robot moved and saw something
// new, memory bounded, a newer view of a place replacing the older, keyframes
// moving with their graph nodes; the mapper
// thread places frames where SLAM has the robot at the frame's stamp.

#include "engine/cloud/live_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/cloud/cloud_mapper.h"

namespace classmate::cloud {
namespace {

// A 40 x 30 frame of a surface 2 m along the camera's z, 10 cm voxels.
RgbdFrame Wall(double stamp = 0.0) {
  RgbdFrame f;
  f.stamp = stamp;
  f.intrinsics = {40, 30, 20.0, 20.0, 19.5, 14.5};
  f.depth.assign(40 * 30, 2000);
  f.rgb.assign(40 * 30 * 3, 90);
  return f;
}

// The camera looking along the base's x (optical z forward, x right, y down).
Eigen::Isometry3d ForwardCamera() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  t.translation() = Eigen::Vector3d(0.1, 0.0, 0.5);
  return t;
}

LiveCloudConfig TestConfig() {
  LiveCloudConfig c;
  c.voxel.voxel = 0.1;
  c.voxel.stride = 1;
  c.min_new_share = 0.2;
  return c;
}

Eigen::Vector3f Mean(const std::vector<ColouredPoint>& points) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (const ColouredPoint& p : points) sum += p.xyz;
  return sum / static_cast<float>(std::max<std::size_t>(1, points.size()));
}

TEST(LiveCloud, AKeyframeNeedsMotionAndSomethingNew) {
  LiveCloud cloud(TestConfig());
  EXPECT_TRUE(cloud.Offer(Wall(), ForwardCamera(), Rigid2(), -1, Rigid2()));
  const std::size_t n = cloud.stats().points;
  EXPECT_GT(n, 900u);
  // The same view again: the robot has not moved.
  EXPECT_FALSE(cloud.Offer(Wall(), ForwardCamera(), Rigid2(0.05, 0.0, 0.0), -1, Rigid2()));
  EXPECT_EQ(cloud.stats().frames_too_close, 1u);
  // Moved 30 cm sideways: the same wall, 7 % of it new.
  EXPECT_FALSE(cloud.Offer(Wall(), ForwardCamera(), Rigid2(0.0, 0.3, 0.0), -1, Rigid2()));
  EXPECT_EQ(cloud.stats().frames_nothing_new, 1u);
  // Turned round: another wall.
  EXPECT_TRUE(cloud.Offer(Wall(), ForwardCamera(), Rigid2(0.0, 0.0, M_PI), -1, Rigid2()));
  const LiveCloudStats s = cloud.stats();
  EXPECT_EQ(s.keyframes, 2);
  EXPECT_GT(s.points, n + 800);
  // The points are where the camera looked: 2 m ahead (+x) and 2 m behind, 0.5 m up at the centre.
  const std::vector<ColouredPoint> points = cloud.Points();
  int ahead = 0, behind = 0;
  for (const ColouredPoint& p : points) {
    ahead += std::abs(p.xyz.x() - 2.1f) < 0.06f;
    behind += std::abs(p.xyz.x() + 2.1f) < 0.06f;
  }
  EXPECT_GT(ahead, 900);
  EXPECT_GT(behind, 900);
  EXPECT_NEAR(Mean(points).z(), 0.5, 0.05);
}

TEST(LiveCloud, KeyframesMoveWithTheirNodes) {
  LiveCloud cloud(TestConfig());
  // Seen from (1, 0), hung on node 7 which was at (1, 0) too.
  ASSERT_TRUE(
      cloud.Offer(Wall(), ForwardCamera(), Rigid2(1.0, 0.0, 0.0), 7, Rigid2(1.0, 0.0, 0.0)));
  const Eigen::Vector3f before = Mean(cloud.Points());
  const std::uint64_t version = cloud.version();
  // The graph moves node 7 by 0.5 m in y and turns it 90 degrees.
  const bool moved = cloud.Reposition([](int id) -> std::optional<Rigid2> {
    if (id == 7) return Rigid2(1.0, 0.5, M_PI / 2);
    return std::nullopt;
  });
  EXPECT_TRUE(moved);
  EXPECT_GT(cloud.version(), version);
  const Eigen::Vector3f after = Mean(cloud.Points());
  // 2.1 m ahead of the node: from (3.1, 0) to (1, 0.5 + 2.1).
  EXPECT_NEAR(before.x(), 3.1, 0.05);
  EXPECT_NEAR(after.x(), 1.0, 0.05);
  EXPECT_NEAR(after.y(), 2.6, 0.05);
  EXPECT_EQ(cloud.stats().recompositions, 1u);
  // Nothing moved: nothing composed again; a node gone keeps its keyframe where it was.
  EXPECT_FALSE(
      cloud.Reposition([](int) { return std::optional<Rigid2>(Rigid2(1.0, 0.5, M_PI / 2)); }));
  EXPECT_FALSE(cloud.Reposition([](int) { return std::optional<Rigid2>(); }));
  EXPECT_NEAR(Mean(cloud.Points()).y(), 2.6, 0.05);
  // Detached, the keyframes no longer follow node ids.
  cloud.Detach();
  EXPECT_FALSE(cloud.Reposition([](int) { return std::optional<Rigid2>(Rigid2()); }));
}

TEST(LiveCloud, MemoryIsBoundedAndWhatDoesNotFitIsCounted) {
  LiveCloudConfig c = TestConfig();
  c.max_keyframe_points = 1500;  // one wall, not two
  LiveCloud cloud(c);
  EXPECT_TRUE(cloud.Offer(Wall(), ForwardCamera(), Rigid2(), -1, Rigid2()));
  EXPECT_FALSE(cloud.Offer(Wall(), ForwardCamera(), Rigid2(0.0, 0.0, M_PI), -1, Rigid2()));
  LiveCloudStats s = cloud.stats();
  EXPECT_EQ(s.frames_no_room, 1u);
  EXPECT_LE(s.keyframe_points, 1500u);
  // The composed cloud has its own bound.
  c.max_keyframe_points = 1'000'000;
  c.voxel.max_voxels = 1000;
  LiveCloud small(c);
  small.Offer(Wall(), ForwardCamera(), Rigid2(), -1, Rigid2());
  s = small.stats();
  EXPECT_EQ(s.points, 1000u);
  EXPECT_GT(s.dropped_points, 0u);
  small.Clear();
  EXPECT_EQ(small.stats().points, 0u);
  EXPECT_EQ(small.stats().keyframes, 0);
}

// A wall `wall_depth_mm` ahead with a box `box_depth_mm` ahead in front of
// image columns [from, to).
RgbdFrame WallWithBox(int from, int to, std::uint16_t box_depth_mm, std::uint16_t wall_depth_mm) {
  RgbdFrame f = Wall();
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 40; ++u) {
      f.depth[static_cast<std::size_t>(v * 40 + u)] = u >= from && u < to ? box_depth_mm : wall_depth_mm;
    }
  }
  return f;
}

// Points 1.6 m ahead (the box's front) to the robot's left (+y) and right.
std::pair<int, int> BoxPoints(const std::vector<ColouredPoint>& points) {
  int left = 0, right = 0;
  for (const ColouredPoint& p : points) {
    if (std::abs(p.xyz.x() - 1.6f) > 0.06f) continue;
    left += p.xyz.y() > 0.1f;
    right += p.xyz.y() < -0.1f;
  }
  return {left, right};
}

TEST(LiveCloud, ANewerViewOfAPlaceReplacesTheOlderOne) {
  LiveCloudConfig c = TestConfig();
  c.min_new_share = 0.05;
  c.max_keyframe_points = 1500;  // one view, not two
  LiveCloud cloud(c);
  // From the origin: a box 1.5 m ahead at the left edge of the image (+y).
  ASSERT_TRUE(cloud.Offer(WallWithBox(0, 4, 1500, 2000), ForwardCamera(), Rigid2(), -1, Rigid2()));
  EXPECT_GT(BoxPoints(cloud.Points()).first, 10);
  EXPECT_EQ(BoxPoints(cloud.Points()).second, 0);
  // Turned round, another place: the budget is full.
  EXPECT_FALSE(cloud.Offer(Wall(), ForwardCamera(), Rigid2(0.0, 0.0, M_PI), -1, Rigid2()));
  EXPECT_EQ(cloud.stats().frames_no_room, 1u);
  // Back: the box was moved to the right edge; the wall shows where it stood.
  ASSERT_TRUE(cloud.Offer(WallWithBox(36, 40, 1500, 2000), ForwardCamera(), Rigid2(), -1, Rigid2()));
  LiveCloudStats s = cloud.stats();
  EXPECT_EQ(s.keyframes, 1);
  EXPECT_EQ(s.keyframes_replaced, 1u);
  EXPECT_EQ(s.frames_no_room, 1u) << "the newer view of a known place fits";
  EXPECT_LE(s.keyframe_points, 1500u);
  const auto [left, right] = BoxPoints(cloud.Points());
  EXPECT_EQ(left, 0) << "where the box was, the map shows the wall";
  EXPECT_GT(right, 10) << "and the box where it is now";
  // Seen from the same place, a view that shares too little with the last
  // one (the wall 0.5 m nearer, half the image a box) does not replace it.
  c.max_keyframe_points = 1'000'000;
  LiveCloud roomy(c);
  ASSERT_TRUE(roomy.Offer(Wall(), ForwardCamera(), Rigid2(), -1, Rigid2()));
  ASSERT_TRUE(roomy.Offer(Wall(), ForwardCamera(), Rigid2(0.0, 0.0, M_PI), -1, Rigid2()));
  ASSERT_TRUE(roomy.Offer(WallWithBox(0, 20, 1000, 1500), ForwardCamera(), Rigid2(), -1, Rigid2()));
  s = roomy.stats();
  EXPECT_EQ(s.keyframes, 3);
  EXPECT_EQ(s.keyframes_replaced, 0u);
}

std::shared_ptr<slam::SlamSnapshot> Snapshot(const Rigid2& map_from_odom, const Rigid2& node_pose) {
  auto s = std::make_shared<slam::SlamSnapshot>();
  s->mode = slam::SlamMode::kMapping;
  s->map_from_odom = map_from_odom;
  s->map_from_base = s->map_from_laser = map_from_odom;
  auto global = std::make_shared<slam::GlobalState>();
  global->nodes.push_back({0, 1.0, node_pose});
  s->global = global;
  return s;
}

TEST(CloudMapper, PlacesFramesWhereSlamHasTheRobotAndFollowsTheGraph) {
  CloudMapperOptions options;
  options.cloud = TestConfig();
  options.exclude_people = false;
  options.laser_height = 0.0;  // the camera's mount is given on the base here
  int published = 0;
  CloudMapper mapper([&published](std::shared_ptr<const CloudSnapshot>) { ++published; }, options);
  // Without SLAM's snapshot a frame has no place.
  mapper.AddFrame(std::make_shared<RgbdFrame>(Wall(1.0)), ForwardCamera());
  mapper.Flush();
  ASSERT_TRUE(mapper.Latest());
  EXPECT_EQ(mapper.Latest()->frames_unplaced, 1u);
  EXPECT_EQ(mapper.Latest()->stats.points, 0u);
  // Odometry: the robot drove from 0 to 2 m along x in 2 s; SLAM's map frame is odometry's shifted
  // 1 m in y.
  for (int i = 0; i <= 20; ++i) {
    OdometryReading r;
    r.stamp = 0.1 * i;
    r.odom_from_base = Rigid2(0.1 * i, 0.0, 0.0);
    mapper.AddOdometry(r);
  }
  mapper.OnSnapshot(Snapshot(Rigid2(0.0, 1.0, 0.0), Rigid2(1.0, 1.0, 0.0)));
  mapper.AddFrame(std::make_shared<RgbdFrame>(Wall(1.0)), ForwardCamera());  // at 1 m in odometry
  mapper.Flush();
  std::shared_ptr<const CloudSnapshot> cloud = mapper.Latest();
  ASSERT_EQ(cloud->stats.keyframes, 1);
  Eigen::Vector3f mean = Mean(*cloud->points);
  EXPECT_NEAR(mean.x(), 1.0 + 2.1, 0.05);
  EXPECT_NEAR(mean.y(), 1.0, 0.05);
  // A loop closure moves the frame's node 1 m back in x: the cloud follows.
  mapper.OnSnapshot(Snapshot(Rigid2(-1.0, 1.0, 0.0), Rigid2(0.0, 1.0, 0.0)));
  mapper.Flush();
  cloud = mapper.Latest();
  mean = Mean(*cloud->points);
  EXPECT_NEAR(mean.x(), 2.1, 0.05);
  EXPECT_EQ(cloud->stats.recompositions, 1u);
  EXPECT_GE(published, 3);
  // A new map: empty again.
  mapper.Reset();
  mapper.Flush();
  EXPECT_EQ(mapper.Latest()->stats.points, 0u);
}

}  // namespace
}  // namespace classmate::cloud
