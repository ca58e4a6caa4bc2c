// Runs the `classmate sim` executable as a user would.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/run_classmate.h"
#include "tests/sim/sim_test_util.h"

namespace {

namespace fs = std::filesystem;

using Result = classmate::testing::CommandResult;

Result RunSim(const std::string& args) { return classmate::testing::RunClassmate("sim " + args); }

std::string World(const std::string& name) {
  return std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/" + name + ".yaml";
}

TEST(SimCommand, MalformedWorldNamesFileFieldAndLine) {
  const std::string path = (fs::temp_directory_path() / "classmate_bad_world.yaml").string();
  std::ofstream(path) << "version: 1\nname: bad\nfloor: [[0, 0], [4, 0], [4, 3]]\n"
                         "walls:\n  - points: [[0, 0], [4, 0]]\n    material: chrome\n"
                         "robot: {start: [1, 1]}\n";
  const Result r = RunSim("--world " + path + " --duration 1 --out /tmp/never.cms");
  std::remove(path.c_str());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path + ":6: walls[0].material"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("chrome"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/never.cms"));
}

// A world the loader would once pass and the simulator then die on
// (std::bad_alloc from a 10^6 m floor): now the loader's message and exit 1.
TEST(SimCommand, HugeWorldExitsOneWithAMessageNotACrash) {
  const std::string path =
      (fs::temp_directory_path() / ("classmate_huge_world_" + std::to_string(::getpid()) + ".yaml"))
          .string();
  for (const std::string far : {"1000000", "100"}) {
    SCOPED_TRACE(far);
    std::ofstream(path) << "version: 1\nname: huge\nfloor: [[0, 0], [" + far + ", 0], [" + far +
                               ", " + far + "], [0, " + far + "]]\nrobot: {start: [1, 1]}\n";
    const Result r = RunSim("--world " + path + " --duration 1 --no-camera --out /tmp/never.cms");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(path + ":3: floor"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists("/tmp/never.cms"));
  }
  std::remove(path.c_str());
}

TEST(SimCommand, BadUsageExitsWithTwo) {
  EXPECT_EQ(RunSim("--world " + World("classroom")).exit_code, 2);  // no --out, no --bench
  EXPECT_EQ(RunSim("--world " + World("classroom") + " --bench --lidar hokuyo").exit_code, 2);
  EXPECT_EQ(RunSim("--world " + World("classroom") + " --bench --resolution 12").exit_code, 2);
  EXPECT_EQ(RunSim("--world " + World("classroom") + " --out x.cms --route nowhere").exit_code, 2);
  EXPECT_EQ(RunSim("--world " + World("classroom") + " --bench --lidar-errors 0.01,0.1,1").exit_code, 2);
  EXPECT_EQ(RunSim("--world " + World("classroom") + " --bench --lidar-errors 0.01,2,1,1,1,0").exit_code, 2);
  EXPECT_EQ(RunSim("--world " + World("classroom") + " --bench --bench-time 0.5 --lidar-errors 0.01,0.1,1,1,0.5,0.01").exit_code, 0);
}

TEST(SimCommand, SameSeedWritesTheSameSessionByteForByte) {
  const std::string a = (fs::temp_directory_path() / "classmate_cli_a.cms").string();
  const std::string b = (fs::temp_directory_path() / "classmate_cli_b.cms").string();
  const std::string args = "--world " + World("playroom") + " --duration 2 --seed 42 --out ";
  ASSERT_EQ(RunSim(args + a).exit_code, 0);
  ASSERT_EQ(RunSim(args + b).exit_code, 0);
  const std::string bytes = classmate::sim::testing::ReadBytes(a);
  EXPECT_GT(bytes.size(), 50000u);
  EXPECT_TRUE(bytes == classmate::sim::testing::ReadBytes(b));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(SimCommand, CheckVerifiesASessionAndReportsTruncation) {
  const std::string path = (fs::temp_directory_path() / "classmate_cli_check.cms").string();
  const std::string cut = path + ".cut";
  ASSERT_EQ(RunSim("--world " + World("maze") + " --duration 1 --out " + path).exit_code, 0);
  const Result ok = RunSim("--check " + path);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("SCAN: 11"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("RGBD: 16"), std::string::npos) << ok.out;
  const std::string bytes = classmate::sim::testing::ReadBytes(path);
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 1000);
  const Result bad = RunSim("--check " + cut);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(cut + ": byte "), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("truncated"), std::string::npos) << bad.err;
  std::remove(path.c_str());
  std::remove(cut.c_str());
}

TEST(SimCommand, BenchPrintsJsonAsItsLastLine) {
  const Result r = RunSim("--world " + World("classroom") + " --bench --bench-time 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.LastLine());
  EXPECT_GT(j.at("scans_per_s").get<double>(), 0.0);
  EXPECT_GT(j.at("rgbd_frames_per_s").get<double>(), 0.0);
  EXPECT_GT(j.at("realtime_factor").get<double>(), 0.0);
  EXPECT_EQ(j.at("scans").get<int>(), 31);
  EXPECT_EQ(j.at("rgbd_frames").get<int>(), 46);
  EXPECT_EQ(j.at("children").get<int>(), 6);
}

}  // namespace
