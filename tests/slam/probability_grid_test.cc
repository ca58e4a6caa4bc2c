#include "engine/slam/probability_grid.h"

#include <gtest/gtest.h>

#include <random>

namespace classmate::slam {
namespace {

ProbabilityGrid RandomGrid() {
  ProbabilityGrid grid(0.05);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> p(0.1f, 0.9f);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) grid.SetProbability({x, y}, p(rng));
  }
  return grid;
}

TEST(ProbabilityGrid, InterpolationReproducesCellCentres) {
  const ProbabilityGrid grid = RandomGrid();
  for (int x = 3; x < 10; ++x) {
    const Eigen::Array2i cell(x, 5);
    EXPECT_NEAR(grid.Interpolate(grid.CenterOf(cell)), grid.Probability(cell), 1e-6);
  }
}

TEST(ProbabilityGrid, GradientMatchesFiniteDifferences) {
  const ProbabilityGrid grid = RandomGrid();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    // Random points away from cell-centre lines, where the bilinear
    // interpolant is smooth.
    const Eigen::Vector2d base = grid.CenterOf({2 + k % 15, 2 + (k / 15) % 15});
    const Eigen::Vector2d p = base + 0.05 * Eigen::Vector2d(u(rng), u(rng));
    Eigen::Vector2d gradient;
    grid.Interpolate(p, &gradient);
    const double dx = (grid.Interpolate(p + Eigen::Vector2d(h, 0)) - grid.Interpolate(p - Eigen::Vector2d(h, 0))) / (2 * h);
    const double dy = (grid.Interpolate(p + Eigen::Vector2d(0, h)) - grid.Interpolate(p - Eigen::Vector2d(0, h))) / (2 * h);
    EXPECT_NEAR(gradient.x(), dx, 1e-5);
    EXPECT_NEAR(gradient.y(), dy, 1e-5);
  }
}

TEST(ProbabilityGrid, UnknownCellsReadLowAndUpdatesFollowOdds) {
  ProbabilityGrid grid(0.1);
  grid.GrowToInclude({0, 0}, {1, 1});
  const Eigen::Array2i c = grid.CellOf({0.5, 0.5});
  EXPECT_FALSE(grid.IsKnown(c));
  EXPECT_FLOAT_EQ(grid.Probability(c), kUnknownProbability);
  grid.Update(c, 0.55f, 1);
  EXPECT_FLOAT_EQ(grid.Probability(c), 0.55f);
  grid.Update(c, 0.55f, 1);  // same insertion: ignored
  EXPECT_FLOAT_EQ(grid.Probability(c), 0.55f);
  grid.Update(c, 0.55f, 2);
  const float odds = (0.55f / 0.45f) * (0.55f / 0.45f);
  EXPECT_NEAR(grid.Probability(c), odds / (1 + odds), 1e-6);
}

TEST(ProbabilityGrid, GrowingKeepsContents) {
  ProbabilityGrid grid(0.05);
  grid.GrowToInclude({0, 0}, {1, 1});
  grid.SetProbability(grid.CellOf({0.52, 0.33}), 0.8f);
  grid.GrowToInclude({-5, -7}, {9, 4});
  EXPECT_NEAR(grid.Probability(grid.CellOf({0.52, 0.33})), 0.8f, 1e-6);
  EXPECT_GE(grid.width(), static_cast<int>(14 / 0.05));
}

}  // namespace
}  // namespace classmate::slam
