#include "engine/nav/layered_costmap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/nav/astar_planner.h"
#include "engine/nav/polygon.h"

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
  // A child 1 m in front of the robot at (2.02, 2.02): three beams return at 1 m.
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  for (int i = 179; i <= 181; ++i) scan.ranges[i] = 1.0f;  // angle 0 and either side
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.02), kLethalObstacle);
  EXPECT_LT(CostAt(costmap, 2.5, 2.02), kInscribedObstacle);  // the beam's path is clear (only inflated)
  // The child walks away: the same beams now reach the wall.
  for (int i = 179; i <= 181; ++i) scan.ranges[i] = 3.95f;
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.02), kFreeSpace);
  // Static walls are not cleared by beams.
  EXPECT_EQ(CostAt(costmap, 5.97, 2.0), kLethalObstacle);
}

TEST(LayeredCostmap, AMarkNoScanRenewsExpiresAfterItsPersistence) {
  // A child seen 1 m ahead; then no beam reaches that cell again (another
  // child, a table leg in the way: the beams there return nothing valid).
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  for (int i = 179; i <= 181; ++i) scan.ranges[i] = 1.0f;
  scan.stamp = 0.0;
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  for (int i = 175; i <= 185; ++i) scan.ranges[i] = 0.0f;  // below range_min: neither marks nor clears
  for (const double t : {1.0, 2.0, 3.0, 4.0}) {
    scan.stamp = t;
    costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  }
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.02), kLethalObstacle);  // still held 4 s on
  scan.stamp = 5.5;
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_LT(CostAt(costmap, 3.02, 2.02), kInscribedObstacle);  // gone after obstacle_persistence (5 s)
  EXPECT_EQ(CostAt(costmap, 5.97, 2.0), kLethalObstacle);      // the map's walls stay
}

TEST(LayeredCostmap, WhatBlocksNamesTheLayerAndTheCell) {
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  ZoneSet zones;
  zones.no_go.push_back({"rug", {{1.0, 1.0}, {1.5, 1.0}, {1.5, 1.5}, {1.0, 1.5}}});
  costmap.SetZones(zones);
  costmap.Update();
  EXPECT_NE(costmap.WhatBlocks({1.25, 1.25}).find("a no-go zone at"), std::string::npos);
  EXPECT_NE(costmap.WhatBlocks({5.9, 2.0}).find("the map's wall at"), std::string::npos);
  EXPECT_EQ(costmap.WhatBlocks({3.0, 3.0}), "");
}

TEST(LayeredCostmap, ALoneReturnMarksNothingUnlessItComesAgain) {
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  // A short reading (seed 000's U2) 0.3 m from the robot, on one beam.
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  scan.ranges[180] = 0.3f;
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_LT(CostAt(costmap, 2.32, 2.02), kInscribedObstacle);
  EXPECT_LT(CostAt(costmap, 2.02, 2.02), kInscribedObstacle);  // the robot is not hemmed in
  // The next scan is clear there: still nothing.
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), RingScan(std::numeric_limits<float>::infinity()));
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_LT(CostAt(costmap, 2.32, 2.02), kInscribedObstacle);
  // A thin pole one beam wide comes back scan after scan: it marks.
  costmap.AddScan(Rigid2(2.02, 2.02, 0.0), scan);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 2.32, 2.02), kLethalObstacle);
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
  map.cells[map.limits.Index({100, 40})] = 40;  // seen, but unsure: not known occupied either
  untracked.SetStaticMap(map);
  untracked.Update();
  EXPECT_EQ(CostAt(untracked, 5.02, 2.02), kFreeSpace);
  // Beams with a return beyond it make unknown space known free.
  LaserScan scan = RingScan(3.95, 3600);
  tracked.AddScan(Rigid2(2.0, 2.0, 0.0), scan);
  tracked.Update();
  EXPECT_EQ(CostAt(tracked, 4.5, 2.0), kFreeSpace);
}

TEST(LayeredCostmap, ABeamWithoutAReturnClearsNothingSoAGlassWallStaysClosed) {
  // A wall across the room at x = 3 with a 1 m glass pane in it: SLAM maps
  // the wall and both halves of the room, and leaves the pane unknown (the
  // laser gets no return from glass).
  OccupancyGrid map = Room();
  for (int y = 1; y < 79; ++y) map.cells[map.limits.Index({60, y})] = y >= 30 && y < 50 ? -1 : 100;
  LayeredCostmap costmap;
  costmap.SetStaticMap(map);
  // The robot faces the pane from 1 m: the beams that hit the glass return nothing.
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  scan.ranges[180] = std::numeric_limits<float>::infinity();
  costmap.AddScan(Rigid2(2.0, 2.0, 0.0), scan);
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.0), kNoInformation);
  AStarPlanner planner;  // unknown is not passable: no way through the pane
  EXPECT_EQ(planner.Plan(costmap.costmap(), costmap.limits().CellOf({2.0, 2.0}), costmap.limits().CellOf({4.0, 2.0})).status,
            PlanStatus::kNoPath);
}

TEST(LayeredCostmap, ALoneRandomReturnBeyondAGlassPaneOpensNothing) {
  // As above, and now and then one beam through the pane comes back with a
  // random reading 3 m off (seed 000's U4): no neighbour sees anything
  // there, so it clears no cell of the pane, scan after scan.
  OccupancyGrid map = Room();
  for (int y = 1; y < 79; ++y) map.cells[map.limits.Index({60, y})] = y >= 30 && y < 50 ? -1 : 100;
  LayeredCostmap costmap;
  costmap.SetStaticMap(map);
  for (int k = 0; k < 20; ++k) {
    LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
    scan.stamp = 0.1 * k;
    scan.ranges[175 + k / 2] = 3.0f;  // a different beam through the glass now and then
    costmap.AddScan(Rigid2(2.0, 2.0, 0.0), scan);
  }
  costmap.Update();
  EXPECT_EQ(CostAt(costmap, 3.02, 2.0), kNoInformation);
  AStarPlanner planner;
  EXPECT_EQ(planner.Plan(costmap.costmap(), costmap.limits().CellOf({2.0, 2.0}), costmap.limits().CellOf({4.0, 2.0})).status,
            PlanStatus::kNoPath);
}

TEST(LayeredCostmap, AChildsMarkInFrontOfAGlassPaneGoesWhenTheBeamsReturnNothing) {
  OccupancyGrid map = Room();
  for (int y = 1; y < 79; ++y) map.cells[map.limits.Index({60, y})] = y >= 30 && y < 50 ? -1 : 100;
  LayeredCostmap costmap;
  costmap.SetStaticMap(map);
  // A child 0.5 m in front of the pane, seen by three beams; then it walks
  // on, and those beams reach the glass: no return.
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  for (int i = 179; i <= 181; ++i) scan.ranges[i] = 0.5f;
  costmap.AddScan(Rigid2(2.0, 2.0, 0.0), scan);
  costmap.Update();
  ASSERT_EQ(CostAt(costmap, 2.48, 2.0), kLethalObstacle);
  costmap.AddScan(Rigid2(2.0, 2.0, 0.0), RingScan(std::numeric_limits<float>::infinity()));
  costmap.Update();
  EXPECT_LT(CostAt(costmap, 2.48, 2.0), kLethalObstacle);
  EXPECT_EQ(CostAt(costmap, 3.02, 2.0), kNoInformation);  // the pane is still closed
}

TEST(LayeredCostmap, UnknownSpaceIsInflatedSoNoGapOpensBesideAGlassPane) {
  // What SLAM leaves of a glass pane in a wall at x = 3: one unknown cell per
  // row, stepping sideways (a diagonal line), and free floor on both sides.
  OccupancyGrid map = Room();
  for (int y = 1; y < 79; ++y) {
    const bool pane = y >= 30 && y < 50;
    map.cells[map.limits.Index({60, y})] = pane ? std::int8_t{0} : std::int8_t{100};
    if (pane) map.cells[map.limits.Index({60 + (y / 2) % 2, y})] = -1;
  }
  LayeredCostmap costmap;  // the robot's 0.2 m square
  costmap.SetStaticMap(map);
  costmap.Update();
  // Beside the pane the footprint would touch it: inscribed, as beside a wall.
  EXPECT_EQ(CostAt(costmap, 3.17, 2.0), kInscribedObstacle);
  EXPECT_EQ(CostAt(costmap, 2.88, 2.0), kInscribedObstacle);
  EXPECT_EQ(CostAt(costmap, 3.02, 2.0) == kNoInformation || CostAt(costmap, 3.07, 2.0) == kNoInformation, true);
  AStarPlanner planner;  // no diagonal slips between the pane's cells
  EXPECT_EQ(planner.Plan(costmap.costmap(), costmap.limits().CellOf({2.0, 2.0}), costmap.limits().CellOf({4.0, 2.0})).status,
            PlanStatus::kNoPath);
  // The footprint may not cover unknown space either.
  EXPECT_TRUE(FootprintCollides(costmap.costmap(), Rigid2(3.0, 2.0, 0.0), costmap.config().footprint));
  // A cell SLAM saw but is unsure of (40 %) is not passable, and not inflated.
  OccupancyGrid unsure = Room();
  unsure.cells[unsure.limits.Index({30, 40})] = 40;
  LayeredCostmap young;
  young.SetStaticMap(unsure);
  young.Update();
  EXPECT_EQ(CostAt(young, 1.52, 2.02), kNoInformation);
  EXPECT_EQ(CostAt(young, 1.67, 2.02), kFreeSpace);
  CostmapConfig off;
  off.inflate_unknown = false;
  LayeredCostmap before(off);
  before.SetStaticMap(map);
  before.Update();
  EXPECT_LT(CostAt(before, 3.17, 2.0), kInscribedObstacle);
}

TEST(LayeredCostmap, KeepsObstaclesWhenTheMapGrows) {
  LayeredCostmap costmap;
  costmap.SetStaticMap(Room());
  LaserScan scan = RingScan(std::numeric_limits<float>::infinity());
  for (int i = 179; i <= 181; ++i) scan.ranges[i] = 1.0f;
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

// The footprint tests look at a cell's cost before its containment and stop
// at the first hit: the same answer as visiting every cell inside.
TEST(Footprint, CollisionTestsAnswerAsAVisitOfEveryCellInside) {
  LayeredCostmap layers;
  layers.SetStaticMap(Room());
  const Costmap& c = layers.Update();
  const Footprint f = Footprint::Rectangle(0.3, 0.1, 0.2);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-0.5, 6.5), y(-0.5, 4.5), a(-M_PI, M_PI);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Rigid2 pose(x(rng), y(rng), a(rng));
    const Polygon2 polygon = Transformed(pose, f.polygon);
    bool off_map = false;
    for (const Eigen::Vector2d& v : polygon) off_map |= !c.limits.Contains(c.limits.CellOf(v));
    bool covered = false;
    ForEachCellInside(c.limits, polygon, [&](const Eigen::Array2i& cell) {
      covered = covered || c.at(cell) >= kLethalObstacle;
    });
    ASSERT_EQ(FootprintCoversCentres(c, pose, f), off_map || covered) << k;
    hits += off_map || covered;
  }
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 2700);
}

TEST(Footprint, PaddingGrowsEveryEdgeOutwardsWhicheverTheWinding) {
  const Footprint square = Footprint::Rectangle(0.2, 0.2, 0.2).Padded(0.05);
  EXPECT_NEAR(square.InscribedRadius(), 0.25, 1e-12);
  EXPECT_NEAR(square.CircumscribedRadius(), 0.25 * std::sqrt(2.0), 1e-12);
  Footprint clockwise = Footprint::Rectangle(0.3, 0.1, 0.2);
  std::reverse(clockwise.polygon.begin(), clockwise.polygon.end());
  const Footprint grown = clockwise.Padded(0.05);
  EXPECT_NEAR(grown.InscribedRadius(), 0.15, 1e-12);
  EXPECT_NEAR(grown.CircumscribedRadius(), std::hypot(0.35, 0.25), 1e-12);
  EXPECT_NEAR(Footprint::Circle(0.2, 24).Padded(0.05).InscribedRadius(), Footprint::Circle(0.2, 24).InscribedRadius() + 0.05, 1e-9);
  // The costmap keeps the padded footprint clear; config() still holds the body.
  LayeredCostmap costmap;
  EXPECT_NEAR(costmap.footprint().InscribedRadius(), costmap.config().footprint.InscribedRadius() + 0.05, 1e-12);
}

}  // namespace
}  // namespace classmate::nav
