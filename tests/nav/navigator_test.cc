// The navigator in closed loop with a kinematic robot (unicycle) and a ray-
// cast laser in a room: goals reached, refusals with reasons, no-go zones
// kept and left, slowing near a person, blocked with where and why.
#include "engine/nav/navigator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace classmate::nav {
namespace {

struct Person {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
  double radius = 0.15;
};

class RoomSim {
 public:
  // 8 m x 5 m room with an inner wall at x = 4 from y = 0 to y = 3 (a door
  // above it), at 5 cm.
  RoomSim() {
    map_.limits = MapLimits(0.05, Eigen::Vector2d(0, 0), 160, 100);
    map_.cells.assign(map_.limits.num_cells(), 0);
    const auto wall = [&](int x0, int y0, int x1, int y1) {
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) map_.cells[map_.limits.Index({x, y})] = 100;
    };
    wall(0, 0, 159, 0);
    wall(0, 99, 159, 99);
    wall(0, 0, 0, 99);
    wall(159, 0, 159, 99);
    wall(80, 0, 80, 60);
  }
  const OccupancyGrid& map() const { return map_; }
  std::vector<Person> people;

  LaserScan Scan(const Rigid2& laser) const {
    LaserScan scan;
    scan.angle_min = -M_PI;
    scan.angle_increment = 2 * M_PI / 360;
    scan.angle_max = scan.angle_min + 359 * scan.angle_increment;
    scan.range_min = 0.05;
    scan.range_max = 8.0;
    for (int i = 0; i < 360; ++i) {
      const double a = laser.theta + scan.angle_min + i * scan.angle_increment;
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      float range = std::numeric_limits<float>::infinity();
      for (double r = 0.05; r < 8.0; r += 0.02) {
        const Eigen::Vector2d p = laser.translation() + r * d;
        bool hit = map_.at(map_.limits.CellOf(p)) >= 65;
        for (const Person& c : people) hit = hit || (p - c.position).norm() <= c.radius;
        if (hit) {
          range = static_cast<float>(r);
          break;
        }
      }
      scan.ranges.push_back(range);
    }
    return scan;
  }

  // Runs until the mission ends or `limit` seconds; returns the robot pose.
  Rigid2 Run(Navigator* nav, Rigid2 pose, double limit, double* max_speed_near_person = nullptr,
             double* min_person_distance = nullptr) {
    Velocity2 v;
    const double dt = 0.05;
    for (double t = 0.0; t < limit && nav->status().active(); t += dt) {
      if (static_cast<int>(std::lround(t / dt)) % 2 == 0) nav->AddScan(t, pose, Scan(pose));
      const Velocity2 cmd = nav->Step(t, pose, v);
      // The base follows the command within its acceleration limits.
      v.linear += std::clamp(cmd.linear - v.linear, -0.8 * dt, 0.8 * dt);
      v.angular += std::clamp(cmd.angular - v.angular, -4.0 * dt, 4.0 * dt);
      pose = Rigid2(pose.x + v.linear * dt * std::cos(pose.theta), pose.y + v.linear * dt * std::sin(pose.theta),
                    pose.theta + v.angular * dt);
      for (Person& c : people) c.position += c.velocity * dt;
      for (const Person& c : people) {
        const double d = (c.position - pose.translation()).norm() - c.radius;
        if (min_person_distance != nullptr) *min_person_distance = std::min(*min_person_distance, d);
        if (max_speed_near_person != nullptr && d <= 1.0) *max_speed_near_person = std::max(*max_speed_near_person, std::abs(v.linear));
      }
    }
    return pose;
  }

 private:
  OccupancyGrid map_;
};

Mission GoTo(double x, double y, double theta) {
  Mission m;
  m.goals.push_back({Rigid2(x, y, theta), "", 0.10, 10.0});
  return m;
}

TEST(Navigator, DrivesThroughTheDoorToTheGoal) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  const Rigid2 start(1.0, 1.0, 0.0);
  ASSERT_EQ(nav.Start(GoTo(6.5, 1.0, M_PI / 2), start).outcome, Outcome::kActive);
  const Rigid2 end = sim.Run(&nav, start, 90.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  EXPECT_LT((end.translation() - Eigen::Vector2d(6.5, 1.0)).norm(), 0.10);
  EXPECT_LT(std::abs(std::remainder(end.theta - M_PI / 2, 2 * M_PI)), 10.0 * M_PI / 180);
}

TEST(Navigator, RefusesGoalsInWallsZonesAndOutsideTheMapWithAReason) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  ZoneSet zones;
  zones.no_go.push_back({"art corner", {{6.0, 3.5}, {7.5, 3.5}, {7.5, 4.8}, {6.0, 4.8}}});
  nav.SetZones(zones);
  const Rigid2 start(1.0, 1.0, 0.0);
  MissionStatus s = nav.Start(GoTo(4.0, 1.0, 0.0), start);
  EXPECT_EQ(s.outcome, Outcome::kUnreachable);
  EXPECT_NE(s.reason.find("in a wall"), std::string::npos) << s.reason;
  s = nav.Start(GoTo(7.0, 4.0, 0.0), start);
  EXPECT_EQ(s.outcome, Outcome::kUnreachable);
  EXPECT_NE(s.reason.find("no-go zone 'art corner'"), std::string::npos) << s.reason;
  s = nav.Start(GoTo(20.0, 1.0, 0.0), start);
  EXPECT_EQ(s.outcome, Outcome::kUnreachable);
  EXPECT_NE(s.reason.find("outside the map"), std::string::npos) << s.reason;
  // Closing the door with a virtual wall makes the far side unreachable.
  zones.walls.push_back({"door", {{4.0, 3.0}, {4.0, 5.0}}});
  nav.SetZones(zones);
  s = nav.Start(GoTo(6.5, 1.0, 0.0), start);
  EXPECT_EQ(s.outcome, Outcome::kUnreachable);
  EXPECT_NE(s.reason.find("no path"), std::string::npos) << s.reason;
  EXPECT_EQ(nav.Step(0.0, start, {}).linear, 0.0);  // nothing moves
}

TEST(Navigator, NeverEntersANoGoZoneOnTheWay) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  ZoneSet zones;
  zones.no_go.push_back({"rug", {{1.8, 0.2}, {2.6, 0.2}, {2.6, 2.5}, {1.8, 2.5}}});  // across the direct line
  nav.SetZones(zones);
  Rigid2 pose(1.0, 1.0, 0.0);
  ASSERT_EQ(nav.Start(GoTo(3.3, 1.0, 0.0), pose).outcome, Outcome::kActive);
  Velocity2 v;
  const Polygon2 footprint = nav.costmap().config().footprint.polygon;
  for (double t = 0.0; t < 60.0 && nav.status().active(); t += 0.05) {
    nav.AddScan(t, pose, sim.Scan(pose));
    v = nav.Step(t, pose, v);
    pose = Rigid2(pose.x + v.linear * 0.05 * std::cos(pose.theta), pose.y + v.linear * 0.05 * std::sin(pose.theta),
                  pose.theta + v.angular * 0.05);
    for (const Eigen::Vector2d& corner : Transformed(pose, footprint)) {
      ASSERT_FALSE(Contains(zones.no_go[0].polygon, corner)) << "entered at t = " << t;
    }
  }
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
}

TEST(Navigator, PlacedInsideAZoneLeavesByTheShortestWayAndSaysSo) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  ZoneSet zones;
  // The robot at (2.0, 2.5) is 0.3 m from the zone's left edge and 1.2 m from the others.
  zones.no_go.push_back({"reading corner", {{1.7, 1.3}, {3.5, 1.3}, {3.5, 3.7}, {1.7, 3.7}}});
  nav.SetZones(zones);
  const Rigid2 start(2.0, 2.5, M_PI / 2);
  const MissionStatus s = nav.Start(GoTo(1.0, 4.0, 0.0), start);
  ASSERT_EQ(s.outcome, Outcome::kActive) << s.reason;
  EXPECT_TRUE(s.leaving_no_go_zone);
  // Drive until out of the zone: the way out is to the left (−x).
  Rigid2 pose = start;
  Velocity2 v;
  bool left = false;
  for (double t = 0.0; t < 30.0 && nav.status().active() && !left; t += 0.05) {
    nav.AddScan(t, pose, sim.Scan(pose));
    v = nav.Step(t, pose, v);
    pose = Rigid2(pose.x + v.linear * 0.05 * std::cos(pose.theta), pose.y + v.linear * 0.05 * std::sin(pose.theta),
                  pose.theta + v.angular * 0.05);
    left = !Contains(zones.no_go[0].polygon, pose.translation());
  }
  ASSERT_TRUE(left);
  EXPECT_LT(pose.x, 1.75);  // out through the nearest edge
  EXPECT_NEAR(pose.y, 2.5, 0.35);
  sim.Run(&nav, pose, 60.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
}

TEST(Navigator, SlowsToAWalkWithinAMetreOfAChildAndKeepsClear) {
  RoomSim sim;
  // A child crossing the robot's way slowly (0.3 m/s), from above.
  sim.people.push_back({Eigen::Vector2d(2.6, 2.8), Eigen::Vector2d(0.0, -0.25), 0.15});
  Navigator nav;
  nav.SetMap(sim.map());
  const Rigid2 start(0.8, 1.2, 0.0);
  ASSERT_EQ(nav.Start(GoTo(3.5, 1.2, 0.0), start).outcome, Outcome::kActive);
  double max_speed_near = 0.0, min_distance = 1e9;
  sim.Run(&nav, start, 60.0, &max_speed_near, &min_distance);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  ASSERT_LT(min_distance, 1.0);  // the robot did pass within a metre of the child
  EXPECT_GT(max_speed_near, 0.0);
  EXPECT_LE(max_speed_near, 0.3 + 1e-6);
  EXPECT_GT(min_distance, 0.15);  // the footprint's half width never reached the child
}

TEST(Navigator, ABlockedCorridorEndsAsBlockedWithWhereAndWhy) {
  RoomSim sim;
  // A standing person in the door (x = 4, y = 3..5 is the opening): the only way.
  sim.people.push_back({Eigen::Vector2d(4.0, 3.6), Eigen::Vector2d::Zero(), 0.3});
  sim.people.push_back({Eigen::Vector2d(4.0, 4.4), Eigen::Vector2d::Zero(), 0.3});
  NavigatorConfig config;
  config.blocked_wait = 0.5;
  config.max_recoveries = 2;
  Navigator nav(config);
  nav.SetMap(sim.map());
  const Rigid2 start(2.0, 4.0, 0.0);
  ASSERT_EQ(nav.Start(GoTo(6.0, 4.0, 0.0), start).outcome, Outcome::kActive);
  sim.Run(&nav, start, 120.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kBlocked);
  EXPECT_NE(nav.status().reason.find(" at ("), std::string::npos) << nav.status().reason;
  EXPECT_LT(nav.status().where.x(), 4.0);
}

TEST(Navigator, CancelAndStopEndTheMission) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  ASSERT_EQ(nav.Start(GoTo(6.5, 1.0, 0.0), Rigid2(1.0, 1.0, 0.0)).outcome, Outcome::kActive);
  nav.Cancel();
  EXPECT_EQ(nav.status().outcome, Outcome::kCancelled);
  EXPECT_EQ(nav.Step(1.0, Rigid2(1.0, 1.0, 0.0), {}).linear, 0.0);
  ASSERT_EQ(nav.Start(GoTo(6.5, 1.0, 0.0), Rigid2(1.0, 1.0, 0.0)).outcome, Outcome::kActive);
  nav.OnRobotStopped("e-stop pressed");
  EXPECT_EQ(nav.status().outcome, Outcome::kStopped);
  EXPECT_EQ(nav.status().reason, "e-stop pressed");
}

TEST(Navigator, APatrolKeepsGoingRoundItsPlaces) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  Mission patrol;
  patrol.kind = Mission::Kind::kPatrol;
  patrol.goals = {{Rigid2(1.0, 1.0, 0.0), "a", 0.1, 10}, {Rigid2(2.5, 3.5, 0.0), "b", 0.1, 10}};
  ASSERT_EQ(nav.Start(patrol, Rigid2(1.5, 2.0, 0.0)).outcome, Outcome::kActive);
  sim.Run(&nav, Rigid2(1.5, 2.0, 0.0), 80.0);
  EXPECT_TRUE(nav.status().active());
  EXPECT_GE(nav.status().goals_reached, 3);
}

}  // namespace
}  // namespace classmate::nav
