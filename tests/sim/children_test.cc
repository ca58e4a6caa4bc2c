#include "engine/sim/children.h"

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"
#include "tests/sim/sim_test_util.h"

namespace classmate::sim {
namespace {

world::World Classroom() {
  return world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
}

TEST(Children, WalkWithinTheirSpeedRangeAndStayOffObstacles) {
  world::World w = Classroom();
  const ClearanceMap map(w, 0.05, 0.04, 0.7);
  SetChildCount(&w, map, 6, 3);
  ASSERT_EQ(w.children.size(), 6u);
  Children kids(w, map, Random(5));
  const Rigid2 robot(1.0, 1.0, 0.0);
  const double dt = 0.005;
  std::vector<double> walked(6, 0.0);
  std::vector<int> pauses(6, 0);
  std::vector<bool> was_pausing(6, true);
  for (int step = 0; step < static_cast<int>(120.0 / dt); ++step) {
    const auto before = kids.agents();
    kids.Step(dt, robot, 0.2);
    for (std::size_t i = 0; i < 6; ++i) {
      const AgentState& a = kids.agents()[i];
      const double speed = (a.position - before[i].position).norm() / dt;
      EXPECT_LE(speed, w.children[i].speed_max + 1e-9);
      walked[i] += speed * dt;
      // Started clear of everything, a child never walks into furniture.
      EXPECT_GE(map.Clearance(a.position), w.children[i].radius - 0.051) << i;
      EXPECT_GE((a.position - robot.translation()).norm(), 0.2 + w.children[i].radius - 1e-6);
      if (a.pausing && !was_pausing[i]) ++pauses[i];
      was_pausing[i] = a.pausing;
    }
  }
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_GT(walked[i], 10.0) << "child " << i << " hardly moved";
    EXPECT_GT(pauses[i], 2) << "child " << i << " never paused";
  }
}

TEST(Children, SometimesCrossTheRobotsPath) {
  world::World w = Classroom();
  for (auto& c : w.children) c.cross_robot_path_probability = 1.0;
  const ClearanceMap map(w, 0.05, 0.04, 0.7);
  Children kids(w, map, Random(9));
  const Rigid2 robot(4.5, 3.3, 0.0);
  int crossing_steps = 0;
  bool passed_in_front = false;
  for (int step = 0; step < 12000; ++step) {
    kids.Step(0.005, robot, 0.2);
    for (const AgentState& a : kids.agents()) {
      if (!a.crossing) continue;
      ++crossing_steps;
      const Eigen::Vector2d local = robot.inverse() * a.position;
      passed_in_front |= local.x() > 0.5 && local.x() < 2.2 && std::abs(local.y()) < 0.2;
    }
  }
  EXPECT_GT(crossing_steps, 100);
  EXPECT_TRUE(passed_in_front);
}

TEST(Children, SameSeedSameWalk) {
  const world::World w = Classroom();
  const ClearanceMap map(w, 0.05, 0.04, 0.7);
  Children a(w, map, Random(4)), b(w, map, Random(4)), c(w, map, Random(5));
  for (int i = 0; i < 4000; ++i) {
    a.Step(0.005, Rigid2(), 0.2);
    b.Step(0.005, Rigid2(), 0.2);
    c.Step(0.005, Rigid2(), 0.2);
  }
  bool differs = false;
  for (std::size_t i = 0; i < a.agents().size(); ++i) {
    EXPECT_EQ(a.agents()[i].position, b.agents()[i].position);
    differs |= a.agents()[i].position != c.agents()[i].position;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace classmate::sim
