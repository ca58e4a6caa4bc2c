// The detector loader: both YOLO output layouts, letterboxing, NMS, clear
// errors for what it cannot use, and the shipped model on rooms it was not
// trained on.

#include "engine/perception/yolo_detector.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/experiment/detection_dataset.h"
#include "engine/perception/detection_classes.h"
#include "engine/world/room_generator.h"

namespace classmate::perception {
namespace {

const std::string kModels = CLASSMATE_TEST_MODELS;

std::string WriteNames(const std::string& name, int n) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream out(path);
  for (int i = 0; i < n; ++i) out << "class" << i << "  \n\n";
  return path;
}

DetectorConfig TestConfig(const std::string& layout, int names = 3) {
  DetectorConfig c;
  c.model_path = kModels + "/yolo_" + layout + ".onnx";
  c.names_path = WriteNames(layout + ".names", names);
  c.input_width = 320;
  c.input_height = 320;
  return c;
}

// The test models' boxes, letterboxed: a 320x240 frame sits 40 px down in the 320x320 input.
void ExpectTestBoxes(const std::vector<ImageDetection>& d) {
  ASSERT_EQ(d.size(), 2u)
      << "the 0.1 box is under the threshold, the shifted duplicate is suppressed";
  EXPECT_EQ(d[0].cls, 1);
  EXPECT_NEAR(d[0].score, 0.9f, 1e-5);
  EXPECT_NEAR(d[0].box.x0, 80.0f, 1e-3);
  EXPECT_NEAR(d[0].box.y0, 10.0f, 1e-3);
  EXPECT_NEAR(d[0].box.x1, 120.0f, 1e-3);
  EXPECT_NEAR(d[0].box.y1, 70.0f, 1e-3);
  EXPECT_EQ(d[1].cls, 0);
  EXPECT_NEAR(d[1].score, 0.6f, 1e-5);
  EXPECT_NEAR(d[1].box.y0, 95.0f, 1e-3);
  EXPECT_NEAR(d[1].box.y1, 125.0f, 1e-3);
}

TEST(YoloDetector, ReadsYolov8Layout) {
  YoloDetector detector(TestConfig("v8"));
  EXPECT_EQ(detector.layout(), DetectorConfig::Layout::kV8);
  EXPECT_EQ(detector.names().size(), 3u);
  EXPECT_EQ(detector.names()[2], "class2");
  const std::vector<std::uint8_t> image(320 * 240 * 3, 90);
  ExpectTestBoxes(detector.Detect(image.data(), 320, 240));
}

TEST(YoloDetector, ReadsYolov5LayoutWithObjectness) {
  YoloDetector detector(TestConfig("v5"));
  EXPECT_EQ(detector.layout(), DetectorConfig::Layout::kV5);
  const std::vector<std::uint8_t> image(320 * 240 * 3, 30);
  ExpectTestBoxes(detector.Detect(image.data(), 320, 240));
}

TEST(YoloDetector, ScalesBoxesBackFromALargerFrame) {
  YoloDetector detector(TestConfig("v8"));
  const std::vector<std::uint8_t> image(640 * 480 * 3, 90);
  const auto d = detector.Detect(image.data(), 640, 480);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].box.x0, 160.0f, 1e-2);
  EXPECT_NEAR(d[0].box.y1, 140.0f, 1e-2);
}

TEST(YoloDetector, ThresholdAndLayoutAreTheCallersToChoose) {
  DetectorConfig c = TestConfig("v8");
  c.score_threshold = 0.05f;
  YoloDetector detector(c);
  const std::vector<std::uint8_t> image(320 * 240 * 3, 90);
  EXPECT_EQ(detector.Detect(image.data(), 320, 240).size(), 3u);
  c.layout = DetectorConfig::Layout::kV5;
  EXPECT_THROW(YoloDetector{c}, DetectorError) << "a v8 output read as v5 is refused, not misread";
}

TEST(YoloDetector, RefusesWhatItCannotUseWithAReason) {
  auto message = [](const DetectorConfig& c) {
    try {
      YoloDetector d(c);
    } catch (const DetectorError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(TestConfig("bad")).find("neither"), std::string::npos);
  EXPECT_NE(message(TestConfig("v8", 5)).find("5 class names"), std::string::npos)
      << "names that do not fit the output";
  DetectorConfig missing = TestConfig("v8");
  missing.model_path = ::testing::TempDir() + "/no_such_model.onnx";
  EXPECT_NE(message(missing).find("cannot read the model"), std::string::npos);
  DetectorConfig garbage = TestConfig("v8");
  garbage.model_path = ::testing::TempDir() + "/garbage.onnx";
  std::ofstream(garbage.model_path) << "this is not a network";
  EXPECT_NE(message(garbage).find("not an ONNX model"), std::string::npos);
  DetectorConfig no_names = TestConfig("v8");
  no_names.names_path = ::testing::TempDir() + "/no_such.names";
  EXPECT_NE(message(no_names).find("cannot read the class names"), std::string::npos);
  DetectorConfig empty_names = TestConfig("v8", 0);
  EXPECT_NE(message(empty_names).find("names no class"), std::string::npos);
}

// The shipped model on generated rooms it was not trained on (training:
// seeds 1000..1199, validation 500000..): children in front of the camera
// are found, and most of the labelled objects are.
TEST(YoloDetector, ShippedModelFindsChildrenInUnseenRooms) {
  DetectorConfig c;
  c.model_path = std::string(CLASSMATE_RESOURCES_DIR) + "/models/classmate_detector.onnx";
  YoloDetector detector(c);
  ASSERT_EQ(detector.names().size(), static_cast<std::size_t>(kNumClasses));
  EXPECT_EQ(detector.names()[0], "child");
  int children = 0, found = 0, objects = 0, objects_found = 0;
  for (std::uint64_t room = 0; room < 4; ++room) {
    const world::World w = world::GenerateRoom(900000 + room);
    experiment::RenderDatasetFrames(
        w, 77 + room, 10, {},
        [&](const RgbdFrame& frame, const FrameTruth&, const std::vector<TruthBox>& truth) {
          const auto boxes = detector.Detect(frame);
          for (const TruthBox& t : truth) {
            if (t.pixels < 600) continue;  // clearly visible
            const bool hit = std::any_of(boxes.begin(), boxes.end(), [&](const ImageDetection& d) {
              return d.cls == t.cls && IoU(d.box, t.box) >= 0.5f;
            });
            ++objects;
            objects_found += hit ? 1 : 0;
            if (t.cls == static_cast<int>(DetectedClass::kChild)) {
              ++children;
              found += hit ? 1 : 0;
            }
          }
        });
  }
  ASSERT_GE(children, 10);
  EXPECT_GE(static_cast<double>(found) / children, 0.9)
      << found << " of " << children << " children";
  EXPECT_GE(static_cast<double>(objects_found) / objects, 0.8)
      << objects_found << " of " << objects;
}

}  // namespace
}  // namespace classmate::perception
