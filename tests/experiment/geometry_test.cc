#include "engine/experiment/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace classmate::experiment {
namespace {

nav::Polygon2 Square(double x, double y, double half) {
  return {{x - half, y - half}, {x + half, y - half}, {x + half, y + half}, {x - half, y + half}};
}

TEST(Geometry, DistanceBetweenSeparatedPolygonsIsTheGap) {
  EXPECT_NEAR(PolygonDistance(Square(0, 0, 0.5), Square(2, 0, 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(PolygonDistance(Square(0, 0, 0.5), Square(2, 2, 0.5)), std::sqrt(2.0), 1e-12);  // corner to corner
}

TEST(Geometry, OverlappingTouchingAndNestedPolygonsAreAtDistanceZero) {
  EXPECT_EQ(PolygonDistance(Square(0, 0, 0.5), Square(0.8, 0.3, 0.5)), 0.0);  // edges cross
  EXPECT_EQ(PolygonDistance(Square(0, 0, 0.5), Square(1.0, 0, 0.5)), 0.0);    // edges touch
  EXPECT_EQ(PolygonDistance(Square(0, 0, 2.0), Square(0.3, 0.2, 0.1)), 0.0);  // one inside the other
  EXPECT_EQ(PolygonDistance(Square(0.3, 0.2, 0.1), Square(0, 0, 2.0)), 0.0);
  EXPECT_TRUE(PolygonsOverlap(Square(0, 0, 0.5), Square(0.9, 0.9, 0.5)));
  EXPECT_FALSE(PolygonsOverlap(Square(0, 0, 0.5), Square(1.01, 0, 0.5)));
}

TEST(Geometry, DiscDistance) {
  EXPECT_NEAR(PolygonDiscDistance(Square(0, 0, 0.5), {2.0, 0.0}, 0.5), 1.0, 1e-12);
  EXPECT_EQ(PolygonDiscDistance(Square(0, 0, 0.5), {0.9, 0.0}, 0.5), 0.0);
  EXPECT_EQ(PolygonDiscDistance(Square(0, 0, 0.5), {0.1, 0.1}, 0.01), 0.0);  // centre inside
}

TEST(Geometry, ABoxFootprintIsItsRotatedRectangle) {
  world::Box box;
  box.center = {1.0, 2.0};
  box.yaw = M_PI / 2;
  box.half_size = {0.5, 0.1};
  const nav::Polygon2 p = BoxPolygon(box);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_TRUE(nav::Contains(p, {1.0, 2.45}));  // its long side now runs along y
  EXPECT_FALSE(nav::Contains(p, {1.3, 2.0}));
  EXPECT_NEAR(nav::Area(p), 0.2, 1e-12);
}

TEST(Geometry, APolygonAroundACircleHoldsTheWholeDisc) {
  const nav::Polygon2 p = PolygonAroundCircle(0.2, 24);
  EXPECT_NEAR(nav::DistanceToBoundary(p, {0, 0}), 0.2, 1e-12);  // edges touch the circle
  for (const Eigen::Vector2d& v : p) EXPECT_LT(v.norm(), 0.2 * 1.01);  // and hardly more
  for (int k = 0; k < 360; ++k) {
    const double a = k * M_PI / 180.0;
    EXPECT_TRUE(nav::Contains(p, 0.1999 * Eigen::Vector2d(std::cos(a), std::sin(a))));
  }
}

}  // namespace
}  // namespace classmate::experiment
