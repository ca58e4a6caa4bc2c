// The particle filter behind the console's SlamRuntime interface: readings
// from another thread, snapshots with the estimate and the tracking state,
// SetPose and StartGlobal; and `classmate slam --localize --localizer mcl`
// on a simulated session mapped by `classmate slam`, scored by `eval ate`,
// with seed 000's q and with the q `classmate learn-beam-model` fits.

#include "engine/localization/particle_localizer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/localization/synthetic_room.h"
#include "tests/run_classmate.h"

namespace classmate::localization {
namespace {

Rigid2 Loop(double t) {
  const double a = 0.2 * t;
  return {4.0 + 1.5 * std::cos(a), 2.6 + 1.5 * std::sin(a), NormalizeAngle(a + M_PI / 2)};
}

void Feed(ParticleLocalizer* runtime, const RangeField& field, double t0, double t1,
          std::mt19937_64* rng) {
  for (int k = static_cast<int>(std::lround(t0 * 50)); k < static_cast<int>(std::lround(t1 * 50));
       ++k) {
    const double t = k / 50.0;
    OdometryReading o;
    o.stamp = t;
    o.odom_from_base = Loop(t);
    runtime->AddOdometry(o);
    if (k % 5 == 0) runtime->AddScan(testing::CastScan(field, Loop(t), 0.01, rng, t), Rigid2());
  }
  runtime->Flush();
}

TEST(ParticleLocalizer, LocalizesGloballyAndPublishesSnapshots) {
  auto map = std::make_shared<const OccupancyGrid>(testing::SyntheticRoom());
  const RangeField field(*map);
  std::atomic<int> snapshots{0};
  ParticleLocalizer runtime(map,
                            [&](const std::shared_ptr<const slam::SlamSnapshot>&) { ++snapshots; });
  EXPECT_EQ(runtime.mode(), slam::SlamMode::kLocalization);
  EXPECT_EQ(runtime.LatestSnapshot(), nullptr);
  std::mt19937_64 rng(9);
  runtime.AddRgbd(std::make_shared<const RgbdFrame>(),
                  Eigen::Isometry3d::Identity());  // the laser model ignores the camera
  Feed(&runtime, field, 0.0, 0.5, &rng);
  auto s = runtime.LatestSnapshot();
  ASSERT_NE(s, nullptr);
  Feed(&runtime, field, 0.5, 6.0, &rng);
  s = runtime.LatestSnapshot();
  EXPECT_EQ(s->tracking, slam::TrackingState::kTracking);
  const Rigid2 truth = Loop(s->stamp);
  EXPECT_LT(std::hypot(s->map_from_base.x - truth.x, s->map_from_base.y - truth.y), 0.08);
  EXPECT_FALSE(s->scan_in_map.empty());
  EXPECT_EQ(s->stats.landmarks, -1);  // laser only: no camera in use
  EXPECT_EQ(s->map, map);
  EXPECT_GT(snapshots.load(), 50);
  EXPECT_EQ(runtime.LatestParticleStats().particles, MclConfig{}.filter.min_particles);
  // Told to localize globally again: the scan's own proposal (global_seed.h)
  // finds the robot within a second.
  runtime.StartGlobal();
  Feed(&runtime, field, 6.0, 7.0, &rng);
  s = runtime.LatestSnapshot();
  EXPECT_EQ(s->tracking, slam::TrackingState::kTracking);
  EXPECT_LT(std::hypot(s->map_from_base.x - Loop(s->stamp).x, s->map_from_base.y - Loop(s->stamp).y), 0.08);
  // Told a wrong pose, 1.5 m off: the scans do not fit there, and it searches and finds the robot.
  runtime.SetPose(Loop(7.0) * Rigid2(1.5, 0.0, 0.5));
  Feed(&runtime, field, 7.0, 12.0, &rng);
  s = runtime.LatestSnapshot();
  EXPECT_EQ(s->tracking, slam::TrackingState::kTracking);
  EXPECT_LT(std::hypot(s->map_from_base.x - Loop(s->stamp).x, s->map_from_base.y - Loop(s->stamp).y), 0.08);
  EXPECT_GE(s->stats.relocalizations, 1);
}

TEST(ParticleLocalizer, ChecksTheStartPoseItIsGivenAgainstTheFirstScan) {
  // Started 0.4 m and 25 degrees from the truth (a saved pose the robot has
  // since left): the first scan's windowed match finds the robot at once.
  auto map = std::make_shared<const OccupancyGrid>(testing::SyntheticRoom());
  const RangeField field(*map);
  ParticleLocalizerOptions options;
  options.initial_map_from_base = Loop(0.0) * Rigid2(0.3, -0.25, 25.0 * M_PI / 180.0);
  ParticleLocalizer runtime(map, nullptr, options);
  std::mt19937_64 rng(4);
  Feed(&runtime, field, 0.0, 1.0, &rng);
  const auto s = runtime.LatestSnapshot();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->tracking, slam::TrackingState::kTracking);
  EXPECT_LT(std::hypot(s->map_from_base.x - Loop(s->stamp).x, s->map_from_base.y - Loop(s->stamp).y), 0.08);
  EXPECT_LT(std::abs(NormalizeAngle(s->map_from_base.theta - Loop(s->stamp).theta)), 2.0 * M_PI / 180.0);
  EXPECT_EQ(s->stats.relocalizations, 0);  // found by the check, not by a global search
}

TEST(ParticleLocalizer, RefusesAnEmptyMapAndACameraModelWithoutLandmarks) {
  EXPECT_THROW(ParticleLocalizer(nullptr, nullptr), std::invalid_argument);
  ParticleLocalizerOptions fused;
  fused.mcl.model = ObservationModel::kFused;
  EXPECT_THROW(ParticleLocalizer(std::make_shared<const OccupancyGrid>(testing::SyntheticRoom()),
                                 nullptr, fused),
               std::invalid_argument);
}

TEST(SlamLocalizeCli, TheParticleFilterFollowsTheSlamTrajectoryOnItsMap) {
  using classmate::testing::RunClassmate;
  const std::string base = (std::filesystem::temp_directory_path() / "classmate_mcl_cli").string();
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";
  ASSERT_EQ(RunClassmate("sim --world " + world + " --duration 30 --seed 5 --no-camera --out " +
                         base + ".cms")
                .exit_code,
            0);
  ASSERT_EQ(RunClassmate("slam --input " + base + ".cms --trajectory " + base + "_slam.txt --map " +
                         base + ".yaml")
                .exit_code,
            0);
  const auto localized =
      RunClassmate("slam --input " + base + ".cms --localize " + base + ".yaml --localizer mcl" +
                   " --initial-pose 0,0,0 --trajectory " + base + "_mcl.txt");
  ASSERT_EQ(localized.exit_code, 0) << localized.err;
  const auto ate =
      RunClassmate("eval ate --trajectory " + base + "_mcl.txt --reference " + base + "_slam.txt");
  ASSERT_EQ(ate.exit_code, 0) << ate.err;
  const nlohmann::json j = nlohmann::json::parse(ate.LastLine());
  EXPECT_GT(j["matched"].get<int>(), 200);
  EXPECT_LT(j["trans_m"]["median"].get<double>(), 0.05);
  // The beam model learned from the same drive (EM), then used by the filter.
  const auto learned =
      RunClassmate("learn-beam-model --input " + base + ".cms --map " + base +
                   ".yaml --reference " + base + "_slam.txt --write " + base + "_beam.json");
  ASSERT_EQ(learned.exit_code, 0) << learned.err;
  const nlohmann::json beam = nlohmann::json::parse(learned.LastLine());
  const double sum = beam["q1"].get<double>() + beam["q2"].get<double>() +
                     beam["q3"].get<double>() + beam["q4"].get<double>();
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_GT(beam["q1"].get<double>(), 0.5);  // a simulated LiDAR's readings are mostly hits
  EXPECT_GT(beam["delta"].get<double>(), 0.0);
  const auto with_learned = RunClassmate(
      "slam --input " + base + ".cms --localize " + base + ".yaml --localizer mcl" +
      " --beam-model " + base + "_beam.json --initial-pose 0,0,0 --trajectory " + base + "_em.txt");
  ASSERT_EQ(with_learned.exit_code, 0) << with_learned.err;
  const auto em_ate =
      RunClassmate("eval ate --trajectory " + base + "_em.txt --reference " + base + "_slam.txt");
  EXPECT_LT(nlohmann::json::parse(em_ate.LastLine())["trans_m"]["median"].get<double>(), 0.05);
  // A beam model file cut in half is refused with its name; so is one whose q do not sum to 1.
  const std::string text = testing::ReadBytes(base + "_beam.json");
  {
    std::ofstream(base + "_cut.json") << text.substr(0, text.size() / 2);
    const auto cut =
        RunClassmate("slam --input " + base + ".cms --localize " + base + ".yaml --localizer mcl" +
                     " --beam-model " + base + "_cut.json --trajectory /tmp/x.txt");
    EXPECT_EQ(cut.exit_code, 1);
    EXPECT_NE(cut.err.find("_cut.json"), std::string::npos) << cut.err;
    std::ofstream(base + "_bad.json")
        << R"({"q1": 0.9, "q2": 0.3, "q3": 0.2, "q4": 0.1, "delta": 0.05, "lambda": 1})";
    const auto bad =
        RunClassmate("slam --input " + base + ".cms --localize " + base + ".yaml --localizer mcl" +
                     " --beam-model " + base + "_bad.json --trajectory /tmp/x.txt");
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.err.find("sum"), std::string::npos) << bad.err;
  }
  EXPECT_EQ(RunClassmate("slam --input " + base + ".cms --localize " + base +
                         ".yaml --beam-model " + base + "_beam.json --trajectory /tmp/x.txt")
                .exit_code,
            2);
  // --localizer without --localize, and an unknown localizer, are refused.
  EXPECT_EQ(RunClassmate("slam --input " + base + ".cms --localizer mcl --trajectory /tmp/x.txt")
                .exit_code,
            2);
  EXPECT_EQ(RunClassmate("slam --input " + base + ".cms --localize " + base +
                         ".yaml --localizer sonar --trajectory /tmp/x.txt")
                .exit_code,
            2);
}

}  // namespace
}  // namespace classmate::localization
