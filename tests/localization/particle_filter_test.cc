// The particle filter on a synthetic room with exact truth: global
// localization, tracking, a kidnapping, KLD's particle count, and weights
// that stay finite however small the likelihoods get.

#include "engine/localization/particle_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "engine/localization/mcl.h"
#include "tests/localization/synthetic_room.h"

namespace classmate::localization {
namespace {

constexpr double kDegree = M_PI / 180.0;

// The robot drives a loop around the room's middle at 0.3 m/s.
Rigid2 PathAt(double t) {
  const double a = 0.3 * t / 1.5;  // on a circle of radius 1.5 m around (4, 2.6)
  return {4.0 + 1.5 * std::cos(a), 2.6 + 1.5 * std::sin(a), NormalizeAngle(a + M_PI / 2)};
}

struct Drive {
  std::shared_ptr<const OccupancyGrid> map =
      std::make_shared<const OccupancyGrid>(testing::SyntheticRoom());
  RangeField field{*map};
  std::mt19937_64 rng{7};
  Rigid2 carried;  // where the robot was put down, relative to the path (a kidnapping)

  Rigid2 Truth(double t) const { return carried * PathAt(t); }
  // Odometry and scans from t0 to t1 (odometry: the path itself, as the wheels saw it).
  void Run(MonteCarloLocalizer* mcl, double t0, double t1,
           const std::function<void(double)>& after_scan = {}) {
    for (int k = static_cast<int>(std::lround(t0 * 50));
         k <= static_cast<int>(std::lround(t1 * 50)); ++k) {
      const double t = k / 50.0;
      OdometryReading o;
      o.stamp = t;
      o.odom_from_base = PathAt(t);
      o.linear_velocity = 0.3;
      o.angular_velocity = 0.2;
      mcl->AddOdometry(o);
      if (k % 5 == 0) {
        mcl->AddScan(testing::CastScan(field, Truth(t), 0.01, &rng, t), Rigid2());
        if (after_scan) after_scan(t);
      }
    }
  }
};

double PositionError(const PoseEstimate& e, const Rigid2& truth) {
  return std::hypot(e.pose.x - truth.x, e.pose.y - truth.y);
}
double HeadingError(const PoseEstimate& e, const Rigid2& truth) {
  return std::abs(NormalizeAngle(e.pose.theta - truth.theta));
}

class ModelTest : public ::testing::TestWithParam<ObservationModel> {};

TEST_P(ModelTest, LocalizesGloballyThenTracks) {
  Drive drive;
  MclConfig config;
  config.model = GetParam();
  MonteCarloLocalizer mcl(drive.map, config);
  mcl.StartGlobal();
  EXPECT_EQ(mcl.Estimate().particles, config.filter.global_particles);
  EXPECT_FALSE(mcl.Estimate().converged);
  drive.Run(&mcl, 0.0, 3.0);
  PoseEstimate e = mcl.Estimate();
  EXPECT_TRUE(e.converged);
  EXPECT_LT(PositionError(e, drive.Truth(3.0)), 0.1);
  EXPECT_LT(HeadingError(e, drive.Truth(3.0)), 3 * kDegree);
  // Tracking: a belief this sure needs only KLD's floor of particles.
  double worst = 0.0;
  drive.Run(&mcl, 3.02, 12.0, [&](double t) {
    worst = std::max(worst, PositionError(mcl.Estimate(), drive.Truth(t)));
  });
  EXPECT_LT(worst, 0.08);
  EXPECT_EQ(mcl.Estimate().particles, config.filter.min_particles);
  EXPECT_EQ(mcl.filter().global_restarts(), 0);
}

TEST_P(ModelTest, RecoversFromAKidnapping) {
  Drive drive;
  MclConfig config;
  config.model = GetParam();
  MonteCarloLocalizer mcl(drive.map, config);
  mcl.SetPose(PathAt(0.0));
  drive.Run(&mcl, 0.0, 4.0);
  ASSERT_LT(PositionError(mcl.Estimate(), drive.Truth(4.0)), 0.05);
  // Carried 2 m away and turned; the odometry goes on as if nothing happened.
  // (Turned by 2 rad about the loop's centre, then moved 0.5 m.)
  drive.carried = Rigid2(4.4, 2.3, 2.0) * Rigid2(-4.0, -2.6, 0.0);
  ASSERT_GT(PositionError(mcl.Estimate(), drive.Truth(4.02)), 1.0);
  double recovered_at = -1.0;
  drive.Run(&mcl, 4.02, 20.0, [&](double t) {
    const PoseEstimate e = mcl.Estimate();
    if (recovered_at < 0 && e.converged && PositionError(e, drive.Truth(t)) < 0.1) recovered_at = t;
  });
  EXPECT_GT(recovered_at, 0.0) << "not localized again";
  EXPECT_LT(PositionError(mcl.Estimate(), drive.Truth(20.0)), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Laser, ModelTest,
                         ::testing::Values(ObservationModel::kLaser, ObservationModel::kAmcl),
                         [](const auto& test) { return std::string(ModelName(test.param)); });

TEST(ParticleFilter, WeightsStayFiniteAndKldGrowsWithTheSpread) {
  auto field = std::make_shared<const RangeField>(testing::SyntheticRoom());
  ParticleFilterConfig config;
  ParticleFilter pf(field, config);
  pf.InitializeAt(Rigid2(4, 3, 0), Eigen::Vector3d(0.01, 0.01, 0.01), 1000);
  // Likelihoods far below what a double holds as a probability.
  pf.Weigh([](const Rigid2& p) { return -1e5 - 1e3 * p.x; }, 60);
  for (const Particle& p : pf.particles()) ASSERT_TRUE(std::isfinite(p.log_weight));
  // Every particle impossible: the weights start over, uniform.
  pf.Weigh([](const Rigid2&) { return -std::numeric_limits<double>::infinity(); }, 60);
  for (const Particle& p : pf.particles()) EXPECT_NEAR(p.log_weight, -std::log(1000.0), 1e-9);
  // A tight belief resamples to KLD's floor; one spread over the room to far more.
  pf.Weigh([](const Rigid2& p) { return -1e5 * (p.x - 4.0) * (p.x - 4.0); }, 60);
  pf.Resample();
  EXPECT_EQ(static_cast<int>(pf.particles().size()), config.min_particles);
  pf.InitializeAt(Rigid2(4, 3, 0), Eigen::Vector3d(1.5, 1.5, 3.0), 5000);
  pf.Weigh([](const Rigid2&) { return -1.0; }, 60);
  pf.Weigh([](const Rigid2& p) { return p.x > 4 ? 0.0 : -3.0; }, 60);
  pf.Resample();
  EXPECT_GT(static_cast<int>(pf.particles().size()), 2 * config.min_particles);
}

TEST(ParticleFilter, RejectsABadConfiguration) {
  auto field = std::make_shared<const RangeField>(testing::SyntheticRoom());
  ParticleFilterConfig config;
  config.max_particles = config.min_particles - 1;
  EXPECT_THROW(ParticleFilter(field, config), std::invalid_argument);
  EXPECT_THROW(ParticleFilter(nullptr, ParticleFilterConfig{}), std::invalid_argument);
  MclConfig fused;  // the camera models need landmarks
  EXPECT_THROW(
      MonteCarloLocalizer(std::make_shared<const OccupancyGrid>(testing::SyntheticRoom()), fused),
      std::invalid_argument);
}

}  // namespace
}  // namespace classmate::localization
