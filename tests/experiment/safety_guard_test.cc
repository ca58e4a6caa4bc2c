#include "cli/safety_guard.h"

#include <gtest/gtest.h>

#include "net/sim_backend.h"
#include "tests/experiment/experiment_test_util.h"

namespace classmate::cli {
namespace {

net::SafetyConfig ConfigOf(const experiment::GuardFactory& guards) {
  const std::unique_ptr<experiment::BaseGuard> guard = guards();
  return dynamic_cast<const SafetyGuard&>(*guard).layer().config();
}

// Issue 10 item 3: one factory for every way of building the robot. The
// experiments' safety layer is the one the daemon's simulated robot gets.
TEST(SafetyGuard, IsConfiguredAsTheDaemonConfiguresTheSimulatedRobot) {
  const sim::SimConfig sim;
  const net::SimBackend backend(experiment::testing::SmallRoom(), sim);
  ASSERT_TRUE(backend.Base());
  const net::SafetyConfig daemon = net::SafetyConfigFor(*backend.Base());
  const net::SafetyConfig guard = ConfigOf(SafetyGuards(net::DescribeBase(sim.base)));
  EXPECT_EQ(guard.footprint, daemon.footprint);
  EXPECT_EQ(guard.max_linear, daemon.max_linear);
  EXPECT_EQ(guard.max_angular, daemon.max_angular);
  EXPECT_EQ(guard.base_deceleration, daemon.base_deceleration);
  EXPECT_EQ(guard.reaction_time, daemon.reaction_time);
  EXPECT_EQ(guard.motion_lag, daemon.motion_lag);
  // The simulated base's 0.2 m disc and its 0.05 s latency, not the policy's defaults.
  EXPECT_DOUBLE_EQ(net::BoundingBox(guard.footprint).half_width, sim.base.footprint_radius);
  EXPECT_DOUBLE_EQ(guard.reaction_time, net::SafetyConfig().reaction_time + sim.base.command_latency);
}

TEST(SafetyGuard, APolicyAboveTheBasesLimitsIsClampedToThem) {
  sim::DiffDriveParams base;
  base.max_linear_speed = 2.0;
  net::SafetyConfig policy;
  policy.max_linear = 5.0;
  EXPECT_EQ(ConfigOf(SafetyGuards(net::DescribeBase(base), policy)).max_linear, 2.0);
}

}  // namespace
}  // namespace classmate::cli
