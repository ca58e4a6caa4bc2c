// The online engine: the console's path through threads, collator and
// snapshots must end where the batch engine without refinement ends, and
// what its snapshots show must agree with itself.

#include "engine/slam/online_slam.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <vector>

#include "engine/io/log_replay.h"
#include "engine/slam/map_compositor.h"
#include "engine/slam/slam_2d.h"
#include "tests/slam/synthetic_loop.h"
#include "tests/slam/test_data.h"

namespace classmate::slam {
namespace {

template <typename Engine>
void Feed(const io::LogData& log, double seconds, Engine* engine) {
  const double end = log.scans.front().stamp + seconds;
  io::ReplayInStampOrder(
      log,
      [&](const OdometryReading& o) {
        if (o.stamp > end) return false;
        engine->AddOdometry(o);
        return true;
      },
      [&](const LaserScan& s) {
        if (s.stamp > end) return false;
        engine->AddScan(s, Rigid2());
        return true;
      });
}

TEST(OnlineSlam, EndsExactlyWhereTheBatchEngineWithoutRefinementEnds) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const io::LogData& log = testing::MitCsail();
  SlamConfig config;
  config.final_refinement_passes = 0;
  Slam2D batch(config);
  Feed(log, 90.0, &batch);
  batch.Finish();

  std::atomic<int> snapshots{0};
  OnlineSlam online(config, [&](const std::shared_ptr<const SlamSnapshot>&) { ++snapshots; });
  Feed(log, 90.0, &online);
  online.FinishTrajectory();

  const auto a = batch.Trajectory(), b = online.Trajectory();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 300u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].stamp, b[i].stamp);
    EXPECT_EQ(a[i].map_from_base.x, b[i].map_from_base.x) << i;
    EXPECT_EQ(a[i].map_from_base.y, b[i].map_from_base.y) << i;
  }
  EXPECT_EQ(batch.stats().loop_closures, online.LatestSnapshot()->stats.loop_closures);
  EXPECT_GE(snapshots.load(), static_cast<int>(a.size())) << "one snapshot per scan at least";
}

TEST(OnlineSlam, SnapshotsShowTheScanOnTheMappedWalls) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const io::LogData& log = testing::MitCsail();
  std::mutex mutex;
  std::uint64_t last_sequence = 0;
  bool ordered = true;
  OnlineSlam online(SlamConfig{}, [&](const std::shared_ptr<const SlamSnapshot>& s) {
    std::lock_guard<std::mutex> lock(mutex);
    ordered = ordered && s->sequence > last_sequence;
    last_sequence = s->sequence;
  });
  Feed(log, 60.0, &online);
  online.FinishTrajectory();
  EXPECT_TRUE(ordered);
  const std::shared_ptr<const SlamSnapshot> s = online.LatestSnapshot();
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->global);
  EXPECT_GT(s->global->nodes.size(), 100u);
  EXPECT_TRUE(s->recent_nodes.empty()) << "after a flush every node is in the graph";
  ASSERT_FALSE(s->submaps.empty());
  ASSERT_GT(s->scan_in_map.size(), 100u);
  // The scan, placed at the snapshot's pose, falls on occupied cells of the
  // map composed from the snapshot's submaps.
  const OccupancyGrid map = ComposeSubmaps(s->submaps, 0.05);
  int on_wall = 0;
  for (const Eigen::Vector2d& p : s->scan_in_map) {
    const Eigen::Array2i c = map.limits.CellOf(p);
    bool hit = false;
    for (int dx = -1; dx <= 1 && !hit; ++dx) {
      for (int dy = -1; dy <= 1 && !hit; ++dy) hit = map.at(c + Eigen::Array2i(dx, dy)) >= 65;
    }
    on_wall += hit ? 1 : 0;
  }
  const double fraction = static_cast<double>(on_wall) / static_cast<double>(s->scan_in_map.size());
  std::printf("scan points on mapped walls: %.3f of %zu\n", fraction, s->scan_in_map.size());
  EXPECT_GT(fraction, 0.9);
  // And the robot sits where its laser does (identity mounting here).
  EXPECT_EQ(s->map_from_laser.x, s->map_from_base.x);
  // The map worker has composed a map by now.
  EXPECT_TRUE(s->map != nullptr);
}

// Round and round one ring corridor: submaps newer ones cover are trimmed,
// and the nodes only they held leave the graph for good; the trajectory
// still has every scan where the robot was, and no node id is reused.
TEST(OnlineSlam, RevisitsTrimTheGraphAndKeepTheWholeTrajectory) {
  const testing::Drive d = testing::DriveRing(5.0, [](double) { return false; }, 0.0);
  SlamConfig config;
  config.scans_per_submap = 30;  // small submaps, so that five laps cover them often
  config.trim_fresh_submaps = 2;
  OnlineSlamOptions options;
  options.map_from_base_at_start = d.truth.front();  // the map frame is the ring's
  OnlineSlam online(config, nullptr, options);
  testing::FeedDrive(
      d, [&](const OdometryReading& o) { online.AddOdometry(o); },
      [&](const LaserScan& scan) { online.AddScan(scan, Rigid2()); });
  online.FinishTrajectory();
  const std::shared_ptr<const SlamSnapshot> s = online.LatestSnapshot();
  ASSERT_TRUE(s && s->global && s->global->trimmed_nodes);
  const GlobalState& g = *s->global;
  std::printf("nodes: %zu in the graph, %zu trimmed; %d submaps trimmed\n", g.nodes.size(),
              g.trimmed_nodes->size(), g.stats.trimmed_submaps);
  EXPECT_GT(g.stats.trimmed_submaps, 5);
  EXPECT_GT(g.trimmed_nodes->size(), g.nodes.size() / 4) << "revisited places hold fewer nodes";
  EXPECT_EQ(static_cast<int>(g.nodes.size()), g.stats.nodes);
  // Each node is either in the graph or trimmed, never both, and ids are
  // those local SLAM gave (0 .. newest, no gap but none reused).
  std::vector<int> ids;
  for (const NodePose& n : g.nodes) ids.push_back(n.id);
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  for (const NodePose& n : *g.trimmed_nodes) ids.push_back(n.id);
  std::sort(ids.begin(), ids.end());
  ASSERT_FALSE(ids.empty());
  EXPECT_TRUE(std::adjacent_find(ids.begin(), ids.end()) == ids.end()) << "a node both kept and trimmed";
  EXPECT_EQ(ids.front(), 0);
  EXPECT_EQ(ids.back(), static_cast<int>(ids.size()) - 1);
  EXPECT_EQ(ids.back(), g.last_node);
  // A saved map holds the graph's nodes, not the trimmed ones.
  EXPECT_EQ(online.ExportMap().nodes.size(), g.nodes.size());
  // The trajectory: one pose per scan, on the truth.
  const std::vector<TrajectoryPose> trajectory = online.Trajectory();
  ASSERT_EQ(trajectory.size(), d.scans.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    worst = std::max(worst, (trajectory[i].map_from_base.translation() - d.truth[i].translation()).norm());
  }
  EXPECT_LT(worst, 0.1);
}

TEST(OnlineSlam, StopsCleanlyWithWorkStillQueued) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const io::LogData& log = testing::MitCsail();
  {
    OnlineSlam online(SlamConfig{}, nullptr);
    Feed(log, 120.0, &online);
  }  // destroyed at once: the threads stop, queued readings are dropped
  SUCCEED();
}

}  // namespace
}  // namespace classmate::slam
