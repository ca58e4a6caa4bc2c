#include "engine/sim/rgbd_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/sim/sim_test_util.h"

namespace classmate::sim {
namespace {

using testing::FirstReadings;
using testing::FlatWorld;
using testing::NoiselessConfig;
using testing::WallAt;

constexpr auto kWall = static_cast<std::uint8_t>(world::ObjectClass::kWall);

// With the default mount the camera sits at (0.05, 0, 0.65) looking along +x.
constexpr double kCameraX = 0.05, kCameraZ = 0.65;

TEST(RgbdCamera, D455IntrinsicsFollowTheFieldOfView) {
  const CameraIntrinsics k = CameraProfile::RealsenseD455().Intrinsics();
  EXPECT_EQ(k.width, 320);
  EXPECT_EQ(k.height, 240);
  EXPECT_NEAR(2 * std::atan(160.0 / k.fx) * 180 / M_PI, 87.0, 1e-9);
  EXPECT_NEAR(2 * std::atan(120.0 / k.fy) * 180 / M_PI, 58.0, 1e-9);
  const CameraIntrinsics vga = CameraProfile::RealsenseD455(640, 480, 30).Intrinsics();
  EXPECT_NEAR(vga.fx, 2 * k.fx, 1e-9);
}

TEST(RgbdCamera, WallAtKnownDistanceGivesExpectedDepths) {
  const world::World w = FlatWorld(WallAt(3.0));
  const auto cap = FirstReadings(w, NoiselessConfig());
  ASSERT_EQ(cap.frames.size(), 1u);
  const RgbdFrame& f = cap.frames[0];
  const FrameTruth& t = cap.frame_truths[0];
  ASSERT_EQ(f.depth.size(), 320u * 240u);
  ASSERT_EQ(f.rgb.size(), 3u * 320u * 240u);
  EXPECT_NEAR(t.map_from_camera.translation().x(), kCameraX, 1e-12);
  EXPECT_NEAR(t.map_from_camera.translation().z(), kCameraZ, 1e-12);
  int wall_pixels = 0;
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (t.classes[i] != kWall) continue;
    ++wall_pixels;
    // A wall facing the camera has the same z-depth everywhere.
    EXPECT_NEAR(f.depth[i], 1000.0 * (3.0 - kCameraX), 1.0) << "pixel " << i;
  }
  EXPECT_GT(wall_pixels, 30000);
}

TEST(RgbdCamera, PitchedMountSeesTheFloorAtTheExpectedDistance) {
  const world::World w = FlatWorld(WallAt(5.0));
  SimConfig c = NoiselessConfig();
  c.camera_mount.pitch_deg = 20.0;  // looking down
  c.camera = CameraProfile::RealsenseD455(321, 241, 15);  // a pixel on the optical axis
  c.camera.depth_noise_coefficient = 0.0;
  const auto cap = FirstReadings(w, c);
  const std::size_t centre = 120 * 321 + 160;
  EXPECT_EQ(cap.frame_truths[0].classes[centre], static_cast<std::uint8_t>(world::ObjectClass::kFloor));
  EXPECT_NEAR(cap.frames[0].depth[centre], 1000.0 * kCameraZ / std::sin(20.0 * M_PI / 180), 2.0);
}

TEST(RgbdCamera, GlassGivesNoDepth) {
  const world::World w = FlatWorld(WallAt(3.0, "glass"));
  const auto cap = FirstReadings(w, NoiselessConfig());
  int glass = 0;
  for (std::size_t i = 0; i < cap.frames[0].depth.size(); ++i) {
    if (cap.frame_truths[0].classes[i] != static_cast<std::uint8_t>(world::ObjectClass::kGlass)) continue;
    ++glass;
    EXPECT_EQ(cap.frames[0].depth[i], 0) << "pixel " << i;
  }
  EXPECT_GT(glass, 30000);
}

TEST(RgbdCamera, DarkTooNearAndTooFarGiveNoDepth) {
  for (const auto& [face, material] : {std::pair<double, const char*>{3.0, "dark"}, {0.35, "opaque"},
                                       {6.5, "opaque"}}) {
    SCOPED_TRACE(std::to_string(face) + " " + material);
    const world::World w = FlatWorld(WallAt(face, material));
    const auto cap = FirstReadings(w, NoiselessConfig());
    int wall = 0;
    for (std::size_t i = 0; i < cap.frames[0].depth.size(); ++i) {
      if (cap.frame_truths[0].classes[i] != kWall) continue;
      ++wall;
      EXPECT_EQ(cap.frames[0].depth[i], 0);
    }
    EXPECT_GT(wall, 10000);
  }
}

TEST(RgbdCamera, TableTopAppearsInDepth) {
  const world::World w = FlatWorld(
      "objects:\n  - {type: table, pose: [2, 0, 0], size: [1.0, 0.6], height: 0.55}\n");
  const auto cap = FirstReadings(w, NoiselessConfig());
  const RgbdFrame& f = cap.frames[0];
  const CameraIntrinsics& k = f.intrinsics;
  int top = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * k.width + u);
      if (cap.frame_truths[0].classes[i] != static_cast<std::uint8_t>(world::ObjectClass::kTable) || f.depth[i] == 0) continue;
      const double z = f.depth[i] / f.depth_scale;
      const double height = kCameraZ - (v - k.cy) / k.fy * z;  // optical y points down
      if (height > 0.515 && height < 0.555) ++top;
    }
  }
  EXPECT_GT(top, 200);
}

TEST(RgbdCamera, ToyBelowTheLaserPlaneAppearsInDepth) {
  const world::World w = FlatWorld(
      "objects:\n  - {type: box, class: toy, pose: [1.5, 0, 0], size: [0.3, 0.3, 0.12]}\n");
  const auto cap = FirstReadings(w, NoiselessConfig());
  int toy = 0;
  for (std::size_t i = 0; i < cap.frames[0].depth.size(); ++i) {
    if (cap.frame_truths[0].classes[i] == static_cast<std::uint8_t>(world::ObjectClass::kToy) &&
        cap.frames[0].depth[i] > 0) {
      ++toy;
      // The front face (z = 1.30 m) or the top (up to z = 1.60 m).
      EXPECT_GE(cap.frames[0].depth[i], 1000.0 * (1.35 - kCameraX) - 1.0);
      EXPECT_LE(cap.frames[0].depth[i], 1000.0 * (1.65 - kCameraX) + 1.0);
    }
  }
  EXPECT_GT(toy, 100);
}

TEST(RgbdCamera, DepthNoiseGrowsWithDistanceSquared) {
  for (const double face : {2.0, 4.0}) {
    SCOPED_TRACE(face);
    const world::World w = FlatWorld(WallAt(face));
    SimConfig c = NoiselessConfig();
    c.camera.depth_noise_coefficient = 0.01;
    const auto cap = FirstReadings(w, c);
    const double z = face - kCameraX;
    double sum = 0, sum2 = 0;
    int n = 0;
    for (std::size_t i = 0; i < cap.frames[0].depth.size(); ++i) {
      if (cap.frame_truths[0].classes[i] != kWall) continue;
      const double e = cap.frames[0].depth[i] / 1000.0 - z;
      sum += e;
      sum2 += e * e;
      ++n;
    }
    ASSERT_GT(n, 30000);
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(sd, 0.01 * z * z, 0.04 * 0.01 * z * z);
    EXPECT_NEAR(mean, 0.0, 0.05 * 0.01 * z * z);
  }
}

TEST(RgbdCamera, NoCracksBetweenTriangles) {
  // In a closed room seen with a level camera, every pixel below the horizon
  // shows some surface; a crack between triangles would show "nothing".
  const world::World w = world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
  SimConfig c;
  c.camera_mount.pitch_deg = 0.0;
  Simulator sim(w, c);
  testing::Capture cap;
  for (int k = 0; k < 40; ++k) {
    sim.SetVelocityCommand(0.2, 0.6);
    sim.Advance(0.1, &cap);
  }
  ASSERT_GT(cap.frames.size(), 50u);
  for (std::size_t f = 0; f < cap.frames.size(); ++f) {
    const CameraIntrinsics& k = cap.frames[f].intrinsics;
    int holes = 0;
    for (int v = static_cast<int>(k.cy) + 1; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u)
        holes += cap.frame_truths[f].object_ids[static_cast<std::size_t>(v * k.width + u)] == FrameTruth::kNoObject;
    EXPECT_EQ(holes, 0) << "frame " << f;
  }
}

TEST(RgbdCamera, PostersGiveOrbFeatures) {
  auto orb_count = [](const std::string& extra) {
    const world::World w = FlatWorld(WallAt(2.0) + extra);
    const auto cap = FirstReadings(w, NoiselessConfig());
    const RgbdFrame& f = cap.frames[0];
    cv::Mat rgb(f.intrinsics.height, f.intrinsics.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
    cv::Mat grey;
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
    std::vector<cv::KeyPoint> keypoints;
    cv::ORB::create(500)->detect(grey, keypoints);
    return keypoints.size();
  };
  const std::size_t plain = orb_count("");
  const std::size_t poster = orb_count(
      "posters:\n  - {pose: [2.0, 0, 180], size: [1.4, 0.9], z: 0.25, pattern: 7}\n");
  EXPECT_GT(poster, 100u);
  EXPECT_GT(poster, 3 * plain + 20);
}

}  // namespace
}  // namespace classmate::sim
