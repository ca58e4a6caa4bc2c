// Degeneracy in a bare corridor (engine/slam/localizability.h): the scan's
// normals find the free axis, local SLAM takes the motion along it from
// odometry, a recovery's jump along it must be worth the odometry it
// overrules, and the pose graph weighs the node's match as knowing nothing
// along it.

#include "engine/slam/localizability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "engine/common/scan_points.h"
#include "engine/slam/global_slam.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/pose_graph.h"
#include "engine/slam/scan_matcher.h"
#include "engine/slam/submap.h"
#include "tests/slam/synthetic_loop.h"

namespace classmate::slam {
namespace {

using testing::CastScan;
using testing::Segment;

// Two walls 2.2 m apart, their ends far beyond the laser's 12 m.
std::vector<Segment> BareCorridor() { return {{{-100, 0}, {100, 0}}, {{-100, 2.2}, {100, 2.2}}}; }

std::vector<Segment> Room() {
  return {
      {{0, 0}, {6, 0}}, {{6, 0}, {6, 5}}, {{6, 5}, {0, 5}}, {{0, 5}, {0, 0}}, {{2, 2}, {2.5, 2}}};
}

PointCloud PointsOf(const LaserScan& scan) { return ScanPoints(scan, Rigid2(), 0.1, 12.0); }

TEST(Localizability, ACorridorLeavesItsLengthFreeAndARoomDoesNot) {
  const Rigid2 at(0.0, 1.1, 0.3);  // turned, so the free axis is not the scan's x
  const Localizability corridor = ScanLocalizability(PointsOf(CastScan(BareCorridor(), at, 0.0)));
  EXPECT_GT(corridor.normals, 100);
  EXPECT_LT(corridor.weak_share, 0.005);
  // The free axis is the corridor's x, seen from a base turned by 0.3 rad.
  const Eigen::Vector2d expected(std::cos(-0.3), std::sin(-0.3));
  EXPECT_GT(std::abs(corridor.weak_axis.dot(expected)), 0.999);

  const Localizability room =
      ScanLocalizability(PointsOf(CastScan(Room(), Rigid2(3.0, 1.5, 0.3), 0.0)));
  EXPECT_GT(room.weak_share, 0.2);
  // Too few points to judge: not called degenerate.
  EXPECT_EQ(ScanLocalizability(PointCloud{{1.0, 0.0}, {1.0, 0.05}, {1.0, 0.1}}).weak_share, 0.5);
}

// 12 m down the bare corridor at 0.3 m/s with exact odometry, scans at 10 Hz.
struct CorridorRun {
  std::vector<double> x_error;  // local x minus the truth, per scan
  LocalStats stats;
  std::vector<std::shared_ptr<const NodeData>> nodes;
};

CorridorRun DriveCorridor(const SlamConfig& config) {
  LocalSlam local(config);
  CorridorRun run;
  const double speed = 0.3, dt = 0.02;
  const int steps = static_cast<int>(12.0 / speed / dt);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const Rigid2 truth(speed * t, 1.1, 0.0);
    local.AddOdometry({t, truth, speed, 0.0});
    if (k % 5 != 0) continue;
    const LocalResult r = local.AddScan(CastScan(BareCorridor(), truth, t), Rigid2());
    run.x_error.push_back(r.local_from_base.x - truth.x);
    if (r.insertion && r.insertion->node) run.nodes.push_back(r.insertion->node);
  }
  run.stats = local.stats();
  return run;
}

TEST(Localizability, LocalSlamTakesTheCorridorsLengthFromOdometry) {
  const CorridorRun run = DriveCorridor(SlamConfig());
  double worst = 0.0;
  for (double e : run.x_error) worst = std::max(worst, std::abs(e));
  EXPECT_LT(worst, 0.02) << "odometry is exact; along the corridor the local pose follows it";
  EXPECT_GT(run.stats.degenerate_matches, static_cast<int>(run.x_error.size()) / 2);
  ASSERT_GT(run.nodes.size(), 10u);
  EXPECT_GT(std::abs(run.nodes.back()->weak_axis.x()), 0.999)
      << "the node says what its scan could not fix (base frame)";

  SlamConfig off;
  off.degenerate_weak_share = 0.0;
  const CorridorRun plain = DriveCorridor(off);
  EXPECT_EQ(plain.stats.degenerate_matches, 0);
  EXPECT_EQ(plain.nodes.back()->weak_axis.squaredNorm(), 0.0);
}

// A submap of `walls` seen `times` from each of `poses` (the truth), and a scan from `at`.
struct Seen {
  std::unique_ptr<Submap> submap;
  PointCloud scan;
};

Seen SeeFrom(const std::vector<Segment>& walls, const std::vector<Rigid2>& poses, const Rigid2& at, int times) {
  const SlamConfig c;
  Seen seen{std::make_unique<Submap>(Rigid2(), std::vector<double>{c.resolution, 2 * c.resolution},
                                     static_cast<float>(c.hit_probability), static_cast<float>(c.miss_probability)),
            PointsOf(CastScan(walls, at, 0.0))};
  for (const Rigid2& pose : poses) {
    RangeData data;
    data.origin = pose.translation();
    for (const Eigen::Vector2d& p : PointsOf(CastScan(walls, pose, 0.0))) data.returns.push_back(pose * p);
    for (int k = 0; k < times; ++k) seen.submap->Insert(data);
  }
  return seen;
}

TEST(HoldWeakAxisToPrior, AFewPercentAlongACorridorDoNotOutweighAMetreOfOdometry) {
  std::vector<Rigid2> driven;
  for (double x = 0.0; x <= 4.0; x += 0.2) driven.emplace_back(x, 1.1, 0.0);
  const Rigid2 truth(2.0, 1.1, 0.0);
  const Seen seen = SeeFrom(BareCorridor(), driven, truth, 4);
  // The recovery jumped a metre down the corridor (and 2 cm across it), and
  // the grid's texture scores it 5 % above where odometry put the robot.
  MatchResult jumped{Rigid2(3.0, 1.12, 0.0), 0.0};
  jumped.score = 1.05 * ScorePose(seen.submap->grid(), seen.scan, jumped.pose);
  bool held = false;
  const MatchResult kept =
      HoldWeakAxisToPrior(seen.submap->grid(), seen.scan, jumped, truth, ScanLocalizability(seen.scan),
                          SlamConfig().recovery_weak_axis_weight, SlamConfig().resolution, &held);
  EXPECT_TRUE(held);
  EXPECT_NEAR(kept.pose.x, 2.0, 0.01) << "along the corridor the odometry decides";
  EXPECT_NEAR(kept.pose.y, 1.12, 1e-6) << "across it the match stands";

  const Localizability l = ScanLocalizability(seen.scan);
  const MatchResult off = HoldWeakAxisToPrior(seen.submap->grid(), seen.scan, jumped, truth, l, 0.0, 0.05, &held);
  EXPECT_FALSE(held);
  EXPECT_EQ(off.pose.x, jumped.pose.x);
  // A sub-cell move is the refinement's placement, not a seed's jump.
  MatchResult nudged{Rigid2(2.03, 1.1, 0.0), 0.0};
  nudged.score = 1.001 * ScorePose(seen.submap->grid(), seen.scan, nudged.pose);
  const MatchResult kept_nudge =
      HoldWeakAxisToPrior(seen.submap->grid(), seen.scan, nudged, truth, l, 1.0, 0.05, &held);
  EXPECT_FALSE(held);
  EXPECT_EQ(kept_nudge.pose.x, 2.03);
}

TEST(HoldWeakAxisToPrior, WhereTheScanPinsThePoseDownTheMatchStands) {
  // The wheels spun: odometry says 0.6 m further than the robot went. The
  // room's walls see it, and the recovery's match is the truth.
  const Rigid2 truth(3.0, 1.5, 0.3);
  const Seen seen = SeeFrom(Room(), {Rigid2(2.5, 1.5, 0.3), truth, Rigid2(3.5, 2.0, 0.3)}, truth, 30);
  const MatchResult matched{truth, ScorePose(seen.submap->grid(), seen.scan, truth)};
  for (const Rigid2& wrong : {Rigid2(3.6, 1.5, 0.3), Rigid2(3.0, 2.1, 0.3)}) {
    const MatchResult kept =
        HoldWeakAxisToPrior(seen.submap->grid(), seen.scan, matched, wrong, ScanLocalizability(seen.scan),
                            SlamConfig().recovery_weak_axis_weight, SlamConfig().resolution);
    // Only the offset's share along the room's weakest direction is
    // weighed, and the walls across that direction refuse it too.
    EXPECT_LT((kept.pose.translation() - truth.translation()).norm(), 0.01)
        << "odometry at " << wrong.x << ", " << wrong.y;
  }
}

TEST(PoseGraph, AWeakAxisLetsAnotherConstraintDecideAlongIt) {
  // Vertex 1 measured at (1, 0) from vertex 0 by a constraint that is sure
  // across x and not along it, and at (1.5, 0.2) by a looser one.
  for (bool weak : {false, true}) {
    PoseGraph g;
    g.AddVertex(Rigid2());
    g.AddVertex(Rigid2(1.0, 0.0, 0.0));
    PoseConstraint sure{0, 1, Rigid2(1.0, 0.0, 0.0), 0.01, 0.01, 0.0, "local"};
    if (weak) {
      sure.weak_axis = Eigen::Vector2d::UnitX();
      sure.weak_sigma = 10.0;
    }
    g.AddConstraint(sure);
    g.AddConstraint({0, 1, Rigid2(1.5, 0.2, 0.0), 0.1, 0.1, 0.0, "visual"});
    g.Optimize(50);
    if (weak) {
      EXPECT_NEAR(g.pose(1).x, 1.5, 1e-3) << "along the weak axis the other constraint decides";
      EXPECT_NEAR(g.pose(1).y, 0.0, 0.005) << "across it the sure one still holds";
    } else {
      EXPECT_NEAR(g.pose(1).x, 1.0, 0.01);
    }
  }
}

}  // namespace
}  // namespace classmate::slam
