#include "engine/nav/layered_costmap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/nav/astar_planner.h"

namespace classmate::nav {
namespace {

// A 6 m x 4 m room at 5 cm: free inside, a wall all round.
OccupancyGrid Room() {
  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(0, 0), 120, 80);
  map.cells.assign(map.limits.num_cells(), 0);
  for (int x = 0; x < 120; ++x) {
    map.cells[map.limits.Index({x, 0})] = map.cells[map.limits.Index({x, 79})] = 100;
  }
  for (int y = 0; y < 80; ++y) {
    map.cells[map.limits.Index({0, y})] = map.cells[map.limits.Index({119, y})] = 100;
  }
  return map;
}

LaserScan RingScan(double range, int beams = 360) {
  LaserScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / beams;
  scan.angle_max = scan.angle_min + scan.angle_increment * (beams - 1);
  scan.range_min = 0.05;
  scan.range_max = 10.0;
  scan.ranges.assign(beams, static_cast<float>(range));
  return scan;
}

std::uint8_t CostAt(const LayeredCostmap& c, double x, double y) {
  return c.costmap().at(c.limits().CellOf({x, y}));
}

TEST(LayeredCostmap, InflatesWallsByTheFootprint) {
  CostmapConfig config;
  config.footprint = Footprint::Rectangle(0.25, 0.15, 0.2);  // inscribed 0.15 m
  LayeredCostmap costmap(config);
  costmap.SetStaticMap(Room());
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 0.02, 2.0), kLethalObstacle);
  EXPECT_EQ(CostAt(costmap, 0.12, 2.0), kInscribedObstacle);  // 2 cells (0.1 m) from the wall
  const int near = CostAt(costmap, 0.32, 2.0), far = CostAt(costmap, 0.52, 2.0);
  EXPECT_GT(near, far);  // decays away from the wall
  EXPECT_GT(far, 0);
  EXPECT_LT(near, kInscribedObstacle);
  EXPECT_EQ(CostAt(costmap, 3.0, 2.0), kFreeSpace);  // beyond the inflation radius
}

TEST(LayeredCostmap, AScanMarksAChildAndALaterScanClearsIt) {
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  // A child 1 m in front of the robot at (2.02, 2.02): one beam returns at 1 m.
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  scan.ranges[180] = 1.0f;  // angle 0
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.02), kLethalObstacle);
  EXPECT_LT(CostAt(costmap, 2.5, 2.02), kInscribedObstacle);  // the beam's path is clear (only inflated)
  // The child walks away: the same beam now reaches the wall.
  scan.ranges[180] = 3.95f;
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.02), kFreeSpace);
  // Static walls are not cleared by beams.
  EXPECT_EQ(CostAt(costmap, 5.97, 2.0), kLethalObstacle);
}

TEST(LayeredCostmap, NoGoZonesAndVirtualWallsAreLethalAndInflated) {
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  ZoneSet zones;
  zones.no_go.push_back({"kitchen", {{4.0, 1.0}, {5.0, 1.0}, {5.0, 2.0}, {4.0, 2.0}}});
  zones.walls.push_back({"door", {{2.0, 0.0}, {2.0, 4.0}}});
  costmap.SetZones(zones);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 4.5, 1.5), kLethalObstacle);
  EXPECT_EQ(CostAt(costmap, 4.0, 1.5), kLethalObstacle);  // the edge's cells too
  EXPECT_EQ(CostAt(costmap, 3.9, 1.5), kInscribedObstacle);
  ASSERT_NE(costmap.NoGoZoneAt({4.5, 1.5}), nullptr);
  EXPECT_EQ(costmap.NoGoZoneAt({4.5, 1.5})->name, "kitchen");
  EXPECT_EQ(costmap.NoGoZoneAt({3.0, 1.5}), nullptr);
  // The virtual wall splits the room: no path from one side to the other.
  AStarPlanner planner;
  const GridPath path = planner.Plan(costmap.costmap(), costmap.limits().CellOf({1.0, 2.0}),
                                     costmap.limits().CellOf({3.0, 2.0}));
  EXPECT_EQ(path.status, PlanStatus::kNoPath);
  // A diagonal wall leaves no diagonal gap either.
  zones.walls = {{"diagonal", {{0.0, 0.0}, {6.0, 4.0}}}};
  costmap.SetZones(zones);
  costmap.Update();
  EXPECT_EQ(planner.Plan(costmap.costmap(), costmap.limits().CellOf({1.0, 3.0}), costmap.limits().CellOf({5.5, 0.5}))
                .status,
            PlanStatus::kNoPath);
  EXPECT_TRUE(planner.Plan(costmap.costmap(), costmap.limits().CellOf({1.0, 3.0}), costmap.limits().CellOf({3.0, 3.5}))
                  .found());
}

TEST(LayeredCostmap, SpeedZonesSetTheLowestLimit) {
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  ZoneSet zones;
  zones.speed.push_back({"reading corner", {{1.0, 1.0}, {3.0, 1.0}, {3.0, 3.0}, {1.0, 3.0}}, 0.3});
  zones.speed.push_back({"rug", {{2.0, 2.0}, {2.5, 2.0}, {2.5, 2.5}, {2.0, 2.5}}, 0.1});
  costmap.SetZones(zones);
  EXPECT_DOUBLE_EQ(costmap.SpeedLimitAt({1.5, 1.5}), 0.3f);
  EXPECT_DOUBLE_EQ(costmap.SpeedLimitAt({2.2, 2.2}), 0.1f);
  EXPECT_TRUE(std::isinf(costmap.SpeedLimitAt({4.0, 2.0})));
  EXPECT_TRUE(std::isinf(costmap.SpeedLimitAt({40.0, 2.0})));  // outside the map
}

TEST(LayeredCostmap, UnknownSpaceIsNotFreeUnlessConfigured) {
  OccupancyGrid map = Room();
  for (int x = 60; x < 120; ++x) {
    for (int y = 1; y < 79; ++y) map.cells[map.limits.Index({x, y})] = -1;
  }
  LayeredCostmap tracked;
  tracked.SetStaticMap(map);
  tracked.Update();
  EXPECT_EQ(CostAt(tracked, 4.5, 2.0), kNoInformation);
  CostmapConfig config;
  config.unknown_is_free = true;
  LayeredCostmap untracked(config);
  untracked.SetStaticMap(map);
  untracked.Update();
  EXPECT_EQ(CostAt(untracked, 4.5, 2.0), kFreeSpace);
  // A beam through unknown space makes it known free.
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  tracked.AddScan(Rigid2(2.0, 2.0, 0.0), scan);
  tracked.Update();
  EXPECT_EQ(CostAt(tracked, 4.5, 2.0), kFreeSpace);
}

TEST(LayeredCostmap, KeepsObstaclesWhenTheMapGrows) {
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  scan.ranges[180] = 1.0f;
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  OccupancyGrid bigger;
  bigger.limits = MapLimits(0.05, Eigen::Vector2d(-1.0, -1.0), 160, 120);
  bigger.cells.assign(bigger.limits.num_cells(), 0);
  costmap.SetStaticMap(bigger);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.02), kLethalObstacle);
}

TEST(Footprint, RadiiAndCollisions) {
  const Footprint f = Footprint::Rectangle(0.3, 0.1, 0.2);
  EXPECT_NEAR(f.InscribedRadius(), 0.1, 1e-12);
  EXPECT_NEAR(f.CircumscribedRadius(), std::hypot(0.3, 0.2), 1e-12);
  EXPECT_NEAR(Footprint::Circle(0.2, 64).InscribedRadius(), 0.2, 0.002);
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  const Costmap& c = costmap.Update();
  EXPECT_FALSE(FootprintCollides(c, Rigid2(3.0, 2.0, 0.0), f));
  EXPECT_TRUE(FootprintCollides(c, Rigid2(5.8, 2.0, 0.0), f));       // the nose is in the wall
  EXPECT_FALSE(FootprintCollides(c, Rigid2(5.8, 2.0, M_PI), f));     // turned round, the short back fits
  EXPECT_TRUE(FootprintCollides(c, Rigid2(-1.0, 2.0, 0.0), f));      // off the map
}

}  // namespace
}  // namespace classmate::nav
