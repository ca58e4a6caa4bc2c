// Runs `classmate eval ate` and `classmate eval map` as a user would, on a
// session `classmate sim` writes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/eval/reference_map.h"
#include "engine/io/log_data.h"
#include "engine/io/map_writer.h"
#include "engine/io/session_writer.h"
#include "engine/io/trajectory_io.h"
#include "engine/world/world_loader.h"
#include "tests/run_classmate.h"

namespace classmate::eval {
namespace {

namespace fs = std::filesystem;
using classmate::testing::RunClassmate;

std::string Temp(const std::string& name) {
  return (fs::temp_directory_path() / ("classmate_eval_cli_" + std::to_string(::getpid()) + "_" + name)).string();
}

const std::string kWorld = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/playroom.yaml";

// One 3 s simulated session for the whole suite.
class EvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    session_ = Temp("session.cms");
    ASSERT_EQ(RunClassmate("sim --world " + kWorld + " --duration 3 --seed 4 --no-camera --out " + session_).exit_code, 0);
  }
  static void TearDownTestSuite() { std::remove(session_.c_str()); }
  static std::string session_;
};
std::string EvalCli::session_;

nlohmann::json LastJson(const classmate::testing::CommandResult& r) { return nlohmann::json::parse(r.LastLine()); }

TEST(EvalHelp, ListsTheThreeEvaluations) {
  const auto r = RunClassmate("help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* line : {"relations  the Freiburg relation error", "ate        absolute trajectory error",
                           "map        an occupancy map against the world"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << r.out;
  }
  EXPECT_EQ(RunClassmate("eval").exit_code, 2);
  EXPECT_EQ(RunClassmate("eval ate --help").exit_code, 0);
}

TEST_F(EvalCli, AteOfTheGroundTruthShiftedSidewaysIsTheShift) {
  // The truth at every scan stamp, in the frame of the true start, 5 cm to the robot's left.
  const io::LogData log = io::ReadLog(session_);
  ASSERT_FALSE(log.ground_truth.empty());
  const Rigid2 start_from_map = log.ground_truth.front().pose.inverse();
  std::vector<io::StampedPose> trajectory;
  for (const LaserScan& s : log.scans) {
    for (const io::StampedPose& t : log.ground_truth) {
      if (t.stamp == s.stamp) trajectory.push_back({s.stamp, start_from_map * t.pose * Rigid2(0.0, 0.05, 0.0)});
    }
  }
  ASSERT_EQ(trajectory.size(), 31u);
  const std::string path = Temp("shifted.txt");
  io::WriteTrajectory(path, trajectory);
  const auto r = RunClassmate("eval ate --trajectory " + path + " --session " + session_);
  std::remove(path.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = LastJson(r);
  EXPECT_EQ(j.at("matched").get<int>(), 31);
  EXPECT_EQ(j.at("unmatched").get<int>(), 0);
  EXPECT_EQ(j.at("frame").get<std::string>(), "start");
  // Trajectory files keep 6 decimals: errors at the micrometre level remain.
  EXPECT_NEAR(j.at("trans_m").at("rmse").get<double>(), 0.05, 1e-5);
  EXPECT_NEAR(j.at("trans_m").at("max").get<double>(), 0.05, 1e-5);
  EXPECT_LT(j.at("rot_rmse_deg").get<double>(), 1e-3);
  // The robot turned, so the shift is not one rigid motion; alignment removes part of it.
  EXPECT_LE(j.at("aligned_trans_m").at("rmse").get<double>(), 0.05 + 1e-5);
}

TEST_F(EvalCli, AteRefusesASessionWithoutGroundTruthAndBadUsage) {
  const std::string live = Temp("live.cms"), trajectory = Temp("t.txt");
  {
    io::SessionWriter w(live, R"({"format": "classmate-session", "version": 1, "source": "robot"})");
    LaserScan scan;
    scan.ranges = {1.0f};
    w.WriteScan(scan);
    w.Finish();
  }
  io::WriteTrajectory(trajectory, {{0.0, Rigid2()}});
  const auto r = RunClassmate("eval ate --trajectory " + trajectory + " --session " + live);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no ground truth"), std::string::npos) << r.err;
  EXPECT_EQ(RunClassmate("eval ate --trajectory " + trajectory).exit_code, 2);
  EXPECT_EQ(RunClassmate("eval ate --trajectory " + trajectory + " --session " + session_ + " --frame map").exit_code, 2);
  std::remove(live.c_str());
  std::remove(trajectory.c_str());
}

TEST_F(EvalCli, MapOfTheReferenceScoresOneAndTheWrongFrameDoesNot) {
  // A perfect map in the frame of the true start, where a SLAM starting at the identity puts it.
  const world::World w = world::LoadWorldFile(kWorld);
  const MapLimits limits(0.05, Eigen::Vector2d(-8.0, -8.0), 320, 320);
  const std::string yaml = Temp("perfect.yaml");
  io::WriteRosMap(yaml, ReferenceMap(w, limits, w.robot_start, 0.2));
  const auto r = RunClassmate("eval map --map " + yaml + " --world " + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = LastJson(r);
  EXPECT_EQ(j.at("f1").get<double>(), 1.0);
  EXPECT_EQ(j.at("false_occupied_fraction").get<double>(), 0.0);
  EXPECT_GT(j.at("reference_observable").get<int>(), 100);
  // The session knows the world, the laser height and the start.
  const auto from_session = RunClassmate("eval map --map " + yaml + " --session " + session_);
  ASSERT_EQ(from_session.exit_code, 0) << from_session.err;
  EXPECT_EQ(LastJson(from_session).at("f1").get<double>(), 1.0);
  EXPECT_EQ(LastJson(from_session).at("laser_height_m").get<double>(), 0.2);
  // Read as if it were in the world's frame, it no longer fits (the playroom's start is not the origin).
  const auto world_frame = RunClassmate("eval map --map " + yaml + " --world " + kWorld + " --frame world");
  EXPECT_LT(LastJson(world_frame).at("f1").get<double>(), 0.5);
  std::remove(yaml.c_str());
  std::remove(Temp("perfect.pgm").c_str());
}

TEST_F(EvalCli, BrokenMapIsReportedWithItsFile) {
  const std::string yaml = Temp("broken.yaml"), pgm = Temp("broken.pgm");
  std::ofstream(yaml) << "image: " << pgm << "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                      << "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(pgm, std::ios::binary) << "P5\n200 100\n255\n" << std::string(5000, '\xfe');
  const auto r = RunClassmate("eval map --map " + yaml + " --world " + kWorld);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(pgm + ": declares 200x100 pixels, only 5000 bytes follow"), std::string::npos) << r.err;
  EXPECT_EQ(RunClassmate("eval map --map " + yaml).exit_code, 2);  // no world, no session
  std::remove(yaml.c_str());
  std::remove(pgm.c_str());
}

}  // namespace
}  // namespace classmate::eval
