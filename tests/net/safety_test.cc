#include "net/safety.h"

#include <gtest/gtest.h>

#include <cmath>

namespace classmate::net {
namespace {

constexpr double kDt = 0.01;

// Drives at `v` with fresh commands every 50 ms until t_end; returns the time.
double DriveUntil(SafetyLayer* safety, double t, double t_end, double v, std::uint64_t* seq) {
  for (; t < t_end; t += kDt) {
    if (std::fmod(t + 1e-9, 0.05) < kDt) safety->OnCommand(t, ++*seq, v, 0.0, 0.15);
    safety->Update(t, kDt);
  }
  return t;
}

LaserScan WallAhead(double distance) {
  LaserScan scan;
  scan.angle_min = static_cast<float>(-M_PI);
  scan.angle_increment = static_cast<float>(2 * M_PI / 360);
  scan.angle_max = scan.angle_min + 359 * scan.angle_increment;
  scan.range_min = 0.05f;
  scan.range_max = 12.0f;
  for (int i = 0; i < 360; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    const double c = std::cos(a);
    scan.ranges.push_back(c > 0.05 ? static_cast<float>(std::min(distance / c, 11.0)) : LaserScan::kNoReturn);
  }
  return scan;
}

TEST(SafetyLayer, StopsWithin300msOfTheLastCommandFromTopSpeed) {
  SafetyLayer safety;
  std::uint64_t seq = 0;
  double t = DriveUntil(&safety, 0.0, 2.0, 10.0, &seq);  // clamped to max_linear
  ASSERT_DOUBLE_EQ(safety.output().linear, safety.config().max_linear);
  const double last_command = t - std::fmod(t, 0.05);
  while (safety.output().linear != 0.0 && t < last_command + 1.0) {
    safety.Update(t, kDt);
    t += kDt;
  }
  EXPECT_EQ(safety.output().linear, 0.0);
  EXPECT_LE(t - last_command, 0.30);
}

TEST(SafetyLayer, HeartbeatsDoNotExtendACommand) {
  SafetyLayer safety;
  safety.OnCommand(0.0, 1, 0.3, 0.0, 0.15);
  double t = 0.0;
  for (; t < 1.0; t += kDt) {
    safety.OnHeartbeat(t);
    safety.Update(t, kDt);
  }
  EXPECT_EQ(safety.output().linear, 0.0);
}

TEST(SafetyLayer, ClampsSpeedAndAcceleration) {
  SafetyConfig config;
  SafetyLayer safety(config);
  EXPECT_EQ(safety.OnCommand(0.0, 1, 3.0, -9.0, 0.15), CommandVerdict::kClamped);
  const Twist out = safety.Update(0.01, 0.01);
  EXPECT_NEAR(out.linear, config.max_linear_acceleration * 0.01, 1e-12);
  EXPECT_NEAR(out.angular, -config.max_angular_acceleration * 0.01, 1e-12);
  std::uint64_t seq = 1;
  DriveUntil(&safety, 0.02, 3.0, 3.0, &seq);
  EXPECT_DOUBLE_EQ(safety.output().linear, config.max_linear);
}

TEST(SafetyLayer, RefusesStaleAndInvalidCommands) {
  SafetyLayer safety;
  EXPECT_EQ(safety.OnCommand(0.0, 5, 0.1, 0.0, 0.15), CommandVerdict::kAccepted);
  EXPECT_EQ(safety.OnCommand(0.0, 5, 0.1, 0.0, 0.15), CommandVerdict::kRejectedStale);
  EXPECT_EQ(safety.OnCommand(0.0, 4, 0.1, 0.0, 0.15), CommandVerdict::kRejectedStale);
  EXPECT_EQ(safety.OnCommand(0.0, 6, std::nan(""), 0.0, 0.15), CommandVerdict::kRejectedInvalid);
  EXPECT_EQ(safety.OnCommand(0.0, 7, INFINITY, 0.0, 0.15), CommandVerdict::kRejectedInvalid);
  EXPECT_EQ(safety.OnCommand(0.0, 8, 0.1, 0.0, 0.0), CommandVerdict::kRejectedInvalid);
  // A new controller starts over.
  safety.OnControllerLost();
  EXPECT_EQ(safety.OnCommand(0.0, 1, 0.1, 0.0, 0.15), CommandVerdict::kAccepted);
}

TEST(SafetyLayer, EstopLatchesUntilReleased) {
  SafetyLayer safety;
  std::uint64_t seq = 0;
  double t = DriveUntil(&safety, 0.0, 1.0, 0.4, &seq);
  safety.EngageEstop("button");
  for (int i = 0; i < 20; ++i, t += kDt) safety.Update(t, kDt);
  EXPECT_EQ(safety.output().linear, 0.0);  // 0.4 m/s at 5 m/s^2: 80 ms
  EXPECT_EQ(safety.OnCommand(t, ++seq, 0.4, 0.0, 0.15), CommandVerdict::kRejectedEstop);
  t = DriveUntil(&safety, t, t + 1.0, 0.4, &seq);
  EXPECT_EQ(safety.output().linear, 0.0);
  EXPECT_TRUE(safety.estop_latched());
  EXPECT_EQ(safety.stop_cause(), StopCause::kEstop);
  safety.ReleaseEstop();
  safety.Update(t, kDt);
  EXPECT_EQ(safety.output().linear, 0.0);  // release alone does not move the robot
  DriveUntil(&safety, t, t + 1.0, 0.4, &seq);
  EXPECT_GT(safety.output().linear, 0.0);
}

TEST(SafetyLayer, ProtectiveStopBeforeAWallAhead) {
  SafetyLayer safety;
  const Rigid2 base_from_laser(0.05, 0.0, 0.0);
  std::uint64_t seq = 0;
  double t = 0.0;
  double wall = 2.0;  // m from the laser, the robot approaches it
  double position = 0.0;
  for (; t < 8.0; t += kDt) {
    if (std::fmod(t + 1e-9, 0.1) < kDt) safety.OnScan(t, WallAhead(wall - position), base_from_laser);
    if (std::fmod(t + 1e-9, 0.05) < kDt) safety.OnCommand(t, ++seq, 0.5, 0.0, 0.15);
    position += safety.Update(t, kDt).linear * kDt;
  }
  EXPECT_EQ(safety.output().linear, 0.0);
  EXPECT_TRUE(safety.protective_stop() || safety.stop_cause() == StopCause::kProtective);
  // The laser is 5 cm ahead of base_link, the footprint's front edge 0.18 m ahead of it.
  const double gap = wall - position + 0.05 - safety.footprint_box().front;  // front edge to wall
  EXPECT_GE(gap, safety.config().stop_margin);  // the margin is kept: no creeping on
  EXPECT_LT(gap, 0.3);
  // Moving away and turning stay allowed.
  EXPECT_NE(safety.OnCommand(t, ++seq, -0.2, 0.0, 0.15), CommandVerdict::kRejectedObstacle);
  EXPECT_EQ(safety.OnCommand(t, ++seq, 0.5, 0.5, 0.15), CommandVerdict::kRejectedObstacle);
  safety.Update(t + kDt, kDt);
  EXPECT_GT(safety.output().angular, 0.0);
  EXPECT_EQ(safety.output().linear, 0.0);
}

TEST(SafetyLayer, ObstacleBehindDoesNotBlockForward) {
  SafetyLayer safety;
  // Laser turned around: the wall is behind the robot.
  safety.OnScan(0.0, WallAhead(0.3), Rigid2(0.0, 0.0, M_PI));
  EXPECT_EQ(safety.OnCommand(0.0, 1, 0.3, 0.0, 0.15), CommandVerdict::kAccepted);
  EXPECT_EQ(safety.OnCommand(0.0, 2, -0.3, 0.0, 0.15), CommandVerdict::kRejectedObstacle);
}

// Time from `t` until the output's linear speed is zero, updating every 10 ms
// and, while `command` holds, sending it at 20 Hz.
double TimeToStandstill(SafetyLayer* safety, double t, std::uint64_t* seq, bool command_zero) {
  const double start = t;
  while (safety->output().linear != 0.0 && t < start + 2.0) {
    if (command_zero && std::fmod(t + 1e-9, 0.05) < kDt) safety->OnCommand(t, ++*seq, 0.0, 0.0, 0.15);
    t += kDt;
    safety->Update(t, kDt);
  }
  return t - start;
}

TEST(SafetyLayer, AnExplicitZeroCommandBrakesAsHardAsTheEstop) {
  SafetyLayer by_command, by_estop;
  std::uint64_t seq_a = 0, seq_b = 0;
  const double t = DriveUntil(&by_command, 0.0, 2.0, 0.5, &seq_a);
  DriveUntil(&by_estop, 0.0, 2.0, 0.5, &seq_b);
  ASSERT_DOUBLE_EQ(by_command.output().linear, 0.5);
  by_command.OnCommand(t, ++seq_a, 0.0, 0.0, 0.15);
  by_estop.EngageEstop("button");
  const double zero_command = TimeToStandstill(&by_command, t, &seq_a, true);
  const double estop = TimeToStandstill(&by_estop, t, &seq_b, false);
  EXPECT_LE(zero_command, estop + 1e-9);
  // 0.5 m/s at 5 m/s^2: 0.1 s (at the normal 0.8 m/s^2 it was 0.625 s).
  EXPECT_LE(zero_command, 0.5 / by_command.config().brake_deceleration + kDt + 1e-9);
}

TEST(SafetyLayer, SlowingDownWithoutStoppingKeepsTheNormalRate) {
  SafetyLayer safety;
  std::uint64_t seq = 0;
  double t = DriveUntil(&safety, 0.0, 2.0, 0.5, &seq);
  safety.OnCommand(t, ++seq, 0.2, 0.0, 0.15);
  t += kDt;
  safety.Update(t, kDt);
  EXPECT_NEAR(safety.output().linear, 0.5 - safety.config().max_linear_acceleration * kDt, 1e-12);
}

TEST(SafetyLayer, MalformedScansAreRefusedAndDoNotClearThePath) {
  SafetyLayer safety;
  ASSERT_TRUE(safety.OnScan(0.0, WallAhead(10.0), Rigid2()));
  LaserScan blind = WallAhead(10.0);
  blind.range_max = std::nanf("");  // every reading would be "invalid": a blind scan
  LaserScan zero_step = WallAhead(10.0);
  zero_step.angle_increment = 0.0f;
  LaserScan empty = WallAhead(10.0);
  empty.ranges.clear();
  LaserScan two_turns = WallAhead(10.0);
  two_turns.angle_increment *= 2.0f;
  double t = 0.0;
  for (const LaserScan* bad : {&blind, &zero_step, &empty, &two_turns}) {
    t += 0.2;
    EXPECT_FALSE(safety.OnScan(t, *bad, Rigid2()));
  }
  EXPECT_EQ(safety.rejected_scans(), 4u);
  safety.Update(t, kDt);  // 0.8 s after the last good scan
  EXPECT_EQ(safety.OnCommand(t, 1, 0.3, 0.0, 0.15), CommandVerdict::kRejectedObstacle);
}

TEST(SafetyLayer, StaleScanDoesNotClearThePath) {
  SafetyLayer safety;
  safety.OnScan(0.0, WallAhead(10.0), Rigid2());
  safety.Update(2.0, kDt);  // scans stopped 2 s ago
  EXPECT_EQ(safety.OnCommand(2.0, 1, 0.3, 0.0, 0.15), CommandVerdict::kRejectedObstacle);
}

}  // namespace
}  // namespace classmate::net
