#include "engine/experiment/free_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/world/world_loader.h"

namespace classmate::experiment {
namespace {

// 6 m x 4 m; a wall from the bottom up to y = 3 at x = 3 leaves a gap at the top.
world::World WallWithGap() {
  return world::ParseWorld(
      "version: 1\nname: gap\nfloor: [[0, 0], [6, 0], [6, 4], [0, 4]]\n"
      "walls:\n  - {points: [[0, 0], [6, 0], [6, 4], [0, 4], [0, 0]]}\n  - {points: [[3, 0], [3, 3]]}\n"
      "robot: {start: [1, 1, 0]}\n",
      "gap.yaml");
}

TEST(FreeSpace, AStraightPathInTheOpenIsTheStraightLine) {
  const world::World w = WallWithGap();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const FreeSpace space(clearance, 0.2);
  const FreePath path = space.ShortestPath({1.0, 3.5}, {2.5, 3.5});
  ASSERT_TRUE(path.found);
  EXPECT_NEAR(path.length, 1.5, 1e-9);
  EXPECT_EQ(path.points.size(), 2u);
}

TEST(FreeSpace, ADiagonalInTheOpenIsEuclideanNotOctile) {
  const world::World w = WallWithGap();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const FreeSpace space(clearance, 0.2);
  const FreePath path = space.ShortestPath({0.5, 0.5}, {2.4, 3.5});
  ASSERT_TRUE(path.found);
  EXPECT_NEAR(path.length, std::hypot(1.9, 3.0), 1e-9);  // an 8-connected path: 3.79 m
}

TEST(FreeSpace, TheWayRoundAWallIsPulledTight) {
  const world::World w = WallWithGap();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const FreeSpace space(clearance, 0.2);
  const FreePath path = space.ShortestPath({1.0, 1.0}, {5.0, 1.0});
  ASSERT_TRUE(path.found);
  // The exact shortest path of a 0.2 m disc round the wall's end is 6.10 m; the clearance
  // grid holds obstacles up to 6 cm larger (sim::ClearanceMap), which makes it 6.20 m.
  // The 8-connected path is 6.32 m, Theta* alone 6.27 m.
  EXPECT_GT(path.length, 6.09);
  EXPECT_LT(path.length, 6.24);
  for (std::size_t k = 1; k < path.points.size(); ++k) {
    const Eigen::Vector2d d = path.points[k] - path.points[k - 1];
    for (double t = 0.0; t <= 1.0; t += 0.01) {
      EXPECT_GE(clearance.Clearance(path.points[k - 1] + t * d), 0.2 - 0.05) << k << " " << t;
    }
  }
  EXPECT_LE(path.points.size(), 10u);  // turning points round the end, not a cell staircase
}

TEST(FreeSpace, AZoneAcrossTheGapCutsTheRoomInTwo) {
  const world::World w = WallWithGap();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  FreeSpace space(clearance, 0.2);
  EXPECT_TRUE(space.Connected({1.0, 1.0}, {5.0, 1.0}));
  space.Block({{2.8, 3.0}, {3.2, 3.0}, {3.2, 4.0}, {2.8, 4.0}});
  EXPECT_FALSE(space.Connected({1.0, 1.0}, {5.0, 1.0}));
  EXPECT_FALSE(space.ShortestPath({1.0, 1.0}, {5.0, 1.0}).found);
  EXPECT_FALSE(space.Free({3.0, 3.5}));
  EXPECT_FALSE(space.Free({2.7, 3.5}));  // the robot's disc would touch the zone
  EXPECT_TRUE(space.Free({2.5, 3.5}));
}

TEST(FreeSpace, ShortestPathToTheNearestPlaceThatQualifies) {
  const world::World w = WallWithGap();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const FreeSpace space(clearance, 0.2);
  const FreePath out = space.ShortestPathTo({1.0, 1.0}, [](const Eigen::Vector2d& p) { return p.y() > 2.0; });
  ASSERT_TRUE(out.found);
  EXPECT_NEAR(out.length, 1.0, 0.05);
  EXPECT_GT(out.points.back().y(), 2.0);
}

TEST(FreeSpace, ObstaclesAndTheRobotsRadiusAreNotFree) {
  const world::World w = WallWithGap();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const FreeSpace space(clearance, 0.2);
  EXPECT_FALSE(space.Free({3.0, 1.0}));   // in the wall
  EXPECT_FALSE(space.Free({3.15, 1.0}));  // too close to it
  EXPECT_FALSE(space.Free({-1.0, 1.0}));  // off the floor
  EXPECT_TRUE(space.Free({3.4, 1.0}));
  EXPECT_EQ(space.Component({3.0, 1.0}), -1);
}

}  // namespace
}  // namespace classmate::experiment
