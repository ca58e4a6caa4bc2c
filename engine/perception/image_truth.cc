#include "engine/perception/image_truth.h"

#include <algorithm>
#include <unordered_map>

#include "engine/perception/detection_classes.h"

namespace classmate::perception {

float IoU(const ImageBox& a, const ImageBox& b) {
  const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const float h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  if (w <= 0 || h <= 0) return 0.0f;
  const float inter = w * h;
  return inter / (a.area() + b.area() - inter);
}

std::vector<TruthBox> VisibleBoxes(const FrameTruth& truth, int width, int height,
                                   const TruthOptions& options) {
  struct Extent {
    int x0, y0, x1, y1, pixels, cls;
  };
  std::unordered_map<int, Extent> by_id;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (truth.object_ids.size() < n || truth.classes.size() < n) return {};
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(u);
      const std::uint16_t id = truth.object_ids[i];
      if (id == FrameTruth::kNoObject) continue;
      const auto cls = DetectedClassOf(static_cast<world::ObjectClass>(truth.classes[i]));
      if (!cls) continue;
      auto [it, fresh] = by_id.try_emplace(id, Extent{u, v, u, v, 0, static_cast<int>(*cls)});
      Extent& e = it->second;
      (void)fresh;
      e.x0 = std::min(e.x0, u);
      e.y0 = std::min(e.y0, v);
      e.x1 = std::max(e.x1, u);
      e.y1 = std::max(e.y1, v);
      ++e.pixels;
    }
  }
  std::vector<TruthBox> out;
  for (const auto& [id, e] : by_id) {
    TruthBox t;
    t.box = {static_cast<float>(e.x0), static_cast<float>(e.y0), static_cast<float>(e.x1 + 1),
             static_cast<float>(e.y1 + 1)};
    t.cls = e.cls;
    t.object_id = id;
    t.pixels = e.pixels;
    t.truncated = e.x0 == 0 || e.y0 == 0 || e.x1 == width - 1 || e.y1 == height - 1;
    if (t.pixels < options.min_pixels) continue;
    if (std::min(t.box.width(), t.box.height()) < options.min_side) continue;
    out.push_back(t);
  }
  std::sort(out.begin(), out.end(),
            [](const TruthBox& a, const TruthBox& b) { return a.object_id < b.object_id; });
  return out;
}

}  // namespace classmate::perception
