#include "engine/nav/depth_obstacle_layer.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/nav/depth_test_util.h"

namespace classmate::nav {
namespace {

using testing::Box3;
using testing::CameraOnRobot;
using testing::RenderDepth;

// A table top (0.52-0.55 m) 1.5-2.3 m ahead, a toy (0.1 m) beside the way,
// and a child (1 m tall) further on; the camera on a robot at the origin.
const Box3 kTableTop{{1.5, -0.4, 0.52}, {2.3, 0.4, 0.55}};
const Box3 kToy{{1.2, 0.5, 0.0}, {1.4, 0.7, 0.1}};
const Box3 kChild{{2.6, -0.9, 0.0}, {2.9, -0.6, 1.0}};

MapLimits Limits() { return MapLimits(0.05, Eigen::Vector2d(-1.0, -2.0), 100, 80); }

bool MarkedAt(const DepthObstacleLayer& layer, double x, double y) {
  const Eigen::Array2i cell = layer.limits().CellOf({x, y});
  return layer.Marked(layer.limits().Index(cell));
}

TEST(DepthObstacleLayer, MarksATableTopAboveTheLaserAndAToyBelowItButNotTheFloor) {
  DepthObstacleLayer layer;
  layer.SetLimits(Limits());
  const Eigen::Isometry3d camera = CameraOnRobot(Rigid2(0, 0, 0));
  layer.AddFrame(camera, RenderDepth(camera, {kTableTop, kToy, kChild}));
  EXPECT_TRUE(MarkedAt(layer, 1.52, 0.0));   // the table top's near edge
  EXPECT_TRUE(MarkedAt(layer, 1.52, 0.3));
  EXPECT_TRUE(MarkedAt(layer, 1.22, 0.6));  // the toy
  EXPECT_FALSE(MarkedAt(layer, 1.0, 0.0));  // floor
  EXPECT_FALSE(MarkedAt(layer, 1.0, -0.6));
  EXPECT_FALSE(MarkedAt(layer, 2.0, 1.2));
}

TEST(DepthObstacleLayer, MarksHandedToAnotherLayerCloseTheSameCells) {
  DepthObstacleLayer seen;
  seen.SetLimits(Limits());
  const Eigen::Isometry3d camera = CameraOnRobot(Rigid2(0, 0, 0));
  seen.AddFrame(camera, RenderDepth(camera, {kTableTop, kToy}));
  ASSERT_GT(seen.CountMarked(), 0u);
  DepthObstacleLayer later;  // another navigator, on a grid shifted by whole cells
  later.SetLimits(MapLimits(0.05, Eigen::Vector2d(-1.5, -2.5), 120, 100));
  later.AddMarks(seen.Marks());
  EXPECT_EQ(later.CountMarked(), seen.CountMarked());
  EXPECT_TRUE(MarkedAt(later, 1.22, 0.6));  // the toy
  EXPECT_TRUE(MarkedAt(later, 1.52, 0.0));  // the table top
  EXPECT_FALSE(MarkedAt(later, 1.0, 0.0));
}

TEST(DepthObstacleLayer, AMatSeenFromAfarIsNotMarkedByTheCamerasNoise) {
  // A 2.5 cm mat 2.2-3.0 m ahead and a 10 cm toy box beside it, seen with
  // the D455's depth noise (sigma 0.005 z^2).
  const Box3 mat{{2.2, -0.8, 0.0}, {3.0, 0.4, 0.025}};
  const Box3 toy{{2.4, 0.6, 0.0}, {2.7, 0.9, 0.10}};
  const Eigen::Isometry3d camera = CameraOnRobot(Rigid2(0, 0, 0));
  std::mt19937 rng(3);
  const auto marks = [&](double sigmas) {
    DepthConfig config;
    config.noise_sigmas = sigmas;
    DepthObstacleLayer layer(config);
    layer.SetLimits(Limits());
    for (int k = 0; k < 5; ++k) {
      RgbdFrame frame = RenderDepth(camera, {mat, toy});
      for (std::uint16_t& d : frame.depth) {
        if (d == 0) continue;
        const double z = d / 1000.0;
        std::normal_distribution<double> noise(0.0, 0.005 * z * z);
        d = static_cast<std::uint16_t>(std::lround(1000.0 * std::max(0.01, z + noise(rng))));
      }
      layer.AddFrame(camera, frame);
    }
    int on_mat = 0;
    for (double x = 2.225; x < 3.0; x += 0.05)
      for (double y = -0.775; y < 0.4; y += 0.05) on_mat += MarkedAt(layer, x, y);
    return std::make_pair(on_mat, MarkedAt(layer, 2.42, 0.75) || MarkedAt(layer, 2.47, 0.75));
  };
  const auto [noisy_mat, noisy_toy] = marks(0.0);
  EXPECT_GT(noisy_mat, 0);  // without the margin the noise marks the mat
  const auto [mat_marks, toy_seen] = marks(3.0);
  EXPECT_EQ(mat_marks, 0);
  EXPECT_TRUE(toy_seen);
  (void)noisy_toy;
}

TEST(DepthObstacleLayer, AMarkOutOfViewStaysAndOneSeenThroughGoes) {
  DepthObstacleLayer layer;
  layer.SetLimits(Limits());
  const Eigen::Isometry3d camera = CameraOnRobot(Rigid2(0, 0, 0));
  layer.AddFrame(camera, RenderDepth(camera, {kTableTop, kToy}));
  ASSERT_TRUE(MarkedAt(layer, 1.22, 0.6));
  // Turned away, and close to the toy (below the image): the marks stay.
  for (const Rigid2& pose : {Rigid2(0, 0, M_PI), Rigid2(1.0, 0.6, 0.0)}) {
    const Eigen::Isometry3d away = CameraOnRobot(pose);
    layer.AddFrame(away, RenderDepth(away, {kTableTop}));
    EXPECT_TRUE(MarkedAt(layer, 1.22, 0.6));
  }
  // Someone picked the toy up: the camera sees the floor where it stood.
  for (int frame = 0; frame < layer.config().clear_after; ++frame) {
    layer.AddFrame(camera, RenderDepth(camera, {kTableTop}));
  }
  EXPECT_FALSE(MarkedAt(layer, 1.22, 0.6));
  EXPECT_TRUE(MarkedAt(layer, 1.52, 0.0));  // the table is still there
}

TEST(DepthObstacleLayer, WhatReachesAcrossTheLasersPlaneIsLeftToTheLaser) {
  DepthObstacleLayer layer;
  layer.SetLimits(Limits());
  const Eigen::Isometry3d camera = CameraOnRobot(Rigid2(0, 0, 0));
  layer.AddFrame(camera, RenderDepth(camera, {kTableTop, kToy, kChild}));
  EXPECT_TRUE(MarkedAt(layer, 1.52, 0.0));     // above the plane
  EXPECT_TRUE(MarkedAt(layer, 1.22, 0.6));     // below it
  EXPECT_FALSE(MarkedAt(layer, 2.62, -0.75));  // the child, 0 to 1 m: the laser sees it
}

TEST(DepthObstacleLayer, LeavesOutThePeopleTheTrackerFollowsAndKeepsMarksWhenTheMapGrows) {
  DepthObstacleLayer layer;
  layer.SetLimits(Limits());
  const Eigen::Isometry3d camera = CameraOnRobot(Rigid2(0, 0, 0));
  // A child crouching (0.5 m) where the tracker follows one: left to the tracker.
  const Box3 crouching{{2.6, -0.9, 0.25}, {2.9, -0.6, 0.5}};
  layer.AddFrame(camera, RenderDepth(camera, {kToy, crouching}), {{Eigen::Vector2d(2.75, -0.75), 0.4}});
  EXPECT_FALSE(MarkedAt(layer, 2.62, -0.75));
  EXPECT_TRUE(MarkedAt(layer, 1.22, 0.6));
  layer.SetLimits(MapLimits(0.05, Eigen::Vector2d(-3.0, -3.0), 200, 150));
  EXPECT_TRUE(MarkedAt(layer, 1.22, 0.6));
  EXPECT_FALSE(MarkedAt(layer, 1.0, 0.0));
}

}  // namespace
}  // namespace classmate::nav
