#include "engine/slam/sensor_collator.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace classmate::slam {
namespace {

struct Recorder {
  std::vector<std::pair<int, double>> out;
  SensorCollator<double> Make(double window) {
    return SensorCollator<double>(window, [this](int channel, double&& stamp) { out.emplace_back(channel, stamp); });
  }
};

TEST(SensorCollator, OrdersTwoChannelsThatArriveOutOfOrder) {
  Recorder r;
  auto c = r.Make(1.0);
  const int odom = c.AddChannel("odometry"), scan = c.AddChannel("scan");
  // Scans arrive a little ahead of the odometry that precedes them.
  c.Add(odom, 0.00, 0.00);
  c.Add(scan, 0.05, 0.05);
  c.Add(odom, 0.02, 0.02);
  c.Add(odom, 0.04, 0.04);
  c.Add(odom, 0.06, 0.06);
  c.Add(scan, 0.15, 0.15);
  c.Add(odom, 0.08, 0.08);
  c.Flush();
  std::vector<double> stamps;
  for (const auto& [channel, stamp] : r.out) stamps.push_back(stamp);
  EXPECT_EQ(stamps, (std::vector<double>{0.00, 0.02, 0.04, 0.05, 0.06, 0.08, 0.15}));
  EXPECT_EQ(c.dropped(), 0u);
}

TEST(SensorCollator, HoldsAReadingUntilEveryActiveChannelHasCaughtUp) {
  Recorder r;
  auto c = r.Make(1.0);
  const int odom = c.AddChannel("odometry"), scan = c.AddChannel("scan");
  c.Add(odom, 0.0, 0.0);
  EXPECT_EQ(r.out.size(), 1u);  // the scan channel has never delivered: it holds nothing back
  c.Add(scan, 0.10, 0.10);
  EXPECT_EQ(r.out.size(), 1u) << "odometry up to 0.10 may still come";
  c.Add(odom, 0.12, 0.12);
  ASSERT_EQ(r.out.size(), 2u);
  EXPECT_EQ(r.out.back(), std::make_pair(scan, 0.10));
  EXPECT_EQ(c.queued(), 1u);  // 0.12 waits for the next scan
}

TEST(SensorCollator, ASilentChannelHoldsTheOthersBackForTheWindowOnly) {
  Recorder r;
  auto c = r.Make(0.3);
  const int odom = c.AddChannel("odometry"), scan = c.AddChannel("scan");
  c.Add(odom, 0.0, 0.0);
  c.Add(scan, 0.1, 0.1);  // odometry stops here
  c.Add(scan, 0.2, 0.2);
  c.Add(scan, 0.3, 0.3);
  EXPECT_EQ(r.out.size(), 1u);
  c.Add(scan, 0.45, 0.45);  // 0.35 s past the first waiting scan
  ASSERT_EQ(r.out.size(), 2u);
  EXPECT_EQ(r.out.back().second, 0.1);
}

TEST(SensorCollator, DropsWhatComesAfterNewerReadingsWereDispatched) {
  Recorder r;
  auto c = r.Make(0.3);
  const int odom = c.AddChannel("odometry"), scan = c.AddChannel("scan");
  c.Add(odom, 1.0, 1.0);
  c.Add(scan, 1.1, 1.1);
  c.Add(odom, 1.2, 1.2);  // dispatches 1.1
  c.Add(scan, 0.5, 0.5);  // far too late: cannot be ordered any more
  c.Flush();
  EXPECT_EQ(c.dropped(), 1u);
  for (std::size_t i = 1; i < r.out.size(); ++i) EXPECT_LE(r.out[i - 1].second, r.out[i].second);
}

TEST(SensorCollator, AnInterpolationChannelIsDispatchedAheadOfTheOrderedOnes) {
  Recorder r;
  auto c = r.Make(1.0);
  const int odom = c.AddChannel("odometry", /*interpolation=*/true), scan = c.AddChannel("scan");
  c.Add(scan, 0.0, 0.0);
  c.Add(odom, 0.0, 0.0);
  c.Add(scan, 0.10, 0.10);
  c.Add(odom, 0.02, 0.02);
  c.Add(odom, 0.12, 0.12);  // the scan at 0.10 is released by odometry past it
  c.Add(odom, 0.11, 0.11);  // older than what the channel delivered: dropped
  const std::vector<std::pair<int, double>> expected = {
      {scan, 0.0}, {odom, 0.0}, {odom, 0.02}, {odom, 0.12}, {scan, 0.10}};
  EXPECT_EQ(r.out, expected);
  EXPECT_EQ(c.dropped(), 1u);
}

TEST(SensorCollator, SortsReadingsWithinAChannel) {
  Recorder r;
  auto c = r.Make(1.0);
  const int scan = c.AddChannel("scan");
  const int odom = c.AddChannel("odometry");
  c.Add(odom, 0.0, 0.0);
  c.Add(scan, 0.3, 0.3);
  c.Add(scan, 0.2, 0.2);
  c.Add(odom, 0.5, 0.5);
  c.Flush();
  ASSERT_EQ(r.out.size(), 4u);
  EXPECT_EQ(r.out[1].second, 0.2);
  EXPECT_EQ(r.out[2].second, 0.3);
}

}  // namespace
}  // namespace classmate::slam
