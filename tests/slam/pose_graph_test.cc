#include "engine/slam/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "engine/slam/odometry_model.h"

namespace classmate::slam {
namespace {

// A square loop of 40 poses; odometry with a heading bias, one true loop
// closure and (optionally) a false one.
struct Loop {
  std::vector<Rigid2> truth;
};

Loop MakeLoop() {
  Loop l;
  Rigid2 p;
  for (int i = 0; i < 40; ++i) {
    l.truth.push_back(p);
    p = p * Rigid2(0.5, 0.0, (i % 10 == 9) ? M_PI / 2 : 0.0);
  }
  return l;
}

double MaxError(const PoseGraph& g, const Loop& l) {
  double e = 0;
  for (int i = 0; i < 40; ++i) {
    e = std::max(e, (g.pose(i).translation() - l.truth[static_cast<std::size_t>(i)].translation()).norm());
  }
  return e;
}

void Build(PoseGraph* g, const Loop& l, bool false_closure, double huber) {
  Rigid2 estimate;
  for (int i = 0; i < 40; ++i) {
    g->AddVertex(estimate);
    if (i + 1 < 40) {
      Rigid2 odo = Between(l.truth[static_cast<std::size_t>(i)], l.truth[static_cast<std::size_t>(i + 1)]);
      odo.theta += 0.005;  // heading bias
      estimate = estimate * odo;
    }
  }
  for (int i = 0; i + 1 < 40; ++i) {
    Rigid2 odo = Between(l.truth[static_cast<std::size_t>(i)], l.truth[static_cast<std::size_t>(i + 1)]);
    odo.theta += 0.005;
    g->AddConstraint({i, i + 1, odo, 0.02, 0.01, 0.0, "odometry"});
  }
  g->AddConstraint({0, 39, Between(l.truth[0], l.truth[39]), 0.02, 0.005, huber, "loop"});
  if (false_closure) {
    // "Pose 30 is pose 5": wrong by several metres.
    g->AddConstraint({5, 30, Rigid2(0.1, 0.0, 0.0), 0.02, 0.005, huber, "loop"});
  }
}

TEST(PoseGraph, LoopClosureRemovesOdometryDrift) {
  const Loop l = MakeLoop();
  PoseGraph g;
  Build(&g, l, false, 1.0);
  const double before = MaxError(g, l);
  g.Optimize(50);
  EXPECT_GT(before, 0.2);
  EXPECT_LT(MaxError(g, l), 0.1);
}

TEST(PoseGraph, HuberLossKeepsAFalseClosureFromWreckingTheMap) {
  const Loop l = MakeLoop();
  PoseGraph robust, plain;
  Build(&robust, l, true, 1.0);
  Build(&plain, l, true, 0.0);
  robust.Optimize(100);
  plain.Optimize(100);
  std::printf("max error: robust %.3f m, plain %.3f m\n", MaxError(robust, l), MaxError(plain, l));
  EXPECT_LT(MaxError(robust, l), 0.5);
  EXPECT_GT(MaxError(plain, l), 1.0);  // without the robust loss the map folds
}

TEST(PoseGraph, ARemovedConstraintNoLongerPullsAndSavedPosesComeBack) {
  const Loop l = MakeLoop();
  PoseGraph g;
  Build(&g, l, false, 1.0);
  g.Optimize(50);
  const std::vector<std::pair<int, Rigid2>> optimised = g.SavePoses();
  ASSERT_EQ(optimised.size(), 40u);
  // The closure 0 -> 39 holds after optimisation; a false one added does not.
  const std::vector<int> ids = g.constraint_ids();
  ASSERT_EQ(ids.size(), 40u);
  EXPECT_LT(g.NormalizedResidual(ids.back()), 1.0);
  const int wrong = g.AddConstraint({5, 30, Rigid2(0.1, 0.0, 0.0), 0.02, 0.005, 0.0, "loop"});
  EXPECT_GT(g.NormalizedResidual(wrong), 100.0);  // metres off at 2 cm sigma
  g.Optimize(50);
  EXPECT_GT(MaxError(g, l), 1.0);  // it folds the loop
  g.RemoveConstraint(wrong);
  EXPECT_EQ(g.num_constraints(), 40);
  EXPECT_THROW(g.NormalizedResidual(wrong), std::out_of_range);
  EXPECT_THROW(g.RemoveConstraint(wrong), std::out_of_range);
  g.RestorePoses(optimised);
  for (const auto& [v, pose] : optimised) {
    EXPECT_EQ(g.pose(v).x, pose.x);
    EXPECT_EQ(g.pose(v).theta, pose.theta);
  }
  EXPECT_LT(MaxError(g, l), 0.1);
  g.Optimize(50);  // nothing left pulls it away
  EXPECT_LT(MaxError(g, l), 0.1);
}

TEST(PoseGraph, NormalizedResidualIsTheErrorInStandardDeviations) {
  PoseGraph g;
  g.AddVertex(Rigid2());
  g.AddVertex(Rigid2(1.3, 0.4, 0.02));
  // Measured (1, 0, 0): the error is (0.3, 0.4) m and 0.02 rad.
  const int id = g.AddConstraint({0, 1, Rigid2(1.0, 0.0, 0.0), 0.1, 0.01, 0.0, "odometry"});
  EXPECT_NEAR(g.NormalizedResidual(id), std::sqrt(3.0 * 3.0 + 4.0 * 4.0 + 2.0 * 2.0), 1e-9);
}

TEST(OdometryModel, ArcInterpolationAndExtrapolation) {
  OdometryBuffer odom;
  OdometryReading a, b;
  a.stamp = 1.0;
  b.stamp = 2.0;
  b.odom_from_base = ExpSe2(1.0, 0.0, M_PI / 2);  // quarter circle of arc length 1
  b.linear_velocity = a.linear_velocity = 1.0;
  b.angular_velocity = a.angular_velocity = M_PI / 2;
  odom.Add(a);
  odom.Add(b);
  const Rigid2 mid = *odom.PoseAt(1.5);
  const double radius = 1.0 / (M_PI / 2);
  EXPECT_NEAR(mid.theta, M_PI / 4, 1e-9);
  EXPECT_NEAR(mid.x, radius * std::sin(M_PI / 4), 1e-9);
  EXPECT_NEAR(mid.y, radius * (1 - std::cos(M_PI / 4)), 1e-9);
  const Rigid2 later = *odom.PoseAt(3.0);  // one more second on the same arc
  EXPECT_NEAR(later.theta, NormalizeAngle(M_PI), 1e-9);
  EXPECT_NEAR(later.x, 0.0, 1e-9);
  EXPECT_NEAR(later.y, 2 * radius, 1e-9);
  const Eigen::Vector3d xi = LogSe2(b.odom_from_base);
  EXPECT_NEAR(xi.x(), 1.0, 1e-9);
  EXPECT_NEAR(xi.y(), 0.0, 1e-9);
}

}  // namespace
}  // namespace classmate::slam
