// The navigator in closed loop with a kinematic robot (unicycle) and a ray-
// cast laser in a room: goals reached, refusals with reasons, no-go zones
// kept and left, slowing near a person, blocked with where and why.
#include "engine/nav/navigator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/nav/depth_test_util.h"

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
    const auto wall = [&](int x0, int y0, int x1, int y1) { Wall(x0, y0, x1, y1); };
    wall(0, 0, 159, 0);
    wall(0, 99, 159, 99);
    wall(0, 0, 0, 99);
    wall(159, 0, 159, 99);
    wall(80, 0, 80, 60);
  }
  /// Occupied cells from (x0, y0) to (x1, y1), inclusive.
  void Wall(int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) map_.cells[map_.limits.Index({x, y})] = 100;
  }
  const OccupancyGrid& map() const { return map_; }
  std::vector<Person> people;
  /// What the laser does not see (a table top, a toy) and the depth camera
  /// does; when there is any, the robot's camera sends a frame every 0.1 s.
  std::vector<testing::Box3> unseen;
  /// Smallest distance from the robot's centre to an unseen box's outline on the floor.
  double min_unseen_distance = 1e9;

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
      if (!unseen.empty() && static_cast<int>(std::lround(t / dt)) % 2 == 1) {
        const Eigen::Isometry3d camera = testing::CameraOnRobot(pose);
        nav->AddDepth(t, camera, testing::RenderDepth(camera, unseen));
      }
      for (const testing::Box3& b : unseen) {
        const Eigen::Vector2d p = pose.translation();
        const Eigen::Vector2d q = p.cwiseMax(b.lo.head<2>()).cwiseMin(b.hi.head<2>());
        min_unseen_distance = std::min(min_unseen_distance, (p - q).norm());
      }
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

TEST(Navigator, GoesRoundATableTopAndAToyThatOnlyTheDepthCameraSees) {
  // Legless for the laser: a table top (0.52-0.55 m) across the straight
  // way, then a toy (0.1 m) on it; the laser at 0.2 m sees neither.
  RoomSim sim;
  sim.unseen = {{{1.6, 0.6, 0.52}, {2.4, 2.2, 0.55}}, {{3.0, 1.3, 0.0}, {3.3, 1.7, 0.1}}};
  Navigator nav;
  nav.SetMap(sim.map());
  const Rigid2 start(0.6, 1.5, 0.0);
  ASSERT_EQ(nav.Start(GoTo(3.7, 1.5, 0.0), start).outcome, Outcome::kActive);
  const Rigid2 end = sim.Run(&nav, start, 60.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  EXPECT_LT((end.translation() - Eigen::Vector2d(3.7, 1.5)).norm(), 0.10);
  // The 0.4 m square body never came over either of them.
  EXPECT_GT(sim.min_unseen_distance, 0.2);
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
      ASSERT_FALSE(Contains(zones.no_go[0].polygon, corner)) << "entered at t = " << t << " at " << pose.x << "," << pose.y << "," << pose.theta << " escape " << nav.status().leaving_no_go_zone;
    }
  }
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason << " at " << pose.x << "," << pose.y;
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

TEST(Navigator, PlacedInAZoneByAWallLeavesWhereThereIsRoomNotIntoTheSlotBeside) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  ZoneSet zones;
  // The zone's nearest edge, 0.25 m away, leaves a 0.5 m slot to the wall at
  // x = 0.05: the 0.4 m robot would fit only head-on at the wall.
  zones.no_go.push_back({"puzzle table", {{0.55, 1.5}, {2.5, 1.5}, {2.5, 3.5}, {0.55, 3.5}}});
  nav.SetZones(zones);
  const Rigid2 start(0.8, 2.5, M_PI);
  ASSERT_EQ(nav.Start(GoTo(3.0, 4.3, 0.0), start).outcome, Outcome::kActive);
  ASSERT_TRUE(nav.status().leaving_no_go_zone);
  ASSERT_FALSE(nav.status().path.empty());
  EXPECT_GT(nav.status().path.back().x(), 0.05 + 0.2 + 0.1);  // not into the slot
  const Rigid2 end = sim.Run(&nav, start, 60.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  EXPECT_LT((end.translation() - Eigen::Vector2d(3.0, 4.3)).norm(), 0.10);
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

TEST(Navigator, WaitsForPeopleInTheDoorToMoveOnRatherThanTurningAwayOrGivingUp) {
  RoomSim sim;
  // Two children stand in the door (the only way) for 15 s, then walk off.
  sim.people.push_back({Eigen::Vector2d(4.0, 3.6), Eigen::Vector2d::Zero(), 0.3});
  sim.people.push_back({Eigen::Vector2d(4.0, 4.4), Eigen::Vector2d::Zero(), 0.3});
  Navigator nav;
  nav.SetMap(sim.map());
  const Rigid2 start(2.0, 4.0, 0.0);
  ASSERT_EQ(nav.Start(GoTo(6.0, 4.0, 0.0), start).outcome, Outcome::kActive);
  const Rigid2 waiting = sim.Run(&nav, start, 15.0);
  ASSERT_TRUE(nav.status().active()) << nav.status().reason;
  EXPECT_EQ(nav.status().recovery, "wait for people to pass");
  EXPECT_LT(std::abs(std::remainder(waiting.theta, 2 * M_PI)), 0.35);  // still facing the door
  EXPECT_LT((waiting.translation() - start.translation()).norm(), 1.5);  // no farther than up to them
  for (Person& p : sim.people) p.velocity = Eigen::Vector2d(0.0, 0.6);
  const Rigid2 end = sim.Run(&nav, waiting, 60.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  EXPECT_LT((end.translation() - Eigen::Vector2d(6.0, 4.0)).norm(), 0.10);
}

TEST(Navigator, CruisesAtItsTopSpeedOnAStraightOpenWay) {
  RoomSim sim;
  NavigatorConfig config;
  Navigator nav(config);
  nav.SetMap(sim.map());
  // 3 m straight along the middle of the left half, facing the goal.
  Rigid2 pose(0.6, 2.0, 0.0);
  ASSERT_EQ(nav.Start(GoTo(3.6, 2.0, 0.0), pose).outcome, Outcome::kActive);
  Velocity2 v;
  double sum = 0.0;
  int cycles = 0;
  for (double t = 0.0; t < 20.0 && nav.status().active(); t += 0.05) {
    nav.AddScan(t, pose, sim.Scan(pose));
    const Velocity2 cmd = nav.Step(t, pose, v);
    v.linear += std::clamp(cmd.linear - v.linear, -0.8 * 0.05, 0.8 * 0.05);
    v.angular += std::clamp(cmd.angular - v.angular, -4.0 * 0.05, 4.0 * 0.05);
    pose = Rigid2(pose.x + v.linear * 0.05 * std::cos(pose.theta), pose.y + v.linear * 0.05 * std::sin(pose.theta),
                  pose.theta + v.angular * 0.05);
    if (pose.x > 1.5 && pose.x < 2.5) sum += cmd.linear, ++cycles;
  }
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  ASSERT_GT(cycles, 0);
  EXPECT_GE(sum / cycles, 0.95 * config.controller.max_linear);  // the middle metre at full speed
}

TEST(Navigator, TakesNoGapNarrowerThanItsBodyAndTheSafetyLayersMarginAndDrivesAWiderOne) {
  // The door (x = 4, y = 3..5) narrowed to a gap: 0.45 m for the 0.4 m
  // square robot, whose safety layer wants 5 cm free beside it, then 0.65 m.
  for (const int gap_cells : {9, 13}) {
    RoomSim sim;
    sim.Wall(80, 60, 80, 99);
    OccupancyGrid map = sim.map();
    for (int y = 70; y < 70 + gap_cells; ++y) map.cells[map.limits.Index({80, y})] = 0;
    Navigator nav;
    nav.SetMap(map);
    const MissionStatus s = nav.Start(GoTo(6.0, 3.7, 0.0), Rigid2(2.0, 3.7, 0.0));
    if (gap_cells == 9) {
      EXPECT_EQ(s.outcome, Outcome::kUnreachable);
      EXPECT_NE(s.reason.find("no path"), std::string::npos) << s.reason;
    } else {
      EXPECT_EQ(s.outcome, Outcome::kActive) << s.reason;
    }
  }
}

TEST(Navigator, PlansFromBesideItsStartWhenItStandsTooCloseToAWall) {
  RoomSim sim;
  Navigator nav;
  nav.SetMap(sim.map());
  // 0.22 m from the bottom wall's face: within its padded reach (the start
  // cell is inscribed), but clear of the wall.
  const Rigid2 start(1.5, 0.05 + 0.22, 0.0);
  const Eigen::Array2i cell = nav.costmap().limits().CellOf(start.translation());
  ASSERT_EQ(nav.costmap().costmap().at(cell), kInscribedObstacle);
  ASSERT_EQ(nav.Start(GoTo(2.5, 2.0, 0.0), start).outcome, Outcome::kActive) << nav.status().reason;
  const Rigid2 end = sim.Run(&nav, start, 60.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  EXPECT_LT((end.translation() - Eigen::Vector2d(2.5, 2.0)).norm(), 0.10);
}

TEST(Navigator, TakesATightBendItsCarrotLiesBeyond) {
  // A 0.6 m corridor along y = 1.0..1.6 that turns up at x = 2.0..2.6: from
  // inside it the path 0.9 m on lies round the corner, behind the wall.
  RoomSim sim;
  sim.Wall(0, 19, 52, 19);   // y = 0.95: below the corridor, to past the bend
  sim.Wall(0, 32, 39, 32);   // y = 1.60: above it, up to the bend
  sim.Wall(52, 19, 52, 70);  // x = 2.60: the bend's outer side, up
  sim.Wall(39, 32, 39, 70);  // x = 1.95: its inner side, up
  Navigator nav;
  nav.SetMap(sim.map());
  const Rigid2 start(0.8, 1.3, 0.0);
  ASSERT_EQ(nav.Start(GoTo(2.3, 3.2, M_PI / 2), start).outcome, Outcome::kActive) << nav.status().reason;
  const Rigid2 end = sim.Run(&nav, start, 60.0);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  EXPECT_LT((end.translation() - Eigen::Vector2d(2.3, 3.2)).norm(), 0.10);
}

TEST(Navigator, PassesAChildStandingBesideItsWayWithTheClearanceItKeeps) {
  // A child stands 1.05 m off the wall's face; between them the robot (0.4 m,
  // padded to 0.5 m) keeps person_clearance (0.15 m) from the child's disc.
  RoomSim sim;
  sim.people.push_back({Eigen::Vector2d(2.5, 1.05), Eigen::Vector2d::Zero(), 0.15});
  Navigator nav;
  nav.SetMap(sim.map());
  const Rigid2 start(1.0, 0.4, 0.0);
  ASSERT_EQ(nav.Start(GoTo(3.5, 0.4, 0.0), start).outcome, Outcome::kActive) << nav.status().reason;
  double max_speed_near = 0.0, min_distance = 1e9;
  const Rigid2 end = sim.Run(&nav, start, 30.0, &max_speed_near, &min_distance);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason;
  EXPECT_LT((end.translation() - Eigen::Vector2d(3.5, 0.4)).norm(), 0.10);
  EXPECT_LE(max_speed_near, 0.3 + 1e-6);
  EXPECT_GT(min_distance, 0.2);  // the robot's centre never came within 0.2 m of the child's surface
}

TEST(Navigator, AChildStandingAtItsSideDoesNotHoldItUp) {
  // The child stands 0.45 m from the robot's centre, closer than the
  // controller keeps when it drives up to a person (0.15 m beyond the
  // padded footprint); moving on, away from the child, is still allowed: a
  // child who waits for the robot to go must not be waited for in turn.
  RoomSim sim;
  sim.people.push_back({Eigen::Vector2d(1.5, 2.95), Eigen::Vector2d::Zero(), 0.15});
  Navigator nav;
  nav.SetMap(sim.map());
  const Rigid2 start(1.5, 2.5, 0.0);
  ASSERT_EQ(nav.Start(GoTo(3.0, 2.5, 0.0), start).outcome, Outcome::kActive) << nav.status().reason;
  double min_distance = 1e9;
  const Rigid2 end = sim.Run(&nav, start, 15.0, nullptr, &min_distance);
  EXPECT_EQ(nav.status().outcome, Outcome::kReached) << nav.status().reason << " at " << end.x << ", " << end.y;
  EXPECT_GE(min_distance, 0.30 - 0.01);  // never nearer the child than where it started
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
