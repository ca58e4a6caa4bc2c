#include "engine/slam/map_compositor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace classmate::slam {
namespace {

// A 1 m x 1 m submap grid (20 x 20 cells at 5 cm) with its origin at (0, 0)
// of its grid frame, every cell at `p`.
std::shared_ptr<const ProbabilityGrid> Uniform(float p) {
  ProbabilityGrid g(0.05);
  g.GrowToInclude({0.0, 0.0}, {0.99, 0.99});
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Eigen::Vector2d c = g.CenterOf({x, y});
      if (c.x() >= 0 && c.y() >= 0 && c.x() < 1 && c.y() < 1) g.SetProbability({x, y}, p);
    }
  }
  return std::make_shared<const ProbabilityGrid>(g.CopyForReading());
}

TEST(MapCompositor, PlacesEachSubmapAtItsPose) {
  std::vector<SubmapSlice> slices;
  slices.push_back({0, 1, true, Rigid2(5.0, 2.0, M_PI / 2), Uniform(0.9f)});
  const OccupancyGrid map = ComposeSubmaps(slices, 0.05);
  // Rotated by 90 degrees about (5, 2): the submap covers x in [4, 5], y in [2, 3].
  EXPECT_GE(map.at(map.limits.CellOf({4.5, 2.5})), 65);
  EXPECT_EQ(map.at(map.limits.CellOf({5.5, 2.5})), OccupancyGrid::kUnknown);
  EXPECT_EQ(map.at(map.limits.CellOf({4.5, 1.5})), OccupancyGrid::kUnknown);
}

TEST(MapCompositor, LaterFreeEvidenceOutweighsOneSubmapThatSawSomethingThere) {
  // A child stood here while one submap was built; two later submaps saw the
  // floor. The composed map shows floor, not a wall.
  std::vector<SubmapSlice> slices;
  slices.push_back({0, 1, true, Rigid2(), Uniform(0.9f)});
  slices.push_back({1, 1, true, Rigid2(), Uniform(0.1f)});
  slices.push_back({2, 1, true, Rigid2(), Uniform(0.1f)});
  const OccupancyGrid map = ComposeSubmaps(slices, 0.05);
  const std::int8_t v = map.at(map.limits.CellOf({0.5, 0.5}));
  EXPECT_GE(v, 0);
  EXPECT_LE(v, 19);
}

TEST(MapCompositor, NoSubmapsGiveAnEmptyMap) { EXPECT_TRUE(ComposeSubmaps({}, 0.05).empty()); }

}  // namespace
}  // namespace classmate::slam
