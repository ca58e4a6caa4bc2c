#include "engine/experiment/trial_sampler.h"

#include <gtest/gtest.h>

#include "engine/experiment/free_space.h"
#include "engine/experiment/geometry.h"
#include "tests/experiment/experiment_test_util.h"

namespace classmate::experiment {
namespace {

using testing::SmallRoom;

constexpr double kRadius = 0.2017;

SamplerOptions Options(int trials, std::uint64_t seed, ZoneMode zones = ZoneMode::kNone) {
  SamplerOptions o;
  o.trials = trials;
  o.seed = seed;
  o.robot_radius = kRadius;
  o.zones = zones;
  return o;
}

bool SameSpec(const TrialSpec& a, const TrialSpec& b) {
  return a.start.x == b.start.x && a.start.y == b.start.y && a.start.theta == b.start.theta && a.goal.x == b.goal.x &&
         a.goal.y == b.goal.y && a.goal.theta == b.goal.theta && a.seed == b.seed &&
         a.zones.no_go.size() == b.zones.no_go.size() && a.optimal_length == b.optimal_length;
}

TEST(TrialSampler, TheSameSeedDrawsTheSameTrialsWhateverTheirNumber) {
  const world::World w = SmallRoom();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const auto a = SampleTrials(clearance, w, Options(6, 42, ZoneMode::kRandom));
  const auto b = SampleTrials(clearance, w, Options(6, 42, ZoneMode::kRandom));
  const auto c = SampleTrials(clearance, w, Options(3, 42, ZoneMode::kRandom));
  const auto d = SampleTrials(clearance, w, Options(3, 43, ZoneMode::kRandom));
  ASSERT_EQ(a.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(SameSpec(a[i], b[i])) << i;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(SameSpec(a[i], c[i])) << i;
  EXPECT_FALSE(SameSpec(a[0], d[0]));
}

TEST(TrialSampler, StartsAndGoalsAreFreeApartAndReachableWithTheTimeTheyAllow) {
  const world::World w = SmallRoom();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const FreeSpace space(clearance, kRadius);
  for (const TrialSpec& s : SampleTrials(clearance, w, Options(40, 7))) {
    EXPECT_GE(clearance.Clearance(s.start.translation()), kRadius + 0.2 - 1e-9);
    EXPECT_GE(clearance.Clearance(s.goal.translation()), kRadius + 0.2 - 1e-9);
    EXPECT_GE((s.goal.translation() - s.start.translation()).norm(), 1.0);
    EXPECT_TRUE(space.Connected(s.start.translation(), s.goal.translation()));
    EXPECT_GE(s.optimal_length, (s.goal.translation() - s.start.translation()).norm() - 1e-9);
    EXPECT_NEAR(s.time_limit, 2.0 * s.optimal_length / 0.45 + 10.0, 1e-9);
    EXPECT_TRUE(s.zones.empty());
    EXPECT_EQ(s.start_zone, -1);
  }
}

TEST(TrialSampler, RandomZonesKeepTheGoalReachableAndEveryTenthTrialStartsInOne) {
  const world::World w = SmallRoom();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  const auto specs = SampleTrials(clearance, w, Options(20, 3, ZoneMode::kRandom));
  int inside = 0;
  for (const TrialSpec& s : specs) {
    ASSERT_FALSE(s.zones.no_go.empty()) << s.index;
    EXPECT_TRUE(nav::ValidateZones(s.zones).empty()) << nav::ValidateZones(s.zones);
    FreeSpace all(clearance, kRadius);
    for (std::size_t k = 0; k < s.zones.no_go.size(); ++k) {
      const nav::Polygon2& zone = s.zones.no_go[k].polygon;
      all.Block(zone);
      EXPECT_GT(PolygonDiscDistance(zone, s.goal.translation(), kRadius), 0.0) << s.index;  // the goal is outside
      if (static_cast<int>(k) == s.start_zone) {
        EXPECT_TRUE(nav::Contains(zone, s.start.translation())) << s.index;
      } else {
        EXPECT_GT(PolygonDiscDistance(zone, s.start.translation(), kRadius), 0.0) << s.index;
      }
    }
    if (s.start_zone >= 0) {
      ++inside;
      EXPECT_EQ(s.index % 10, 9);
      EXPECT_GT(s.shortest_exit, 0.0);
      EXPECT_GT(s.optimal_length, s.shortest_exit);
    } else {
      EXPECT_TRUE(all.Connected(s.start.translation(), s.goal.translation())) << s.index;
    }
  }
  EXPECT_EQ(inside, 2);
}

TEST(TrialSampler, FixedZonesHoldInEveryTrialAndNoRobotIsPlacedInThem) {
  const world::World w = SmallRoom();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  SamplerOptions o = Options(15, 5, ZoneMode::kFixed);
  o.fixed_zones.no_go.push_back({"kitchen", {{4.0, 0.0}, {6.0, 0.0}, {6.0, 2.0}, {4.0, 2.0}}});
  for (const TrialSpec& s : SampleTrials(clearance, w, o)) {
    ASSERT_EQ(s.zones.no_go.size(), 1u);
    EXPECT_GT(PolygonDiscDistance(s.zones.no_go[0].polygon, s.start.translation(), kRadius), 0.0);
    EXPECT_GT(PolygonDiscDistance(s.zones.no_go[0].polygon, s.goal.translation(), kRadius), 0.0);
  }
}

TEST(TrialSampler, ARoomTooSmallForTwoPlacesIsAnErrorNotALoop) {
  const world::World w = world::ParseWorld(
      "version: 1\nname: closet\nfloor: [[0, 0], [1.2, 0], [1.2, 1.2], [0, 1.2]]\n"
      "walls:\n  - {points: [[0, 0], [1.2, 0], [1.2, 1.2], [0, 1.2], [0, 0]]}\nrobot: {start: [0.6, 0.6, 0]}\n",
      "closet.yaml");
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  SamplerOptions o = Options(1, 1);
  o.max_attempts = 200;
  EXPECT_THROW(SampleTrials(clearance, w, o), std::runtime_error);
}

TEST(TrialSampler, MakeTrialRefusesAGoalThatCannotBeReached) {
  const world::World w = SmallRoom();
  const sim::ClearanceMap clearance(w, 0.05, 0.04, 0.7);
  nav::ZoneSet wall;  // a zone across the whole room at x = 2
  wall.no_go.push_back({"band", {{1.8, -1.0}, {2.2, -1.0}, {2.2, 5.0}, {1.8, 5.0}}});
  EXPECT_THROW(MakeTrial(clearance, kRadius, {1.0, 2.0, 0.0}, {5.0, 2.0, 0.0}, wall), std::runtime_error);
  EXPECT_NO_THROW(MakeTrial(clearance, kRadius, {1.0, 2.0, 0.0}, {1.0, 3.0, 0.0}, wall));
}

}  // namespace
}  // namespace classmate::experiment
