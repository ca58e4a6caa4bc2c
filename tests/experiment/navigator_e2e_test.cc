// The real navigator (engine/nav) through `classmate experiment`, end to end:
// built only when engine/nav has the navigator (tests/experiment/CMakeLists.txt).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/experiment/experiment_test_util.h"
#include "tests/run_classmate.h"

namespace classmate::experiment {
namespace {

class ClassmateExperiment : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("classmate_experiment_e2e_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    std::ofstream(Path("room.yaml")) << testing::SmallRoomYaml();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

// The criteria on a few trials in a small static room: every goal
// reached within 0.10 m and 10 degrees in time, no collision.
TEST_F(ClassmateExperiment, TheNavigatorReachesEveryGoalOfASmallRoom) {
  const classmate::testing::CommandResult r = classmate::testing::RunClassmate(
      "experiment navigation --world " + Path("room.yaml") + " --trials 4 --seed 1 --static --json " + Path("out.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(classmate::testing::ReadBytes(Path("out.json")));
  ASSERT_EQ(j["trials"].size(), 4u);
  for (const auto& t : j["trials"]) {
    EXPECT_TRUE(t["success"].get<bool>()) << t.dump();
    EXPECT_EQ(t["furniture_collisions"], 0) << t.dump();
  }
  EXPECT_EQ(j["success_rate"], 1.0) << r.out;
}

TEST_F(ClassmateExperiment, BarnRunsWithTheNavigatorAndWritesItsFields) {
  const std::string course = Path("course.json");
  std::ofstream(course) << "{\"cylinders\": [[-4.0, 1.0, 0.075], [-0.5, 1.0, 0.075]], \"start\": [-2, 1, 1.57], "
                           "\"goal\": [-2, 3], \"reference_path_length_m\": 2.0}";
  const classmate::testing::CommandResult r =
      classmate::testing::RunClassmate("experiment barn --world " + course + " --json " + Path("barn.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(classmate::testing::ReadBytes(Path("barn.json")));
  EXPECT_EQ(j["success"], true) << j.dump();
  EXPECT_EQ(j["collision"], false) << j.dump();
  EXPECT_TRUE(j["time_s"].is_number());
  EXPECT_GT(j["metric"].get<double>(), 0.0);
}

}  // namespace
}  // namespace classmate::experiment
