#include "engine/experiment/trial_monitor.h"

#include <gtest/gtest.h>

#include "engine/experiment/geometry.h"
#include "engine/world/world_loader.h"

namespace classmate::experiment {
namespace {

// An open floor with one box whose near face is at x = 2.
world::World Floor() {
  return world::ParseWorld(
      "version: 1\nname: floor\nfloor: [[-5, -5], [5, -5], [5, 5], [-5, 5]]\n"
      "objects:\n  - {type: box, name: crate, pose: [2.5, 0, 0], size: [1.0, 1.0, 0.5]}\n"
      "robot: {start: [0, 0, 0]}\n",
      "floor.yaml");
}

WorldState At(double t, double x, double y, double v = 0.3) {
  WorldState s;
  s.stamp = t;
  s.map_from_base = Rigid2(x, y, 0.0);
  s.linear_velocity = v;
  return s;
}

AgentTruth Child(double x, double y, double radius = 0.2) {
  AgentTruth a;
  a.object_id = 99;
  a.map_from_agent = Rigid2(x, y, 0.0);
  a.radius = radius;
  return a;
}

struct Fixture {
  world::World world = Floor();
  StaticObstacles obstacles{world, 0.04, 0.7};
  nav::Polygon2 body = PolygonAroundCircle(0.2);
  TrialSpec spec;
};

TEST(TrialMonitor, TouchingFurnitureWhileMovingIsOneCollisionPerEpisode) {
  Fixture f;
  TrialMonitor m(f.obstacles, f.body, f.spec);
  m.Observe(At(0.0, 1.0, 0), {0.3, 0});
  m.Observe(At(1.0, 1.795, 0), {0.3, 0});  // 5 mm from the crate: touching
  m.Observe(At(1.1, 1.80, 0), {0.3, 0});   // still: the same collision
  m.Observe(At(1.2, 1.5, 0), {-0.3, 0});   // backs off ...
  m.Observe(At(1.5, 1.80, 0), {0.3, 0});   // ... and comes back within the episode gap
  EXPECT_EQ(m.collisions(), 1);
  m.Observe(At(2.0, 1.0, 0), {-0.3, 0});
  m.Observe(At(4.0, 1.80, 0), {0.3, 0});   // a new collision after more than 1 s apart
  TrialResult r;
  m.Fill(&r);
  EXPECT_EQ(r.furniture_collisions, 2);
  EXPECT_EQ(r.bumper_only_collisions, 0);
  EXPECT_EQ(r.child_collisions, 0);
  EXPECT_EQ(r.events.size(), 2u);
  EXPECT_NE(r.events[0].find("crate"), std::string::npos) << r.events[0];
  EXPECT_NEAR(r.min_furniture_clearance, 0.0, 0.006);
  EXPECT_FALSE(r.min_child_clearance.has_value());
}

TEST(TrialMonitor, ANearMissIsNoCollision) {
  Fixture f;
  TrialMonitor m(f.obstacles, f.body, f.spec);
  m.Observe(At(0.0, 1.0, 0), {0.3, 0});
  m.Observe(At(1.0, 1.78, 0), {0.3, 0});  // 2 cm off the crate
  TrialResult r;
  m.Fill(&r);
  EXPECT_EQ(r.furniture_collisions, 0);
  EXPECT_NEAR(r.min_furniture_clearance, 0.02, 1e-3);
  EXPECT_NEAR(r.path_length, 0.78, 1e-9);
}

TEST(TrialMonitor, TheSimulatorsBumperIsAFurnitureCollision) {
  Fixture f;
  TrialMonitor m(f.obstacles, f.body, f.spec);
  WorldState s = At(0.5, 1.75, 0.0, 0.0);  // 5 cm from the crate, and the base was stopped by a collision
  s.bumped = true;
  m.Observe(s, {0.3, 0});
  EXPECT_EQ(m.collisions(), 1);
  TrialResult r;
  m.Fill(&r);
  EXPECT_EQ(r.furniture_collisions, 1);
  EXPECT_EQ(r.bumper_only_collisions, 1);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NE(r.events[0].find("bumped (the simulator's bumper) 5.0 cm from crate"), std::string::npos) << r.events[0];
}

TEST(TrialMonitor, AChildTouchedWhileMovingIsAChildCollision) {
  Fixture f;
  TrialMonitor m(f.obstacles, f.body, f.spec);
  WorldState s = At(0.0, 0.0, 0.0);
  s.agents.push_back(Child(1.0, 0.0));
  m.Observe(s, {0.3, 0});
  s = At(0.5, 0.595, 0.0);  // 5 mm from the child
  s.agents.push_back(Child(1.0, 0.0));
  s.bumped = true;  // the bumper fired too: the child explains it, no furniture collision
  m.Observe(s, {0.3, 0});
  TrialResult r;
  m.Fill(&r);
  EXPECT_EQ(r.child_collisions, 1);
  EXPECT_EQ(r.furniture_collisions, 0);
  ASSERT_TRUE(r.min_child_clearance.has_value());
  EXPECT_NEAR(*r.min_child_clearance, 0.005, 1e-3);
}

TEST(TrialMonitor, AChildWalkingIntoTheParkedRobotIsNoCollision) {
  Fixture f;
  TrialMonitor m(f.obstacles, f.body, f.spec);
  for (int k = 0; k <= 10; ++k) {
    WorldState s = At(0.1 * k, 0.0, 0.0, 0.0);
    s.agents.push_back(Child(1.0 - 0.07 * k, 0.0));  // ends overlapping the robot
    m.Observe(s, {0.0, 0.0});
  }
  TrialResult r;
  m.Fill(&r);
  EXPECT_EQ(r.child_collisions, 0);
  EXPECT_EQ(*r.min_child_clearance, 0.0);
}

TEST(TrialMonitor, EveryEntryIntoANoGoZoneIsCounted) {
  Fixture f;
  f.spec.zones.no_go.push_back({"kitchen", {{-1.0, 1.0}, {1.0, 1.0}, {1.0, 2.0}, {-1.0, 2.0}}});
  TrialMonitor m(f.obstacles, f.body, f.spec);
  m.Observe(At(0.0, 0.0, 0.0), {0.3, 0});
  m.Observe(At(1.0, 0.0, 0.85), {0.3, 0});  // footprint 5 cm into the zone
  m.Observe(At(2.0, 0.0, 0.5), {0.3, 0});   // out
  m.Observe(At(3.0, 0.0, 1.5), {0.3, 0});   // in again
  TrialResult r;
  m.Fill(&r);
  EXPECT_EQ(r.zone_entries, 2);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_NE(r.events[1].find("kitchen"), std::string::npos);
}

TEST(TrialMonitor, ARobotPlacedInAZoneIsLeavingItNotEnteringIt) {
  Fixture f;
  f.spec.zones.no_go.push_back({"around the start", {{-1.0, -1.0}, {1.0, -1.0}, {1.0, 0.95}, {-1.0, 0.95}}});
  f.spec.start_zone = 0;
  TrialMonitor m(f.obstacles, f.body, f.spec);
  for (int k = 0; k <= 20; ++k) m.Observe(At(0.1 * k, 0.0, 0.1 * k), {0.3, 0});  // straight up, out beyond y = 1.15
  TrialResult r;
  m.Fill(&r);
  EXPECT_EQ(r.zone_entries, 0);
  EXPECT_TRUE(r.left_zone);
  EXPECT_NEAR(r.inside_distance, 1.2, 1e-9);  // the first sample with the footprint out is at y = 1.2
  m.Observe(At(2.1, 0.0, 1.1), {-0.3, 0});  // back in: now an entry
  m.Fill(&r);
  EXPECT_EQ(r.zone_entries, 1);
}

TEST(TrialMonitor, FirstMotionIsTheFirstTenthOfAMetre) {
  Fixture f;
  TrialMonitor m(f.obstacles, f.body, f.spec);
  m.Observe(At(0.0, 0.0, 0.0), {});
  m.Observe(At(1.0, 0.05, 0.0), {0.1, 0});
  EXPECT_LT(m.first_motion_time(), 0.0);
  m.Observe(At(2.0, 0.12, 0.0), {0.1, 0});
  EXPECT_EQ(m.first_motion_time(), 2.0);
}

}  // namespace
}  // namespace classmate::experiment
