// Camera-LiDAR calibration: the motion compensation of a scan, the mount
// file, what the estimator refuses, and the whole path on simulated drives:
// a session made with a mount the calibration does not know, recovered from
// the built-in robot's nominal mount.

#include "engine/rgbd/mount_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/io/camera_mount_file.h"
#include "tests/run_classmate.h"

namespace classmate::rgbd {
namespace {

TEST(LaserPointsAt, ABeamTakenEarlierIsMovedByTheBasesMotion) {
  LaserScan scan;
  scan.stamp = 10.0;
  scan.angle_min = scan.angle_max = 0.0f;
  scan.angle_increment = 0.0f;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.ranges = {2.0f};
  // At rest: the return where it was measured.
  std::vector<Eigen::Vector3d> p = LaserPointsAt(scan, Rigid2(), 0.0, 0.0, 10.05);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].x(), 2.0, 1e-12);
  // Driving forward at 1 m/s: 50 ms later the wall is 5 cm nearer.
  p = LaserPointsAt(scan, Rigid2(), 1.0, 0.0, 10.05);
  EXPECT_NEAR(p[0].x(), 1.95, 1e-9);
  // Turning left at 1 rad/s: the return swings right.
  p = LaserPointsAt(scan, Rigid2(), 0.0, 1.0, 10.05);
  EXPECT_NEAR(std::atan2(p[0].y(), p[0].x()), -0.05, 1e-9);
  EXPECT_NEAR(p[0].z(), 0.0, 1e-12);
  scan.ranges = {std::numeric_limits<float>::infinity()};  // no return: no point
  EXPECT_TRUE(LaserPointsAt(scan, Rigid2(), 0.0, 0.0, 10.0).empty());
}

TEST(CalibrateMount, WithoutFloorOrSurfacesItSaysWhatIsMissing) {
  CalibrationView v;
  v.frame.intrinsics = {64, 48, 50.0, 50.0, 31.5, 23.5};
  v.frame.depth.assign(64 * 48, 0);  // no depth at all
  const MountCalibration c =
      CalibrateMount({v}, MountPose{0.05, 0, 0.45, 0, 5, 0}, CalibrationConfig{});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("too little floor"), std::string::npos) << c.failure;
  CalibrationConfig bad;
  bad.gate_end = 0.5;  // above gate_start
  EXPECT_THROW(CalibrateMount({v}, MountPose{}, bad), std::invalid_argument);
}

class MountFile : public ::testing::Test {
 protected:
  std::string path_ = (std::filesystem::temp_directory_path() /
                       ("classmate_mount_" + std::to_string(::getpid()) + ".yaml"))
                          .string();
  void TearDown() override { std::filesystem::remove(path_); }
};

TEST_F(MountFile, RoundTripsAndRefusesWhatIsBroken) {
  io::CameraMountFile f;
  f.mount = {0.07, -0.02, 0.41, 1.25, 7.5, -3.0};
  f.sigma = MountPose{0.001, 0.001, 0.0005, 0.01, 0.02, 0.05};
  f.source = "drive: \"a\".cms";
  io::WriteCameraMountFile(path_, f);
  const io::CameraMountFile g = io::ReadCameraMountFile(path_);
  EXPECT_DOUBLE_EQ(g.mount.y, -0.02);
  EXPECT_DOUBLE_EQ(g.mount.pitch_deg, 7.5);
  ASSERT_TRUE(g.sigma.has_value());
  EXPECT_DOUBLE_EQ(g.sigma->yaw_deg, 0.05);
  EXPECT_EQ(g.source, f.source);

  auto expect = [&](const std::string& text, const std::string& needle) {
    std::ofstream(path_) << text;
    try {
      io::ReadCameraMountFile(path_);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const io::CameraMountFileError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect("camera_mount: {x: 0.05, y: 0, z: 0.45, roll_deg: 0, pitch_deg: 5}",
         "camera_mount.yaw_deg: missing");
  expect("camera_mount: {x: 0.05, y: zero, z: 0.45, roll_deg: 0, pitch_deg: 5, yaw_deg: 0}",
         "camera_mount.y: not a number");
  expect("camera_mount: {x: 5, y: 0, z: 0.45, roll_deg: 0, pitch_deg: 5, yaw_deg: 0}", "beyond");
  expect("camera_mount: {x: 0.05, y: 0, z: 0.4", "not YAML");  // cut in half
  expect("just words", "no camera_mount");
  EXPECT_THROW(io::ReadCameraMountFile(path_ + ".absent"), io::CameraMountFileError);
}

// The measure: 60 simulated seconds, within 0.5 degrees and 1 cm.
TEST(CalibrateCli, RecoversAnUnknownMountFromSixtySimulatedSeconds) {
  using testing::RunClassmate;
  const std::string base =
      (std::filesystem::temp_directory_path() / ("classmate_cal_" + std::to_string(::getpid())))
          .string();
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";
  const double truth[6] = {0.09, -0.04, 0.41, 2.0, 9.0, -4.0};  // nominal: 0.05, 0, 0.45, 0, 5, 0
  const auto sim = RunClassmate(
      "sim --world " + world +
      " --duration 60 --seed 11 --camera-mount 0.09,-0.04,0.41,2,9,-4 --out " + base + ".cms");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto r = RunClassmate("calibrate --input " + base + ".cms --write " + base + ".yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.LastLine());
  const char* keys[6] = {"x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(j.at(keys[k]).get<double>(), truth[k], k < 3 ? 0.01 : 0.5) << keys[k];
    EXPECT_GT(j.at("sigma").at(keys[k]).get<double>(), 0.0) << keys[k];
  }
  const MountPose written = io::ReadCameraMountFile(base + ".yaml").mount;
  EXPECT_NEAR(written.pitch_deg, j["pitch_deg"].get<double>(), 1e-3);
  // The written file drives the simulator as the option does.
  EXPECT_EQ(RunClassmate("sim --world " + world + " --duration 1 --no-camera --camera-mount-file " +
                         base + ".yaml --out " + base + "_2.cms")
                .exit_code,
            0);
  // Without a camera there is nothing to calibrate from: a message, exit 1.
  ASSERT_EQ(
      RunClassmate("sim --world " + world + " --duration 2 --no-camera --out " + base + "_3.cms")
          .exit_code,
      0);
  const auto none = RunClassmate("calibrate --input " + base + "_3.cms");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no camera frame"), std::string::npos) << none.err;
  EXPECT_EQ(RunClassmate("calibrate --input " + base + ".cms --initial 1,2,3").exit_code, 2);
  for (const char* suffix : {".cms", ".yaml", "_2.cms", "_3.cms"})
    std::filesystem::remove(base + suffix);
}

}  // namespace
}  // namespace classmate::rgbd
