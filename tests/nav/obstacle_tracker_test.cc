#include "engine/nav/obstacle_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace classmate::nav {
namespace {

// A scan from the origin seeing a wall at x = 3 (in the map) and a round
// object of `radius` at `centre` (not in the map).
LaserScan See(const Eigen::Vector2d& centre, double radius) {
  LaserScan scan;
  scan.angle_min = -M_PI / 2;
  scan.angle_increment = M_PI / 360;
  scan.angle_max = M_PI / 2;
  scan.range_min = 0.05;
  scan.range_max = 10;
  for (int i = 0; i <= 360; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double r = d.x() > 1e-6 ? 3.0 / d.x() : 1e9;
    // Ray-circle intersection.
    const double b = d.dot(centre), c = centre.squaredNorm() - radius * radius, disc = b * b - c;
    if (disc >= 0 && b - std::sqrt(disc) > 0) r = std::min(r, b - std::sqrt(disc));
    scan.ranges.push_back(r < 10 ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
  }
  return scan;
}

OccupancyGrid WallMap() {
  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(-1, -6), 100, 240);
  map.cells.assign(map.limits.num_cells(), 0);
  for (int y = 0; y < 240; ++y) map.cells[map.limits.Index({80, y})] = 100;  // x in [3.0, 3.05)
  return map;
}

TEST(ObstacleTracker, IgnoresTheMapAndTracksAMovingChildWithItsVelocity) {
  ObstacleTracker tracker;
  tracker.SetMap(WallMap());
  Eigen::Vector2d child(1.5, -1.0);
  const Eigen::Vector2d velocity(0.0, 0.8);
  for (int k = 0; k <= 20; ++k) {
    tracker.Update(0.1 * k, Rigid2(), See(child, 0.15));
    child += 0.1 * velocity;
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);  // the wall is the map, not a track
  const TrackedObstacle& t = tracker.tracks()[0];
  EXPECT_TRUE(t.dynamic);
  EXPECT_NEAR(t.velocity.x(), 0.0, 0.1);
  EXPECT_NEAR(t.velocity.y(), 0.8, 0.1);
  EXPECT_NEAR(t.position.x(), 1.5, 0.1);
  EXPECT_NEAR(t.position.y(), child.y() - 0.1 * velocity.y(), 0.15);
  EXPECT_NEAR(t.radius, 0.15, 0.07);
  EXPECT_GE(t.hits, 20);
}

TEST(ObstacleTracker, AStandingObjectIsNotDynamicAndAVanishedOneIsDropped) {
  ObstacleTracker tracker;
  tracker.SetMap(WallMap());
  for (int k = 0; k < 10; ++k) tracker.Update(0.1 * k, Rigid2(), See({2.0, 0.5}, 0.1));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_FALSE(tracker.tracks()[0].dynamic);
  EXPECT_LT(tracker.tracks()[0].velocity.norm(), 0.05);
  // Gone: only the wall is seen for a second.
  for (int k = 10; k < 20; ++k) tracker.Update(0.1 * k, Rigid2(), See({20.0, 0.0}, 0.1));
  EXPECT_TRUE(tracker.tracks().empty());
}

}  // namespace
}  // namespace classmate::nav
