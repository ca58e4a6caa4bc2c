#include "engine/sim/odometry_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/diff_drive.h"
#include "tests/sim/sim_test_util.h"

namespace classmate::sim {
namespace {

// Drives a bare DiffDrive + WheelOdometry pair (no world) with a constant
// command for `seconds`; returns {truth, odometry}.
std::pair<Rigid2, Rigid2> Drive(const DiffDriveParams& p, const OdometryNoise& noise,
                                double v, double w, double seconds, std::uint64_t seed = 1) {
  DiffDrive base(p, Rigid2());
  WheelOdometry odom(p.wheel_radius, p.wheelbase, noise, Random(seed));
  const double dt = 0.005;
  OdometryReading r = odom.Update(0.0, 0.0, 0.0);
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    base.SetCommand(t, v, w);
    base.Step(t, dt, nullptr);
    if ((i + 1) % 4 == 0) {  // encoders at 50 Hz
      r = odom.Update(t + dt, base.state().left_wheel_angle, base.state().right_wheel_angle);
    }
  }
  return {base.state().map_from_base, r.odom_from_base};
}

DiffDriveParams Params() {
  DiffDriveParams p;
  p.command_timeout = 1e9;
  return p;
}

OdometryNoise Exact() {
  OdometryNoise n;
  n.wheel_travel_noise = 0.0;
  n.ticks_per_revolution = 0;
  return n;
}

TEST(DiffDrive, CommandsTakeEffectAfterTheLatency) {
  DiffDriveParams p = Params();
  p.command_latency = 0.1;
  DiffDrive base(p, Rigid2());
  base.SetCommand(0.0, 0.5, 0.0);
  for (int i = 0; i < 19; ++i) base.Step(i * 0.005, 0.005, nullptr);  // up to t = 0.095
  EXPECT_DOUBLE_EQ(base.state().map_from_base.x, 0.0);
  for (int i = 19; i < 40; ++i) base.Step(i * 0.005, 0.005, nullptr);
  EXPECT_GT(base.state().map_from_base.x, 0.0);
}

TEST(DiffDrive, AccelerationAndSpeedAreLimited) {
  DiffDriveParams p = Params();
  p.command_latency = 0.0;
  p.max_linear_accel = 0.5;
  p.max_linear_speed = 0.4;
  DiffDrive base(p, Rigid2());
  for (int i = 0; i < 40; ++i) {  // 0.2 s
    base.SetCommand(i * 0.005, 5.0, 0.0);
    base.Step(i * 0.005, 0.005, nullptr);
  }
  EXPECT_NEAR(base.state().linear_velocity, 0.1, 1e-9);
  for (int i = 40; i < 400; ++i) {
    base.SetCommand(i * 0.005, 5.0, 0.0);
    base.Step(i * 0.005, 0.005, nullptr);
  }
  EXPECT_NEAR(base.state().linear_velocity, 0.4, 1e-9);
}

TEST(DiffDrive, BrakesHarderThanItAccelerates) {
  DiffDriveParams p = Params();
  p.command_latency = 0.0;
  p.max_linear_accel = 0.5;
  p.max_linear_decel = 4.0;
  p.max_linear_speed = 0.6;
  DiffDrive base(p, Rigid2());
  int i = 0;
  for (; i < 400; ++i) {  // 2 s: up to full speed
    base.SetCommand(i * 0.005, 0.6, 0.0);
    base.Step(i * 0.005, 0.005, nullptr);
  }
  ASSERT_NEAR(base.state().linear_velocity, 0.6, 1e-9);
  for (int k = 0; k < 20; ++k, ++i) {  // 0.1 s of braking at 4 m/s^2
    base.SetCommand(i * 0.005, 0.0, 0.0);
    base.Step(i * 0.005, 0.005, nullptr);
  }
  EXPECT_NEAR(base.state().linear_velocity, 0.2, 1e-9);
  // Reversing is braking down to zero, then accelerating.
  for (int k = 0; k < 20; ++k, ++i) {
    base.SetCommand(i * 0.005, -0.6, 0.0);
    base.Step(i * 0.005, 0.005, nullptr);
  }
  EXPECT_LT(base.state().linear_velocity, 0.0);
  EXPECT_GT(base.state().linear_velocity, -0.6);
}

TEST(DiffDrive, StopsWithoutCommands) {
  DiffDriveParams p = Params();
  p.command_timeout = 0.3;
  DiffDrive base(p, Rigid2());
  base.SetCommand(0.0, 0.3, 0.0);
  for (int i = 0; i < 400; ++i) base.Step(i * 0.005, 0.005, nullptr);
  EXPECT_DOUBLE_EQ(base.state().linear_velocity, 0.0);
}

TEST(DiffDrive, BumperStopsTheRobotAtAWall) {
  const world::World w = testing::FlatWorld(testing::WallAt(1.0));
  Simulator sim(w, testing::NoiselessConfig());
  for (int i = 0; i < 100; ++i) {
    sim.SetVelocityCommand(0.5, 0.0);
    sim.Advance(0.1, nullptr);
  }
  const WorldState s = sim.State();
  EXPECT_LT(s.map_from_base.x, 1.0 - 0.2 + 1e-6);  // the footprint never enters the wall
  EXPECT_GT(s.map_from_base.x, 0.65);
  EXPECT_TRUE(s.bumped);
}

TEST(DiffDrive, ARobotPlacedAgainstAWallCanBackAway) {
  world::World w = testing::FlatWorld(testing::WallAt(1.0));
  w.robot_start = Rigid2(0.88, 0.0, 0.0);  // footprint radius 0.2: touching the wall
  Simulator forward(w, testing::NoiselessConfig()), backward(w, testing::NoiselessConfig());
  for (int i = 0; i < 20; ++i) {
    forward.SetVelocityCommand(0.3, 0.0);
    backward.SetVelocityCommand(-0.3, 0.0);
    forward.Advance(0.1, nullptr);
    backward.Advance(0.1, nullptr);
  }
  // It cannot push further into the wall (the clearance map has 5 cm cells).
  EXPECT_LT(forward.State().map_from_base.x, 0.88 + 0.05);
  EXPECT_LT(backward.State().map_from_base.x, 0.5);
}

TEST(WheelOdometry, ExactWheelsFollowTheTruth) {
  const auto [truth, odom] = Drive(Params(), Exact(), 0.3, 0.4, 10.0);
  // The arc model lags the truth by about half an encoder period of motion.
  EXPECT_NEAR(odom.x, truth.x, 0.01);
  EXPECT_NEAR(odom.y, truth.y, 0.01);
  EXPECT_NEAR(NormalizeAngle(odom.theta - truth.theta), 0.0, 0.02);
}

TEST(WheelOdometry, ArcModelAveragesPreviousAndCurrentVelocity) {
  // Seed 000: v = (v_1 + v_t) / 2, w = (w_1 + w_t) / 2.
  const DiffDriveParams p = Params();
  WheelOdometry odom(p.wheel_radius, p.wheelbase, Exact(), Random(1));
  odom.Update(0.0, 0.0, 0.0);
  // First interval: 0.1 m straight in 0.1 s -> v_t = 1, v = (0 + 1) / 2.
  const double a = 0.1 / p.wheel_radius;
  OdometryReading r = odom.Update(0.1, a, a);
  EXPECT_NEAR(r.linear_velocity, 1.0, 1e-12);
  EXPECT_NEAR(r.odom_from_base.x, 0.05, 1e-12);
  // Second interval at the same speed: v = (1 + 1) / 2.
  r = odom.Update(0.2, 2 * a, 2 * a);
  EXPECT_NEAR(r.odom_from_base.x, 0.15, 1e-12);
}

TEST(WheelOdometry, WheelRadiusErrorBendsTheTrueTrack) {
  DiffDriveParams p = Params();
  p.right_wheel_radius_error = 0.02;  // the right wheel is 2 % larger than nominal
  const double v = 0.3, seconds = 10.0;
  const auto [truth, odom] = Drive(p, Exact(), v, 0.0, seconds);
  // Odometry believes it went straight; the robot turned left by
  // (r_R - r_L) * omega / b = 0.02 * v_wheel / b per second (v_wheel = v / 1.01).
  EXPECT_NEAR(odom.theta, 0.0, 1e-9);
  const double distance = truth.translation().norm();
  const double expected_turn = (0.02 / (1.0 + 0.01)) * distance / p.wheelbase;
  EXPECT_NEAR(truth.theta, expected_turn, 0.03 * expected_turn);
}

TEST(WheelOdometry, WheelbaseErrorScalesRotation) {
  DiffDriveParams p = Params();
  p.wheelbase_error = 0.1;  // true wheelbase 10 % wider: the robot turns less
  const auto [truth, odom] = Drive(p, Exact(), 0.0, 0.5, 2.0);
  EXPECT_NEAR(truth.theta, odom.theta / 1.1, 0.01);
}

TEST(WheelOdometry, RandomErrorMatchesConfiguration) {
  // Straight driving: each wheel's travel gets N(0, k^2 |ds|); the mean of the
  // two wheels has variance k^2 d / 2 after distance d.
  const double k = 0.02, d = 2.0;
  const DiffDriveParams p = Params();
  OdometryNoise noise = Exact();
  noise.wheel_travel_noise = k;
  double sum = 0, sum2 = 0;
  const int runs = 400;
  for (int run = 0; run < runs; ++run) {
    WheelOdometry odom(p.wheel_radius, p.wheelbase, noise, Random(1000 + run));
    odom.Update(0.0, 0.0, 0.0);
    OdometryReading r;
    const int steps = 100;
    for (int i = 1; i <= steps; ++i) {
      const double angle = d * i / steps / p.wheel_radius;
      r = odom.Update(0.02 * i, angle, angle);
    }
    // Undo the arc model's half-step lag before comparing with d.
    const double e = r.odom_from_base.translation().norm() + 0.5 * d / steps - d;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / runs, sd = std::sqrt(sum2 / runs - mean * mean);
  EXPECT_NEAR(sd, k * std::sqrt(d / 2), 0.12 * k * std::sqrt(d / 2));
}

}  // namespace
}  // namespace classmate::sim
