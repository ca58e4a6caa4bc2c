#include "engine/slam/hit_density_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/slam/scan_matcher.h"

namespace classmate::slam {
namespace {

// On a cell centre of the 5 and 10 cm grids (no quantisation of the peak).
constexpr double kWallX = 2.025;

// A scan of the wall x = kWallX from `pose`, beams every degree within +-60
// degrees of the heading, ranges with Gaussian noise of `sigma`.
PointCloud ScanOfWall(const Rigid2& pose, double sigma, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  PointCloud points;
  for (int deg = -60; deg <= 60; ++deg) {
    const double a = pose.theta + deg * M_PI / 180.0;
    const double range = (kWallX - pose.x) / std::cos(a);
    if (range <= 0.0 || range > 8.0) continue;
    const double r = range + (sigma > 0.0 ? noise(*rng) : 0.0);
    points.emplace_back(r * std::cos(deg * M_PI / 180.0), r * std::sin(deg * M_PI / 180.0));
  }
  return points;
}

// Many noisy scans of the wall, all from its x < kWallX side, placed at
// poses with the small errors a whole optimised trajectory still has: the
// map the final refinement matches against.
struct OneSidedRun {
  std::vector<Rigid2> map_poses;
  std::vector<PointCloud> scans;
  explicit OneSidedRun(int n) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(0.0, 1.2), y(-1.0, 1.0), theta(-0.3, 0.3);
    std::normal_distribution<double> error(0.0, 0.03);
    for (int i = 0; i < n; ++i) {
      const Rigid2 truth(x(rng), y(rng), theta(rng));
      scans.push_back(ScanOfWall(truth, 0.015, &rng));
      map_poses.emplace_back(truth.x + error(rng), truth.y + error(rng),
                             truth.theta + 0.3 * error(rng));
    }
  }
  std::vector<PosedReturns> Posed() const {
    std::vector<PosedReturns> out;
    for (std::size_t i = 0; i < map_poses.size(); ++i) out.push_back({map_poses[i], &scans[i]});
    return out;
  }
};

TEST(HitDensityGrid, RidgeLiesOnAWallSeenFromOneSide) {
  const OneSidedRun run(400);
  const ProbabilityGrid grid = BuildHitDensityGrid(run.Posed(), 0.05, 1.0, 2);
  // The profile across the wall peaks at it and is centred on it.
  double best = 0.0, moment = 0.0, mass = 0.0;
  for (double x = kWallX - 0.2; x <= kWallX + 0.2; x += 0.001) {
    const double m = grid.Interpolate({x, 0.0}) - kMinProbability;
    best = std::max(best, m);
    moment += m * x;
    mass += m;
  }
  EXPECT_NEAR(moment / mass, kWallX, 0.005);
  EXPECT_GT(best, 0.7);
  // Far from any return the grid reads unknown.
  EXPECT_FLOAT_EQ(grid.Probability(grid.CellOf({0.5, 0.0})), kUnknownProbability);
}

// A scan that sees the wall ahead only (a 180-degree LMS sees nothing
// behind it), matched without a prior from 4 cm short of or beyond its true
// pose 0.6 m.
std::vector<double> MatchOneSidedScan(const std::vector<ProbabilityGrid>& levels_finest_first) {
  const PointCloud scan = ScanOfWall(Rigid2(0.6, 0.0, 0.0), 0.0, nullptr);
  std::vector<double> out;
  for (double start : {-0.04, 0.04}) {
    out.push_back(
        MatchMultiResolution(levels_finest_first, scan, Rigid2(0.6 + start, 0.0, 0.0), MatchOptions()).pose.x);
  }
  return out;
}

TEST(HitDensityGrid, AScanSeeingOnlyAheadIsNotPulledForward) {
  const OneSidedRun run(400);
  const std::vector<PosedReturns> posed = run.Posed();
  const std::vector<ProbabilityGrid> levels = {BuildHitDensityGrid(posed, 0.05, 1.0, 2),
                                               BuildHitDensityGrid(posed, 0.10, 1.0, 2)};
  for (double x : MatchOneSidedScan(levels)) EXPECT_NEAR(x, 0.6, 0.005);
}

TEST(HitDensityGrid, ARayCastGridOfTheSameScansPushesTheScanTowardsTheWall) {
  // Why the final refinement does not use a ray-cast probability grid: with
  // hundreds of insertions at slightly wrong poses its wall is a thick
  // saturated plateau whose near side the misses erode while its far side
  // keeps the hits, so its middle lies beyond the wall and a scan that sees
  // the wall from one side is pulled towards it (on intel and aces the whole
  // trajectory came out about 2.5 cm "ahead" of the reference; docs/slam.md).
  const OneSidedRun run(400);
  Submap submap(Rigid2(), {0.05, 0.10}, 0.55f, 0.49f);
  for (std::size_t i = 0; i < run.map_poses.size(); ++i) {
    RangeData data;
    data.origin = run.map_poses[i].translation();
    for (const Eigen::Vector2d& p : run.scans[i]) data.returns.push_back(run.map_poses[i] * p);
    submap.Insert(data);
  }
  for (double x : MatchOneSidedScan(submap.grids())) EXPECT_GT(x, 0.615);
}

TEST(HitDensityGrid, AFewStrayReturnsReadLowerThanAWallManyScansAgreeOn) {
  OneSidedRun run(400);
  // A passer-by seen by two scans at (1.025, 0.525), a cell centre.
  PointCloud stray = {Eigen::Vector2d(1.025, 0.525)};
  std::vector<PosedReturns> posed = run.Posed();
  posed.push_back({Rigid2(), &stray});
  posed.push_back({Rigid2(), &stray});
  const ProbabilityGrid normalised = BuildHitDensityGrid(posed, 0.05, 1.0, 2, 0.0);
  const ProbabilityGrid floored = BuildHitDensityGrid(posed, 0.05, 1.0, 2, 10.0);
  const Eigen::Vector2d person(1.025, 0.525), wall(kWallX, 0.025);
  // Normalised to its own peak, the stray looks as solid as the wall ...
  EXPECT_NEAR(normalised.Interpolate(person), normalised.Interpolate(wall), 0.1);
  // ... with a floor of 10 returns it reads far lower, the wall unchanged.
  EXPECT_LT(floored.Interpolate(person), 0.35);
  EXPECT_NEAR(floored.Interpolate(wall), normalised.Interpolate(wall), 1e-6);
}

TEST(HitDensityGrid, EmptyInputGivesAnEmptyGrid) {
  EXPECT_TRUE(BuildHitDensityGrid({}, 0.05, 1.0, 2).empty());
}

}  // namespace
}  // namespace classmate::slam
