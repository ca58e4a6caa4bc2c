// The pipeline with the static map: what the map holds (walls cut into
// pieces by what stands before them, mapped posts) is left out of tracking,
// so a child walking along a wall behind a row of posts keeps one identity.

#include "engine/perception/pipeline.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>

#include "tests/perception/disc_scan.h"

namespace classmate::perception {
namespace {

constexpr double kRoom = 6.0;

// Posts at y = 4.5 every 0.5 m: they cut the far wall into short pieces
// (shorter than GeometryConfig::max_extent, so obstacles to the laser).
std::vector<std::pair<Eigen::Vector2d, double>> Posts() {
  std::vector<std::pair<Eigen::Vector2d, double>> posts;
  for (double x = 1.0; x <= 5.01; x += 0.5) posts.push_back({{x, 4.5}, 0.03});
  return posts;
}

// The room as SLAM would map it: walls and posts occupied, the rest free.
std::shared_ptr<const OccupancyGrid> RoomMap() {
  auto map = std::make_shared<OccupancyGrid>();
  map->limits = MapLimits(0.05, {-0.5, -0.5}, 140, 140);
  map->cells.assign(map->limits.num_cells(), 0);
  for (int y = 0; y < map->limits.height; ++y) {
    for (int x = 0; x < map->limits.width; ++x) {
      const Eigen::Vector2d c = map->limits.CenterOf({x, y});
      bool occupied = std::abs(c.x()) < 0.05 || std::abs(c.y()) < 0.05 ||
                      std::abs(c.x() - kRoom) < 0.05 || std::abs(c.y() - kRoom) < 0.05;
      for (const auto& [p, r] : Posts()) occupied |= (c - p).norm() < r + 0.03;
      const bool outside = c.x() < -0.05 || c.y() < -0.05 || c.x() > kRoom + 0.05 ||
                           c.y() > kRoom + 0.05;
      map->cells[map->limits.Index({x, y})] =
          outside ? OccupancyGrid::kUnknown : (occupied ? 100 : 0);
    }
  }
  return map;
}

struct Walk {
  std::set<int> child_ids;       // confirmed tracks on the child
  std::set<int> other_ids;       // confirmed tracks elsewhere
  int mapped_dropped = 0;
};

// A child (radius 0.2) walks along the far wall, behind the posts, at
// 0.5 m/s; the robot stands at (3, 1). One perception step per 0.2 s.
Walk WalkBehindThePosts(std::shared_ptr<const OccupancyGrid> map) {
  PerceptionPipeline pipeline;
  pipeline.SetMap(std::move(map));
  const Eigen::Vector2d robot(3.0, 1.0);
  RgbdFrame frame;  // no depth: the laser alone
  Walk walk;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.2 * k;
    const Eigen::Vector2d child(1.0 + 0.5 * t, 5.2);
    auto discs = Posts();
    discs.push_back({child, 0.2});
    LaserScan scan = testing::DiscScan(robot, discs, kRoom);
    scan.stamp = t;
    pipeline.AddScan(Rigid2(robot.x(), robot.y(), 0.0), scan);
    frame.stamp = t;
    const PerceptionStep step = pipeline.AddFrame(Eigen::Isometry3d::Identity(), frame);
    walk.mapped_dropped += step.mapped_dropped;
    if (k < 3) continue;  // tracks are confirmed after two hits
    for (const Obstacle& o : step.tracks) {
      ((o.centre2d() - child).norm() < 0.35 ? walk.child_ids : walk.other_ids).insert(o.track_id);
    }
  }
  return walk;
}

TEST(PerceptionPipeline, WhatTheMapHoldsIsNotTrackedAndTheChildKeepsOneIdentity) {
  const Walk mapped = WalkBehindThePosts(RoomMap());
  EXPECT_GT(mapped.mapped_dropped, 40) << "posts and wall pieces, every step";
  EXPECT_EQ(mapped.child_ids.size(), 1u) << "one identity for the whole walk";
  EXPECT_TRUE(mapped.other_ids.empty()) << "nothing else moves or is new";

  const Walk bare = WalkBehindThePosts(nullptr);
  EXPECT_EQ(bare.mapped_dropped, 0);
  EXPECT_GT(bare.other_ids.size(), 5u) << "without a map, posts and wall pieces are tracks";
}

}  // namespace
}  // namespace classmate::perception
