// The 3D map: voxels merge what falls in them, memory stays bounded,
// people are left out, and the PLY file round-trips and refuses what is
// broken; `classmate cloud` on a short simulated session.

#include "engine/rgbd/voxel_cloud.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/io/ply_file.h"
#include "tests/run_classmate.h"

namespace classmate::rgbd {
namespace {

// A 40 x 30 frame looking at a wall 2 m away, all one colour.
RgbdFrame Wall(std::uint8_t red = 200) {
  RgbdFrame f;
  f.intrinsics = {40, 30, 20.0, 20.0, 19.5, 14.5};
  f.depth.assign(40 * 30, 2000);
  f.rgb.assign(40 * 30 * 3, 10);
  for (std::size_t i = 0; i < 40 * 30; ++i) f.rgb[3 * i] = red;
  return f;
}

TEST(VoxelCloud, OneMeanPointPerVoxelAndTheSameFrameTwiceAddsNone) {
  VoxelCloudConfig c;
  c.stride = 1;
  c.voxel = 0.1;
  VoxelCloud cloud(c);
  cloud.AddFrame(Wall(), Eigen::Isometry3d::Identity());
  const std::size_t n = cloud.size();
  // The wall at z = 2 m spans 4 m x 3 m at 10 cm (pixels are 10 cm apart there).
  EXPECT_GT(n, 900u);
  EXPECT_LT(n, 1300u);
  cloud.AddFrame(Wall(100), Eigen::Isometry3d::Identity());
  EXPECT_EQ(cloud.size(), n);
  const std::vector<ColouredPoint> points = cloud.Points();
  ASSERT_EQ(points.size(), n);
  for (const ColouredPoint& p : points) {
    EXPECT_NEAR(p.xyz.z(), 2.0, 1e-5);
    EXPECT_EQ(p.r, 150);  // the mean of 200 and 100
    EXPECT_EQ(p.g, 10);
  }
}

TEST(VoxelCloud, PointsTakenBackLeaveWhatTheOthersHold) {
  VoxelCloudConfig c;
  c.stride = 1;
  c.voxel = 0.1;
  VoxelCloud red(c), both(c);
  red.AddFrame(Wall(200), Eigen::Isometry3d::Identity());
  const std::vector<ColouredPoint> red_points = red.Points();
  // A blue wall 1 m to the side, overlapping the red one's right part.
  VoxelCloud blue_only(c);
  RgbdFrame blue = Wall(0);
  Eigen::Isometry3d aside = Eigen::Isometry3d::Identity();
  aside.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  blue_only.AddFrame(blue, aside);
  const std::vector<ColouredPoint> blue_points = blue_only.Points();
  both.AddPoints(red_points, Eigen::Isometry3d::Identity());
  both.AddPoints(blue_points, Eigen::Isometry3d::Identity());
  EXPECT_GT(both.size(), red.size());
  both.RemovePoints(red_points, Eigen::Isometry3d::Identity());
  ASSERT_EQ(both.size(), blue_only.size()) << "the red wall's own voxels are gone, the shared ones stay";
  const std::vector<ColouredPoint> left = both.Points();
  for (std::size_t i = 0; i < left.size(); ++i) {
    EXPECT_EQ(left[i].r, 0) << "what is left is the blue wall's colour";
    EXPECT_NEAR(left[i].xyz.x(), blue_points[i].xyz.x(), 1e-4);
  }
}

TEST(VoxelCloud, MemoryIsBoundedAndWhatDoesNotFitIsCounted) {
  VoxelCloudConfig c;
  c.stride = 1;
  c.voxel = 0.01;
  c.max_voxels = 100;
  VoxelCloud cloud(c);
  cloud.AddFrame(Wall(), Eigen::Isometry3d::Identity());
  EXPECT_EQ(cloud.size(), 100u);
  EXPECT_GT(cloud.dropped(), 1000u);
}

TEST(VoxelCloud, InvalidDepthFarPointsAndPeopleAreLeftOut) {
  VoxelCloudConfig c;
  c.stride = 1;
  RgbdFrame f = Wall();
  f.depth.assign(f.depth.size(), 0);  // no depth
  VoxelCloud cloud(c);
  cloud.AddFrame(f, Eigen::Isometry3d::Identity());
  EXPECT_EQ(cloud.size(), 0u);
  f.depth.assign(f.depth.size(), 9000);  // 9 m: beyond max_depth
  cloud.AddFrame(f, Eigen::Isometry3d::Identity());
  EXPECT_EQ(cloud.size(), 0u);
  // A person standing in the whole view (the disc covers every point).
  cloud.AddFrame(Wall(), Eigen::Isometry3d::Identity(), {{Eigen::Vector2d(0.0, 0.0), 10.0}});
  EXPECT_EQ(cloud.size(), 0u);
  f.depth.resize(10);  // a broken frame: nothing, no crash
  cloud.AddFrame(f, Eigen::Isometry3d::Identity());
  EXPECT_EQ(cloud.size(), 0u);
}

TEST(PlyFile, RoundTripsAndRefusesACutOrForeignFile) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("classmate_ply_" + std::to_string(::getpid()) + ".ply"))
                               .string();
  std::vector<ColouredPoint> points(3);
  points[1].xyz = Eigen::Vector3f(1.5f, -2.0f, 0.25f);
  points[1].r = 9, points[1].g = 99, points[1].b = 199;
  io::WritePly(path, points);
  const std::vector<ColouredPoint> back = io::ReadPly(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].xyz, points[1].xyz);
  EXPECT_EQ(back[1].b, 199);
  std::filesystem::resize_file(path,
                               std::filesystem::file_size(path) - 20);  // cut in half a vertex
  EXPECT_THROW(io::ReadPly(path), io::PlyError);
  std::ofstream(path) << "solid cube\nfacet normal 0 0 1\n";  // an STL file
  EXPECT_THROW(io::ReadPly(path), io::PlyError);
  std::filesystem::remove(path);
}

TEST(CloudCli, ASimulatedSessionBecomesAColouredCloud) {
  using testing::RunClassmate;
  const std::string base =
      (std::filesystem::temp_directory_path() / ("classmate_cloud_" + std::to_string(::getpid())))
          .string();
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";
  ASSERT_EQ(RunClassmate("sim --world " + world + " --duration 5 --seed 3 --out " + base + ".cms")
                .exit_code,
            0);
  for (const char* poses : {"slam", "truth"}) {
    const auto r =
        RunClassmate("cloud --input " + base + ".cms --out " + base + ".ply --poses " + poses);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.LastLine());
    EXPECT_GE(j.at("frames").get<int>(), 70) << poses;
    const std::vector<ColouredPoint> cloud = io::ReadPly(base + ".ply");
    EXPECT_EQ(cloud.size(), j.at("points").get<std::size_t>());
    EXPECT_GT(cloud.size(), 50000u);
    // The room is 9 m x 7 m x 2.6 m: nothing far outside it (SLAM's frame
    // starts at the robot, a metre or two in).
    for (std::size_t k = 0; k < cloud.size(); k += 97) EXPECT_LT(cloud[k].xyz.norm(), 14.0f);
  }
  ASSERT_EQ(
      RunClassmate("sim --world " + world + " --duration 2 --no-camera --out " + base + "_2.cms")
          .exit_code,
      0);
  EXPECT_EQ(RunClassmate("cloud --input " + base + "_2.cms --out " + base + "_2.ply").exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(base + "_2.ply"));
  EXPECT_EQ(RunClassmate("cloud --input " + base + ".cms").exit_code, 2);
  for (const char* suffix : {".cms", ".ply", "_2.cms"}) std::filesystem::remove(base + suffix);
}

}  // namespace
}  // namespace classmate::rgbd
