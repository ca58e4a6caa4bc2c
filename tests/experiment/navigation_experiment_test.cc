#include "engine/experiment/navigation_experiment.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/safety_guard.h"
#include "engine/experiment/report_json.h"
#include "net/sim_base.h"
#include "tests/experiment/experiment_test_util.h"

namespace classmate::experiment {
namespace {

using testing::SmallRoom;
using testing::SmallRoomYaml;
using testing::TinyNavigators;

// Map the small room with SLAM, then 4 trials with random zones, the safety
// layer between navigator and wheels: the harness end to end, with the tests' navigator.
TEST(NavigationExperiment, TheSmallRoomEndToEndWithTheTestNavigator) {
  NavigationExperiment e = DefaultNavigationExperiment(SmallRoom(), 4, 11);
  e.world_key = SmallRoomYaml();
  e.sampler.zones = ZoneMode::kRandom;
  const NavigationReport report = RunNavigationExperiment(e, TinyNavigators(), cli::SafetyGuards(net::DescribeBase(e.sim.base)));
  EXPECT_FALSE(report.mapping.from_cache);
  EXPECT_EQ(report.mapping.waypoints_reached, report.mapping.waypoints);
  EXPECT_GT(report.map_coverage, 0.9);
  ASSERT_EQ(report.results.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const TrialResult& r = report.results[i];
    EXPECT_TRUE(r.success) << i << ": " << ToString(r.outcome) << " " << r.reason << " "
                           << ::testing::PrintToString(r.events) << " at " << r.goal_distance << " m";
    EXPECT_EQ(r.zone_entries, 0);
    EXPECT_FALSE(report.specs[i].zones.no_go.empty());
  }
  EXPECT_EQ(report.success_rate, 1.0);

  // The JSON downstream tools read: the names of issue 11, the types they expect.
  const nlohmann::json j = nlohmann::json::parse(NavigationJson(report));
  ASSERT_TRUE(j["trials"].is_array());
  ASSERT_EQ(j["trials"].size(), 4u);
  EXPECT_TRUE(j["success_rate"].is_number());
  for (const auto& t : j["trials"]) {
    EXPECT_TRUE(t["outcome"].is_string());
    EXPECT_EQ(t["outcome"], "reached");
    for (const char* n : {"child_collisions", "furniture_collisions", "zone_entries"}) EXPECT_TRUE(t[n].is_number_integer()) << n;
    for (const char* n : {"path_ratio", "time_s"}) EXPECT_TRUE(t[n].is_number()) << n;
    EXPECT_TRUE(t.contains("min_child_clearance_m"));
    EXPECT_TRUE(t["min_child_clearance_m"].is_null());  // no children in this room
  }
}

TEST(NavigationExperiment, AMapKeptInTheCacheGivesTheSameTrialsAgain) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("classmate_mapcache_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  NavigationExperiment e = DefaultNavigationExperiment(SmallRoom(), 1, 5);
  e.world_key = SmallRoomYaml();
  e.cache_dir = dir;
  const NavigationReport first = RunNavigationExperiment(e, TinyNavigators(), {});
  EXPECT_FALSE(first.mapping.from_cache);
  EXPECT_TRUE(std::filesystem::exists(MapCachePath(e)));
  const NavigationReport second = RunNavigationExperiment(e, TinyNavigators(), {});
  EXPECT_TRUE(second.mapping.from_cache);
  ASSERT_EQ(second.mapping.grid->cells, first.mapping.grid->cells);
  EXPECT_EQ(second.results[0].path_length, first.results[0].path_length);
  EXPECT_EQ(second.results[0].time_s, first.results[0].time_s);
  // What the camera saw while mapping comes back with the map.
  ASSERT_TRUE(first.mapping.depth_marks && second.mapping.depth_marks);
  EXPECT_EQ(second.mapping.depth_marks->size(), first.mapping.depth_marks->size());
  // A depth file cut in half: the map is made again, not half used.
  {
    const std::string depth = MapCachePath(e) + ".depth.txt";
    const auto size = std::filesystem::file_size(depth);
    std::filesystem::resize_file(depth, size / 2);
    const NavigationReport third = RunNavigationExperiment(e, TinyNavigators(), {});
    EXPECT_FALSE(third.mapping.from_cache);
    EXPECT_EQ(third.mapping.depth_marks->size(), first.mapping.depth_marks->size());
  }
  // Another room (or seed) is another file.
  NavigationExperiment other = e;
  other.world_key += "# another room\n";
  EXPECT_NE(MapCachePath(other), MapCachePath(e));
  std::filesystem::remove_all(dir);
}

TEST(DepthMarks, SurviveTheirTextAndADamagedFileIsAnError) {
  const std::vector<nav::DepthMark> marks = {{Eigen::Vector2d(1.025, -2.475), 0.05f, 0.12f},
                                             {Eigen::Vector2d(3.5, 4.0), 0.5f, 0.55f}};
  const std::vector<nav::DepthMark> back = ParseDepthMarks(DepthMarksText(marks));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[0].at.x(), 1.025, 1e-9);
  EXPECT_NEAR(back[1].z_hi, 0.55f, 1e-6);
  const std::string text = DepthMarksText(marks);
  EXPECT_THROW(ParseDepthMarks(text.substr(0, text.size() - 12)), std::runtime_error);
  EXPECT_THROW(ParseDepthMarks("P5\n640 480\n"), std::runtime_error);
  EXPECT_TRUE(ParseDepthMarks(DepthMarksText({})).empty());
}

TEST(NavigationReport, TheNavigatorsTimePerCycleAndItsReplanningRateAreSummedOverTrials) {
  TrialResult a, b;
  for (int k = 1; k <= 100; ++k) a.cycle_cpu_ms.push_back(static_cast<float>(k)), a.cycle_wall_ms.push_back(2.0f * k);
  b.cycle_cpu_ms = {0.5f};
  b.cycle_wall_ms = {1.0f};
  a.time_s = 8.0, a.replans = 40;
  b.time_s = 2.0, b.replans = 10;
  const NavigatorTiming t = SummarizeTiming({a, b});
  EXPECT_EQ(t.cycles, 101u);
  EXPECT_EQ(t.cpu_p50_ms, 50.0);
  EXPECT_EQ(t.cpu_p99_ms, 99.0);
  EXPECT_EQ(t.cpu_max_ms, 100.0);
  EXPECT_EQ(t.wall_max_ms, 200.0);
  EXPECT_DOUBLE_EQ(t.replans_per_s, 5.0);  // 50 plans in 10 s under way
  EXPECT_EQ(SummarizeTiming({}).cycles, 0u);
}

}  // namespace
}  // namespace classmate::experiment
