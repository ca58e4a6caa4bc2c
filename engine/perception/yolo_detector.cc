#include "engine/perception/yolo_detector.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

namespace classmate::perception {

void SetDetectorThreads(int n) { cv::setNumThreads(n <= 0 ? -1 : n); }

std::vector<std::string> ReadClassNames(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DetectorError("cannot read the class names file '" + path + "'");
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) names.push_back(line);
  }
  if (names.empty()) throw DetectorError("the class names file '" + path + "' names no class");
  return names;
}

struct YoloDetector::Impl {
  DetectorConfig config;
  cv::dnn::Net net;
  std::vector<std::string> names;
  DetectorConfig::Layout layout = DetectorConfig::Layout::kAuto;
  std::vector<cv::String> outputs;
};

namespace {

std::string NamesPathFor(const DetectorConfig& c) {
  if (!c.names_path.empty()) return c.names_path;
  std::string p = c.model_path;
  const auto dot = p.rfind('.');
  if (dot != std::string::npos && p.find('/', dot) == std::string::npos) p.resize(dot);
  return p + ".names";
}

// What the output's shape says, given the class count.
DetectorConfig::Layout ReadLayout(const cv::Mat& out, int nc) {
  if (out.dims != 3 || out.size[0] != 1) return DetectorConfig::Layout::kAuto;
  if (out.size[1] == 4 + nc && out.size[2] != 4 + nc) return DetectorConfig::Layout::kV8;
  if (out.size[2] == 5 + nc) return DetectorConfig::Layout::kV5;
  return DetectorConfig::Layout::kAuto;
}

}  // namespace

YoloDetector::YoloDetector(DetectorConfig config) : impl_(std::make_unique<Impl>()) {
  impl_->config = std::move(config);
  const DetectorConfig& c = impl_->config;
  if (c.input_width < 32 || c.input_height < 32 || c.input_width > 4096 || c.input_height > 4096) {
    throw DetectorError("the detector's input must be 32..4096 pixels a side");
  }
  if (!std::ifstream(c.model_path))
    throw DetectorError("cannot read the model '" + c.model_path + "'");
  impl_->names = ReadClassNames(NamesPathFor(c));
  try {
    impl_->net = cv::dnn::readNetFromONNX(c.model_path);
  } catch (const cv::Exception& e) {
    throw DetectorError("'" + c.model_path + "' is not an ONNX model OpenCV can run: " + e.msg);
  }
  if (impl_->net.empty()) throw DetectorError("'" + c.model_path + "' holds no network");
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  impl_->outputs = impl_->net.getUnconnectedOutLayersNames();
  // One pass on a grey image: the output's shape tells the layout.
  cv::Mat grey(c.input_height, c.input_width, CV_8UC3, cv::Scalar(114, 114, 114));
  cv::Mat out;
  try {
    impl_->net.setInput(cv::dnn::blobFromImage(grey, 1.0 / 255.0));
    out = impl_->net.forward();
  } catch (const cv::Exception& e) {
    throw DetectorError("the model does not run on a " + std::to_string(c.input_width) + "x" +
                        std::to_string(c.input_height) + " input: " + e.msg);
  }
  const int nc = static_cast<int>(impl_->names.size());
  const DetectorConfig::Layout seen = ReadLayout(out, nc);
  impl_->layout = c.layout == DetectorConfig::Layout::kAuto ? seen : c.layout;
  if (impl_->layout == DetectorConfig::Layout::kAuto ||
      (c.layout != DetectorConfig::Layout::kAuto && seen != c.layout)) {
    std::string shape;
    for (int i = 0; i < out.dims; ++i) shape += (i ? "x" : "") + std::to_string(out.size[i]);
    throw DetectorError("the model's output " + shape + " is neither YOLOv5's [1, N, 5+" +
                        std::to_string(nc) + "] nor YOLOv8's [1, 4+" + std::to_string(nc) +
                        ", N] for the " + std::to_string(nc) + " class names given");
  }
}

YoloDetector::~YoloDetector() = default;
YoloDetector::YoloDetector(YoloDetector&&) noexcept = default;
YoloDetector& YoloDetector::operator=(YoloDetector&&) noexcept = default;

const std::vector<std::string>& YoloDetector::names() const { return impl_->names; }
DetectorConfig::Layout YoloDetector::layout() const { return impl_->layout; }
const DetectorConfig& YoloDetector::config() const { return impl_->config; }

std::vector<ImageDetection> YoloDetector::Detect(const RgbdFrame& frame) {
  if (frame.rgb.size() <
      static_cast<std::size_t>(frame.intrinsics.width) * frame.intrinsics.height * 3)
    return {};
  return Detect(frame.rgb.data(), frame.intrinsics.width, frame.intrinsics.height);
}

std::vector<ImageDetection> YoloDetector::Detect(const std::uint8_t* rgb, int width, int height) {
  const DetectorConfig& c = impl_->config;
  if (rgb == nullptr || width <= 0 || height <= 0) return {};
  // Letterbox: scale to fit, centre, pad with grey.
  const double scale = std::min(static_cast<double>(c.input_width) / width,
                                static_cast<double>(c.input_height) / height);
  const int sw = std::max(1, static_cast<int>(std::lround(width * scale)));
  const int sh = std::max(1, static_cast<int>(std::lround(height * scale)));
  const int ox = (c.input_width - sw) / 2, oy = (c.input_height - sh) / 2;
  const cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb));
  cv::Mat input(c.input_height, c.input_width, CV_8UC3, cv::Scalar(114, 114, 114));
  if (sw == width && sh == height) {
    image.copyTo(input(cv::Rect(ox, oy, sw, sh)));
  } else {
    cv::resize(image, input(cv::Rect(ox, oy, sw, sh)), cv::Size(sw, sh), 0, 0, cv::INTER_LINEAR);
  }
  impl_->net.setInput(cv::dnn::blobFromImage(input, 1.0 / 255.0));  // RGB already: no swap
  cv::Mat out = impl_->net.forward();

  const int nc = static_cast<int>(impl_->names.size());
  const bool v8 = impl_->layout == DetectorConfig::Layout::kV8;
  const int n = v8 ? out.size[2] : out.size[1];
  const int stride = v8 ? 1 : out.size[2];  // between fields of one box
  const int step = v8 ? out.size[2] : 1;    // between consecutive fields
  const float* data = reinterpret_cast<const float*>(out.data);
  std::vector<cv::Rect2d> boxes;
  std::vector<float> scores;
  std::vector<int> classes;
  for (int i = 0; i < n; ++i) {
    const float* p = v8 ? data + i : data + static_cast<std::ptrdiff_t>(i) * stride;
    auto field = [&](int k) { return p[static_cast<std::ptrdiff_t>(k) * step]; };
    const float objectness = v8 ? 1.0f : field(4);
    if (objectness < c.score_threshold) continue;
    int best = 0;
    float best_score = -1.0f;
    for (int k = 0; k < nc; ++k) {
      const float s = field((v8 ? 4 : 5) + k);
      if (s > best_score) {
        best_score = s;
        best = k;
      }
    }
    const float score = objectness * best_score;
    if (score < c.score_threshold) continue;
    const double cx = (field(0) - ox) / scale, cy = (field(1) - oy) / scale;
    const double w = field(2) / scale, h = field(3) / scale;
    boxes.emplace_back(cx - 0.5 * w, cy - 0.5 * h, w, h);
    scores.push_back(score);
    classes.push_back(best);
  }
  // Per-class NMS: offset each class's boxes so that classes never suppress each other.
  std::vector<cv::Rect2d> shifted = boxes;
  const double offset = 4.0 * std::max(width, height);
  for (std::size_t i = 0; i < shifted.size(); ++i) shifted[i].x += offset * classes[i];
  std::vector<int> keep;
  cv::dnn::NMSBoxes(shifted, scores, c.score_threshold, c.nms_iou, keep, 1.0f, c.max_detections);
  std::vector<ImageDetection> result;
  for (const int i : keep) {
    const cv::Rect2d& b = boxes[static_cast<std::size_t>(i)];
    ImageDetection d;
    d.box = {static_cast<float>(std::clamp(b.x, 0.0, static_cast<double>(width))),
             static_cast<float>(std::clamp(b.y, 0.0, static_cast<double>(height))),
             static_cast<float>(std::clamp(b.x + b.width, 0.0, static_cast<double>(width))),
             static_cast<float>(std::clamp(b.y + b.height, 0.0, static_cast<double>(height)))};
    d.cls = classes[static_cast<std::size_t>(i)];
    d.score = scores[static_cast<std::size_t>(i)];
    if (d.box.width() > 0 && d.box.height() > 0) result.push_back(d);
  }
  std::sort(result.begin(), result.end(),
            [](const ImageDetection& a, const ImageDetection& b) { return a.score > b.score; });
  return result;
}

}  // namespace classmate::perception
