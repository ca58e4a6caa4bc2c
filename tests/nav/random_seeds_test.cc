// The genetic planner's sources of initial chains: random walks and
// RRT-Connect trees, and the random numbers behind them.
#include <gtest/gtest.h>

#include <set>

#include "engine/nav/random_tree.h"
#include "engine/nav/random_walk.h"
#include "engine/nav/segment_check.h"
#include "tests/nav/nav_test_util.h"

namespace classmate::nav {
namespace {

using testing::ExpectConnected;
using testing::FreeMap;

// A wall with one door, and a closed box in the corner.
Costmap DoorAndBoxMap() {
  Costmap map = FreeMap(30, 20);
  for (int y = 0; y < 20; ++y) {
    if (y != 14) map.set({15, y}, kLethalObstacle);
  }
  for (int k = 0; k <= 4; ++k) {
    map.set({k, 15}, kLethalObstacle);
    map.set({4, 15 + k}, kLethalObstacle);
  }
  return map;
}

TEST(PlannerRandom, IsReproducibleAndInRange) {
  PlannerRandom a(42), b(42);
  std::set<int> seen;
  for (int k = 0; k < 2000; ++k) {
    const int i = a.Index(7);
    EXPECT_EQ(i, b.Index(7));
    EXPECT_GE(i, 0);
    EXPECT_LT(i, 7);
    seen.insert(i);
    const double u = a.Uniform();
    EXPECT_EQ(u, b.Uniform());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(RandomWalk, ReachesATargetBehindADoorAlongTheAStarMoves) {
  const Costmap map = DoorAndBoxMap();
  PlannerRandom random(1);
  const RandomWalk walk = WalkTowards(map, {3, 3}, {27, 3}, {}, 2.0, 100000, &random);
  ASSERT_FALSE(walk.cells.empty());
  EXPECT_FALSE(walk.exhausted);
  EXPECT_EQ(walk.cells.front().matrix(), Eigen::Vector2i(3, 3));
  EXPECT_EQ(walk.cells.back().matrix(), Eigen::Vector2i(27, 3));
  ExpectConnected(walk.cells, map);
  // Its chain: few via-points, every segment free, the same ends.
  const std::vector<Eigen::Array2i> chain = ChainAlong(map, walk.cells, {});
  EXPECT_TRUE(PolylineIsFree(map, chain, {}));
  EXPECT_EQ(chain.front().matrix(), Eigen::Vector2i(3, 3));
  EXPECT_EQ(chain.back().matrix(), Eigen::Vector2i(27, 3));
  EXPECT_LT(chain.size(), walk.cells.size());
  EXPECT_LE(PathLength(chain), PathLength(walk.cells) + 1e-9);
}

TEST(RandomWalk, SaysWhenItHasSearchedTheWholeRegion) {
  const Costmap map = DoorAndBoxMap();
  PlannerRandom random(1);
  const RandomWalk boxed = WalkTowards(map, {1, 18}, {27, 3}, {}, 2.0, 100000, &random);
  EXPECT_TRUE(boxed.cells.empty());
  EXPECT_TRUE(boxed.exhausted);
  // Out of steps is not the same thing.
  const RandomWalk short_walk = WalkTowards(map, {3, 3}, {27, 3}, {}, 2.0, 10, &random);
  EXPECT_TRUE(short_walk.cells.empty());
  EXPECT_FALSE(short_walk.exhausted);
}

TEST(RandomTree, JoinsStartAndGoalWithFreeSegments) {
  const Costmap map = DoorAndBoxMap();
  PlannerRandom random(3);
  long checks = 0;
  const std::vector<Eigen::Array2i> chain = RandomTreeChain(map, {3, 3}, {27, 3}, {}, {}, &random, &checks);
  ASSERT_GE(chain.size(), 3u);  // the wall is in the way of the straight segment
  EXPECT_EQ(chain.front().matrix(), Eigen::Vector2i(3, 3));
  EXPECT_EQ(chain.back().matrix(), Eigen::Vector2i(27, 3));
  EXPECT_TRUE(PolylineIsFree(map, chain, {}));
  EXPECT_GT(checks, 0);
  // Into the closed box it cannot.
  EXPECT_TRUE(RandomTreeChain(map, {3, 3}, {1, 18}, {}, {}, &random).empty());
}

}  // namespace
}  // namespace classmate::nav
