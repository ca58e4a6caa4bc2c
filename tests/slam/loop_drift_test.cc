// Loop closure that survives long drift, on generated data
// (tests/slam/synthetic_loop.h): local tracking breaks after a stretch on
// odometry alone, and the loose segment is re-attached by a verified closure.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/slam/global_slam.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/slam_2d.h"
#include "tests/slam/synthetic_loop.h"

namespace classmate::slam {
namespace {

using testing::Drive;
using testing::DriveRing;

// Feeds a drive to local SLAM the way the collator does.
std::vector<LocalResult> RunLocal(LocalSlam* local, const Drive& d) {
  std::vector<LocalResult> out;
  testing::FeedDrive(
      d, [&](const OdometryReading& o) { local->AddOdometry(o); },
      [&](const LaserScan& scan) { out.push_back(local->AddScan(scan, Rigid2())); });
  return out;
}

// The first scan after the laser's dark stretch, and its node.
const LocalResult& FirstAfterGap(const std::vector<LocalResult>& results) {
  for (std::size_t i = 1; i < results.size(); ++i) {
    if (results[i].stamp - results[i - 1].stamp > 1.0) return results[i];
  }
  ADD_FAILURE() << "no gap";
  return results.front();
}

TEST(LocalSlam, AStretchOnOdometryAloneStartsAFreshSubmap) {
  // Dark for 3 m (break_unmatched_distance is 2 m).
  const Drive d = DriveRing(0.4, [](double s) { return s >= 10.0 && s < 13.0; }, 0.0);
  LocalSlam local{SlamConfig()};
  const std::vector<LocalResult> results = RunLocal(&local, d);
  const LocalResult& after = FirstAfterGap(results);
  ASSERT_TRUE(after.insertion.has_value()) << "the scan after the break is a node";
  EXPECT_TRUE(after.insertion->node->after_break);
  EXPECT_TRUE(after.used_odometry) << "placed by odometry, not matched against the submap it left";
  // Every submap active before the gap is finished; the node is alone in a new one.
  EXPECT_FALSE(after.insertion->finished.empty());
  ASSERT_EQ(after.insertion->submaps.size(), 1u);
  for (const auto& [id, submap] : after.insertion->finished) EXPECT_LT(id, after.insertion->submaps.front().id);
  EXPECT_EQ(local.stats().tracking_breaks, 1);
  // The scans after it match the fresh submap.
  const auto it = std::find_if(results.begin(), results.end(), [&](const LocalResult& r) { return &r == &after; });
  int matched = 0;
  for (auto next = it + 1; next != results.end() && next != it + 20; ++next) matched += next->used_odometry ? 0 : 1;
  EXPECT_EQ(matched, 19);
}

TEST(LocalSlam, AShortGapKeepsTheSubmapsAndMatches) {
  const Drive d = DriveRing(0.4, [](double s) { return s >= 10.0 && s < 11.0; }, 0.0);
  LocalSlam local{SlamConfig()};
  const std::vector<LocalResult> results = RunLocal(&local, d);
  const LocalResult& after = FirstAfterGap(results);
  EXPECT_FALSE(after.used_odometry);
  EXPECT_GT(after.score, 0.5);
  EXPECT_EQ(local.stats().tracking_breaks, 0);
  for (const LocalResult& r : results) {
    if (r.insertion) {
      EXPECT_FALSE(r.insertion->node->after_break);
    }
  }
}

TEST(LocalSlam, ABreakCountsTheDriveAlongOdometrysPathNotTheChord) {
  // Dark round the ring's first corner: 2.2 m along the path, 1.8 m from
  // where the laser went dark to where it came back.
  const Drive d = DriveRing(0.4, [](double s) { return s >= 19.6 && s < 21.8; }, 0.0);
  LocalSlam local{SlamConfig()};
  const std::vector<LocalResult> results = RunLocal(&local, d);
  const LocalResult& after = FirstAfterGap(results);
  const LocalResult& before = *(&after - 1);
  ASSERT_LT(Between(before.odom_from_base, after.odom_from_base).translation().norm(), 2.0);
  ASSERT_TRUE(after.insertion.has_value());
  EXPECT_TRUE(after.insertion->node->after_break);
  EXPECT_EQ(local.stats().tracking_breaks, 1);
  // The drive since the node before (at most node_min_distance before the
  // gap), along the path.
  EXPECT_GE(after.insertion->node->odom_path, 2.2);
  EXPECT_LE(after.insertion->node->odom_path, 2.25 + SlamConfig().node_min_distance + 0.01);
}

TEST(OdometryLinkSigmas, BetweenNodesTheyGrowWithTheDistance) {
  const SlamConfig c;
  const OdometrySigmas s = OdometryLinkSigmas(c, 0.3, 0.3, false);
  EXPECT_DOUBLE_EQ(s.translation, c.odometry_translation_sigma + 0.3 * c.odometry_translation_sigma_per_m);
  EXPECT_DOUBLE_EQ(s.rotation, c.odometry_rotation_sigma + 0.3 * c.odometry_rotation_sigma_per_m);
}

TEST(OdometryLinkSigmas, AcrossABreakTheyAreTheChainOfLinksTheScansWouldHaveGiven) {
  const SlamConfig c;
  const OdometrySigmas one = OdometryLinkSigmas(c, c.node_min_distance, c.node_min_distance, false);
  const OdometrySigmas s = OdometryLinkSigmas(c, 19.0, 19.0, true);
  EXPECT_NEAR(s.rotation, std::sqrt(19.0 / c.node_min_distance) * one.rotation, 1e-9);
  // The chain's heading error makes lateral error: metres, not centimetres.
  EXPECT_GT(s.translation, 0.5 * 19.0 * s.rotation / std::sqrt(3.0));
  // What the verification of a re-attaching pair relies on: the link holds
  // a segment from being turned round after 19 m blind (a corridor seen
  // from its other end: 180 degrees beyond 3 sigma), while a heading drift
  // of 1.5 degrees per metre, as the held-out proxies have, stays within
  // 2 sigma up to 60 m blind.
  EXPECT_GT(M_PI / s.rotation, 3.0);
  for (double path : {2.0, 10.0, 20.0, 40.0, 60.0}) {
    EXPECT_LT(1.5 * M_PI / 180.0 * path / OdometryLinkSigmas(c, path, path, true).rotation, 2.0) << path << " m";
  }
  // Odometry's path counts, not the chord between its ends (a U-turn in
  // the dark leaves the heading as unsure as the drive).
  EXPECT_DOUBLE_EQ(OdometryLinkSigmas(c, 2.0, 19.0, true).rotation, s.rotation);
  EXPECT_DOUBLE_EQ(OdometryLinkSigmas(c, 19.0, 0.0, true).rotation, s.rotation);
}

struct LoopRun {
  double max_error = 0.0;    ///< metres, any scan, against the truth
  double after_gap = 0.0;    ///< the same over the scans after the gap
  SlamStats stats;
};

// Two laps round the ring; on the second the laser is dark for 10 m while
// odometry's heading drifts 2 degrees per metre (20 degrees and about two
// metres off when the laser comes back: beyond local SLAM's recovery search).
LoopRun RunTwoLapsWithBlackout(const SlamConfig& config) {
  const testing::RingPath path;
  const double gap_from = path.length() + 20.0, gap_to = gap_from + 10.0;
  const Drive d = DriveRing(1.6, [&](double s) { return s >= gap_from && s < gap_to; }, 2.0);
  Slam2D slam(config, d.truth.front());
  testing::FeedDrive(
      d, [&](const OdometryReading& o) { slam.AddOdometry(o); }, [&](const LaserScan& scan) { slam.AddScan(scan); });
  slam.Finish();
  const std::vector<TrajectoryPose> poses = slam.Trajectory();
  EXPECT_EQ(poses.size(), d.truth.size());
  LoopRun run;
  const double gap_end_stamp = gap_to / 0.5;
  for (std::size_t i = 0; i < poses.size() && i < d.truth.size(); ++i) {
    const double e = (poses[i].map_from_base.translation() - d.truth[i].translation()).norm();
    run.max_error = std::max(run.max_error, e);
    if (poses[i].stamp > gap_end_stamp) run.after_gap = std::max(run.after_gap, e);
  }
  run.stats = slam.stats();
  return run;
}

TEST(Slam2D, ClosesTheLoopAfterAnOdometryBlackoutWithHeadingDrift) {
  const LoopRun run = RunTwoLapsWithBlackout(SlamConfig());
  std::printf("blackout: max error %.3f m (after the gap %.3f m), breaks %d, loop closures %d, global %d, "
              "rejected pairs %d\n",
              run.max_error, run.after_gap, run.stats.tracking_breaks, run.stats.loop_closures,
              run.stats.global_closures, run.stats.rejected_closures);
  EXPECT_EQ(run.stats.tracking_breaks, 1);
  EXPECT_LT(run.max_error, 0.10);
}

TEST(Slam2D, WithoutTheBreakTheScansAfterTheBlackoutCorruptTheMap) {
  // The engine before tracking breaks: what the test above guards against.
  SlamConfig never_break;
  never_break.break_unmatched_distance = 1000.0;
  const LoopRun run = RunTwoLapsWithBlackout(never_break);
  std::printf("blackout without the break: max error %.3f m (after the gap %.3f m)\n", run.max_error,
              run.after_gap);
  EXPECT_EQ(run.stats.tracking_breaks, 0);
  EXPECT_GT(run.max_error, 0.30);
}

}  // namespace
}  // namespace classmate::slam
