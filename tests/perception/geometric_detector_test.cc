// Geometry alone: laser clusters without walls, depth clusters above a
// fitted floor, and the two fused.

#include "engine/perception/geometric_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/random.h"
#include "tests/perception/disc_scan.h"
#include "engine/sim/rgbd_camera.h"
#include "engine/sim/simulator.h"
#include "engine/world/world_loader.h"

namespace classmate::perception {
namespace {

// A 6 m x 4 m room: a toy below the laser, a table, a chair.
const char kRoom[] = R"(
name: perception test room
floor: [[0, 0], [6, 0], [6, 4], [0, 4]]
walls:
  - {points: [[0, 0], [6, 0], [6, 4], [0, 4], [0, 0]], height: 2.5}
objects:
  - {type: box, class: toy, pose: [1.8, 2.0, 0], size: [0.2, 0.2, 0.12]}
  - {type: table, pose: [3.2, 1.2, 0], size: [1.0, 0.6], height: 0.55}
  - {type: chair, pose: [2.6, 2.9, 0]}
robot:
  start: [0.5, 2.0, 0]
)";

using testing::DiscScan;

TEST(GeometricDetector, LaserClustersLeaveTheWallsOut) {
  GeometricDetector g;
  const std::vector<std::pair<Eigen::Vector2d, double>> discs = {{{2.0, 3.0}, 0.2},
                                                                 {{4.5, 1.5}, 0.05}};
  const auto obstacles = g.FromScan(Rigid2(3.0, 3.0, 0.0), DiscScan({3.0, 3.0}, discs));
  ASSERT_EQ(obstacles.size(), 2u);
  for (const auto& [c, radius] : discs) {
    const bool found = std::any_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
      return (o.centre2d() - c).norm() < radius + 0.05 && o.sources == kSourceLidar;
    });
    EXPECT_TRUE(found) << "obstacle at " << c.transpose();
  }
}

class DepthRoom : public ::testing::Test {
 protected:
  DepthRoom() : world_(world::ParseWorld(kRoom, "test")) {}
  // The frame the simulated D455 sees from `base` with the camera pitched by
  // `pitch_error` degrees more than the engine is told.
  RgbdFrame Render(const Rigid2& base, double pitch_error, Eigen::Isometry3d* told) {
    sim::SimConfig config;
    sim::RgbdCamera camera(world_, sim::CameraProfile::RealsenseD455(), sim::Random(3));
    Eigen::Isometry3d map_from_base = Eigen::Isometry3d::Identity();
    map_from_base.translation() << base.x, base.y, 0.0;
    map_from_base.linear() =
        Eigen::AngleAxisd(base.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    *told = map_from_base * sim::BaseFromCamera(config);
    config.camera_mount.pitch_deg += pitch_error;
    RgbdFrame frame;
    FrameTruth truth;
    camera.Render(0.0, map_from_base * sim::BaseFromCamera(config), {}, &frame, &truth);
    return frame;
  }
  world::World world_;
};

TEST_F(DepthRoom, FindsTheToyAndTheTableAboveTheFloor) {
  GeometricDetector g;
  Eigen::Isometry3d map_from_camera;
  const RgbdFrame frame = Render(Rigid2(0.5, 2.0, -0.3), 0.0, &map_from_camera);
  const auto obstacles = g.FromDepth(map_from_camera, frame);
  EXPECT_NEAR(g.floor_plane().w(), 0.0, 0.02);
  EXPECT_GT(g.floor_plane().z(), 0.99);
  const auto near = [&](const Eigen::Vector2d& c, double r) {
    return std::count_if(obstacles.begin(), obstacles.end(),
                         [&](const Obstacle& o) { return (o.centre2d() - c).norm() < r; });
  };
  EXPECT_EQ(near({1.8, 2.0}, 0.2), 1) << "the toy, below the laser";
  EXPECT_GE(near({3.2, 1.2}, 0.5), 1) << "the table";
  for (const Obstacle& o : obstacles) {
    EXPECT_GT(o.max.z(), 0.05) << "no floor cluster at " << o.centre().transpose();
    EXPECT_EQ(o.sources, kSourceDepth);
  }
  const bool toy_box = std::any_of(obstacles.begin(), obstacles.end(), [](const Obstacle& o) {
    return (o.centre2d() - Eigen::Vector2d(1.8, 2.0)).norm() < 0.2 && o.max.z() > 0.08 &&
           o.max.z() < 0.2;
  });
  EXPECT_TRUE(toy_box) << "the toy's box reaches its 0.12 m top";
}

// Obstacles farther than 0.3 m from every object's footprint and from the walls.
long Phantoms(const std::vector<Obstacle>& obstacles) {
  const Eigen::AlignedBox2d objects[] = {
      {Eigen::Vector2d(1.7, 1.9), Eigen::Vector2d(1.9, 2.1)},      // toy
      {Eigen::Vector2d(2.7, 0.9), Eigen::Vector2d(3.7, 1.5)},      // table
      {Eigen::Vector2d(2.44, 2.74), Eigen::Vector2d(2.76, 3.06)},  // chair
  };
  return std::count_if(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
    const Eigen::Vector2d c = o.centre2d();
    if (c.x() < 0.3 || c.x() > 5.7 || c.y() < 0.3 || c.y() > 3.7) return false;
    return std::all_of(std::begin(objects), std::end(objects),
                       [&](const Eigen::AlignedBox2d& b) { return b.exteriorDistance(c) > 0.3; });
  });
}

TEST_F(DepthRoom, AFittedFloorTakesACameraThatIsOffByThreeDegrees) {
  Eigen::Isometry3d map_from_camera;
  const RgbdFrame frame = Render(Rigid2(0.5, 2.0, -0.3), 3.0, &map_from_camera);
  GeometryConfig flat;
  flat.fit_floor_plane = false;
  EXPECT_GT(Phantoms(GeometricDetector(flat).FromDepth(map_from_camera, frame)), 0)
      << "taken at its word, the camera sees the far floor rise out of the margin";
  GeometricDetector fitted;
  const auto obstacles = fitted.FromDepth(map_from_camera, frame);
  EXPECT_LT(fitted.floor_plane().z(), std::cos(2.0 * M_PI / 180.0)) << "the fitted plane is tilted";
  EXPECT_GT(fitted.floor_plane().z(), std::cos(4.0 * M_PI / 180.0));
  EXPECT_EQ(Phantoms(obstacles), 0);
  EXPECT_TRUE(std::any_of(obstacles.begin(), obstacles.end(), [](const Obstacle& o) {
    return (o.centre2d() - Eigen::Vector2d(1.8, 2.0)).norm() < 0.25;
  })) << "and still finds the toy";
}

TEST_F(DepthRoom, FusionJoinsTheTableLegsIntoTheTable) {
  GeometricDetector g;
  Eigen::Isometry3d map_from_camera;
  const RgbdFrame frame = Render(Rigid2(1.6, 1.2, 0.0), 0.0, &map_from_camera);
  const auto depth = g.FromDepth(map_from_camera, frame);

  std::vector<std::pair<Eigen::Vector2d, double>> legs;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) legs.push_back({{3.2 + sx * 0.465, 1.2 + sy * 0.265}, 0.025});
  }
  const auto laser = g.FromScan(Rigid2(1.6, 1.2, 0.0), DiscScan({1.6, 1.2}, legs));
  const auto fused = g.Fuse(laser, depth);
  // Seen at a grazing angle the top comes in strips (rows of pixels 10-20 cm
  // apart on it): the legs join the strips and leg clusters they fall in.
  const long both = std::count_if(fused.begin(), fused.end(), [](const Obstacle& o) {
    return (o.centre2d() - Eigen::Vector2d(3.2, 1.2)).norm() < 0.7 &&
           o.sources == (kSourceLidar | kSourceDepth);
  });
  EXPECT_GE(both, 2);
  const long lidar_only = std::count_if(fused.begin(), fused.end(), [](const Obstacle& o) {
    return o.sources == kSourceLidar && (o.centre2d() - Eigen::Vector2d(3.2, 1.2)).norm() < 0.6;
  });
  EXPECT_EQ(lidar_only, 0) << "every seen leg is the table's";
}

}  // namespace
}  // namespace classmate::perception
