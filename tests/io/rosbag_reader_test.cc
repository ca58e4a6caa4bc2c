#include "engine/io/rosbag_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/io/carmen_reader.h"
#include "engine/io/log_data.h"

#include "tests/io/test_files.h"
#include "tests/shared_data.h"

namespace classmate::io {
namespace {

using testing::ReadBytes;
using testing::TempPath;
std::string DataPath(const std::string& name) {
  return classmate::testing::SharedDataPath("slam2d/" + name);
}

LogData SmallLog() {
  LogData d;
  for (int i = 0; i < 5; ++i) {
    LaserScan s;
    s.stamp = 1134864629.895182 + 0.2 * i;
    s.angle_min = -1.5f;
    s.angle_increment = 0.75f;
    s.angle_max = 1.5f;
    s.range_max = 80.0f;
    s.ranges = {1.0f + 0.1f * static_cast<float>(i), 2.0f, LaserScan::kNoReturn, 3.5f, 4.0f};
    d.scans.push_back(s);
    OdometryReading o;
    o.stamp = s.stamp - 0.01;
    o.odom_from_base = Rigid2(0.1 * i, -0.05 * i, 0.3 * i - 0.5);
    o.linear_velocity = 0.5;
    o.angular_velocity = -0.1;
    d.odometry.push_back(o);
  }
  return d;
}

TEST(RosbagReader, WriteThenReadRoundTrips) {
  const LogData a = SmallLog();
  const std::string path = TempPath("roundtrip.bag");
  WriteRosBag(a, path);
  const LogData b = ReadLog(path);  // detected as a bag by its magic line
  ASSERT_EQ(b.scans.size(), a.scans.size());
  ASSERT_EQ(b.odometry.size(), a.odometry.size());
  EXPECT_TRUE(b.warnings.empty());
  for (std::size_t i = 0; i < a.scans.size(); ++i) {
    EXPECT_NEAR(b.scans[i].stamp, a.scans[i].stamp, 1e-6);
    EXPECT_EQ(b.scans[i].ranges.size(), a.scans[i].ranges.size());
    EXPECT_FLOAT_EQ(b.scans[i].ranges[0], a.scans[i].ranges[0]);
    EXPECT_TRUE(std::isinf(b.scans[i].ranges[2]));
    EXPECT_FLOAT_EQ(b.scans[i].angle_increment, a.scans[i].angle_increment);
    EXPECT_NEAR(b.odometry[i].odom_from_base.x, a.odometry[i].odom_from_base.x, 1e-12);
    EXPECT_NEAR(b.odometry[i].odom_from_base.theta, a.odometry[i].odom_from_base.theta, 1e-12);
    EXPECT_NEAR(b.odometry[i].angular_velocity, -0.1, 1e-12);
  }
}

TEST(RosbagReader, LaserMountComesFromTfStatic) {
  LogData a = SmallLog();
  a.base_from_laser = Rigid2(0.15, -0.02, 0.3);
  const std::string path = TempPath("mounted.bag");
  WriteRosBag(a, path);
  const LogData b = ReadRosBag(path);
  EXPECT_NEAR(b.base_from_laser.x, 0.15, 1e-12);
  EXPECT_NEAR(b.base_from_laser.y, -0.02, 1e-12);
  EXPECT_NEAR(b.base_from_laser.theta, 0.3, 1e-12);
  EXPECT_TRUE(b.ground_truth.empty());
  // The Freiburg bags mount the laser at base_link's origin.
  const LogData intel = ReadLog(DataPath("intel.bag"));
  EXPECT_EQ(intel.base_from_laser.x, 0.0);
  EXPECT_EQ(intel.base_from_laser.theta, 0.0);
}

TEST(RosbagReader, DamagedBagIsReportedNotCrashed) {
  const std::string path = TempPath("damaged.bag");
  WriteRosBag(SmallLog(), path);
  const std::string bytes = ReadBytes(path);
  const std::string cut = TempPath("damaged_cut.bag");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 300);
  const LogData d = ReadRosBag(cut);  // scans before the cut survive
  EXPECT_FALSE(d.warnings.empty());
  EXPECT_LT(d.odometry.size(), 5u);
  ReadOptions strict;
  strict.strict = true;
  EXPECT_THROW(ReadRosBag(cut, strict), LogReadError);

  const std::string junk = TempPath("junk.bag");
  std::ofstream(junk, std::ios::binary) << "#ROSBAG V2.0\n\xff\xff\xff\x7f garbage";
  EXPECT_THROW(ReadRosBag(junk), LogReadError);  // nothing readable: no scans
  const std::string not_bag = TempPath("not_a.bag");
  std::ofstream(not_bag) << "hello\n";
  EXPECT_THROW(ReadRosBag(not_bag), LogReadError);
}

// The two recordings of the Freiburg logs hold the same data.
TEST(RosbagReader, RealBagMatchesTheCarmenLog) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.bag");
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const LogData bag = ReadLog(DataPath("mit-csail.bag"));
  const LogData clf = ReadLog(DataPath("mit-csail.clf.gz"));
  ASSERT_EQ(bag.scans.size(), clf.scans.size());
  ASSERT_EQ(bag.odometry.size(), clf.odometry.size());
  for (std::size_t i = 0; i < bag.scans.size(); i += 37) {
    // After canonicalisation the two copies agree exactly.
    EXPECT_EQ(bag.scans[i].stamp, clf.scans[i].stamp);
    EXPECT_EQ(bag.scans[i].angle_min, clf.scans[i].angle_min);
    EXPECT_EQ(bag.scans[i].angle_increment, clf.scans[i].angle_increment);
    ASSERT_EQ(bag.scans[i].ranges.size(), clf.scans[i].ranges.size());
    for (std::size_t k = 0; k < bag.scans[i].ranges.size(); ++k) {
      EXPECT_EQ(bag.scans[i].IsValid(k), clf.scans[i].IsValid(k)) << i << " " << k;
      if (bag.scans[i].IsValid(k)) {
        EXPECT_EQ(bag.scans[i].ranges[k], clf.scans[i].ranges[k]);
      }
    }
    EXPECT_EQ(bag.odometry[i].stamp, clf.odometry[i].stamp);
    EXPECT_EQ(bag.odometry[i].odom_from_base.x, clf.odometry[i].odom_from_base.x);
    EXPECT_EQ(bag.odometry[i].odom_from_base.theta, clf.odometry[i].odom_from_base.theta);
  }
}

}  // namespace
}  // namespace classmate::io
