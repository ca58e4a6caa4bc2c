#include "engine/nav/genetic_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "engine/io/movingai.h"
#include "engine/nav/astar_planner.h"
#include "engine/nav/movingai_costmap.h"
#include "engine/nav/segment_check.h"
#include "tests/nav/nav_test_util.h"
#include "tests/shared_data.h"

namespace classmate::nav {
namespace {

using testing::DijkstraLength;
using testing::ExpectConnected;
using testing::FreeMap;

// What every path the GA returns must be: from start to goal, collision
// free segment by segment, with grid moves that are a valid grid path no
// shorter than the optimum, and a polyline no shorter than the straight line.
void ExpectValid(const GridPath& path, const Costmap& map, const Eigen::Array2i& s, const Eigen::Array2i& g) {
  ASSERT_TRUE(path.found());
  EXPECT_EQ(path.cells.front().matrix(), s.matrix());
  EXPECT_EQ(path.cells.back().matrix(), g.matrix());
  EXPECT_TRUE(PolylineIsFree(map, path.cells, {}));
  EXPECT_NEAR(path.length, PathLength(path.cells), 1e-9);
  const std::vector<Eigen::Array2i> moves = GridMovesAlong(map, path.cells, {});
  ExpectConnected(moves, map);
  EXPECT_NEAR(path.grid_length, PathLength(moves), 1e-9);
  EXPECT_GE(path.grid_length, DijkstraLength(map, s, g) - 1e-9);
  EXPECT_GE(path.length, (g - s).cast<double>().matrix().norm() - 1e-9);
}

GeneticPlannerOptions Seeded(std::uint64_t seed) {
  GeneticPlannerOptions options;
  options.planner.seed = seed;
  return options;
}

// A wall across the map with one gap at the top.
Costmap WallMap() {
  Costmap map = FreeMap(40, 30);
  for (int y = 0; y < 25; ++y) map.set({20, y}, kLethalObstacle);
  return map;
}

TEST(GeneticPlanner, FindsAPathAroundAWall) {
  const Costmap map = WallMap();
  const Eigen::Array2i s(5, 5), g(35, 5);
  ASSERT_GT(CheckSegment(map, s, g, {}).blocked, 0);
  GeneticPlanner planner(Seeded(1));
  const GridPath path = planner.Plan(map, s, g);
  ExpectValid(path, map, s, g);
  // Through the gap: no way round is shorter than the two segments through
  // the centre of (20, 25), the cell above the wall's top.
  const double shortest = 2.0 * std::hypot(15.0, 20.0);
  EXPECT_GE(path.length, shortest - 1e-9);
  EXPECT_LE(path.length, shortest * 1.05);
  EXPECT_LE(path.grid_length, DijkstraLength(map, s, g) * 1.05);
  EXPECT_GT(planner.last_stats().seed_walks_found, 0);
  EXPECT_GT(planner.last_stats().seed_trees_found, 0);
  EXPECT_GT(planner.last_stats().generations, 0);
}

TEST(GeneticPlanner, TakesTheStraightSegmentWhenItIsFree) {
  const Costmap map = FreeMap(30, 30);
  const GridPath path = GeneticPlanner().Plan(map, {2, 3}, {22, 8});
  ExpectValid(path, map, {2, 3}, {22, 8});
  EXPECT_EQ(path.cells.size(), 2u);
  EXPECT_DOUBLE_EQ(path.length, std::hypot(20.0, 5.0));
  EXPECT_NEAR(path.grid_length, OctileDistance({2, 3}, {22, 8}), 1e-9);
}

// Random maps, both outcomes: a found path is always valid; where none
// exists the planner says so (the A*'s test maps).
TEST(GeneticPlanner, NeverReturnsACollidingPath) {
  std::mt19937 rng(7);
  GeneticPlannerOptions options = Seeded(3);
  options.max_generations = 60;
  int found = 0, unreachable = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const testing::RandomQuery query = testing::RandomGridQuery(&rng, 40, 30, 0.3);
    const Costmap& map = query.map;
    const Eigen::Array2i &s = query.start, &g = query.goal;
    GeneticPlanner planner(options);
    const GridPath path = planner.Plan(map, s, g);
    if (std::isinf(DijkstraLength(map, s, g))) {
      EXPECT_EQ(path.status, PlanStatus::kNoPath) << "trial " << trial;
      EXPECT_TRUE(path.cells.empty());
      EXPECT_TRUE(planner.last_stats().no_path_proved);  // the first walk searched the whole region
      ++unreachable;
    } else {
      // Within the default walk budget a walk always gets there.
      ExpectValid(path, map, s, g);
      ++found;
    }
  }
  EXPECT_GT(found, 10);  // the grids exercise both outcomes
  EXPECT_GT(unreachable, 2);
}

// Scattered blocks: many ways of nearly equal length.
Costmap ClutteredMap() {
  Costmap map = FreeMap(48, 40);
  std::mt19937 rng(29);
  std::bernoulli_distribution blocked(0.25);
  for (int y = 1; y < 40; y += 3) {
    for (int x = 1; x < 48; x += 3) {
      if (!blocked(rng)) continue;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) map.set({x + dx, y + dy}, kLethalObstacle);
      }
    }
  }
  return map;
}

TEST(GeneticPlanner, IsDeterministicForASeed) {
  Costmap map = ClutteredMap();
  std::vector<std::vector<Eigen::Array2i>> first, again, short_runs, other;
  const std::vector<std::pair<Eigen::Array2i, Eigen::Array2i>> queries = {
      {{0, 0}, {47, 39}}, {{0, 39}, {47, 0}}, {{0, 20}, {47, 20}}};
  for (const auto& [s, g] : queries) {
    map.set(s, kFreeSpace);
    map.set(g, kFreeSpace);
  }
  for (const auto& [s, g] : queries) {
    first.push_back(GeneticPlanner(Seeded(7)).Plan(map, s, g).cells);
    again.push_back(GeneticPlanner(Seeded(7)).Plan(map, s, g).cells);
    // Run to the end, both seeds often agree on the best chain; a few
    // generations in, they differ.
    GeneticPlannerOptions brief = Seeded(7), brief_other = Seeded(8);
    brief.max_generations = brief_other.max_generations = 3;
    short_runs.push_back(GeneticPlanner(brief).Plan(map, s, g).cells);
    other.push_back(GeneticPlanner(brief_other).Plan(map, s, g).cells);
    ASSERT_FALSE(first.back().empty());
  }
  const auto same = [](const std::vector<std::vector<Eigen::Array2i>>& a,
                       const std::vector<std::vector<Eigen::Array2i>>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k].size() != b[k].size()) return false;
      for (std::size_t i = 0; i < a[k].size(); ++i) {
        if (!(a[k][i] == b[k][i]).all()) return false;
      }
    }
    return true;
  };
  EXPECT_TRUE(same(first, again));
  EXPECT_FALSE(same(short_runs, other));  // the seed does reach the search
  // One planner reused gives what a fresh one gives: no state between queries.
  GeneticPlanner reused(Seeded(7));
  reused.Plan(map, queries[1].first, queries[1].second);
  EXPECT_TRUE(same({reused.Plan(map, queries[0].first, queries[0].second).cells}, {first[0]}));
}

// Ten walls with alternating gaps: a collision-free chain needs a via-point
// at every gap.
Costmap SerpentineMap() {
  Costmap map = FreeMap(44, 20);
  for (int k = 0; k < 10; ++k) {
    const int x = 3 + 4 * k;
    for (int y = 0; y < 20; ++y) {
      const bool gap = k % 2 == 0 ? y >= 18 : y <= 1;
      if (!gap) map.set({x, y}, kLethalObstacle);
    }
  }
  return map;
}

TEST(GeneticPlanner, ReportsFailureWhenThereIsNoPathWithinItsBudget) {
  const Costmap serpentine = SerpentineMap();
  const Eigen::Array2i s(1, 10), g(42, 10);
  ASSERT_FALSE(std::isinf(DijkstraLength(serpentine, s, g)));
  // A budget too small for the way that exists.
  GeneticPlannerOptions tiny = Seeded(1);
  tiny.seeding.random_tree.max_samples = 5;
  tiny.seeding.max_walk_steps = 5;
  tiny.max_generations = 2;
  const GridPath starved = GeneticPlanner(tiny).Plan(serpentine, s, g);
  EXPECT_EQ(starved.status, PlanStatus::kNoPath);
  EXPECT_TRUE(starved.cells.empty());
  // A time budget that is over before the first generation.
  GeneticPlannerOptions hurried = Seeded(1);
  hurried.seeding.walks = 0;
  hurried.seeding.trees = 0;
  hurried.time_budget_ms = 1e-6;
  GeneticPlanner hurried_planner(hurried);
  EXPECT_EQ(hurried_planner.Plan(serpentine, s, g).status, PlanStatus::kNoPath);
  EXPECT_TRUE(hurried_planner.last_stats().time_budget_hit);
  EXPECT_EQ(hurried_planner.last_stats().generations, 0);
  // The default budget finds it.
  ExpectValid(GeneticPlanner(Seeded(1)).Plan(serpentine, s, g), serpentine, s, g);
  // No way at all: the goal walled in.
  Costmap closed = FreeMap(20, 20);
  for (int k = 12; k <= 16; ++k) {
    closed.set({k, 12}, kLethalObstacle);
    closed.set({k, 16}, kLethalObstacle);
    closed.set({12, k}, kLethalObstacle);
    closed.set({16, k}, kLethalObstacle);
  }
  EXPECT_EQ(GeneticPlanner().Plan(closed, {2, 2}, {14, 14}).status, PlanStatus::kNoPath);
}

TEST(GlobalPlanner, EveryPlannerSaysWhyItCannotStart) {
  Costmap map = FreeMap(10, 10);
  map.set({1, 5}, kLethalObstacle);
  for (const char* name : {"astar", "ga"}) {
    const std::unique_ptr<GlobalPlanner> planner = MakePlanner(name, {});
    EXPECT_EQ(planner->Plan(map, {1, 1}, {1, 5}).status, PlanStatus::kGoalBlocked) << name;
    EXPECT_EQ(planner->Plan(map, {1, 5}, {1, 1}).status, PlanStatus::kStartBlocked) << name;
    EXPECT_EQ(planner->Plan(map, {1, 1}, {1, -1}).status, PlanStatus::kOutsideMap) << name;
    const GridPath here = planner->Plan(map, {3, 3}, {3, 3});
    ASSERT_TRUE(here.found()) << name;
    EXPECT_EQ(here.cells.size(), 1u) << name;
    EXPECT_EQ(here.length, 0.0) << name;
    EXPECT_EQ(here.grid_length, 0.0) << name;
  }
}

// A maze needs a via-point at every turn: initial chains longer than
// max_via_points are kept whole (only mutation and crossover are capped).
TEST(GeneticPlanner, KeepsAnInitialChainLongerThanTheViaPointCap) {
  const Costmap serpentine = SerpentineMap();
  GeneticPlannerOptions capped = Seeded(1);
  capped.max_via_points = 3;
  const GridPath path = GeneticPlanner(capped).Plan(serpentine, {1, 10}, {42, 10});
  ExpectValid(path, serpentine, {1, 10}, {42, 10});
  EXPECT_GT(path.cells.size(), 3u + 2u);
}

TEST(GeneticPlanner, RejectsBadOptionsWithAReason) {
  const auto error = [](GeneticPlannerOptions options) {
    try {
      GeneticPlanner planner(options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  GeneticPlannerOptions o;
  EXPECT_EQ(error(o), "");
  o.population = 1;
  EXPECT_NE(error(o).find("population must be at least 2"), std::string::npos);
  o = {};
  o.elites = o.population;
  EXPECT_NE(error(o).find("elites"), std::string::npos);
  o = {};
  o.crossover_rate = std::nan("");
  EXPECT_NE(error(o).find("crossover_rate"), std::string::npos);
  o = {};
  o.time_budget_ms = -1.0;
  EXPECT_NE(error(o).find("time_budget_ms"), std::string::npos);
  o = {};
  o.seeding.random_tree.max_step = 0;
  EXPECT_NE(error(o).find("max_step"), std::string::npos);
}

TEST(GeneticPlanner, CostWeightKeepsThePathAwayFromCostlyCells) {
  Costmap map = FreeMap(40, 21);
  for (int y = 0; y < 16; ++y) map.set({20, y}, 250);
  const Eigen::Array2i s(5, 5), g(35, 5);
  GeneticPlannerOptions careful = Seeded(2);
  careful.planner.cost_weight = 50.0;
  const GridPath around = GeneticPlanner(careful).Plan(map, s, g);
  ASSERT_TRUE(around.found());
  for (std::size_t k = 1; k < around.cells.size(); ++k) {
    PlannerOptions plain;
    plain.impassable_cost = 250;  // the band as a wall: no segment crosses it
    EXPECT_EQ(CheckSegment(map, around.cells[k - 1], around.cells[k], plain).blocked, 0) << "segment " << k;
  }
  EXPECT_GT(around.length, 30.0);
  EXPECT_DOUBLE_EQ(GeneticPlanner().Plan(map, s, g).length, 30.0);  // cost ignored: straight through
}

TEST(GeneticPlanner, IsChosenByName) {
  EXPECT_STREQ(MakePlanner("ga", {})->name(), "ga");
  EXPECT_STREQ(MakePlanner("astar", {})->name(), "astar");
}

// Rooms and corridors: the grid length is close to the A* optimum.
TEST(GeneticPlanner, IsCloseToOptimalOnASmallMap) {
  Costmap map = FreeMap(48, 48);
  for (int k = 0; k < 48; ++k) {
    for (int wall : {16, 32}) {
      const bool door = (k >= 6 && k <= 8) || (k >= 22 && k <= 25) || (k >= 39 && k <= 41);
      if (!door) {
        map.set({wall, k}, kLethalObstacle);
        map.set({k, wall}, kLethalObstacle);
      }
    }
  }
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> u(0, 47);
  AStarPlanner astar;
  double sum_ratio = 0.0;
  int queries = 0;
  while (queries < 25) {
    const Eigen::Array2i s(u(rng), u(rng)), g(u(rng), u(rng));
    const GridPath optimal = astar.Plan(map, s, g);
    if (!optimal.found() || optimal.length < 20.0) continue;
    const GridPath path = GeneticPlanner(Seeded(static_cast<std::uint64_t>(queries))).Plan(map, s, g);
    ExpectValid(path, map, s, g);
    sum_ratio += path.grid_length / optimal.length;
    ++queries;
  }
  EXPECT_LE(sum_ratio / queries, 1.05);
}

// The Moving AI map with the fewest queries, all of them.
TEST(GeneticPlanner, IsCloseToOptimalOnMovingAiArena) {
  const std::string rel = "planning/movingai/arena.map";
  CLASSMATE_REQUIRE_SHARED_DATA(rel);
  const io::MovingAiMap movingai = io::ReadMovingAiMap(classmate::testing::SharedDataPath(rel));
  const auto queries = io::ReadMovingAiScenarios(classmate::testing::SharedDataPath(rel + ".scen"), &movingai);
  const Costmap map = CostmapFromMovingAi(movingai);
  GeneticPlanner planner(Seeded(1));
  double sum_ratio = 0.0;
  int counted = 0;
  for (const io::MovingAiQuery& q : queries) {
    const GridPath path = planner.Plan(map, {q.start_x, q.start_y}, {q.goal_x, q.goal_y});
    ASSERT_TRUE(path.found());
    EXPECT_TRUE(PolylineIsFree(map, path.cells, {}));
    EXPECT_GE(path.grid_length, q.optimal_length * 0.9999 - 1e-9);
    if (q.optimal_length > 0.0) {
      sum_ratio += path.grid_length / q.optimal_length;
      ++counted;
    }
  }
  ASSERT_GT(counted, 100);
  EXPECT_LE(sum_ratio / counted, 1.05);
}

}  // namespace
}  // namespace classmate::nav
