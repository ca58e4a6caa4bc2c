#include "engine/slam/probability_grid.h"

#include <gtest/gtest.h>

#include <cmath>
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

TEST(ProbabilityGrid, BicubicInterpolatesCellCentresAndItsGradientMatchesFiniteDifferences) {
  const ProbabilityGrid grid = RandomGrid();
  for (int x = 3; x < 10; ++x) {
    const Eigen::Array2i cell(x, 6);
    EXPECT_NEAR(grid.InterpolateBicubic(grid.CenterOf(cell)), grid.Probability(cell), 1e-6);
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p = grid.CenterOf({3 + k % 12, 3 + (k / 12) % 12}) + 0.05 * Eigen::Vector2d(u(rng), u(rng));
    Eigen::Vector2d gradient;
    grid.InterpolateBicubic(p, &gradient);
    const Eigen::Vector2d ex(h, 0), ey(0, h);
    EXPECT_NEAR(gradient.x(), (grid.InterpolateBicubic(p + ex) - grid.InterpolateBicubic(p - ex)) / (2 * h), 1e-4);
    EXPECT_NEAR(gradient.y(), (grid.InterpolateBicubic(p + ey) - grid.InterpolateBicubic(p - ey)) / (2 * h), 1e-4);
  }
}

TEST(ProbabilityGrid, BicubicPlacesASmoothPeakBetweenCellCentres) {
  // Samples of a Gaussian ridge along y centred at x = 1.012 (between the
  // centres 0.975 and 1.025): bilinear interpolation peaks on a centre,
  // bicubic much closer to the ridge.
  ProbabilityGrid grid(0.05);
  grid.GrowToInclude({0.0, 0.0}, {2.0, 0.5});
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const double cx = grid.CenterOf({x, y}).x() - 1.012;
      grid.SetProbability({x, y}, static_cast<float>(0.1 + 0.8 * std::exp(-0.5 * cx * cx / (0.05 * 0.05))));
    }
  }
  auto peak = [&grid](bool bicubic) {
    double best = -1.0, at = 0.0;
    for (double x = 0.9; x <= 1.1; x += 0.0005) {
      const Eigen::Vector2d p(x, 0.25);
      const double m = bicubic ? grid.InterpolateBicubic(p) : grid.Interpolate(p);
      if (m > best) best = m, at = x;
    }
    return at;
  };
  EXPECT_NEAR(peak(false), 1.025, 0.001);  // 13 mm off: the nearest centre
  EXPECT_NEAR(peak(true), 1.012, 0.006);   // measured 5.5 mm off
  EXPECT_LT(std::abs(peak(true) - 1.012), 0.5 * std::abs(peak(false) - 1.012));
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
