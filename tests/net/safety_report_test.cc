// What the robot reports of its safety layer (docs/protocol.md §7, §8):
// the SafetyProfile after AuthOk, and in RobotStatus the commanded velocity,
// why the robot stops, its corridor, and the stamps that make the watchdog
// bound checkable from outside.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <thread>

#include "net/robot_host.h"
#include "raw_console.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

using namespace std::chrono_literals;

/// The first message matching `pred` within `seconds` (a robot streams
/// odometry at 50 Hz, so RawConsole::ReceiveUntil alone would not time out).
std::optional<v1::RobotMessage> First(RawConsole& raw, double seconds,
                                      const std::function<bool(const v1::RobotMessage&)>& pred) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    auto m = raw.Receive(0.1);
    if (m && pred(*m)) return m;
  }
  return std::nullopt;
}

TEST(SafetyReport, TheProfileAfterAuthOkDescribesTheSafetyLayer) {
  KinematicBackend backend;  // no base description: SafetyConfig's defaults
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  const auto m = First(raw, 3.0, [](const v1::RobotMessage& r) { return r.has_safety_profile(); });
  ASSERT_TRUE(m.has_value());
  const v1::SafetyProfile& p = m->safety_profile();
  const SafetyConfig defaults;
  ASSERT_EQ(p.footprint_size(), 4);
  EXPECT_DOUBLE_EQ(p.footprint(0).x(), 0.18);
  EXPECT_DOUBLE_EQ(p.corridor_half_width(), 0.18 + defaults.corridor_side_margin);
  EXPECT_DOUBLE_EQ(p.corridor_front(), 0.18);
  EXPECT_DOUBLE_EQ(p.max_linear(), defaults.max_linear);
  EXPECT_DOUBLE_EQ(p.brake_deceleration(), defaults.brake_deceleration);
  EXPECT_DOUBLE_EQ(p.watchdog_timeout(), defaults.watchdog_timeout);
  EXPECT_DOUBLE_EQ(p.watchdog_stop_bound(), WatchdogStopBound(defaults));
  EXPECT_LE(p.watchdog_stop_bound(), 0.3);
  EXPECT_EQ(p.confirm_scans(), static_cast<std::uint32_t>(defaults.confirm_scans));
}

TEST(SafetyReport, StatusSaysWhatTheRobotCommandsAndWhyItStopped) {
  KinematicBackend::Options options;
  options.wall_x = 1.5;
  KinematicBackend backend(options);
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  ASSERT_TRUE(raw.Send(LeaseMessage()));
  std::optional<v1::RobotStatus> driving, stopped;
  for (std::uint64_t seq = 1; seq <= 100 && !stopped; ++seq) {  // up to 5 s at 20 Hz
    ASSERT_TRUE(raw.Send(VelocityMessage(seq, 0.4)));
    const auto deadline = std::chrono::steady_clock::now() + 50ms;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto m = raw.Receive(0.01);
      if (!m || !m->has_status()) continue;
      const v1::RobotStatus& s = m->status();
      if (!driving && s.commanded_linear_velocity() > 0.35) driving = s;
      if (driving && s.stop_cause() == v1::STOP_CAUSE_PROTECTIVE && s.commanded_linear_velocity() == 0.0) stopped = s;
    }
  }
  ASSERT_TRUE(driving.has_value());
  EXPECT_EQ(driving->stop_cause(), v1::STOP_CAUSE_NONE);
  EXPECT_DOUBLE_EQ(driving->target_linear_velocity(), 0.4);
  EXPECT_GT(driving->free_distance_ahead(), driving->stopping_distance());
  ASSERT_TRUE(stopped.has_value());
  EXPECT_EQ(stopped->mode(), v1::MODE_PROTECTIVE_STOP);
  // Why: the wall is nearer than the corridor must be free at 0.4 m/s.
  EXPECT_LT(stopped->free_distance_ahead(), stopped->stopping_distance());
  EXPECT_GT(stopped->free_distance_ahead(), 0.0);
  // The corridor checked: ahead of the footprint's front edge, as wide as it plus 5 cm.
  ASSERT_EQ(stopped->corridor_size(), 4);
  double x_min = 1e9, x_max = -1e9, y_max = 0.0;
  for (const auto& p : stopped->corridor()) {
    x_min = std::min(x_min, p.x());
    x_max = std::max(x_max, p.x());
    y_max = std::max(y_max, p.y());
  }
  EXPECT_DOUBLE_EQ(x_min, 0.18);
  EXPECT_NEAR(x_max - x_min, stopped->stopping_distance(), 1e-9);
  EXPECT_DOUBLE_EQ(y_max, 0.23);
}

TEST(SafetyReport, AConsoleCanCheckTheWatchdogBoundFromOutside) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  const auto profile = First(raw, 3.0, [](const v1::RobotMessage& r) { return r.has_safety_profile(); });
  ASSERT_TRUE(profile.has_value());
  ASSERT_TRUE(raw.Send(LeaseMessage()));
  for (std::uint64_t seq = 1; seq <= 30; ++seq) {  // 1.5 s at 20 Hz: top speed
    ASSERT_TRUE(raw.Send(VelocityMessage(seq, 0.5)));
    std::this_thread::sleep_for(50ms);
  }
  // Silence. The status says when the last input came and since when the
  // commanded speed is zero, both on the robot's clock.
  const auto stopped = First(raw, 3.0, [](const v1::RobotMessage& r) {
    return r.has_status() && r.status().stopped_since() > 0.0 && r.status().commanded_linear_velocity() == 0.0;
  });
  ASSERT_TRUE(stopped.has_value());
  const double took = stopped->status().stopped_since() - stopped->status().last_input_stamp();
  EXPECT_LE(took, profile->safety_profile().watchdog_stop_bound());
  // Not before the watchdog could have fired, and braking takes 0.1 s from 0.5 m/s.
  EXPECT_GE(took, profile->safety_profile().watchdog_timeout() + 0.5 / profile->safety_profile().brake_deceleration() - 0.02);
  EXPECT_GT(stopped->status().last_input_stamp(), 0.0);
}

TEST(SafetyReport, ABaseOutOfRangeIsAClearErrorAndNoRobotRuns) {
  KinematicBackend::Options options;
  BaseDescription base;
  base.footprint = DiscFootprint(0.2);
  base.max_linear_decel = -5.0;  // a sign error in a driver's description
  options.base = base;
  ServerConfig config;
  config.bind_address = "127.0.0.1";
  config.log = [](const std::string&) {};
  try {
    RobotHost host(std::make_unique<KinematicBackend>(options), config);
    FAIL() << "a robot ran with a negative deceleration";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_linear_decel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace classmate::net::testing
