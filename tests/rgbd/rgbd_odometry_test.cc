// RGB-D odometry on frames the simulator renders at known poses (its D455
// profile, depth noise on), and on the real samples in ../shared/data/rgbd.

#include "engine/rgbd/rgbd_odometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/io/rgbd_dataset.h"
#include "engine/sim/rgbd_camera.h"
#include "engine/sim/simulator.h"
#include "engine/world/world_loader.h"
#include "tests/shared_data.h"

namespace classmate::rgbd {
namespace {

double Deg(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle() * 180.0 / M_PI; }

struct Error {
  double m = 0.0, deg = 0.0;
};

Error Compare(const Eigen::Isometry3d& truth, const Eigen::Isometry3d& estimate) {
  const Eigen::Isometry3d e = truth.inverse() * estimate;
  return {e.translation().norm(), Deg(e.linear())};
}

class SimulatedClassroom : public ::testing::Test {
 protected:
  SimulatedClassroom()
      : world_(
            world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml")),
        camera_(world_, sim::CameraProfile::RealsenseD455(640, 480, 15), sim::Random(7)) {}

  // The camera on a robot at (x, y, theta) in the map.
  Eigen::Isometry3d CameraAt(double x, double y, double theta_deg) const {
    Eigen::Isometry3d map_from_base = Eigen::Isometry3d::Identity();
    map_from_base.translation() = Eigen::Vector3d(x, y, 0.0);
    map_from_base.linear() =
        Eigen::AngleAxisd(theta_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return map_from_base * sim::BaseFromCamera(sim::SimConfig{});
  }
  RgbdFrame Render(const Eigen::Isometry3d& map_from_camera,
                   const std::vector<sim::ChildBody>& children = {}) {
    RgbdFrame frame;
    FrameTruth truth;
    camera_.Render(0.0, map_from_camera, children, &frame, &truth);
    return frame;
  }

  world::World world_;
  sim::RgbdCamera camera_;
  OdometryConfig config_;
};

TEST_F(SimulatedClassroom, RecoversARobotsMotionBetweenFrames) {
  // Facing the craft table and the posters from the room's middle; the
  // robot drives 8 cm and turns 3 degrees, as in 1/15 s at speed.
  const Eigen::Isometry3d a = CameraAt(4.5, 4.5, -120.0), b = CameraAt(4.46, 4.43, -117.0);
  const auto fa = Prepare(Render(a), config_), fb = Prepare(Render(b), config_);
  const OdometryResult r = EstimateOdometry(*fa, *fb, config_);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_FALSE(r.used_prior);
  EXPECT_GE(r.inliers, config_.min_inliers);
  const Error e = Compare(a.inverse() * b, r.i_from_j);
  // The simulator's depth noise is independent per pixel (0.005 z^2: 4.5 cm
  // at 3 m), so far pixels' normals are too noisy to pair: overlap stays low.
  EXPECT_GT(r.overlap, 0.3);
  EXPECT_LT(r.free_space, 0.01);
  EXPECT_LT(e.m, 0.005);
  EXPECT_LT(e.deg, 0.15);
}

TEST_F(SimulatedClassroom, FramesThatShareNoViewAreAFailureNotAPose) {
  const auto fa = Prepare(Render(CameraAt(4.5, 3.5, 0.0)), config_);
  const auto fb = Prepare(Render(CameraAt(4.5, 3.5, 180.0)), config_);
  const OdometryResult r = EstimateOdometry(*fa, *fb, config_);
  // Twin chairs and tables may agree on a false motion; the dense check
  // then refuses it. Either way: a failure with its reason, never a pose.
  EXPECT_FALSE(r.ok) << r.inliers << " inliers of " << r.feature_matches << ", overlap "
                     << r.overlap << ", rms " << r.rms_m << ", free space " << r.free_space
                     << ", wide " << r.used_prior << "\n"
                     << r.i_from_j.matrix();
  EXPECT_FALSE(r.failure.empty());
}

// Across the room, facing every way: a small motion is recovered, and the
// view behind the robot is never taken for the view ahead.
TEST_F(SimulatedClassroom, AcrossTheRoomSmallMotionsHoldAndOppositeViewsFail) {
  const double poses[][3] = {{1.5, 1.2, 30},  {4.5, 1.2, 80},  {7.6, 1.3, 140}, {1.4, 5.6, -40},
                             {4.5, 3.8, 200}, {7.5, 3.4, 250}, {2.4, 4.4, 300}, {7.0, 6.1, -100}};
  int held = 0;
  for (const auto& p : poses) {
    const Eigen::Isometry3d a = CameraAt(p[0], p[1], p[2]),
                            b = CameraAt(p[0] + 0.05, p[1] - 0.03, p[2] + 2.0);
    const auto fa = Prepare(Render(a), config_), fb = Prepare(Render(b), config_);
    const OdometryResult r = EstimateOdometry(*fa, *fb, config_);
    if (r.ok) {
      ++held;
      const Error e = Compare(a.inverse() * b, r.i_from_j);
      EXPECT_LT(e.m, 0.01) << p[0] << ", " << p[1] << ", " << p[2];
      EXPECT_LT(e.deg, 0.3) << p[0] << ", " << p[1] << ", " << p[2];
    }
    const auto back = Prepare(Render(CameraAt(p[0], p[1], p[2] + 180.0)), config_);
    const OdometryResult wrong = EstimateOdometry(*fa, *back, config_);
    EXPECT_FALSE(wrong.ok) << p[0] << ", " << p[1] << ", " << p[2] << ": " << wrong.inliers
                           << " inliers, free space " << wrong.free_space;
  }
  EXPECT_GE(held, 7);  // a view of bare wall may find too few features; it says so
}

// A child filling the view's middle, walking ahead of the robot faster
// than it drives: with the wheel odometry as the prior the estimate is the
// robot's motion or a failure, never the child's; a prior that disagrees
// with what the camera sees (a wheel slipping) is a failure too.
TEST_F(SimulatedClassroom, WithAPriorAChildWalkingAheadCannotCarryTheEstimateAway) {
  const Eigen::Isometry3d a = CameraAt(4.5, 4.5, -120.0),
                          b = CameraAt(4.485, 4.474, -120.0);  // 3 cm
  // 0.8 m in front, 35 cm in radius, walking 5 cm a frame: without a prior
  // the estimate follows the child (5 cm off the robot's motion).
  const Eigen::Vector2d ahead(4.5 - 0.8 * 0.5, 4.5 - 0.8 * 0.866);
  const Eigen::Vector2d step(-0.5 * 0.05, -0.866 * 0.05);
  sim::ChildBody child;
  child.radius = 0.35, child.height = 1.1, child.color = {150, 80, 50}, child.object_id = 900;
  child.center = ahead;
  const auto fa = Prepare(Render(a, {child}), config_);
  child.center = ahead + step;
  const auto fb = Prepare(Render(b, {child}), config_);
  const Eigen::Isometry3d truth = a.inverse() * b;
  const OdometryResult r = EstimateOdometry(*fa, *fb, config_, &truth);
  if (r.ok) {
    const Error e = Compare(truth, r.i_from_j);
    EXPECT_LT(e.m, 0.01);
    EXPECT_LT(e.deg, 0.3);
  } else {
    EXPECT_FALSE(r.failure.empty());
  }
  Eigen::Isometry3d slipped = truth;
  slipped.translation() +=
      truth.linear() * Eigen::Vector3d(0.0, 0.0, 0.15);  // 15 cm further than driven
  const OdometryResult s = EstimateOdometry(*fa, *fb, config_, &slipped);
  EXPECT_FALSE(s.ok) << "a pose " << Compare(truth, s.i_from_j).m << " m from the truth";
}

TEST_F(SimulatedClassroom, AFrameIsItsOwnIdentity) {
  const auto f = Prepare(Render(CameraAt(4.5, 4.5, -120.0)), config_);
  const OdometryResult r = EstimateOdometry(*f, *f, config_);
  ASSERT_TRUE(r.ok) << r.failure;
  const Error e = Compare(Eigen::Isometry3d::Identity(), r.i_from_j);
  EXPECT_LT(e.m, 1e-4);
  EXPECT_LT(e.deg, 0.01);
  EXPECT_NEAR(r.overlap, 1.0, 0.02);
}

TEST(RgbdOdometry, RefusesABrokenFrameOrConfiguration) {
  RgbdFrame frame;
  frame.intrinsics = {4, 4, 100.0, 100.0, 2.0, 2.0};
  frame.depth.assign(15, 1000);  // one short
  EXPECT_THROW(Prepare(frame, OdometryConfig{}), std::invalid_argument);
  frame.depth.assign(16, 1000);
  frame.rgb.assign(47, 0);
  EXPECT_THROW(Prepare(frame, OdometryConfig{}), std::invalid_argument);
  frame.rgb.clear();
  frame.intrinsics.fy = 0.0;
  EXPECT_THROW(Prepare(frame, OdometryConfig{}), std::invalid_argument);
  OdometryConfig bad;
  EXPECT_EQ(bad.Validate(), "");
  bad.max_depth = bad.min_depth;
  bad.min_inliers = 2;
  EXPECT_NE(bad.Validate().find("max_depth"), std::string::npos);
  EXPECT_NE(bad.Validate().find("min_inliers"), std::string::npos);
  frame.intrinsics.fy = 100.0;
  const auto prepared = Prepare(frame, OdometryConfig{});
  EXPECT_THROW(EstimateOdometry(*prepared, *prepared, bad), std::invalid_argument);
}

// ---- real data ----

struct PairScore {
  OdometryResult result;
  Error error;
};

std::vector<PairScore> Consecutive(const std::string& relative) {
  const io::RgbdDataset d = io::OpenRgbdDataset(testing::SharedDataPath(relative));
  const OdometryConfig config;
  std::vector<PairScore> out;
  std::shared_ptr<const PreparedFrame> previous;
  for (std::size_t j = 0; j < d.frames.size(); ++j) {
    auto current = Prepare(io::LoadRgbdFrame(d, j), config);
    if (previous) {
      PairScore s;
      s.result = EstimateOdometry(*previous, *current, config);
      s.error =
          Compare(d.frames[j - 1].world_from_camera->inverse() * *d.frames[j].world_from_camera,
                  s.result.i_from_j);
      out.push_back(s);
    }
    previous = current;
  }
  return out;
}

TEST(RgbdOdometryRealData, RedwoodConsecutivePairsToTheMillimetre) {
  CLASSMATE_REQUIRE_SHARED_DATA("rgbd/redwood_sample/trajectory.log");
  const std::vector<PairScore> pairs = Consecutive("rgbd/redwood_sample");
  ASSERT_EQ(pairs.size(), 4u);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ASSERT_TRUE(pairs[k].result.ok) << "pair " << k << ": " << pairs[k].result.failure;
    // Open3D 0.16 on these pairs: 0.7-1.4 mm, 0.01-0.07 deg (docs/benchmarks.md).
    EXPECT_LT(pairs[k].error.m, 0.0015) << "pair " << k;
    EXPECT_LT(pairs[k].error.deg, 0.08) << "pair " << k;
  }
}

TEST(RgbdOdometryRealData, IclNuimOverlappingPairsHoldAndDisjointOnesFail) {
  CLASSMATE_REQUIRE_SHARED_DATA("rgbd/icl_nuim_livingroom/pose.txt");
  const std::vector<PairScore> pairs = Consecutive("rgbd/icl_nuim_livingroom");
  ASSERT_EQ(pairs.size(), 4u);
  for (std::size_t k : {0u, 3u}) {  // frames 1-2 and 4-5 see the same part of the room
    ASSERT_TRUE(pairs[k].result.ok) << "pair " << k << ": " << pairs[k].result.failure;
    EXPECT_LT(pairs[k].error.m, 0.02) << "pair " << k;
    EXPECT_LT(pairs[k].error.deg, 1.5) << "pair " << k;
  }
  for (std::size_t k : {1u, 2u}) {  // 2-3 and 3-4 share no view
    EXPECT_FALSE(pairs[k].result.ok)
        << "pair " << k << " gave a pose " << pairs[k].error.m << " m off";
    EXPECT_FALSE(pairs[k].result.failure.empty());
  }
}

}  // namespace
}  // namespace classmate::rgbd
