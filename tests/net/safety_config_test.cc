// The one factory of the safety configuration, and what it refuses.
#include "net/safety_config.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "net/safety.h"
#include "scan_world.h"

namespace classmate::net {
namespace {

using testing::SimulatedBase;

std::string ErrorOf(const BaseDescription& base) {
  try {
    SafetyConfigFor(base);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SafetyConfig, ADiscFootprintsBoxIsTheDisc) {
  const FootprintBox box = BoundingBox(DiscFootprint(0.2));
  EXPECT_NEAR(box.front, 0.2, 1e-12);
  EXPECT_NEAR(box.back, 0.2, 1e-12);
  EXPECT_NEAR(box.half_width, 0.2, 1e-12);
  // And the polygon contains the disc: its vertices lie outside it.
  for (const auto& p : DiscFootprint(0.2)) EXPECT_GE(p.norm(), 0.2);
}

TEST(SafetyConfig, TheFactoryAdaptsThePolicyToTheBase) {
  const SafetyConfig c = SafetyConfigFor(SimulatedBase());
  const SafetyConfig policy;
  EXPECT_EQ(c.max_linear, policy.max_linear);    // 0.5: the policy is lower than the base
  EXPECT_EQ(c.max_angular, policy.max_angular);  // 1.5
  EXPECT_DOUBLE_EQ(c.reaction_time, policy.reaction_time + 0.05);
  EXPECT_EQ(c.base_deceleration, 5.0);
  EXPECT_EQ(c.footprint.size(), 16u);
  EXPECT_NEAR(BoundingBox(c.footprint).front, 0.2, 1e-12);
  // A slower base caps the speeds.
  BaseDescription slow = SimulatedBase();
  slow.max_linear_speed = 0.3;
  EXPECT_EQ(SafetyConfigFor(slow).max_linear, 0.3);
}

TEST(SafetyConfig, ABadBaseIsAClearErrorNamingTheField) {
  BaseDescription b = SimulatedBase();
  b.max_linear_decel = -1.0;
  EXPECT_NE(ErrorOf(b).find("max_linear_decel"), std::string::npos) << ErrorOf(b);
  b = SimulatedBase();
  b.command_latency = std::nan("");
  EXPECT_NE(ErrorOf(b).find("command_latency"), std::string::npos) << ErrorOf(b);
  b = SimulatedBase();
  b.footprint.resize(2);
  EXPECT_NE(ErrorOf(b).find("footprint"), std::string::npos) << ErrorOf(b);
  b = SimulatedBase();
  b.footprint = {{0.5, 0.1}, {1.0, 0.1}, {1.0, -0.1}};  // does not surround base_link
  EXPECT_NE(ErrorOf(b).find("surround"), std::string::npos) << ErrorOf(b);
}

TEST(SafetyConfig, TheSafetyLayerRefusesAConfigurationOutOfRange) {
  SafetyConfig c;
  c.brake_deceleration = 0.0;
  EXPECT_THROW(SafetyLayer{c}, std::invalid_argument);
  c = SafetyConfig{};
  c.confirm_scans = 0;
  EXPECT_THROW(SafetyLayer{c}, std::invalid_argument);
}

TEST(SafetyConfig, TheWatchdogBoundOfTheDefaultsIsWithin300ms) {
  const double bound = WatchdogStopBound(SafetyConfigFor(SimulatedBase()));
  EXPECT_NEAR(bound, 0.15 + 0.1 + 0.02, 1e-12);
  EXPECT_LE(bound, 0.3);
}

}  // namespace
}  // namespace classmate::net
