// The RGB-D dataset reader: the three layouts, their poses and intrinsics,
// and a clear error for each way a folder can be broken.

#include "engine/io/rgbd_dataset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/shared_data.h"

namespace classmate::io {
namespace {

namespace fs = std::filesystem;

class Folder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("classmate_rgbd_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  void Write(const std::string& relative, const std::string& text) const {
    fs::create_directories((root_ / relative).parent_path());
    std::ofstream(root_ / relative) << text;
  }
  void Images(const std::string& color, const std::string& depth, int w = 8, int h = 6) const {
    fs::create_directories((root_ / color).parent_path());
    fs::create_directories((root_ / depth).parent_path());
    cv::imwrite((root_ / color).string(), cv::Mat(h, w, CV_8UC3, cv::Scalar(10, 20, 30)));  // BGR
    cv::imwrite((root_ / depth).string(), cv::Mat(h, w, CV_16UC1, cv::Scalar(1234)));
  }
  std::string Expect(const std::string& needle) const {
    try {
      OpenRgbdDataset(root_.string());
    } catch (const RgbdDatasetError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "no error; expected one with '" << needle << "'";
    return "";
  }

  fs::path root_;
};

const char kCamera[] =
    R"({"width": 8, "height": 6, "intrinsic_matrix": [500, 0, 0, 0, 501, 0, 3.5, 2.5, 1]})";
const char kLog[] =
    "0 0 1\n1 0 0 0.1\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"
    "1 1 2\n1 0 0 0.2\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";

TEST_F(Folder, RedwoodLayoutReadsCameraPosesAndNumericOrder) {
  Images("color/2.jpg", "depth/2.png");
  Images("color/10.jpg", "depth/10.png");
  Write("camera_primesense.json", kCamera);
  Write("trajectory.log", kLog);
  const RgbdDataset d = OpenRgbdDataset(root_.string());
  EXPECT_EQ(d.layout, "redwood");
  EXPECT_EQ(d.depth_scale, 1000.0);
  EXPECT_EQ(d.intrinsics.fx, 500.0);
  EXPECT_EQ(d.intrinsics.fy, 501.0);
  EXPECT_EQ(d.intrinsics.cx, 3.5);
  ASSERT_EQ(d.frames.size(), 2u);
  EXPECT_NE(d.frames[0].color_path.find("2.jpg"), std::string::npos);  // 2 before 10
  ASSERT_TRUE(d.frames[1].world_from_camera.has_value());
  EXPECT_DOUBLE_EQ(d.frames[1].world_from_camera->translation().x(), 0.2);

  const RgbdFrame f = LoadRgbdFrame(d, 0);
  ASSERT_EQ(f.depth.size(), 48u);
  EXPECT_EQ(f.depth[0], 1234);
  EXPECT_EQ(f.rgb[0], 30);  // red first: the file's BGR reordered
  EXPECT_EQ(f.rgb[2], 10);
}

TEST_F(Folder, ATrajectoryCutInHalfIsAnErrorNamingTheFile) {
  Images("color/0.jpg", "depth/0.png");
  const std::string log = kLog;
  Write("trajectory.log",
        log.substr(0, log.find("1 0 0 0.2") + 10));  // frame 1: header and one row
  Expect("trajectory.log: ends inside the matrix of frame 1");
  Write("trajectory.log", log.substr(0, log.find("1 0 0 0.2") + 5));  // cut inside a row
  Expect("trajectory.log:7: expected 4 numbers");
}

TEST_F(Folder, ABrokenCameraFileIsAnError) {
  Images("color/0.jpg", "depth/0.png");
  Write("camera_primesense.json", "{\"width\": 8, \"intrin");
  Expect("not an Open3D camera file");
}

TEST_F(Folder, IclLayoutHasAFlippedYAndReportsAMalformedPoseLine) {
  Images("color/1.png", "depth/1.png");
  Images("color/2.png", "depth/2.png");
  Write("pose.txt", "0 0 0 0 0 0 1\n0.5 0 0 0 0 0.7071068 0.7071068\n");
  const RgbdDataset d = OpenRgbdDataset(root_.string());
  EXPECT_EQ(d.layout, "icl-nuim");
  EXPECT_EQ(d.intrinsics.fy, -480.0);
  EXPECT_EQ(d.depth_scale, 5000.0);
  ASSERT_EQ(d.frames.size(), 2u);
  EXPECT_NEAR(d.frames[1].world_from_camera->linear()(1, 0), 1.0, 1e-6);  // 90 deg about z

  Write("pose.txt", "0 0 0 0 0 0 1\n0.5 0 zero 0 0 0 1\n");
  Expect("pose.txt:2: expected 'tx ty tz qx qy qz qw'");
  Write("pose.txt", "0 0 0 0 0 0 0\n");
  Expect("pose.txt:1: quaternion of norm 0");
}

TEST_F(Folder, TumLayoutAssociatesByStampAndInterpolatesTheGroundTruth) {
  Images("rgb/1.000.png", "depth/1.005.png");
  Images("rgb/2.000.png", "depth/2.100.png");  // 100 ms apart: not associated
  Write("rgb.txt", "# colour\n1.000 rgb/1.000.png\n2.000 rgb/2.000.png\n");
  Write("depth.txt", "# depth\n1.005 depth/1.005.png\n2.100 depth/2.100.png\n");
  Write("groundtruth.txt", "# truth\n0.99 0 0 0 0 0 0 1\n1.01 1 0 0 0 0 0 1\n");
  const RgbdDataset d = OpenRgbdDataset(root_.string());
  EXPECT_EQ(d.layout, "tum");
  ASSERT_EQ(d.frames.size(), 1u);
  EXPECT_DOUBLE_EQ(d.frames[0].stamp, 1.005);
  ASSERT_TRUE(d.frames[0].world_from_camera.has_value());
  EXPECT_NEAR(d.frames[0].world_from_camera->translation().x(), 0.75, 1e-9);

  Write("depth.txt", "1.005\n");
  Expect("depth.txt:1: expected 'timestamp filename'");
}

TEST_F(Folder, TumFlatPairsNeedTheirDepthImage) {
  Images("1.png", "1_depth.png");
  cv::imwrite((root_ / "2.png").string(), cv::Mat(6, 8, CV_8UC3));
  const RgbdDataset d = OpenRgbdDataset(root_.string());
  EXPECT_EQ(d.layout, "tum");
  ASSERT_EQ(d.frames.size(), 1u);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("no 2_depth.png"), std::string::npos);
}

TEST_F(Folder, NoLayoutOrNoFolderIsAClearError) {
  Write("notes.txt", "nothing here");
  Expect("no RGB-D layout found");
  EXPECT_THROW(OpenRgbdDataset((root_ / "absent").string()), RgbdDatasetError);
}

TEST_F(Folder, ACorruptOrWrongImageFailsToLoadWithItsName) {
  Images("color/0.jpg", "depth/0.png");
  Images("color/1.jpg", "depth/1.png");
  Images("color/2.jpg", "depth/2.png", 16, 12);
  Write("camera.json", kCamera);
  const std::string cut = (root_ / "depth/0.png").string();
  fs::resize_file(cut, fs::file_size(cut) / 2);
  cv::imwrite((root_ / "depth/1.png").string(),
              cv::Mat(6, 8, CV_8UC1, cv::Scalar(7)));  // 8-bit depth
  const RgbdDataset d = OpenRgbdDataset(root_.string());
  ASSERT_EQ(d.frames.size(), 3u);
  try {
    LoadRgbdFrame(d, 0);
    ADD_FAILURE() << "a half PNG loaded";
  } catch (const RgbdDatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("0.png: not a readable image"), std::string::npos)
        << e.what();
  }
  try {
    LoadRgbdFrame(d, 1);
    ADD_FAILURE() << "an 8-bit depth image loaded";
  } catch (const RgbdDatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("16-bit"), std::string::npos) << e.what();
  }
  try {
    LoadRgbdFrame(d, 2);
    ADD_FAILURE() << "an image of the wrong size loaded";
  } catch (const RgbdDatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("16x12"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadRgbdFrame(d, 3), RgbdDatasetError);
}

TEST(RgbdDatasetRealData, TheSharedSamplesOpenInTheirLayouts) {
  CLASSMATE_REQUIRE_SHARED_DATA("rgbd/icl_nuim_livingroom/pose.txt");
  const RgbdDataset redwood = OpenRgbdDataset(testing::SharedDataPath("rgbd/redwood_sample"));
  EXPECT_EQ(redwood.layout, "redwood");
  EXPECT_EQ(redwood.frames.size(), 5u);
  EXPECT_EQ(redwood.intrinsics.fx, 525.0);
  EXPECT_TRUE(redwood.frames[4].world_from_camera.has_value());
  const RgbdDataset icl = OpenRgbdDataset(testing::SharedDataPath("rgbd/icl_nuim_livingroom"));
  EXPECT_EQ(icl.layout, "icl-nuim");
  EXPECT_EQ(icl.frames.size(), 5u);
  EXPECT_TRUE(icl.warnings.empty());
  const RgbdDataset tum = OpenRgbdDataset(testing::SharedDataPath("rgbd/tum_fr1_pair"));
  EXPECT_EQ(tum.layout, "tum");
  EXPECT_EQ(tum.frames.size(), 2u);
  const RgbdFrame f = LoadRgbdFrame(tum, 0);
  EXPECT_EQ(f.depth.size(), 640u * 480u);
}

}  // namespace
}  // namespace classmate::io
