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
      Steer(&driver, &sim);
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

namespace classmate::sim {
namespace {

// Odd but valid worlds (clockwise floor, overlapping furniture, children
// starting inside furniture, the robot touching a wall) must simulate
// without crashing and give well-formed readings.
TEST(OddWorlds, SimulateWithoutCrashing) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    Random rng(seed);
    std::ostringstream y;
    y << "version: 1\nname: odd " << seed << "\n"
      << "floor: [[0, 0], [0, 5], [3, 5], [3, 2.5], [6, 2.5], [6, 0]]\n"  // clockwise, concave
      << "walls:\n  - {points: [[0, 0], [0, 5], [3, 5], [3, 2.5], [6, 2.5], [6, 0], [0, 0]]}\n"
      << "objects:\n";
    for (int i = 0; i < 12; ++i) {
      const double x = rng.Uniform(0.3, 5.7), yy = rng.Uniform(0.3, 2.2);
      switch (i % 4) {
        case 0: y << "  - {type: table, pose: [" << x << ", " << yy << ", " << rng.Uniform(-180, 180) << "], size: [0.8, 0.5]}\n"; break;
        case 1: y << "  - {type: chair, pose: [" << x << ", " << yy << ", 30]}\n"; break;
        case 2: y << "  - {type: box, class: toy, pose: [" << x << ", " << yy << "], size: [0.2, 0.3, " << rng.Uniform(0.02, 0.5) << "]}\n"; break;
        default: y << "  - {type: cylinder, class: other, pose: [" << x << ", " << yy << "], radius: 0.1, height: 1.0, material: " << (rng.Bernoulli(0.5) ? "dark" : "glass") << "}\n";
      }
    }
    y << "children:\n";
    for (int i = 0; i < 4; ++i) {
      y << "  - {waypoints: [[" << rng.Uniform(0.2, 5.8) << ", " << rng.Uniform(0.2, 2.3) << "], [1, 4]], behaviour: "
        << (i % 2 ? "waypoints" : "random") << ", cross_robot_path: 0.8}\n";
    }
    y << "robot: {start: [0.12, 0.12, 45]}\n";
    const world::World w = world::ParseWorld(y.str(), "odd.yaml");
    SimConfig c;
    c.seed = seed;
    Simulator sim(w, c);
    RouteDriver driver(sim.clearance(), c.base.footprint_radius, 0.45, Random(seed));
    testing::Capture cap;
    for (int k = 0; k < 30; ++k) {
      Steer(&driver, &sim);
      sim.Advance(0.1, &cap);
    }
    ASSERT_EQ(cap.scans.size(), 31u);
    for (const LaserScan& scan : cap.scans) {
      for (const float r : scan.ranges) EXPECT_TRUE(std::isnan(r) || std::isinf(r) || (r >= scan.range_min && r <= scan.range_max));
    }
    for (const WorldState& s : cap.states) {
      EXPECT_TRUE(std::isfinite(s.map_from_base.x) && std::isfinite(s.map_from_base.y));
      for (const auto& a : s.agents) EXPECT_TRUE(std::isfinite(a.map_from_agent.x));
    }
  }
}

}  // namespace
}  // namespace classmate::sim
