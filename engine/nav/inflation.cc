#include "engine/nav/inflation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace classmate::nav {
const Costmap& Inflation::Inflate(const MapLimits& limits, const std::vector<std::uint8_t>& base,
                                  const std::vector<std::uint8_t>& source) {
  const std::size_t n = limits.num_cells();
  if (base.size() != n || source.size() != n)
    throw std::invalid_argument("Inflation: a layer does not match the map");
  return InflateCells(limits, [&](std::size_t i, std::uint8_t* b, std::uint8_t* s) {
    *b = base[i];
    *s = source[i];
  });
}

const Costmap& Inflation::Restart(const MapLimits& limits) {
  limits_ = limits;
  out_ = Costmap(limits, kNoInformation);
  valid_ = true;
  Recompute(0, 0, limits.width - 1, limits.height - 1, 0);
  return out_;
}

const Costmap& Inflation::Refresh(int x0, int y0, int x1, int y1) {
  if (x1 < 0) {
    last_recomputed_ = 0;
    return out_;
  }
  // Beyond this many cells from a source a cell is free: the window's margin.
  const int margin = static_cast<int>(std::ceil(p_.inflation_radius / limits_.resolution)) + 1;
  Recompute(x0, y0, x1, y1, margin);
  return out_;
}

void Inflation::Recompute(int x0, int y0, int x1, int y1, int margin) {
  const int w = limits_.width, h = limits_.height;
  // The cells whose cost may change, and the window whose sources decide them.
  const int ix0 = std::max(0, x0 - margin), iy0 = std::max(0, y0 - margin);
  const int ix1 = std::min(w - 1, x1 + margin), iy1 = std::min(h - 1, y1 + margin);
  int cx0 = std::max(0, x0 - 2 * margin), cy0 = std::max(0, y0 - 2 * margin);
  int cx1 = std::min(w - 1, x1 + 2 * margin), cy1 = std::min(h - 1, y1 + 2 * margin);
  // A window as large as most of the map costs what the whole map does.
  if (static_cast<double>(cx1 - cx0 + 1) * (cy1 - cy0 + 1) > 0.6 * w * h) {
    cx0 = 0;
    cy0 = 0;
    cx1 = w - 1;
    cy1 = h - 1;
  }
  const int cw = cx1 - cx0 + 1, ch = cy1 - cy0 + 1;
  // OpenCV's exact Euclidean transform measures to the zero pixels.
  cv::Mat sources(ch, cw, CV_8UC1);
  for (int y = 0; y < ch; ++y) {
    const std::size_t row = static_cast<std::size_t>(y + cy0) * static_cast<std::size_t>(w);
    std::uint8_t* dst = sources.ptr<std::uint8_t>(y);
    for (int x = 0; x < cw; ++x)
      dst[x] = source_[row + static_cast<std::size_t>(x + cx0)] ? 0 : 255;
  }
  cv::Mat distance;
  cv::distanceTransform(sources, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double resolution = limits_.resolution;
  std::size_t recomputed = 0;
  for (int y = iy0; y <= iy1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    const float* d = distance.ptr<float>(y - cy0);
    for (int x = ix0; x <= ix1; ++x) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      ++recomputed;
      if (base_[i] == kLethalObstacle) {
        out_.cost[i] = kLethalObstacle;
        continue;
      }
      const double metres = static_cast<double>(d[x - cx0]) * resolution;
      std::uint8_t c = kFreeSpace;
      if (metres <= p_.inscribed_radius) {
        c = kInscribedObstacle;
      } else if (metres <= p_.inflation_radius) {
        c = static_cast<std::uint8_t>(
            std::lround((kInscribedObstacle - 1) *
                        std::exp(-p_.cost_scaling_factor * (metres - p_.inscribed_radius))));
      }
      // Unknown stays unknown: not passable, and "unmapped" in what the navigator says.
      out_.cost[i] = base_[i] == kNoInformation ? kNoInformation : c;
    }
  }
  last_recomputed_ = recomputed;
}

}  // namespace classmate::nav
