#pragma once
// Average precision at an IoU threshold, per class, over many images (VOC's
// all-point interpolation; tools/detector/metrics.py computes the same).

#include <vector>

#include "engine/perception/image_truth.h"
#include "engine/perception/yolo_detector.h"

namespace classmate::perception {

class ApAccumulator {
 public:
  explicit ApAccumulator(int classes, float iou = 0.5f)
      : iou_(iou),
        scored_(static_cast<std::size_t>(classes)),
        truths_(static_cast<std::size_t>(classes), 0) {}

  /// One image's detections (any score) against its truth.
  void Add(const std::vector<ImageDetection>& detections, const std::vector<TruthBox>& truth);
  /// AP of one class; negative when the class had no truth.
  double Ap(int cls) const;
  /// Mean over the classes that had truth.
  double MeanAp() const;
  int truths(int cls) const { return truths_[static_cast<std::size_t>(cls)]; }

 private:
  float iou_;
  std::vector<std::vector<std::pair<float, bool>>> scored_;  // per class: (score, true positive)
  std::vector<int> truths_;
};

}  // namespace classmate::perception
