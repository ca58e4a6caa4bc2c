#include "engine/perception/recognition_score.h"

#include <algorithm>

namespace classmate::perception {

void ApAccumulator::Add(const std::vector<ImageDetection>& detections,
                        const std::vector<TruthBox>& truth) {
  const int nc = static_cast<int>(truths_.size());
  for (const TruthBox& t : truth) {
    if (t.cls >= 0 && t.cls < nc) ++truths_[static_cast<std::size_t>(t.cls)];
  }
  std::vector<const ImageDetection*> order;
  for (const ImageDetection& d : detections) order.push_back(&d);
  std::sort(order.begin(), order.end(),
            [](const ImageDetection* a, const ImageDetection* b) { return a->score > b->score; });
  std::vector<bool> used(truth.size(), false);
  for (const ImageDetection* d : order) {
    if (d->cls < 0 || d->cls >= nc) continue;
    int best = -1;
    float best_iou = iou_;
    for (std::size_t j = 0; j < truth.size(); ++j) {
      if (used[j] || truth[j].cls != d->cls) continue;
      const float iou = IoU(d->box, truth[j].box);
      if (iou >= best_iou) {
        best_iou = iou;
        best = static_cast<int>(j);
      }
    }
    if (best >= 0) used[static_cast<std::size_t>(best)] = true;
    scored_[static_cast<std::size_t>(d->cls)].emplace_back(d->score, best >= 0);
  }
}

double ApAccumulator::Ap(int cls) const {
  const int n = truths_[static_cast<std::size_t>(cls)];
  if (n == 0) return -1.0;
  std::vector<std::pair<float, bool>> s = scored_[static_cast<std::size_t>(cls)];
  std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> recall, precision;
  int tp = 0, fp = 0;
  for (const auto& [score, hit] : s) {
    (hit ? tp : fp) += 1;
    recall.push_back(static_cast<double>(tp) / n);
    precision.push_back(static_cast<double>(tp) / (tp + fp));
  }
  // Precision made monotone from the right, integrated over recall.
  for (std::size_t i = precision.size(); i-- > 1;)
    precision[i - 1] = std::max(precision[i - 1], precision[i]);
  double ap = 0.0, last_recall = 0.0;
  for (std::size_t i = 0; i < recall.size(); ++i) {
    ap += (recall[i] - last_recall) * precision[i];
    last_recall = recall[i];
  }
  return ap;
}

double ApAccumulator::MeanAp() const {
  double sum = 0.0;
  int n = 0;
  for (int c = 0; c < static_cast<int>(truths_.size()); ++c) {
    const double ap = Ap(c);
    if (ap >= 0.0) {
      sum += ap;
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

}  // namespace classmate::perception
