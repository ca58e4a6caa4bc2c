// Maps a slice of a real log and checks the benchmark's relation error on it.

#include <gtest/gtest.h>

#include "engine/io/relations.h"
#include "engine/slam/slam_2d.h"
#include "tests/slam/test_data.h"

namespace classmate::slam {
namespace {

std::vector<io::StampedPose> RunSlice(const io::LogData& log, double seconds) {
  Slam2D slam;
  std::size_t o = 0;
  const double end = log.scans.front().stamp + seconds;
  for (const LaserScan& scan : log.scans) {
    if (scan.stamp > end) break;
    while (o < log.odometry.size() && log.odometry[o].stamp < scan.stamp) slam.AddOdometry(log.odometry[o++]);
    if (o < log.odometry.size()) slam.AddOdometry(log.odometry[o++]);
    slam.AddScan(scan);
  }
  slam.Finish();
  std::vector<io::StampedPose> out;
  for (const TrajectoryPose& p : slam.Trajectory()) out.push_back({p.stamp, p.global_from_base});
  const OccupancyMap map = slam.BuildMap();
  EXPECT_GT(map.width, 100);
  return out;
}

TEST(Slam2D, MapsASliceOfMitCsailWithinTheBenchmarkError) {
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

TEST(Slam2D, BagAndCarmenCopiesOfARecordingGiveTheSameTrajectory) {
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
  EXPECT_EQ(slam.BuildMap().width, 0);
}

}  // namespace
}  // namespace classmate::slam
