// The observation and motion models: each part of seed 000's U as the
// paper defines it, the range field against an exact cell walk, EM that
// finds the parameters a known mixture was drawn from, and the arc model.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "engine/localization/beam_em.h"
#include "engine/localization/beam_model.h"
#include "engine/localization/motion_model.h"
#include "engine/localization/range_field.h"
#include "tests/localization/synthetic_room.h"

namespace classmate::localization {
namespace {

TEST(SeedBeamModel, EachErrorSourceAsTheSeedDefinesIt) {
  const SeedBeamModel m;  // q = 0.4, 0.3, 0.2, 0.1
  EXPECT_DOUBLE_EQ(m.params().q1, 0.4);
  EXPECT_DOUBLE_EQ(m.params().q2, 0.3);
  EXPECT_DOUBLE_EQ(m.params().q3, 0.2);
  EXPECT_DOUBLE_EQ(m.params().q4, 0.1);
  const double z_max = 12.0;
  // U1: Gaussian around z*, none at z_max.
  EXPECT_NEAR(m.U1(3.0, 3.0, z_max), 1.0 / (0.05 * std::sqrt(2 * M_PI)), 1e-9);
  EXPECT_LT(m.U1(3.4, 3.0, z_max), 1e-12);
  EXPECT_EQ(m.U1(z_max, z_max, z_max), 0.0);
  // U2: exponential in z, normalised over (0, z_max); U3: only a no-return; U4: uniform.
  EXPECT_GT(m.U2(0.5, z_max), m.U2(2.0, z_max));
  EXPECT_EQ(m.U2(z_max, z_max), 0.0);
  EXPECT_EQ(m.U3(5.0, z_max), 0.0);
  EXPECT_EQ(m.U3(z_max, z_max), 1.0);
  EXPECT_DOUBLE_EQ(m.U4(5.0, z_max), 1.0 / z_max);
  // The densities integrate to one over (0, z_max).
  double u1 = 0, u2 = 0, u4 = 0;
  const double dz = 1e-4;
  for (double z = dz / 2; z < z_max - 0.02; z += dz) {
    u1 += m.U1(z, 4.0, z_max) * dz;
    u2 += m.U2(z, z_max) * dz;
    u4 += m.U4(z, z_max) * dz;
  }
  EXPECT_NEAR(u1, 1.0, 1e-3);
  EXPECT_NEAR(u2, 1.0, 1e-2);
  EXPECT_NEAR(u4, 1.0, 1e-2);
  EXPECT_DOUBLE_EQ(m.BeamProbability(4.0, 4.0, z_max),
                   0.4 * m.U1(4.0, 4.0, z_max) + 0.3 * m.U2(4.0, z_max) + 0.1 / z_max);
}

TEST(SeedBeamModel, PrefersTheTruePoseAndToleratesAChildInTheWay) {
  const RangeField field(testing::SyntheticRoom());
  std::mt19937_64 rng(3);
  const Rigid2 truth(4.0, 3.0, 0.3);
  LaserScan scan = testing::CastScan(field, truth, 0.01, &rng);
  const BeamSet beams = SelectBeams(scan, 60);
  const SeedBeamModel model;
  const double at_truth = model.LogLikelihood(field, truth, beams);
  EXPECT_GT(at_truth, model.LogLikelihood(field, Rigid2(4.1, 3.0, 0.3), beams));
  EXPECT_GT(at_truth, model.LogLikelihood(field, Rigid2(4.0, 3.0, 0.35), beams));
  // A child blocks a sixth of the beams: the truth still wins (U2 explains short readings).
  for (std::size_t i = 0; i < scan.ranges.size() / 6; ++i) scan.ranges[i] = 0.6f;
  const BeamSet blocked = SelectBeams(scan, 60);
  EXPECT_GT(model.LogLikelihood(field, truth, blocked),
            model.LogLikelihood(field, Rigid2(4.1, 3.0, 0.3), blocked));
  const LikelihoodFieldModel amcl;
  EXPECT_GT(amcl.LogLikelihood(field, truth, beams),
            amcl.LogLikelihood(field, Rigid2(4.1, 3.0, 0.3), beams));
}

// The shortcut that casts no ray where U1 cannot count changes a scan's
// likelihood by no more than the bound it is built on, at good poses and
// bad, with a child in the way.
TEST(SeedBeamModel, SkippingRaysWhereU1IsZeroKeepsTheLikelihood) {
  const RangeField field(testing::SyntheticRoom());
  std::mt19937_64 rng(5);
  const Rigid2 truth(4.0, 3.0, 0.3);
  LaserScan scan = testing::CastScan(field, truth, 0.01, &rng);
  for (std::size_t i = 0; i < scan.ranges.size() / 6; ++i) scan.ranges[i] = 0.6f;
  const BeamSet beams = SelectBeams(scan, 60);
  SeedBeamParams full_params;
  full_params.u1_cutoff = 0.0;
  const SeedBeamModel shortcut, full(full_params);
  std::uniform_real_distribution<double> x(0.5, 7.5), y(0.5, 5.5), a(-M_PI, M_PI);
  std::normal_distribution<double> near(0.0, 0.1);
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const Rigid2 pose = k % 2 == 0 ? Rigid2(x(rng), y(rng), a(rng))
                                   : Rigid2(truth.x + near(rng), truth.y + near(rng),
                                            truth.theta + near(rng));
    const double cut = shortcut.LogLikelihood(field, pose, beams);
    const double exact = full.LogLikelihood(field, pose, beams);
    worst = std::max(worst, std::abs(cut - exact));
  }
  // Per beam, at most log(1 + q1 U1(6 delta) / (q4 / z_max)), tempered.
  EXPECT_LT(worst, 1e-3);
  std::printf("largest change of a scan's log likelihood: %.2e\n", worst);
}

TEST(SelectBeams, DropsTooNearAndReadsNoReturnAsMaxRange) {
  LaserScan scan;
  scan.angle_increment = 0.1f;
  scan.range_min = 0.2f;
  scan.range_max = 10.0f;
  scan.ranges = {1.0f, std::nanf(""), LaserScan::kNoReturn, 0.1f, 11.0f};
  const BeamSet b = SelectBeams(scan, 10);
  ASSERT_EQ(b.ranges.size(), 3u);  // 1.0, inf -> z_max, 11 -> z_max
  EXPECT_EQ(b.ranges[0], 1.0);
  EXPECT_EQ(b.ranges[1], 10.0);
  EXPECT_EQ(b.ranges[2], 10.0);
}

TEST(RangeField, ExpectedRangeMatchesAnExactCellWalk) {
  const OccupancyGrid room = testing::SyntheticRoom();
  const RangeField field(room);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.3, 7.7), y(0.3, 5.7), a(-M_PI, M_PI);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d o(x(rng), y(rng));
    if (field.Distance(o, 0) < 0.1) continue;
    const double angle = a(rng);
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    // The first occupied cell along the beam, walked cell by cell.
    double exact = 12.0;
    const Eigen::Vector2d far = o + 12.0 * dir;
    bool hit = false;
    TraverseRay(room.limits, o, far, [&](const Eigen::Array2i& c) {
      if (hit || !room.limits.Contains(c) || room.at(c) < 65) return;
      hit = true;
      // Where the beam enters that cell's square.
      const Eigen::Vector2d lo = room.limits.CenterOf(c) - Eigen::Vector2d::Constant(0.025);
      double t_enter = 0.0;
      for (int d = 0; d < 2; ++d) {
        if (dir[d] == 0) continue;
        const double t0 = (lo[d] - o[d]) / dir[d], t1 = (lo[d] + 0.05 - o[d]) / dir[d];
        t_enter = std::max(t_enter, std::min(t0, t1));
      }
      exact = t_enter;
    });
    EXPECT_NEAR(field.ExpectedRange(o, dir, 12.0), exact, 1e-6)
        << "from " << o.transpose() << " at " << angle;
    ++checked;
  }
  EXPECT_GT(checked, 1500);
  // Leaving the map reads z_max; so does a beam longer than z_max would need.
  EXPECT_EQ(field.ExpectedRange({4.0, 3.0}, {1.0, 0.0}, 1.0), 1.0);
}

TEST(RangeField, RejectsAnEmptyMap) {
  EXPECT_THROW(RangeField(OccupancyGrid{}), std::invalid_argument);
}

TEST(BeamEm, RecoversTheMixtureASampleWasDrawnFrom) {
  // Readings drawn from q = (0.6, 0.2, 0.15, 0.05), delta 3 cm, lambda 0.5.
  const double z_max = 10.0;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1), where(0.5, 8.0), anywhere(0, z_max);
  std::normal_distribution<double> hit(0, 0.03);
  std::exponential_distribution<double> short_return(0.5);
  std::vector<BeamSample> samples;
  for (int k = 0; k < 40000; ++k) {
    const double z_star = where(rng), u = unit(rng);
    double z;
    if (u < 0.6)
      z = z_star + hit(rng);
    else if (u < 0.8)
      do z = short_return(rng);
      while (z >= z_max);
    else if (u < 0.95)
      z = z_max;
    else
      z = anywhere(rng);
    samples.push_back({z, z_star});
  }
  const BeamEmResult r = LearnSeedBeamParams(samples, z_max);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.params.q1, 0.6, 0.01);
  EXPECT_NEAR(r.params.q3, 0.15, 0.015);
  EXPECT_NEAR(r.params.delta, 0.03, 0.002);
  // A flat exponential and a uniform explain much the same readings: their
  // shares are told apart only loosely, their sum well.
  EXPECT_NEAR(r.params.q2 + r.params.q4, 0.25, 0.015);
  EXPECT_NEAR(r.params.q2, 0.2, 0.05);
  EXPECT_NEAR(r.params.lambda, 0.5, 0.2);
  EXPECT_THROW(LearnSeedBeamParams({}, z_max), std::invalid_argument);
}

TEST(ArcMotion, VelocitiesAreTheIntervalsAverageAndSamplesCentreOnTheOdometry) {
  const Rigid2 delta = ExactArcMotion(0.4, 0.5, 0.2);
  const Eigen::Vector2d vw = ArcVelocities(delta, 0.2);
  EXPECT_NEAR(vw.x(), 0.4, 1e-9);
  EXPECT_NEAR(vw.y(), 0.5, 1e-9);
  EXPECT_NEAR(ArcVelocities(ExactArcMotion(-0.3, 0.1, 0.5), 0.5).x(), -0.3, 1e-9);
  // Without noise the sample is the odometry's motion.
  ArcMotionNoise none;
  none.a1 = none.a2 = none.a3 = none.a4 = none.a5 = none.a6 = none.min_linear = none.min_angular =
      none.lateral = 0.0;
  std::mt19937_64 rng(1);
  const Rigid2 start(1.0, 2.0, 0.5);
  const Rigid2 moved = SampleArcMotion(start, delta, 0.2, none, &rng);
  const Rigid2 expected = start * delta;
  EXPECT_NEAR(moved.x, expected.x, 1e-12);
  EXPECT_NEAR(moved.y, expected.y, 1e-12);
  EXPECT_NEAR(moved.theta, expected.theta, 1e-12);
  // With noise, the mean of many samples is still there, and they spread.
  double mx = 0, my = 0, sx = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Rigid2 p = SampleArcMotion(start, delta, 0.2, ArcMotionNoise{}, &rng);
    mx += p.x / n, my += p.y / n, sx += (p.x - expected.x) * (p.x - expected.x) / n;
  }
  EXPECT_NEAR(mx, expected.x, 1e-3);
  EXPECT_NEAR(my, expected.y, 1e-3);
  EXPECT_GT(std::sqrt(sx), 1e-3);
}

}  // namespace
}  // namespace classmate::localization
