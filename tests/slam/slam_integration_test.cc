// Maps a slice of a real log and checks the benchmark's relation error on it.

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/io/log_replay.h"
#include "engine/io/relations.h"
#include "engine/slam/slam_2d.h"
#include "tests/slam/test_data.h"

namespace classmate::slam {
namespace {

std::vector<io::StampedPose> RunSlice(const io::LogData& log, double seconds) {
  Slam2D slam;
  const double end = log.scans.front().stamp + seconds;
  io::ReplayInStampOrder(
      log, [&](const OdometryReading& o) { return slam.AddOdometry(o), true; },
      [&](const LaserScan& scan) {
        if (scan.stamp > end) return false;
        slam.AddScan(scan);
        return true;
      });
  slam.Finish();
  std::vector<io::StampedPose> out;
  for (const TrajectoryPose& p : slam.Trajectory()) out.push_back({p.stamp, p.map_from_base});
  const OccupancyGrid map = slam.BuildMap();
  EXPECT_GT(map.limits.width, 100);
  return out;
}

TEST(Slam2D, MapsASliceOfMitCsailWithinTheBenchmarkError) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.relations");
  const io::LogData& log = testing::MitCsail();
  const auto trajectory = RunSlice(log, 150.0);
  ASSERT_GT(trajectory.size(), 500u);
  // One pose per scan, at the scan's own stamp.
  for (std::size_t i = 0; i < trajectory.size(); ++i) EXPECT_EQ(trajectory[i].stamp, log.scans[i].stamp);
  std::vector<io::Relation> inside;
  for (const io::Relation& r : io::ReadRelations(testing::DataPath("mit-csail.relations"))) {
    if (r.stamp1 <= trajectory.back().stamp && r.stamp2 <= trajectory.back().stamp) inside.push_back(r);
  }
  ASSERT_GT(inside.size(), 100u);
  const io::RelationError e = io::EvaluateRelations(trajectory, inside);
  EXPECT_EQ(e.matched, static_cast<int>(inside.size()));
  EXPECT_LT(e.trans_mean_m, 0.06);
  EXPECT_LT(e.rot_mean_deg, 0.6);

}

// Relations whose both stamps fall inside the trajectory.
std::vector<io::Relation> RelationsInside(const std::string& file,
                                          const std::vector<io::StampedPose>& trajectory) {
  std::vector<io::Relation> inside;
  for (const io::Relation& r : io::ReadRelations(testing::DataPath(file))) {
    if (r.stamp1 <= trajectory.back().stamp && r.stamp2 <= trajectory.back().stamp) inside.push_back(r);
  }
  return inside;
}

// The raw odometry pose at each scan's stamp (the latest reading not after it).
std::vector<io::StampedPose> OdometryAtScans(const io::LogData& log, double end) {
  std::vector<io::StampedPose> out;
  std::size_t o = 0;
  for (const LaserScan& scan : log.scans) {
    if (scan.stamp > end) break;
    while (o + 1 < log.odometry.size() && log.odometry[o + 1].stamp <= scan.stamp) ++o;
    out.push_back({scan.stamp, log.odometry[o].odom_from_base});
  }
  return out;
}

TEST(Slam2D, MapsTheFirstFifteenMinutesOfIntelFarBetterThanOdometry) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/intel.clf.gz");
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/intel.relations");
  static const io::LogData log = io::ReadLog(testing::DataPath("intel.clf.gz"));
  const double seconds = 900.0;
  const auto slam = RunSlice(log, seconds);
  const auto odometry = OdometryAtScans(log, log.scans.front().stamp + seconds);
  ASSERT_EQ(slam.size(), odometry.size());
  const auto inside = RelationsInside("intel.relations", slam);
  ASSERT_GT(inside.size(), 100u);
  const io::RelationError e_slam = io::EvaluateRelations(slam, inside);
  const io::RelationError e_odom = io::EvaluateRelations(odometry, inside);
  std::printf("intel first %.0f s: SLAM %.4f m %.3f deg, odometry %.4f m %.3f deg, %d relations\n",
              seconds, e_slam.trans_mean_m, e_slam.rot_mean_deg, e_odom.trans_mean_m,
              e_odom.rot_mean_deg, e_slam.matched);
  EXPECT_EQ(e_slam.matched, static_cast<int>(inside.size()));
  // Measured: SLAM 0.0170 m / 0.22 deg against odometry 3.7 m / 43 deg on 898
  // relations (0.021 m before the final refinement used the density grid).
  EXPECT_LT(e_slam.trans_mean_m, 0.020);
  EXPECT_LT(e_slam.rot_mean_deg, 0.4);
  EXPECT_LT(e_slam.trans_mean_m, 0.05 * e_odom.trans_mean_m);
  EXPECT_LT(e_slam.rot_mean_deg, 0.05 * e_odom.rot_mean_deg);
}

TEST(Slam2D, BagAndCarmenCopiesOfARecordingGiveTheSameTrajectory) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.bag");
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const io::LogData bag = io::ReadLog(testing::DataPath("mit-csail.bag"));
  const auto from_bag = RunSlice(bag, 40.0);
  const auto from_clf = RunSlice(testing::MitCsail(), 40.0);
  ASSERT_EQ(from_bag.size(), from_clf.size());
  for (std::size_t i = 0; i < from_bag.size(); ++i) {
    EXPECT_EQ(from_bag[i].stamp, from_clf[i].stamp);
    EXPECT_EQ(from_bag[i].pose.x, from_clf[i].pose.x);
    EXPECT_EQ(from_bag[i].pose.y, from_clf[i].pose.y);
    EXPECT_EQ(from_bag[i].pose.theta, from_clf[i].pose.theta);
  }
}

TEST(Slam2D, ScansWithoutReturnsOrOdometryDoNotCrash) {
  Slam2D slam;
  LaserScan empty;
  empty.stamp = 1.0;
  empty.range_max = 10.0f;
  empty.angle_increment = 0.1f;
  empty.ranges.assign(30, LaserScan::kNoReturn);
  slam.AddScan(empty);
  empty.stamp = 2.0;
  empty.ranges.assign(30, std::numeric_limits<float>::quiet_NaN());
  slam.AddScan(empty);
  slam.Finish();
  EXPECT_EQ(slam.Trajectory().size(), 2u);
  EXPECT_TRUE(slam.BuildMap().empty());
}

}  // namespace
}  // namespace classmate::slam
