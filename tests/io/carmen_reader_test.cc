#include "engine/io/carmen_reader.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/io/log_data.h"

#include "tests/io/test_files.h"

namespace classmate::io {
namespace {

const char kGoodLog[] =
    "# laser: angle_min -1.570796 angle_max 1.570796 angle_increment 1.570796 range_max 80.00\n"
    "ODOM 0.000000 0.000000 0.000000 0.100000 0.000000 0 100.000000 host 100.000000\n"
    "FLASER 3 1.000 2.500 81.910 0 0 0 0 0 0 100.050000 host 100.050000\n"
    "ODOM 0.010000 0.000000 0.001000 0.100000 0.010000 0 100.100000 host 100.100000\n"
    "PARAM robot_width 0.5\n"
    "FLASER 3 1.000 2.400 3.000 0 0 0 0 0 0 100.150000 host 100.150000\n";

using testing::ReadBytes;
using testing::TempPath;

TEST(CarmenReader, ParsesOdometryAndLaser) {
  std::istringstream in(kGoodLog);
  const LogData d = ParseCarmenLog(in, "good");
  ASSERT_EQ(d.scans.size(), 2u);
  ASSERT_EQ(d.odometry.size(), 2u);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_DOUBLE_EQ(d.scans[0].stamp, 100.05);
  EXPECT_NEAR(d.scans[0].angle_min, -M_PI / 2, 1e-6);
  EXPECT_FLOAT_EQ(d.scans[0].ranges[1], 2.5f);
  EXPECT_TRUE(std::isinf(d.scans[0].ranges[2]));  // beyond range_max: no return
  EXPECT_FALSE(d.scans[0].IsValid(2));
  EXPECT_NEAR(d.odometry[1].odom_from_base.theta, 0.001, 1e-12);
  EXPECT_NEAR(d.odometry[1].angular_velocity, 0.01, 1e-12);
}

TEST(CarmenReader, SaysNothingOfTheLaserMountOrGroundTruth) {
  std::istringstream in(kGoodLog);
  const LogData d = ParseCarmenLog(in, "good");
  EXPECT_EQ(d.base_from_laser.x, 0.0);
  EXPECT_EQ(d.base_from_laser.y, 0.0);
  EXPECT_EQ(d.base_from_laser.theta, 0.0);
  EXPECT_TRUE(d.ground_truth.empty());
  EXPECT_TRUE(d.world_file.empty());
}

TEST(CarmenReader, GarbledAndTruncatedLinesAreReportedWithLineNumbersAndSkipped) {
  std::string log = kGoodLog;
  log += "FLASER 3 1.0 2.0\n";                                           // line 7: truncated
  log += "ODOM 0.0 0.0 abc 0 0 0 101.0 host 101.0\n";                    // line 8: garbled
  log += "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 101.5 host 101.5\n";          // line 9: fine
  log += "FLASER x 1.0\n";                                               // line 10: garbled count
  std::istringstream in(log);
  const LogData d = ParseCarmenLog(in, "bad.log");
  EXPECT_EQ(d.scans.size(), 3u);
  EXPECT_EQ(d.odometry.size(), 2u);
  ASSERT_EQ(d.warnings.size(), 3u);
  EXPECT_NE(d.warnings[0].find("bad.log:7:"), std::string::npos) << d.warnings[0];
  EXPECT_NE(d.warnings[0].find("truncated"), std::string::npos);
  EXPECT_NE(d.warnings[1].find("bad.log:8:"), std::string::npos) << d.warnings[1];
  EXPECT_NE(d.warnings[2].find("bad.log:10:"), std::string::npos) << d.warnings[2];
}

TEST(CarmenReader, StrictModeStopsAtTheFirstBadLine) {
  std::string log = kGoodLog;
  log += "FLASER 3 1.0 2.0\n";
  std::istringstream in(log);
  ReadOptions strict;
  strict.strict = true;
  try {
    ParseCarmenLog(in, "bad.log", strict);
    FAIL() << "expected LogReadError";
  } catch (const LogReadError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.log:7:"), std::string::npos) << e.what();
  }
}

TEST(CarmenReader, EmptyAndMissingLogsGiveClearErrors) {
  const std::string empty = TempPath("empty.log");
  std::ofstream(empty).close();
  EXPECT_THROW(ReadLog(empty), LogReadError);
  EXPECT_THROW(ReadLog(TempPath("does_not_exist.clf")), LogReadError);
  std::istringstream only_odom("ODOM 0 0 0 0 0 0 1.0 host 1.0\n");
  try {
    ParseCarmenLog(only_odom, "odom_only");
    FAIL();
  } catch (const LogReadError& e) {
    EXPECT_NE(std::string(e.what()).find("no laser scans"), std::string::npos);
  }
}

TEST(CarmenReader, ReadsGzipAndReportsATruncatedStream) {
  const std::string path = TempPath("test_log.clf.gz");
  std::string text = kGoodLog;
  for (int i = 0; i < 2000; ++i) {
    text += "FLASER 3 1.000 2.400 3.000 0 0 0 0 0 0 " + std::to_string(200 + i) + ".000000 host 0\n";
  }
  gzFile f = gzopen(path.c_str(), "wb");
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  const LogData whole = ReadLog(path);
  EXPECT_EQ(whole.scans.size(), 2002u);
  EXPECT_TRUE(whole.warnings.empty());

  // Cut the compressed file in half: the reader keeps what it could read.
  const std::string bytes = ReadBytes(path);
  const std::string cut = TempPath("test_log_cut.clf.gz");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const LogData part = ReadLog(cut);
  EXPECT_GT(part.scans.size(), 2u);
  EXPECT_LT(part.scans.size(), 2002u);
  EXPECT_FALSE(part.warnings.empty());
  ReadOptions strict;
  strict.strict = true;
  EXPECT_THROW(ReadLog(cut, strict), LogReadError);
}

TEST(CarmenReader, WriteThenReadRoundTrips) {
  std::istringstream in(kGoodLog);
  const LogData a = ParseCarmenLog(in, "good");
  std::ostringstream out;
  WriteCarmenLog(a, out);
  std::istringstream again(out.str());
  const LogData b = ParseCarmenLog(again, "again");
  ASSERT_EQ(b.scans.size(), a.scans.size());
  ASSERT_EQ(b.odometry.size(), a.odometry.size());
  for (std::size_t i = 0; i < a.scans.size(); ++i) {
    EXPECT_DOUBLE_EQ(b.scans[i].stamp, a.scans[i].stamp);
    ASSERT_EQ(b.scans[i].ranges.size(), a.scans[i].ranges.size());
    for (std::size_t k = 0; k < a.scans[i].ranges.size(); ++k) {
      EXPECT_EQ(std::isinf(a.scans[i].ranges[k]), std::isinf(b.scans[i].ranges[k]));
      if (std::isfinite(a.scans[i].ranges[k])) {
        EXPECT_FLOAT_EQ(b.scans[i].ranges[k], a.scans[i].ranges[k]);
      }
    }
  }
  for (std::size_t i = 0; i < a.odometry.size(); ++i) {
    EXPECT_NEAR(b.odometry[i].odom_from_base.x, a.odometry[i].odom_from_base.x, 1e-6);
    EXPECT_NEAR(b.odometry[i].odom_from_base.theta, a.odometry[i].odom_from_base.theta, 1e-6);
  }
}

}  // namespace
}  // namespace classmate::io
