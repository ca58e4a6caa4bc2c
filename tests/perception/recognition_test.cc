// Ground-truth boxes from the simulator's pixels, average precision, and a
// detector box lifted into the map with depth.

#include <gtest/gtest.h>

#include "engine/perception/detection_classes.h"
#include "engine/perception/image_truth.h"
#include "engine/perception/recognition_fusion.h"
#include "engine/perception/recognition_score.h"

namespace classmate::perception {
namespace {

TEST(ImageTruth, BoxesAroundEachObjectsPixels) {
  FrameTruth t;
  const int W = 40, H = 30;
  t.object_ids.assign(W * H, FrameTruth::kNoObject);
  t.classes.assign(W * H, 0);
  auto paint = [&](int x0, int y0, int x1, int y1, int id, world::ObjectClass cls) {
    for (int v = y0; v < y1; ++v) {
      for (int u = x0; u < x1; ++u) {
        t.object_ids[v * W + u] = static_cast<std::uint16_t>(id);
        t.classes[v * W + u] = static_cast<std::uint8_t>(cls);
      }
    }
  };
  paint(2, 3, 12, 20, 5, world::ObjectClass::kChild);
  paint(20, 10, 30, 18, 6, world::ObjectClass::kCubby);
  paint(0, 25, 40, 30, 1, world::ObjectClass::kFloor);  // background
  paint(35, 0, 37, 2, 7, world::ObjectClass::kToy);     // 4 pixels: too few
  const auto boxes = VisibleBoxes(t, W, H);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[0].cls, static_cast<int>(DetectedClass::kChild));
  EXPECT_FLOAT_EQ(boxes[0].box.x0, 2.0f);
  EXPECT_FLOAT_EQ(boxes[0].box.y1, 20.0f);
  EXPECT_EQ(boxes[0].pixels, 170);
  EXPECT_EQ(boxes[1].cls, static_cast<int>(DetectedClass::kShelf))
      << "cubbies are shelves to the detector";
}

TEST(ApAccumulator, PerfectHalfAndRankedDetections) {
  const TruthBox a{{0, 0, 10, 10}, 0, 1, 100, false}, b{{20, 20, 30, 30}, 0, 2, 100, false};
  ApAccumulator perfect(2);
  perfect.Add({{{0, 0, 10, 10}, 0, 0.9f}, {{20, 20, 30, 30}, 0, 0.8f}}, {a, b});
  EXPECT_DOUBLE_EQ(perfect.Ap(0), 1.0);
  EXPECT_LT(perfect.Ap(1), 0.0) << "no truth of class 1";
  EXPECT_DOUBLE_EQ(perfect.MeanAp(), 1.0);
  ApAccumulator half(1);
  half.Add({{{0, 0, 10, 10}, 0, 0.9f}}, {a, b});
  EXPECT_DOUBLE_EQ(half.Ap(0), 0.5);
  // A false positive ranked above the true one: precision 0.5 at recall 0.5.
  ApAccumulator ranked(1);
  ranked.Add({{{50, 50, 60, 60}, 0, 0.95f}, {{1, 0, 11, 10}, 0, 0.9f}}, {a, b});
  EXPECT_DOUBLE_EQ(ranked.Ap(0), 0.25);
}

TEST(RecognitionFusion, LiftsABoxWithDepthAndLabelsTheClusterThere) {
  RgbdFrame frame;
  frame.intrinsics = {64, 48, 50.0, 50.0, 32.0, 24.0};
  frame.depth.assign(64 * 48, 0);
  for (int v = 10; v < 40; ++v) {
    for (int u = 20; u < 44; ++u) frame.depth[v * 64 + u] = 2000;  // 2 m away
  }
  // Camera at 0.5 m height looking along map x.
  Eigen::Isometry3d map_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  map_from_camera.linear() = R;
  map_from_camera.translation() << 0, 0, 0.5;
  const ImageDetection d{{20, 10, 44, 40}, 0, 0.8f};
  Obstacle lifted;
  ASSERT_TRUE(LiftDetection(d, map_from_camera, frame, {}, &lifted));
  EXPECT_NEAR(lifted.min.x(), 2.0, 1e-6);
  EXPECT_NEAR(lifted.centre().y(), 0.0, 1e-6);
  EXPECT_EQ(lifted.sources, kSourceDetector | kSourceDepth);

  Obstacle cluster;
  cluster.min << 2.0, -0.2, 0.0;
  cluster.max << 2.3, 0.2, 1.0;
  cluster.sources = kSourceDepth;
  Obstacle elsewhere = cluster;
  elsewhere.min.y() += 3.0;
  elsewhere.max.y() += 3.0;
  const auto fused = FuseDetections({cluster, elsewhere}, {d}, map_from_camera, frame);
  ASSERT_EQ(fused.size(), 2u) << "the box matched: no obstacle of its own";
  EXPECT_EQ(fused[0].cls, 0);
  EXPECT_EQ(fused[0].sources, kSourceDepth | kSourceDetector);
  EXPECT_EQ(fused[1].cls, -1);
  // Nothing there: the box becomes an obstacle of its own.
  const auto alone = FuseDetections({elsewhere}, {d}, map_from_camera, frame);
  ASSERT_EQ(alone.size(), 2u);
  EXPECT_EQ(alone[1].cls, 0);
}

}  // namespace
}  // namespace classmate::perception
