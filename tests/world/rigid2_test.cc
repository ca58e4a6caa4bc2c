#include "engine/common/rigid2.h"

#include <gtest/gtest.h>

namespace classmate {
namespace {

TEST(Rigid2, ComposeWithInverseIsIdentity) {
  const Rigid2 map_from_base(1.5, -2.0, 2.9);
  const Rigid2 id = map_from_base * map_from_base.inverse();
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
}

TEST(Rigid2, TransformsPointsAsComposition) {
  const Rigid2 a(1.0, 2.0, M_PI / 2), b(0.5, 0.0, M_PI / 4);
  const Eigen::Vector2d p(0.3, -0.7);
  EXPECT_TRUE(((a * b) * p).isApprox(a * (b * p), 1e-12));
  EXPECT_TRUE((a * Eigen::Vector2d(1, 0)).isApprox(Eigen::Vector2d(1, 3), 1e-12));
}

TEST(Rigid2, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(NormalizeAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(NormalizeAngle(7.0), 7.0 - 2 * M_PI, 1e-12);
}

TEST(Rigid2, BetweenGivesRelativeMotion) {
  const Rigid2 a(1, 1, 0.3), b(2, -1, -1.2);
  const Rigid2 d = Between(a, b);
  const Rigid2 b2 = a * d;
  EXPECT_NEAR(b2.x, b.x, 1e-12);
  EXPECT_NEAR(b2.y, b.y, 1e-12);
  EXPECT_NEAR(b2.theta, b.theta, 1e-12);
}

}  // namespace
}  // namespace classmate
