#include "engine/sim/lidar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/sim_test_util.h"

namespace classmate::sim {
namespace {

using testing::FirstReadings;
using testing::FlatWorld;
using testing::NoiselessConfig;
using testing::WallAt;

TEST(Lidar, WallAtKnownDistanceGivesExpectedRanges) {
  const world::World w = FlatWorld(WallAt(3.0));
  const auto cap = FirstReadings(w, NoiselessConfig());
  ASSERT_EQ(cap.scans.size(), 1u);
  const LaserScan& s = cap.scans[0];
  ASSERT_EQ(s.ranges.size(), 360u);
  EXPECT_FLOAT_EQ(s.angle_min, static_cast<float>(-M_PI));
  EXPECT_NEAR(s.angle_increment, 2 * M_PI / 360, 1e-7);
  EXPECT_FLOAT_EQ(s.range_min, 0.15f);
  EXPECT_FLOAT_EQ(s.range_max, 12.0f);
  int checked = 0;
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const double a = s.AngleOf(i);
    if (std::abs(a) < 1.0) {  // these beams hit the wall's face at x = 3
      EXPECT_NEAR(s.ranges[i], 3.0 / std::cos(a), 1e-4) << "beam " << i;
      EXPECT_EQ(cap.scan_truths[0].classes[i], static_cast<std::uint8_t>(world::ObjectClass::kWall));
      ++checked;
    } else if (std::abs(a) > 2.0) {  // backwards: nothing there
      EXPECT_TRUE(std::isinf(s.ranges[i]) && s.ranges[i] > 0) << "beam " << i;
      EXPECT_FALSE(s.IsValid(i));
      EXPECT_EQ(cap.scan_truths[0].outcomes[i], static_cast<std::uint8_t>(BeamOutcome::kNothing));
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Lidar, MountYawRotatesTheScan) {
  const world::World w = FlatWorld(WallAt(3.0));
  SimConfig c = NoiselessConfig();
  c.base_from_laser = Rigid2(0.0, 0.0, M_PI / 2);  // laser x points left
  const auto cap = FirstReadings(w, c);
  const LaserScan& s = cap.scans[0];
  // The wall is now at -90 degrees in the laser frame: beam 90 (angle -pi/2).
  EXPECT_NEAR(s.ranges[90], 3.0, 1e-4);
  EXPECT_TRUE(std::isinf(s.ranges[180]));
}

TEST(Lidar, GlassPaneGivesNoReturn) {
  const world::World w = FlatWorld(WallAt(3.0, "glass"));
  const auto cap = FirstReadings(w, NoiselessConfig());
  const LaserScan& s = cap.scans[0];
  const ScanTruth& t = cap.scan_truths[0];
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    if (std::abs(s.AngleOf(i)) < 1.0) {
      EXPECT_TRUE(std::isinf(s.ranges[i])) << "beam " << i << " read " << s.ranges[i];
      EXPECT_FALSE(s.IsValid(i));
      EXPECT_EQ(t.classes[i], static_cast<std::uint8_t>(world::ObjectClass::kGlass));
      EXPECT_EQ(t.outcomes[i], static_cast<std::uint8_t>(BeamOutcome::kFailure));
      EXPECT_NEAR(t.true_ranges[i], 3.0 / std::cos(s.AngleOf(i)), 1e-4);
    }
  }
}

TEST(Lidar, DarkSurfaceFailsWithConfiguredProbability) {
  const world::World w = FlatWorld(WallAt(3.0, "dark"));
  SimConfig c = NoiselessConfig();
  c.lidar.dark_failure_probability = 0.7;
  Simulator sim(w, c);
  testing::Capture cap;
  sim.AdvanceTo(20.0, &cap);
  int hits = 0, failures = 0;
  for (std::size_t k = 0; k < cap.scans.size(); ++k) {
    for (std::size_t i = 0; i < cap.scans[k].ranges.size(); ++i) {
      if (std::abs(cap.scans[k].AngleOf(i)) >= 1.0) continue;
      ++hits;
      failures += std::isinf(cap.scans[k].ranges[i]) ? 1 : 0;
    }
  }
  ASSERT_GT(hits, 20000);
  EXPECT_NEAR(static_cast<double>(failures) / hits, 0.7, 0.02);
}

TEST(Lidar, TableShowsItsLegsNotItsTop) {
  // Legs at x = 2 +- 0.465, y = +-0.265 (radius 0.025); top from 0.52 to 0.55 m.
  const world::World w = FlatWorld(
      "objects:\n  - {type: table, pose: [2, 0, 0], size: [1.0, 0.6], height: 0.55}\n");
  const auto cap = FirstReadings(w, NoiselessConfig());
  const LaserScan& s = cap.scans[0];
  const ScanTruth& t = cap.scan_truths[0];
  int leg_beams = 0;
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    if (t.classes[i] != static_cast<std::uint8_t>(world::ObjectClass::kTable)) continue;
    ++leg_beams;
    // Every table return is at a leg's surface.
    const Eigen::Vector2d p = s.ranges[i] * Eigen::Vector2d(std::cos(s.AngleOf(i)), std::sin(s.AngleOf(i)));
    double nearest = 1e9;
    for (const double lx : {2.0 - 0.465, 2.0 + 0.465})
      for (const double ly : {-0.265, 0.265}) nearest = std::min(nearest, (p - Eigen::Vector2d(lx, ly)).norm());
    EXPECT_NEAR(nearest, 0.025, 1e-3) << "beam " << i;
  }
  EXPECT_GE(leg_beams, 2);
  // The beam straight ahead passes under the top between the legs.
  EXPECT_TRUE(std::isinf(s.ranges[180]));
}

TEST(Lidar, ToyBelowTheLaserPlaneIsAbsent) {
  const world::World w = FlatWorld(
      "objects:\n  - {type: box, class: toy, pose: [1.5, 0, 0], size: [0.3, 0.3, 0.12]}\n");
  const auto cap = FirstReadings(w, NoiselessConfig());
  for (const std::uint8_t c : cap.scan_truths[0].classes) {
    EXPECT_NE(c, static_cast<std::uint8_t>(world::ObjectClass::kToy));
  }
  EXPECT_TRUE(std::isinf(cap.scans[0].ranges[180]));
  // Mounted lower than the toy, the laser sees it.
  SimConfig low = NoiselessConfig();
  low.lidar_height = 0.08;
  const auto cap_low = FirstReadings(w, low);
  EXPECT_NEAR(cap_low.scans[0].ranges[180], 1.35, 1e-4);
  EXPECT_EQ(cap_low.scan_truths[0].classes[180], static_cast<std::uint8_t>(world::ObjectClass::kToy));
}

TEST(Lidar, ShelfAboveTheLaserPlaneIsAbsentButTheCameraSeesIt) {
  const world::World w = FlatWorld(
      "objects:\n  - {type: box, class: shelf, pose: [1.5, 0, 0], size: [0.3, 1.0, 0.25], z: 0.5}\n");
  const auto cap = FirstReadings(w, NoiselessConfig());
  for (const std::uint8_t c : cap.scan_truths[0].classes) {
    EXPECT_NE(c, static_cast<std::uint8_t>(world::ObjectClass::kShelf));
  }
  int shelf_pixels = 0;
  for (std::size_t i = 0; i < cap.frames[0].depth.size(); ++i) {
    shelf_pixels += cap.frame_truths[0].classes[i] == static_cast<std::uint8_t>(world::ObjectClass::kShelf) &&
                    cap.frames[0].depth[i] > 0;
  }
  EXPECT_GT(shelf_pixels, 1000);
}

TEST(Lidar, ChildGivesAShortReturnLabelledChild) {
  world::World w = FlatWorld(WallAt(3.0) +
                             "children:\n  - {radius: 0.2, height: 1.0, pause: [100, 100], waypoints: [[1.5, 0]]}\n");
  const auto cap = FirstReadings(w, NoiselessConfig());
  EXPECT_NEAR(cap.scans[0].ranges[180], 1.3, 1e-3);
  EXPECT_EQ(cap.scan_truths[0].classes[180], static_cast<std::uint8_t>(world::ObjectClass::kChild));
  EXPECT_EQ(cap.scan_truths[0].object_ids[180], w.children[0].object_id);
  ASSERT_EQ(cap.states.size(), 1u);
  ASSERT_EQ(cap.states[0].agents.size(), 1u);
  EXPECT_NEAR(cap.states[0].agents[0].map_from_agent.x, 1.5, 1e-9);
}

TEST(Lidar, GaussianNoiseMatchesConfiguration) {
  const world::World w = FlatWorld(WallAt(3.0));
  SimConfig c = NoiselessConfig();
  c.lidar.range_noise_stddev = 0.02;
  c.lidar.range_noise_proportional = 0.01;  // sigma = 0.02 + 0.01 z
  Simulator sim(w, c);
  testing::Capture cap;
  sim.AdvanceTo(30.0, &cap);
  double sum = 0, sum2 = 0, sum_sigma2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < cap.scans.size(); ++k) {
    for (std::size_t i = 0; i < cap.scans[k].ranges.size(); ++i) {
      if (std::abs(cap.scans[k].AngleOf(i)) >= 0.8) continue;
      const double truth = cap.scan_truths[k].true_ranges[i];
      const double e = cap.scans[k].ranges[i] - truth;
      const double sigma = 0.02 + 0.01 * truth;
      sum += e / sigma;
      sum2 += (e / sigma) * (e / sigma);
      sum_sigma2 += sigma * sigma;
      ++n;
    }
  }
  ASSERT_GT(n, 20000);
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.03);  // in sigmas
  EXPECT_NEAR(std::sqrt(var), 1.0, 0.03);
}

TEST(Lidar, ShortRandomAndFailureRatesMatchConfiguration) {
  const world::World w = FlatWorld(WallAt(3.0));
  SimConfig c = NoiselessConfig();
  c.lidar.short_return_probability = 0.10;
  c.lidar.short_return_lambda = 0.8;
  c.lidar.random_return_probability = 0.05;
  c.lidar.opaque_failure_probability = 0.08;
  Simulator sim(w, c);
  testing::Capture cap;
  sim.AdvanceTo(30.0, &cap);
  int n = 0, shorts = 0, randoms = 0, failures = 0;
  for (std::size_t k = 0; k < cap.scans.size(); ++k) {
    const LaserScan& s = cap.scans[k];
    const ScanTruth& t = cap.scan_truths[k];
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      if (std::abs(s.AngleOf(i)) >= 1.0) continue;
      ++n;
      const auto o = static_cast<BeamOutcome>(t.outcomes[i]);
      if (o == BeamOutcome::kShort || (o == BeamOutcome::kTooNear && std::isnan(s.ranges[i]))) {
        ++shorts;
        if (!std::isnan(s.ranges[i])) {
          EXPECT_LT(s.ranges[i], t.true_ranges[i]);
        }
      } else if (o == BeamOutcome::kRandom) {
        ++randoms;
        EXPECT_GE(s.ranges[i], s.range_min);
        EXPECT_LE(s.ranges[i], s.range_max);
      } else if (o == BeamOutcome::kFailure) {
        ++failures;
        EXPECT_TRUE(std::isinf(s.ranges[i]));
      }
    }
  }
  ASSERT_GT(n, 30000);
  // Precedence: random, then failure, then short.
  EXPECT_NEAR(static_cast<double>(randoms) / n, 0.05, 0.006);
  EXPECT_NEAR(static_cast<double>(failures) / n, 0.95 * 0.08, 0.006);
  EXPECT_NEAR(static_cast<double>(shorts) / n, 0.95 * 0.92 * 0.10, 0.008);
}

TEST(Lidar, ReadingsBelowRangeMinAreNaN) {
  const world::World w = FlatWorld(WallAt(0.1));
  const auto cap = FirstReadings(w, NoiselessConfig());
  EXPECT_TRUE(std::isnan(cap.scans[0].ranges[180]));
  EXPECT_EQ(cap.scan_truths[0].outcomes[180], static_cast<std::uint8_t>(BeamOutcome::kTooNear));
}

TEST(Lidar, Vlp16RingProfile) {
  const LidarProfile p = LidarProfile::Vlp16Ring();
  EXPECT_EQ(p.beams, 1800);
  EXPECT_DOUBLE_EQ(p.range_max, 100.0);
  const world::World w = FlatWorld(WallAt(3.0));
  SimConfig c = NoiselessConfig();
  c.lidar = p;
  c.lidar.range_noise_stddev = 0.0;
  const auto cap = FirstReadings(w, c);
  const LaserScan& s = cap.scans[0];
  ASSERT_EQ(s.ranges.size(), 1800u);
  EXPECT_NEAR(s.angle_increment * 180.0 / M_PI, 0.2, 1e-5);
  EXPECT_NEAR(s.ranges[900], 3.0, 1e-4);
  LidarProfile by_name;
  EXPECT_TRUE(LidarProfile::ByName("vlp16_ring", &by_name));
  EXPECT_FALSE(LidarProfile::ByName("hokuyo", &by_name));
}

}  // namespace
}  // namespace classmate::sim
