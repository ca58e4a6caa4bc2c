#include "engine/eval/trajectory_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace classmate::eval {
namespace {

// A robot driving a left-hand arc from `start` for 10 s, sampled at `rate_hz`.
std::vector<io::StampedPose> Arc(const Rigid2& start, double rate_hz) {
  std::vector<io::StampedPose> poses;
  for (int k = 0; k <= static_cast<int>(10 * rate_hz); ++k) {
    const double t = k / rate_hz;
    const double heading = 0.2 * t;
    // Speed 0.5 m/s, turn 0.2 rad/s: radius 2.5 m.
    const Rigid2 start_from_base(2.5 * std::sin(heading), 2.5 * (1.0 - std::cos(heading)), heading);
    poses.push_back({t, start * start_from_base});
  }
  return poses;
}

std::vector<io::StampedPose> Transformed(const Rigid2& s, std::vector<io::StampedPose> poses) {
  for (io::StampedPose& p : poses) p.pose = s * p.pose;
  return poses;
}

const Rigid2 kStart(2.0, 1.0, 0.5);

TEST(TrajectoryError, EstimateInTheStartFrameMatchesTheTruthExactly) {
  const std::vector<io::StampedPose> truth = Arc(kStart, 50.0);
  // A SLAM starting at the identity reports poses in the frame of the true start.
  const std::vector<io::StampedPose> estimate = Transformed(kStart.inverse(), Arc(kStart, 10.0));
  const TrajectoryError e = EvaluateTrajectory(estimate, truth);
  EXPECT_EQ(e.matched, 101);
  EXPECT_EQ(e.unmatched, 0);
  EXPECT_LT(e.translation_m.max, 1e-9);
  EXPECT_LT(e.rotation_rmse_deg, 1e-9);
  EXPECT_LT(e.aligned_translation_m.max, 1e-9);
}

TEST(TrajectoryError, WorldFrameEstimateNeedsTheWorldAnchor) {
  const std::vector<io::StampedPose> truth = Arc(kStart, 50.0);
  const std::vector<io::StampedPose> estimate = Arc(kStart, 10.0);
  AteOptions world;
  world.anchor_at_start = false;
  EXPECT_LT(EvaluateTrajectory(estimate, truth, world).translation_m.max, 1e-9);
  const TrajectoryError anchored = EvaluateTrajectory(estimate, truth);
  EXPECT_GT(anchored.translation_m.rmse, 1.0);  // compared in the wrong frame
  EXPECT_LT(anchored.aligned_translation_m.max, 1e-9);  // which alignment undoes
}

TEST(TrajectoryError, AlignmentRemovesARigidOffsetAndReportsIt) {
  const std::vector<io::StampedPose> truth = Arc(kStart, 50.0);
  const Rigid2 offset(0.5, -0.3, 0.2);
  AteOptions world;
  world.anchor_at_start = false;
  const TrajectoryError e = EvaluateTrajectory(Transformed(offset, Arc(kStart, 10.0)), truth, world);
  EXPECT_GT(e.translation_m.mean, 0.3);
  EXPECT_NEAR(e.rotation_rmse_deg, 0.2 * 180.0 / M_PI, 1e-9);
  EXPECT_LT(e.aligned_translation_m.max, 1e-9);
  EXPECT_LT(e.aligned_rotation_rmse_deg, 1e-7);
  const Rigid2 undo = offset.inverse();
  EXPECT_NEAR(e.alignment.x, undo.x, 1e-9);
  EXPECT_NEAR(e.alignment.y, undo.y, 1e-9);
  EXPECT_NEAR(e.alignment.theta, undo.theta, 1e-9);
}

TEST(TrajectoryError, GroundTruthIsInterpolatedBetweenItsStamps) {
  const std::vector<io::StampedPose> truth = {{0.0, Rigid2(0, 0, 3.1)}, {1.0, Rigid2(1.0, 2.0, -3.1)}};
  const std::optional<Rigid2> p = InterpolatePose(truth, 0.25, 2.0);
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->x, 0.25);
  EXPECT_DOUBLE_EQ(p->y, 0.5);
  // The short way round through pi, not the long way through 0.
  EXPECT_NEAR(p->theta, NormalizeAngle(3.1 + 0.25 * (2 * M_PI - 6.2)), 1e-12);
  EXPECT_DOUBLE_EQ(InterpolatePose(truth, 1.0, 2.0)->y, 2.0);  // exact at a stamp
  EXPECT_FALSE(InterpolatePose(truth, -0.1, 2.0));             // before the truth
  EXPECT_FALSE(InterpolatePose(truth, 1.1, 2.0));              // after it
  EXPECT_FALSE(InterpolatePose(truth, 0.5, 0.9));              // in a gap wider than max_gap
}

TEST(TrajectoryError, PosesWithoutGroundTruthAreCountedNotScored) {
  const std::vector<io::StampedPose> truth = Arc(kStart, 50.0);
  std::vector<io::StampedPose> estimate = Transformed(kStart.inverse(), Arc(kStart, 10.0));
  estimate.push_back({10.5, Rigid2(100, 100, 0)});  // after the truth ends
  estimate.push_back({-1.0, Rigid2(100, 100, 0)});  // before it begins
  const TrajectoryError e = EvaluateTrajectory(estimate, truth);
  EXPECT_EQ(e.matched, 101);
  EXPECT_EQ(e.unmatched, 2);
  EXPECT_LT(e.translation_m.max, 1e-9);
}

TEST(TrajectoryError, StatisticsAreRmseMeanMedianAndMax) {
  const ErrorStats odd = Summarize({0.3, 0.1, 0.2});
  EXPECT_DOUBLE_EQ(odd.median, 0.2);
  EXPECT_DOUBLE_EQ(odd.max, 0.3);
  const ErrorStats even = Summarize({0.1, 0.3, 0.1, 0.3});
  EXPECT_DOUBLE_EQ(even.rmse, std::sqrt(0.05));
  EXPECT_DOUBLE_EQ(even.mean, 0.2);
  EXPECT_DOUBLE_EQ(even.median, 0.2);
  const ErrorStats none = Summarize({});
  EXPECT_EQ(none.rmse, 0.0);
  // Through the evaluation: estimates 0.1 m and 0.3 m to the side, as is.
  const std::vector<io::StampedPose> truth = {{0.0, Rigid2()}, {1.0, Rigid2(1, 0, 0)}, {2.0, Rigid2(2, 0, 0)},
                                              {3.0, Rigid2(3, 0, 0)}};
  const std::vector<io::StampedPose> estimate = {{0.0, Rigid2(0, 0.1, 0)}, {1.0, Rigid2(1, 0.3, 0)},
                                                 {2.0, Rigid2(2, 0.1, 0)}, {3.0, Rigid2(3, 0.3, 0)}};
  const TrajectoryError e = EvaluateTrajectory(estimate, truth);
  EXPECT_NEAR(e.translation_m.rmse, std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(e.translation_m.median, 0.2, 1e-12);
  EXPECT_NEAR(e.translation_m.max, 0.3, 1e-12);
  // Shifting by the mean offset leaves +-0.1 m; the best rigid fit, free to
  // turn a little as well, can only do better.
  EXPECT_LE(e.aligned_translation_m.rmse, 0.1 + 1e-12);
  EXPECT_GT(e.aligned_translation_m.rmse, 0.05);
}

TEST(TrajectoryError, AStandingRobotIsAlignedByItsHeadings) {
  const std::vector<Rigid2> estimate = {Rigid2(1, 1, 0.0), Rigid2(1, 1, 0.1)};
  const std::vector<Rigid2> truth = {Rigid2(0, 2, 0.5), Rigid2(0, 2, 0.6)};
  const Rigid2 s = AlignRigid(estimate, truth);
  EXPECT_NEAR(s.theta, 0.5, 1e-12);
  const Rigid2 mapped = s * estimate[0];
  EXPECT_NEAR(mapped.x, 0.0, 1e-12);
  EXPECT_NEAR(mapped.y, 2.0, 1e-12);
}

}  // namespace
}  // namespace classmate::eval
