#include "net/convert.h"

#include <gtest/gtest.h>

#include <cmath>

namespace classmate::net {
namespace {

RgbdFrame Gradient(int w, int h) {
  RgbdFrame f;
  f.stamp = 12.5;
  f.intrinsics = {w, h, 525.0, 525.0, w / 2.0, h / 2.0};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      f.rgb.push_back(static_cast<std::uint8_t>(x * 255 / w));
      f.rgb.push_back(static_cast<std::uint8_t>(y * 255 / h));
      f.rgb.push_back(128);
      f.depth.push_back(static_cast<std::uint16_t>(500 + x + 7 * y));
    }
  }
  return f;
}

TEST(Convert, RgbdRoundTripKeepsDepthExactlyAndColourClosely) {
  const RgbdFrame frame = Gradient(64, 48);
  Eigen::Isometry3d laser_from_camera = Eigen::Isometry3d::Identity();
  laser_from_camera.translation() = Eigen::Vector3d(0.05, 0.0, 0.2);
  const auto message = EncodeRgbd(frame, laser_from_camera, {90, 1});
  ASSERT_TRUE(message);
  EXPECT_EQ(message->color_jpeg().substr(0, 2), "\xff\xd8");  // JPEG SOI
  EXPECT_EQ(message->depth_png().substr(1, 3), "PNG");
  const auto decoded = DecodeRgbd(*message);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->depth, frame.depth);
  ASSERT_EQ(decoded->rgb.size(), frame.rgb.size());
  double error = 0.0;
  for (std::size_t i = 0; i < frame.rgb.size(); ++i) error += std::abs(decoded->rgb[i] - frame.rgb[i]);
  EXPECT_LT(error / frame.rgb.size(), 3.0);
  EXPECT_DOUBLE_EQ(decoded->stamp, 12.5);
  EXPECT_DOUBLE_EQ(decoded->intrinsics.fx, 525.0);
  EXPECT_NEAR(FromProto(message->laser_from_camera()).translation().z(), 0.2, 1e-12);
}

TEST(Convert, CorruptImagesAreRefusedNotCrashed) {
  auto message = EncodeRgbd(Gradient(32, 24), Eigen::Isometry3d::Identity());
  ASSERT_TRUE(message);
  v1::RgbdFrame broken = *message;
  broken.set_color_jpeg("\xff\xd8 not really a jpeg");
  EXPECT_FALSE(DecodeRgbd(broken));
  broken = *message;
  broken.mutable_intrinsics()->set_width(33);  // size disagrees with the images
  EXPECT_FALSE(DecodeRgbd(broken));
  broken = *message;
  broken.set_depth_png(broken.depth_png().substr(0, 30));
  EXPECT_FALSE(DecodeRgbd(broken));
}

TEST(Convert, MismatchedBuffersAreNotEncoded) {
  RgbdFrame frame = Gradient(16, 16);
  frame.depth.pop_back();
  EXPECT_FALSE(EncodeRgbd(frame, Eigen::Isometry3d::Identity()));
}

TEST(Convert, ScanRoundTripKeepsNoReturnAndRejected) {
  LaserScan scan;
  scan.stamp = 3.0;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.5f;
  scan.angle_max = 0.0f;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.ranges = {1.0f, LaserScan::kNoReturn, std::nanf("")};
  const auto back = FromProto(ToProto(scan, Rigid2(0.1, 0.0, 0.0)));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->ranges[0], 1.0f);
  EXPECT_TRUE(std::isinf(back->ranges[1]));
  EXPECT_TRUE(std::isnan(back->ranges[2]));
  v1::LaserScan bad = ToProto(scan, Rigid2());
  bad.add_intensities(1.0f);  // one intensity for three beams
  EXPECT_FALSE(FromProto(bad));
}

}  // namespace
}  // namespace classmate::net
