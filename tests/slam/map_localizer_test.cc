// Localization on a frozen map: tracking from a known pose, global
// localization from an unknown one, and recovery from a kidnapping, on a
// real log mapped first by the batch engine (its trajectory is the
// reference).

#include "engine/slam/map_localizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/io/log_replay.h"
#include "engine/slam/slam_2d.h"
#include "tests/slam/test_data.h"

namespace classmate::slam {
namespace {

struct Reference {
  std::shared_ptr<const OccupancyGrid> map;
  std::map<double, Rigid2> poses;  // map_from_base at each scan
};

// The first two minutes of mit-csail, mapped in batch.
const Reference& MitCsailReference() {
  static const Reference reference = [] {
    Reference r;
    Slam2D slam;
    const io::LogData& log = testing::MitCsail();
    const double end = log.scans.front().stamp + 120.0;
    io::ReplayInStampOrder(
        log,
        [&](const OdometryReading& o) {
          slam.AddOdometry(o);
          return o.stamp <= end;
        },
        [&](const LaserScan& s) {
          if (s.stamp > end) return false;
          slam.AddScan(s);
          return true;
        });
    slam.Finish();
    r.map = std::make_shared<const OccupancyGrid>(slam.BuildMap());
    for (const TrajectoryPose& p : slam.Trajectory()) r.poses[p.stamp] = p.map_from_base;
    return r;
  }();
  return reference;
}

// Feeds the log between `from` and `to` seconds after its start; odometry
// is shifted by `odom_offset` (a kidnapped robot's odometry does not jump).
// The engine catches up after every second of data, as it does when the
// data streams in real time.
void Feed(MapLocalizer* localizer, double from, double to, const Rigid2& odom_offset = Rigid2()) {
  const io::LogData& log = testing::MitCsail();
  const double t0 = log.scans.front().stamp;
  double next_flush = t0 + from + 1.0;
  io::ReplayInStampOrder(
      log,
      [&](const OdometryReading& o) {
        if (o.stamp >= t0 + from && o.stamp <= t0 + to + 0.5) {
          OdometryReading shifted = o;
          shifted.odom_from_base = odom_offset * o.odom_from_base;
          localizer->AddOdometry(shifted);
        }
        return o.stamp <= t0 + to + 0.5;
      },
      [&](const LaserScan& s) {
        if (s.stamp >= t0 + from && s.stamp <= t0 + to) localizer->AddScan(s, Rigid2());
        if (s.stamp >= next_flush) {
          localizer->Flush();
          next_flush = s.stamp + 1.0;
        }
        return s.stamp <= t0 + to;
      });
  localizer->Flush();
}

double ErrorNow(const MapLocalizer& localizer) {
  const auto s = localizer.LatestSnapshot();
  const auto it = MitCsailReference().poses.find(s->stamp);
  if (it == MitCsailReference().poses.end()) return 1e9;
  return (s->map_from_base.translation() - it->second.translation()).norm();
}

TEST(MapLocalizer, TracksTheRobotFromAKnownPose) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const Reference& ref = MitCsailReference();
  const double t0 = testing::MitCsail().scans.front().stamp;
  const auto start = ref.poses.lower_bound(t0 + 30.0);
  LocalizerOptions options;
  options.initial_map_from_base = start->second;
  double worst = 0.0;
  int tracked = 0, snapshots = 0;
  MapLocalizer localizer(SlamConfig{}, ref.map,
                         [&](const std::shared_ptr<const SlamSnapshot>& s) {
                           ++snapshots;
                           const auto it = ref.poses.find(s->stamp);
                           if (it == ref.poses.end() || s->tracking != TrackingState::kTracking) return;
                           ++tracked;
                           worst = std::max(worst, (s->map_from_base.translation() - it->second.translation()).norm());
                         },
                         options);
  Feed(&localizer, 30.0, 120.0);
  const auto last = localizer.LatestSnapshot();
  EXPECT_EQ(last->mode, SlamMode::kLocalization);
  EXPECT_EQ(last->tracking, TrackingState::kTracking);
  EXPECT_GT(tracked, snapshots * 9 / 10);
  EXPECT_LT(worst, 0.15);
  EXPECT_LT(ErrorNow(localizer), 0.05);
  EXPECT_EQ(last->map, ref.map) << "the frozen map is what the snapshot shows";
}

TEST(MapLocalizer, LocalizesGloballyWithoutAnInitialPose) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  MapLocalizer localizer(SlamConfig{}, MitCsailReference().map, nullptr);
  Feed(&localizer, 60.0, 90.0);
  const auto last = localizer.LatestSnapshot();
  EXPECT_GE(last->stats.relocalizations, 1);
  EXPECT_EQ(last->tracking, TrackingState::kTracking);
  EXPECT_LT(ErrorNow(localizer), 0.10);
}

TEST(MapLocalizer, RecoversFromAKidnapping) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const Reference& ref = MitCsailReference();
  const double t0 = testing::MitCsail().scans.front().stamp;
  LocalizerOptions options;
  options.initial_map_from_base = ref.poses.lower_bound(t0 + 20.0)->second;
  MapLocalizer localizer(SlamConfig{}, ref.map, nullptr, options);
  Feed(&localizer, 20.0, 40.0);
  ASSERT_EQ(localizer.LatestSnapshot()->tracking, TrackingState::kTracking);
  // Carried off to where the log is 50 s later; its odometry says it stood still.
  const io::LogData& log = testing::MitCsail();
  auto odom_at = [&](double t) {
    for (const OdometryReading& o : log.odometry) {
      if (o.stamp >= t0 + t) return o.odom_from_base;
    }
    return log.odometry.back().odom_from_base;
  };
  const Rigid2 offset = odom_at(40.0) * odom_at(90.0).inverse();
  Feed(&localizer, 90.0, 115.0, offset);
  const auto last = localizer.LatestSnapshot();
  EXPECT_GE(last->stats.relocalizations, 1);
  EXPECT_EQ(last->tracking, TrackingState::kTracking);
  EXPECT_LT(ErrorNow(localizer), 0.10);
}

TEST(MapLocalizer, AnEmptyMapIsRefused) {
  EXPECT_THROW(MapLocalizer(SlamConfig{}, std::make_shared<const OccupancyGrid>(), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace classmate::slam
