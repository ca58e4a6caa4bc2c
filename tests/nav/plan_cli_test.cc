// Runs `classmate plan` as a user would, on a small Moving AI map it writes.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/nav/costmap.h"
#include "tests/nav/nav_test_util.h"
#include "tests/read_bytes.h"
#include "tests/run_classmate.h"

namespace classmate::nav {
namespace {

namespace fs = std::filesystem;
using classmate::testing::RunClassmate;

std::string Temp(const std::string& name) {
  return (fs::temp_directory_path() / ("classmate_plan_cli_" + std::to_string(::getpid()) + "_" + name)).string();
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// 24 x 12, a wall down column 12 with a gap in the last two rows; queries
// across it with their optimal lengths from the reference Dijkstra.
class PlanCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    map_ = Temp("wall.map");
    scen_ = map_ + ".scen";
    std::string text = "type octile\nheight 12\nwidth 24\nmap\n";
    Costmap costmap = testing::FreeMap(24, 12);
    for (int y = 0; y < 12; ++y) {
      for (int x = 0; x < 24; ++x) {
        const bool wall = x == 12 && y < 10;
        text += wall ? '@' : '.';
        if (wall) costmap.set({x, y}, kLethalObstacle);  // rows as the file's: y = 0 is the first
      }
      text += '\n';
    }
    Write(map_, text);
    std::string scen = "version 1\n";
    for (const auto& [s, g] : {std::pair<Eigen::Array2i, Eigen::Array2i>{{2, 2}, {20, 3}}, {{0, 0}, {23, 0}},
                               {{5, 11}, {18, 1}}, {{3, 4}, {8, 9}}}) {
      char line[160];
      std::snprintf(line, sizeof line, "0\twall.map\t24\t12\t%d\t%d\t%d\t%d\t%.8f\n", s.x(), s.y(), g.x(), g.y(),
                    testing::DijkstraLength(costmap, s, g));
      scen += line;
    }
    Write(scen_, scen);
  }
  static void TearDownTestSuite() {
    std::remove(map_.c_str());
    std::remove(scen_.c_str());
  }
  static std::string map_, scen_;
};
std::string PlanCli::map_, PlanCli::scen_;

TEST_F(PlanCli, TheGeneticPlannerWritesBothLengthsOfEveryQuery) {
  const std::string json_path = Temp("ga.json");
  const auto r = RunClassmate("plan --map " + map_ + " --scen " + scen_ + " --planner ga --seed 3 --json " + json_path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ga on "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("grid length / optimal"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(classmate::testing::ReadBytes(json_path));
  EXPECT_EQ(j["planner"], "ga");
  EXPECT_EQ(j["seed"], 3);
  ASSERT_EQ(j["queries"].size(), 4u);
  for (const auto& q : j["queries"]) {
    for (const char* key : {"start_x", "start_y", "goal_x", "goal_y", "length", "grid_length", "optimal", "ms"}) {
      EXPECT_TRUE(q.contains(key)) << key;
    }
    const double optimal = q["optimal"];
    EXPECT_GE(q["grid_length"].get<double>(), optimal * 0.9999);
    EXPECT_LE(q["grid_length"].get<double>(), optimal * 1.2);
    EXPECT_GE(q["length"].get<double>(), optimal / 1.0824);  // any-angle: at most 8 % below the grid optimum
  }
  EXPECT_LE(j["mean_grid_ratio"].get<double>(), 1.1);
  // The same seed, the same paths.
  const std::string again_path = Temp("ga_again.json");
  ASSERT_EQ(RunClassmate("plan --map " + map_ + " --scen " + scen_ + " --planner ga --seed 3 --json " + again_path).exit_code, 0);
  const nlohmann::json again = nlohmann::json::parse(classmate::testing::ReadBytes(again_path));
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(j["queries"][k]["length"], again["queries"][k]["length"]) << k;
  std::remove(json_path.c_str());
  std::remove(again_path.c_str());
}

TEST_F(PlanCli, AStarMeetsEveryOptimum) {
  const auto r = RunClassmate("plan --map " + map_ + " --scen " + scen_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("0 without a path, 0 longer than optimal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(0 shorter than optimal"), std::string::npos) << r.out;
}

TEST_F(PlanCli, BadInputIsAClearErrorAndLeavesTheOutputAlone) {
  const std::string json_path = Temp("kept.json");
  Write(json_path, "{\"earlier\": true}\n");
  const auto unknown = RunClassmate("plan --map " + map_ + " --scen " + scen_ + " --planner rrt --json " + json_path);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown planner 'rrt'"), std::string::npos) << unknown.err;
  const auto seed = RunClassmate("plan --map " + map_ + " --scen " + scen_ + " --planner ga --seed -4");
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_NE(seed.err.find("bad argument '--seed'"), std::string::npos) << seed.err;
  const std::string bad_map = Temp("bad.map");
  Write(bad_map, "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n");
  const auto broken = RunClassmate("plan --map " + bad_map + " --scen " + scen_ + " --planner ga --json " + json_path);
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find("unknown terrain 'x'"), std::string::npos) << broken.err;
  const auto mismatch = RunClassmate("plan --map " + bad_map + ".none --scen " + scen_ + " --json " + json_path);
  EXPECT_EQ(mismatch.exit_code, 1);
  EXPECT_NE(mismatch.err.find("cannot open"), std::string::npos) << mismatch.err;
  EXPECT_EQ(classmate::testing::ReadBytes(json_path), "{\"earlier\": true}\n");
  std::remove(json_path.c_str());
  std::remove(bad_map.c_str());
}

}  // namespace
}  // namespace classmate::nav
