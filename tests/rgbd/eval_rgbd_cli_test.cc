// `classmate eval rgbd` as a user runs it: usage errors, a broken folder,
// and the JSON summary on the shared Redwood sample.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/run_classmate.h"
#include "tests/shared_data.h"

namespace classmate {
namespace {

using testing::RunClassmate;

TEST(EvalRgbdCli, BadUsageAndABadFolderAreClearErrors) {
  EXPECT_EQ(RunClassmate("eval rgbd").exit_code, 2);
  EXPECT_EQ(RunClassmate("eval rgbd --dataset . --depth-scale -1").exit_code, 2);
  const auto missing = RunClassmate("eval rgbd --dataset /nonexistent/folder");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/folder: not a folder"), std::string::npos)
      << missing.err;
}

TEST(EvalRgbdCli, RedwoodGivesOneScoredEntryPerConsecutivePair) {
  CLASSMATE_REQUIRE_SHARED_DATA("rgbd/redwood_sample/trajectory.log");
  const auto r =
      RunClassmate("eval rgbd --dataset " + testing::SharedDataPath("rgbd/redwood_sample"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.LastLine());
  ASSERT_EQ(j.at("pairs").size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const nlohmann::json& p = j["pairs"][k];
    EXPECT_EQ(p.at("i").get<int>(), static_cast<int>(k));
    EXPECT_EQ(p.at("j").get<int>(), static_cast<int>(k) + 1);
    EXPECT_FALSE(p.at("failed").get<bool>());
    EXPECT_LT(p.at("trans_err_m").get<double>(), 0.0015);
    EXPECT_LT(p.at("rot_err_deg").get<double>(), 0.08);
    EXPECT_GT(p.at("ms").get<double>(), 0.0);
  }
  const auto list = RunClassmate("eval rgbd --list --dataset " +
                                 testing::SharedDataPath("rgbd/icl_nuim_livingroom"));
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const nlohmann::json l = nlohmann::json::parse(list.LastLine());
  EXPECT_EQ(l.at("layout"), "icl-nuim");
  EXPECT_EQ(l.at("intrinsics").at("fy").get<double>(), -480.0);
  EXPECT_EQ(l.at("frames").size(), 5u);
  EXPECT_EQ(l["frames"][0].at("world_from_camera").size(), 16u);
}

// A simulated session is a dataset whose reference is the ground truth, and
// whose wheel odometry is the prior.
TEST(EvalRgbdCli, ASessionIsScoredAgainstItsGroundTruth) {
  const std::string base =
      (std::filesystem::temp_directory_path() / ("classmate_evrgbd_" + std::to_string(::getpid())))
          .string();
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";
  ASSERT_EQ(RunClassmate("sim --world " + world + " --duration 4 --seed 2 --children 0 --out " +
                         base + ".cms")
                .exit_code,
            0);
  for (const char* prior : {"odometry", "none"}) {
    const auto r =
        RunClassmate("eval rgbd --prior " + std::string(prior) + " --dataset " + base + ".cms");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.LastLine());
    ASSERT_EQ(j.at("pairs").size(), 60u) << prior;  // 61 frames at 15 Hz
    int good = 0;
    for (const nlohmann::json& p : j["pairs"]) {
      if (p.at("failed").get<bool>()) continue;
      EXPECT_LT(p.at("trans_err_m").get<double>(), 0.02) << prior << " pair " << p.at("j");
      good += p.at("trans_err_m").get<double>() < 0.005 ? 1 : 0;
    }
    EXPECT_GE(good, 50) << prior;
  }
  EXPECT_EQ(RunClassmate("eval rgbd --prior sometimes --dataset " + base + ".cms").exit_code, 2);
  EXPECT_EQ(RunClassmate("eval rgbd --list --dataset " + base + ".cms").exit_code, 2);
  std::filesystem::remove(base + ".cms");
}

// The depth layer against what the laser misses: the classroom's table tops
// and toys found, the free floor left free; a session without the camera
// has nothing to score.
TEST(EvalCameraCli, TheClassroomsOverhangsAreFoundAndItsFloorLeftFree) {
  const std::string base =
      (std::filesystem::temp_directory_path() / ("classmate_evcam_" + std::to_string(::getpid()))).string();
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";
  ASSERT_EQ(RunClassmate("sim --world " + world + " --duration 12 --seed 3 --out " + base + ".cms").exit_code, 0);
  const auto r = RunClassmate("eval camera --session " + base + ".cms");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.LastLine());
  EXPECT_GT(j.at("missed_by_laser").at("seen").get<int>(), 100);
  EXPECT_GT(j["missed_by_laser"].at("recall").get<double>(), 0.9);
  EXPECT_GT(j.at("free_floor_seen").get<int>(), 1000);
  EXPECT_LT(j.at("false_rate").get<double>(), 0.02);
  ASSERT_EQ(RunClassmate("sim --world " + world + " --duration 2 --no-camera --out " + base + "_2.cms").exit_code, 0);
  const auto none = RunClassmate("eval camera --session " + base + "_2.cms");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no RGB-D frame"), std::string::npos) << none.err;
  EXPECT_EQ(RunClassmate("eval camera").exit_code, 2);
  std::filesystem::remove(base + ".cms");
  std::filesystem::remove(base + "_2.cms");
}

}  // namespace
}  // namespace classmate
