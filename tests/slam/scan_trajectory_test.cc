// engine/slam/scan_trajectory.h: local poses between scans, and a relative
// pose between two stamps carried onto the graph nodes of the scans nearest
// them (how the camera's links join the pose graph).

#include "engine/slam/scan_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace classmate::slam {
namespace {

void ExpectNear(const Rigid2& a, const Rigid2& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.theta, b.theta, tolerance);
}

// A robot driving along x at 1 m/s and turning 0.1 rad/s, a scan every 0.1 s
// and a node every fifth scan. Local poses are exact on the arc.
Rigid2 TruePose(double t) {
  const double w = 0.1, v = 1.0;
  return Rigid2(v / w * std::sin(w * t), v / w * (1.0 - std::cos(w * t)), w * t);
}

ScanTrajectory Drive() {
  ScanTrajectory trajectory;
  Rigid2 node_pose;
  int node = -1;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    if (k % 5 == 0) {
      ++node;
      node_pose = TruePose(t);
    }
    trajectory.Add(t, TruePose(t), node, node_pose);
  }
  return trajectory;
}

TEST(ScanTrajectory, LocalPosesAreInterpolatedBetweenScansOnly) {
  const ScanTrajectory trajectory = Drive();
  ExpectNear(*trajectory.LocalPoseAt(0.0), TruePose(0.0), 1e-12);  // the first scan itself
  ExpectNear(*trajectory.LocalPoseAt(2.0), TruePose(2.0), 1e-12);
  // Halfway between two scans: the chord of a 0.1 m arc of 10 m radius lies
  // 0.125 mm inside it (L^2 / 8R).
  ExpectNear(*trajectory.LocalPoseAt(2.05), TruePose(2.05), 1.5e-4);
  EXPECT_FALSE(trajectory.LocalPoseAt(-0.01)) << "before the first scan";
  EXPECT_FALSE(trajectory.LocalPoseAt(4.01)) << "after the last: never extrapolated";
  EXPECT_FALSE(ScanTrajectory().LocalPoseAt(0.0));
}

TEST(ScanTrajectory, ALinkBetweenStampsJoinsTheNodesOfTheNearestScans) {
  const ScanTrajectory trajectory = Drive();
  // A camera link between frames at 0.62 s and 2.33 s, with the true motion.
  const double from = 0.62, to = 2.33;
  const auto link = trajectory.BetweenNodes(from, to, Between(TruePose(from), TruePose(to)));
  ASSERT_TRUE(link);
  // Nearest scans: 0.6 s (node 1, from 0.5 s) and 2.3 s (node 4, from 2.0 s).
  EXPECT_EQ(link->from, 1);
  EXPECT_EQ(link->to, 4);
  ExpectNear(link->from_from_to, Between(TruePose(0.5), TruePose(2.0)), 3e-4);  // two chords

  // Both ends on one node, a stamp with no scan near it, a scan before the first node.
  EXPECT_FALSE(trajectory.BetweenNodes(0.52, 0.88, Rigid2()));
  EXPECT_FALSE(trajectory.BetweenNodes(0.6, 5.0, Rigid2()));
  ScanTrajectory early;
  early.Add(0.0, Rigid2(), -1, Rigid2());
  early.Add(0.1, Rigid2(0.1, 0.0, 0.0), 0, Rigid2(0.1, 0.0, 0.0));
  EXPECT_FALSE(early.BetweenNodes(0.0, 0.1, Rigid2(0.1, 0.0, 0.0)));
}

}  // namespace
}  // namespace classmate::slam
