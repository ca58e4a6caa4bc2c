#include "engine/nav/astar_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/nav/nav_test_util.h"

namespace classmate::nav {
namespace {

using testing::DijkstraLength;
using testing::FreeMap;

void ExpectConnected(const GridPath& path, const Costmap& map) { testing::ExpectConnected(path.cells, map); }

TEST(AStarPlanner, OnAnEmptyGridThePathIsOctile) {
  const Costmap map = FreeMap(30, 20);
  AStarPlanner planner;
  const GridPath path = planner.Plan(map, {2, 3}, {22, 8});
  ASSERT_TRUE(path.found());
  EXPECT_NEAR(path.length, 15.0 + 5.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(path.length, OctileDistance({2, 3}, {22, 8}), 1e-9);
  EXPECT_EQ(path.cells.front().matrix(), Eigen::Vector2i(2, 3));
  EXPECT_EQ(path.cells.back().matrix(), Eigen::Vector2i(22, 8));
  ExpectConnected(path, map);
  // Exact ties towards the goal: on an empty grid only the path is expanded.
  EXPECT_EQ(path.expansions, static_cast<long>(path.cells.size()));
}

TEST(AStarPlanner, NeverCutsACorner) {
  Costmap map = FreeMap(3, 3);
  map.set({1, 0}, kLethalObstacle);
  AStarPlanner planner;
  const GridPath path = planner.Plan(map, {0, 0}, {1, 1});
  ASSERT_TRUE(path.found());
  EXPECT_DOUBLE_EQ(path.length, 2.0);  // not the diagonal past (1, 0)
  ExpectConnected(path, map);
}

TEST(AStarPlanner, MatchesDijkstraOnRandomGrids) {
  std::mt19937 rng(7);
  AStarPlanner planner;
  int found = 0, unreachable = 0;
  // 300 queries on one planner: past the wrap of its byte-sized generation (127).
  for (int trial = 0; trial < 300; ++trial) {
    const testing::RandomQuery query = testing::RandomGridQuery(&rng, 40, 30, 0.3);
    const Costmap& map = query.map;
    const Eigen::Array2i &s = query.start, &g = query.goal;
    const double expected = DijkstraLength(map, s, g);
    const GridPath path = planner.Plan(map, s, g);
    if (std::isinf(expected)) {
      EXPECT_EQ(path.status, PlanStatus::kNoPath) << "trial " << trial;
      ++unreachable;
      continue;
    }
    ASSERT_TRUE(path.found()) << "trial " << trial;
    EXPECT_NEAR(path.length, expected, 1e-5) << "trial " << trial;
    ExpectConnected(path, map);
    ++found;
  }
  EXPECT_GT(found, 20);  // the grids exercise both outcomes
  EXPECT_GT(unreachable, 2);
}

TEST(AStarPlanner, SaysWhyThereIsNoPath) {
  Costmap map = FreeMap(10, 10);
  for (int x = 0; x < 10; ++x) map.set({x, 5}, kLethalObstacle);
  AStarPlanner planner;
  EXPECT_EQ(planner.Plan(map, {1, 1}, {1, 8}).status, PlanStatus::kNoPath);
  EXPECT_EQ(planner.Plan(map, {1, 1}, {1, 5}).status, PlanStatus::kGoalBlocked);
  EXPECT_EQ(planner.Plan(map, {1, 5}, {1, 1}).status, PlanStatus::kStartBlocked);
  EXPECT_EQ(planner.Plan(map, {1, 1}, {10, 1}).status, PlanStatus::kOutsideMap);
  EXPECT_EQ(planner.Plan(map, {-1, 1}, {1, 1}).status, PlanStatus::kOutsideMap);
  map.set({4, 5}, kInscribedObstacle);  // inscribed is impassable by default
  EXPECT_EQ(planner.Plan(map, {1, 1}, {1, 8}).status, PlanStatus::kNoPath);
  const GridPath same = planner.Plan(map, {3, 3}, {3, 3});
  ASSERT_TRUE(same.found());
  EXPECT_EQ(same.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(same.length, 0.0);
}

TEST(AStarPlanner, CrossesUnknownCellsOnlyWhenAllowed) {
  Costmap map = FreeMap(10, 10);
  for (int x = 0; x < 10; ++x) map.set({x, 5}, kNoInformation);
  EXPECT_EQ(AStarPlanner().Plan(map, {1, 1}, {1, 8}).status, PlanStatus::kNoPath);
  PlannerOptions options;
  options.allow_unknown = true;
  EXPECT_TRUE(AStarPlanner(options).Plan(map, {1, 1}, {1, 8}).found());
}

TEST(AStarPlanner, CostWeightKeepsThePathAwayFromCostlyCells) {
  // A costly band across the direct line, with free space around its end.
  Costmap map = FreeMap(40, 21);
  for (int y = 0; y < 16; ++y) map.set({20, y}, 250);
  const Eigen::Array2i s(5, 5), g(35, 5);
  const GridPath shortest = AStarPlanner().Plan(map, s, g);
  ASSERT_TRUE(shortest.found());
  EXPECT_DOUBLE_EQ(shortest.length, 30.0);  // straight through: cost_weight 0 ignores cost
  PlannerOptions careful;
  careful.cost_weight = 50.0;  // one step across costs about 50 free steps
  const GridPath around = AStarPlanner(careful).Plan(map, s, g);
  ASSERT_TRUE(around.found());
  for (const Eigen::Array2i& c : around.cells) EXPECT_NE(map.at(c), 250) << c.transpose();
  EXPECT_GT(around.length, shortest.length);
}

TEST(AStarPlanner, ReusesItsBuffersAcrossMapsOfDifferentSizes) {
  AStarPlanner planner;
  for (int k = 0; k < 3; ++k) {
    Costmap a = FreeMap(20, 20);
    Costmap b = FreeMap(50, 8);
    for (int y = 0; y < 7; ++y) b.set({25, y}, kLethalObstacle);
    EXPECT_NEAR(planner.Plan(a, {0, 0}, {19, 19}).length, 19.0 * std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(planner.Plan(b, {0, 0}, {49, 0}).length, DijkstraLength(b, {0, 0}, {49, 0}), 1e-5);
  }
}

TEST(GlobalPlanner, IsChosenByName) {
  EXPECT_STREQ(MakePlanner("astar", {})->name(), "astar");
  EXPECT_EQ(MakePlanner("dijkstra?", {}), nullptr);
}

}  // namespace
}  // namespace classmate::nav
