#include "engine/experiment/barn_run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/experiment/experiment_test_util.h"
#include "tests/shared_data.h"

namespace classmate::experiment {
namespace {

std::string TempFile(const std::string& name, const std::string& text) {
  const std::string path =
      (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

// A field like BARN's (walls of 7.5 cm cylinders at x = -0.075 and -4.425, a row
// at the bottom) with `obstacles` inside; start and goal as in every BARN world.
std::string Course(const std::string& obstacles) {
  std::ostringstream s;
  s << "{\"source\": \"test course\", \"cylinders\": [";
  for (int k = 0; k < 64; ++k) s << "[-0.075, " << 0.075 + 0.15 * k << ", 0.075], [-4.425, " << 0.075 + 0.15 * k << ", 0.075], ";
  for (int k = 1; k < 29; ++k) s << "[" << -0.075 - 0.15 * k << ", 0.075, 0.075], ";
  s << obstacles << "], \"start\": [-2, 3, 1.57], \"goal\": [-2, 13], \"reference_path_length_m\": 10.5}";
  return s.str();
}

TEST(Barn, ReadsEveryShippedCourse) {
  CLASSMATE_REQUIRE_SHARED_DATA("barn/barn_000.json");
  int courses = 0;
  for (const auto& entry : std::filesystem::directory_iterator(::classmate::testing::SharedDataPath("barn"))) {
    if (entry.path().extension() != ".json") continue;
    const BarnCourse c = ReadBarnCourse(entry.path().string());
    EXPECT_GT(c.cylinders.size(), 100u) << entry.path();
    EXPECT_NEAR(c.start.x, -2.0, 1e-9);
    EXPECT_NEAR(c.goal.y(), 13.0, 1e-9);
    EXPECT_GT(c.reference_path_length, 10.0);
    ++courses;
  }
  EXPECT_EQ(courses, 100);
}

TEST(Barn, TheMetricIsTheChallenges) {
  const double ref = 13.432, optimal = ref / 2.0;
  EXPECT_DOUBLE_EQ(BarnMetric(true, 5.0, ref), 0.5);                // faster than 2 x optimal counts as 2 x
  EXPECT_DOUBLE_EQ(BarnMetric(true, 20.0, ref), optimal / 20.0);
  EXPECT_DOUBLE_EQ(BarnMetric(true, 90.0, ref), optimal / (8.0 * optimal));  // slower than 8 x counts as 8 x
  EXPECT_EQ(BarnMetric(false, 10.0, ref), 0.0);
}

TEST(Barn, ABadCourseFileIsAnErrorNamingTheField) {
  const auto message = [](const std::string& text) {
    try {
      ReadBarnCourse(TempFile("bad_barn.json", text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{\"cylinders\": [[0, 0, 0.1]], \"start\": [0, 0, 0], \"goal\": [1, 1]}").find("reference_path_length_m: missing"),
            std::string::npos);
  EXPECT_NE(message("{\"cylinders\": [[0, 0]], \"start\": [0, 0, 0], \"goal\": [1, 1], \"reference_path_length_m\": 3}")
                .find("cylinders[0]: expected [x, y, radius]"),
            std::string::npos);
  EXPECT_NE(message("{\"cylinders\": [[0, 0, -1]], \"start\": [0, 0, 0], \"goal\": [1, 1], \"reference_path_length_m\": 3}")
                .find("cylinders[0].radius"),
            std::string::npos);
  EXPECT_NE(message("{\"cylinders\": [[0, 0, 0.1]], \"start\": [0, \"x\", 0], \"goal\": [1, 1], \"reference_path_length_m\": 3}")
                .find("start.y: expected a number"),
            std::string::npos);
  EXPECT_NE(message("[1, 2").find("not a BARN course"), std::string::npos);
  EXPECT_NE(message("").find("bad_barn.json"), std::string::npos);
}

TEST(Barn, TheTestNavigatorCrossesAnEasyCourse) {
  const BarnCourse course = ReadBarnCourse(TempFile("easy_barn.json", Course("[-2.9, 6.0, 0.075], [-1.1, 7.5, 0.075]")));
  const BarnResult r = RunBarn(course, testing::TinyNavigators(), {});
  EXPECT_TRUE(r.success) << ToString(r.trial.outcome) << " " << r.trial.reason << " "
                         << ::testing::PrintToString(r.trial.events);
  EXPECT_FALSE(r.collision);
  EXPECT_LE(r.trial.goal_distance, kBarnGoalRadius + 0.05);  // the referee stopped it at 0.3 m (then it brakes)
  EXPECT_GT(r.time_s, 9.6 / 0.4 - 1.0);  // 10 m less the referee's 0.3 m and BARN's first 0.1 m, at 0.4 m/s
  EXPECT_DOUBLE_EQ(r.metric, BarnMetric(true, r.time_s, 10.5));
  EXPECT_GT(r.metric, 0.0);
}

TEST(Barn, TheFirstCollisionEndsTheRun) {
  const BarnCourse course = ReadBarnCourse(TempFile("wall_barn.json", Course("[-2.0, 4.5, 0.075]")));
  const BarnResult r = RunBarn(course, testing::Scripted([](double) { return nav::Velocity2{0.5, 0.0}; }), {});
  EXPECT_TRUE(r.collision);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.metric, 0.0);
  EXPECT_LT(r.trial.path_length, 1.5);  // it stopped at the cylinder 1.5 m ahead
  ASSERT_FALSE(r.trial.events.empty());
  EXPECT_NE(r.trial.events[0].find("cylinder"), std::string::npos) << r.trial.events[0];
}

}  // namespace
}  // namespace classmate::experiment
