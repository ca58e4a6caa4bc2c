#include "net/console_messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace classmate::net {
namespace {

TEST(ConsoleMessages, AMemberOfANewerConsoleIsFoundByItsFieldNumber) {
  // Field 99, length-delimited, an empty message: tag (99 << 3 | 2) = 794 = 0x9a 0x06.
  v1::ConsoleMessage m;
  ASSERT_TRUE(m.ParseFromString(std::string("\x9a\x06\x00", 3)));
  EXPECT_EQ(m.msg_case(), v1::ConsoleMessage::MSG_NOT_SET);
  EXPECT_EQ(UnknownMember(m), 99);
  v1::ConsoleMessage empty;
  ASSERT_TRUE(empty.ParseFromString(""));
  EXPECT_EQ(UnknownMember(empty), 0);
}

TEST(ConsoleMessages, SettingOnlyTheRgbdRateLeavesTheStreamsOn) {
  v1::SensorConfig state = DefaultSensorConfig();
  v1::SensorConfig update;
  update.set_max_rgbd_rate_hz(5.0f);
  ASSERT_EQ(ApplySensorConfig(update, &state), "");
  EXPECT_TRUE(state.odometry());
  EXPECT_TRUE(state.scans());
  EXPECT_TRUE(state.rgbd());
  EXPECT_FLOAT_EQ(state.max_rgbd_rate_hz(), 5.0f);
  EXPECT_FLOAT_EQ(state.max_scan_rate_hz(), 0.0f);
}

TEST(ConsoleMessages, AnExplicitFalseTurnsAStreamOffAndTheRestStays) {
  v1::SensorConfig state = DefaultSensorConfig();
  v1::SensorConfig off;
  off.set_rgbd(false);
  // On the wire: field 3 present with value 0 (proto3 `optional` keeps presence).
  v1::SensorConfig parsed;
  ASSERT_TRUE(parsed.ParseFromString(off.SerializeAsString()));
  ASSERT_TRUE(parsed.has_rgbd());
  ASSERT_EQ(ApplySensorConfig(parsed, &state), "");
  EXPECT_FALSE(state.rgbd());
  EXPECT_TRUE(state.odometry());
  EXPECT_TRUE(state.scans());
  v1::SensorConfig on_again;
  on_again.set_max_scan_rate_hz(2.0f);
  ASSERT_EQ(ApplySensorConfig(on_again, &state), "");
  EXPECT_FALSE(state.rgbd());  // still off: unset means unchanged
}

TEST(ConsoleMessages, ABadRateChangesNothingAndSaysWhy) {
  v1::SensorConfig state = DefaultSensorConfig();
  v1::SensorConfig update;
  update.set_scans(false);
  update.set_max_rgbd_rate_hz(std::numeric_limits<float>::quiet_NaN());
  EXPECT_NE(ApplySensorConfig(update, &state).find("max_rgbd_rate_hz"), std::string::npos);
  update.set_max_rgbd_rate_hz(1.0f);
  update.set_max_scan_rate_hz(-1.0f);
  EXPECT_NE(ApplySensorConfig(update, &state).find("max_scan_rate_hz"), std::string::npos);
  EXPECT_TRUE(state.scans());  // nothing changed
  EXPECT_FLOAT_EQ(state.max_rgbd_rate_hz(), 0.0f);
}

TEST(ConsoleMessages, TheDefaultSetsAllFiveFieldsSoThatAnOlderRobotReadsItAlike) {
  const v1::SensorConfig c = DefaultSensorConfig();
  EXPECT_TRUE(c.has_odometry() && c.has_scans() && c.has_rgbd() && c.has_max_rgbd_rate_hz() &&
              c.has_max_scan_rate_hz());
}

}  // namespace
}  // namespace classmate::net
