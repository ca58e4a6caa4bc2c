// Every shipped world runs in the simulator and the robot gets around in it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/sim/route_driver.h"
#include "tests/sim/sim_test_util.h"

namespace classmate::sim {
namespace {

TEST(ShippedWorlds, TheExampleInTheDocsLoadsAndSimulates) {
  std::ifstream in(std::string(CLASSMATE_RESOURCES_DIR) + "/../docs/worlds.md");
  ASSERT_TRUE(in) << "docs/worlds.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::size_t begin = doc.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const world::World w = world::ParseWorld(doc.substr(begin + 8, end - begin - 8), "docs/worlds.md");
  EXPECT_EQ(w.children.size(), 2u);
  EXPECT_EQ(w.places.size(), 2u);
  Simulator sim(w, SimConfig());
  testing::Capture cap;
  sim.AdvanceTo(1.0, &cap);
  EXPECT_EQ(cap.scans.size(), 11u);
  EXPECT_EQ(cap.frames.size(), 16u);
}

TEST(ShippedWorlds, EveryPlaceIsReachableFromTheStart) {
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const world::World w = world::LoadWorldFile(entry.path().string());
    const ClearanceMap map(w, 0.05, 0.04, 0.7);
    for (const auto& place : w.places) {
      if ((place.map_from_place.translation() - w.robot_start.translation()).norm() < 0.1) continue;
      EXPECT_FALSE(PlanPath(map, w.robot_start.translation(), place.map_from_place.translation(), 0.28).empty())
          << place.name;
    }
    ++worlds;
  }
  EXPECT_GE(worlds, 4);
}

TEST(ShippedWorlds, TheRobotDrivesAroundWithoutBumping) {
  for (const char* name : {"classroom", "playroom", "corridor_rooms", "maze"}) {
    SCOPED_TRACE(name);
    const world::World w =
        world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/" + name + ".yaml");
    SimConfig c;
    c.camera_enabled = false;
    Simulator sim(w, c);
    RouteDriver driver(sim.clearance(), c.base.footprint_radius, 0.45, Random(2));
    int bumps = 0;
    double travelled = 0.0;
    Eigen::Vector2d last = w.robot_start.translation();
    for (int k = 0; k < 600; ++k) {  // 60 s
      const WorldState s = sim.State();
      std::vector<Eigen::Vector2d> kids;
      for (const auto& a : s.agents) kids.push_back(a.map_from_agent.translation());
      const DriveCommand cmd = driver.Update(sim.now(), s.map_from_base, kids);
      sim.SetVelocityCommand(cmd.linear, cmd.angular);
      sim.Advance(0.1, nullptr);
      bumps += sim.State().bumped ? 1 : 0;
      travelled += (sim.State().map_from_base.translation() - last).norm();
      last = sim.State().map_from_base.translation();
    }
    EXPECT_EQ(bumps, 0);
    EXPECT_GT(travelled, 5.0);
  }
}

}  // namespace
}  // namespace classmate::sim
