#include "engine/slam/scan_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/slam/fast_correlative_matcher.h"
#include "tests/slam/test_data.h"

namespace classmate::slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

PointCloud Points(const LaserScan& scan) {
  PointCloud points;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i) || scan.ranges[i] > 30.0f) continue;
    const double a = scan.AngleOf(i);
    points.emplace_back(scan.ranges[i] * std::cos(a), scan.ranges[i] * std::sin(a));
  }
  return points;
}

Submap SubmapFrom(const PointCloud& points, const Rigid2& pose, int insertions = 3) {
  Submap submap(pose, {0.05, 0.1}, 0.55f, 0.49f);
  RangeData data;
  data.origin = pose.translation();
  for (const Eigen::Vector2d& p : points) data.returns.push_back(pose * p);
  for (int k = 0; k < insertions; ++k) submap.Insert(data);  // repeated insertions make cells confident
  return submap;
}

// The first relation of the mit-csail benchmark: 0.31 m forward, 13.9 degrees.
struct ScanPair {
  const LaserScan* first;
  const LaserScan* second;
  Rigid2 truth;  // second in the frame of first
};

ScanPair RealPair() {
  const io::LogData& log = testing::MitCsail();
  return {testing::ScanAt(log, 1134864645.90321), testing::ScanAt(log, 1134864646.32420),
          Rigid2(0.31293, 0.02935, 0.24198)};
}

TEST(ScanMatcher, GaussNewtonConvergesFromSmallOffsetsOnARealScanPair) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const ScanPair pair = RealPair();
  ASSERT_NE(pair.first, nullptr);
  ASSERT_NE(pair.second, nullptr);
  const Submap submap = SubmapFrom(Points(*pair.first), Rigid2());
  const PointCloud points = Points(*pair.second);
  for (const Rigid2& offset : {Rigid2(0.05, -0.04, 0.03), Rigid2(-0.06, 0.05, -0.03)}) {
    const Rigid2 initial = pair.truth * offset;
    const MatchResult r = MatchMultiResolution(submap, points, initial, {});
    EXPECT_NEAR(r.pose.x, pair.truth.x, 0.03);
    EXPECT_NEAR(r.pose.y, pair.truth.y, 0.03);
    EXPECT_NEAR(r.pose.theta, pair.truth.theta, 0.7 * kDeg);
  }
}

TEST(ScanMatcher, ConvergesFromThirtyCentimetresAndTenDegreesOnARealScanPair) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const ScanPair pair = RealPair();
  const Submap submap = SubmapFrom(Points(*pair.first), Rigid2());
  const PointCloud points = Points(*pair.second);
  SearchWindow window;
  window.linear = 0.4;
  window.angular = 15 * kDeg;
  window.angular_step = 0.5 * kDeg;
  for (double dx : {-0.3, 0.3}) {
    for (double dy : {-0.3, 0.3}) {
      for (double dth : {-10 * kDeg, 10 * kDeg}) {
        const Rigid2 initial(pair.truth.x + dx, pair.truth.y + dy, pair.truth.theta + dth);
        const MatchResult r = MatchWithRecovery(submap, points, {initial}, {}, window, 0.55, true);
        EXPECT_NEAR(r.pose.x, pair.truth.x, 0.03) << dx << " " << dy << " " << dth;
        EXPECT_NEAR(r.pose.y, pair.truth.y, 0.03) << dx << " " << dy << " " << dth;
        EXPECT_NEAR(r.pose.theta, pair.truth.theta, 0.7 * kDeg) << dx << " " << dy << " " << dth;
      }
    }
  }
}

TEST(ScanMatcher, ScoreIsHighAtTheTruthAndLowFarAway) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const ScanPair pair = RealPair();
  const Submap submap = SubmapFrom(Points(*pair.first), Rigid2());
  const PointCloud points = Points(*pair.second);
  const double good = MatchMultiResolution(submap, points, pair.truth, {}).score;
  EXPECT_GT(good, 0.4);
  EXPECT_LT(ScorePose(submap.grid(0), points, pair.truth * Rigid2(0.0, 0.0, 1.5)), 0.5 * good);
}

TEST(LoopClosure, BranchAndBoundFindsTheTruePoseAndRejectsAWrongCandidate) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const io::LogData& log = testing::MitCsail();
  const ScanPair pair = RealPair();
  Submap submap = SubmapFrom(Points(*pair.first), Rigid2(2.0, -1.0, 0.5), 30);
  submap.Finish();
  const PrecomputationStack stack(submap.grid(0), 6);
  const Rigid2 truth = Rigid2(2.0, -1.0, 0.5) * pair.truth;
  BranchAndBoundWindow window;
  window.linear = 3.0;
  window.angular = 25 * kDeg;
  // The submap holds a single view, so the true pair overlaps only partly
  // (0.58 here); the engine's threshold (0.6) applies to full submaps.
  const double kMinScore = 0.5;
  // A true candidate, 1.5 m and 12 degrees off, is found.
  const auto found = MatchBranchAndBound(submap.grid(0), stack, Points(*pair.second), truth * Rigid2(1.0, -1.1, 0.2), window, kMinScore);
  ASSERT_TRUE(found.has_value());
  EXPECT_NEAR(found->pose.x, truth.x, 0.08);
  EXPECT_NEAR(found->pose.y, truth.y, 0.08);
  EXPECT_NEAR(found->pose.theta, truth.theta, 1.0 * kDeg);
  // A scan taken two minutes later elsewhere in the building is rejected.
  const LaserScan& elsewhere = log.scans[log.scans.size() / 2];
  ASSERT_GT(elsewhere.stamp - pair.first->stamp, 100.0);
  const auto wrong = MatchBranchAndBound(submap.grid(0), stack, Points(elsewhere), truth, window, 0.0);
  ASSERT_TRUE(wrong.has_value());
  std::printf("scores: true %.3f, wrong %.3f\n", found->score, wrong->score);
  EXPECT_LT(wrong->score, kMinScore);
  EXPECT_FALSE(MatchBranchAndBound(submap.grid(0), stack, Points(elsewhere), truth, window, kMinScore).has_value());
}

}  // namespace
}  // namespace classmate::slam
