#pragma once
// Seed 001's single-stage detector on the camera image: a YOLO-family ONNX
// model run through OpenCV's DNN module on the CPU. Reads our own model
// (tools/detector, resources/models/classmate_detector.onnx) and a user's
// YOLOv5 or YOLOv8 export, with class names from a file (one per line):
//   v5: [1, N, 5 + classes]  cx cy w h objectness scores...
//   v8: [1, 4 + classes, N]  cx cy w h scores...   (ours)
// Boxes are in the model's input pixels; the frame is letterboxed into the
// input (aspect kept, grey padding) and boxes are mapped back.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/common/sensor_data.h"
#include "engine/perception/image_truth.h"

namespace classmate::perception {

class DetectorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DetectorConfig {
  std::string model_path;
  std::string names_path;  ///< empty: the model's path with .names for .onnx
  int input_width = 320;   ///< the model's input (a user's v5/v8 export: often 640 x 640)
  int input_height = 240;
  float score_threshold = 0.3f;
  float nms_iou = 0.5f;
  int max_detections = 100;
  enum class Layout { kAuto, kV5, kV8 } layout = Layout::kAuto;
};

struct ImageDetection {
  ImageBox box;  ///< frame pixels
  int cls = 0;   ///< index into names()
  float score = 0.0f;
};

class YoloDetector {
 public:
  /// Loads the model and its names. Throws DetectorError with what is wrong
  /// (no file, not ONNX, an output that is neither layout, a names file
  /// whose count does not match the output).
  explicit YoloDetector(DetectorConfig config);
  ~YoloDetector();
  YoloDetector(YoloDetector&&) noexcept;
  YoloDetector& operator=(YoloDetector&&) noexcept;

  /// Boxes in the frame's pixels, best first, after per-class NMS.
  std::vector<ImageDetection> Detect(const RgbdFrame& frame);
  /// The same on an RGB image (row-major, 3 bytes a pixel).
  std::vector<ImageDetection> Detect(const std::uint8_t* rgb, int width, int height);

  const std::vector<std::string>& names() const;
  DetectorConfig::Layout layout() const;  ///< what the output was read as
  const DetectorConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How many threads OpenCV's parallel loops (the detector's layers among
/// them) may use, process-wide: cv::setNumThreads. On the console's two
/// cores a detector that spreads over both delays the GUI thread's frames;
/// one thread costs it next to nothing (15.1 ms against 15.7 ms median,
/// docs/benchmarks.md). n <= 0: OpenCV's default.
void SetDetectorThreads(int n);

/// Class names, one per line (blank lines and trailing spaces ignored).
/// Throws DetectorError when the file cannot be read or names nothing.
std::vector<std::string> ReadClassNames(const std::string& path);

}  // namespace classmate::perception
