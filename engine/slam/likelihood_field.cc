#include "engine/slam/likelihood_field.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace classmate::slam {

ProbabilityGrid LikelihoodField(const OccupancyGrid& map, double sigma, int occupied_threshold) {
  const MapLimits& l = map.limits;
  ProbabilityGrid field = ProbabilityGrid::FromOccupancy(map);
  if (map.empty()) return field;
  // distanceTransform measures to the nearest zero pixel: occupied cells are 0.
  cv::Mat free(l.height, l.width, CV_8UC1);
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      free.at<std::uint8_t>(y, x) = map.cells[l.Index({x, y})] >= occupied_threshold ? 0 : 255;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double sigma_cells = sigma / l.resolution;
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      const double d = distance.at<float>(y, x);
      const std::int8_t v = map.cells[l.Index({x, y})];
      if (v < 0 && d > 3.0 * sigma_cells) continue;  // unknown, and no wall near: stays unknown
      const double p = kMinProbability + (kMaxProbability - kMinProbability) *
                                             std::exp(-0.5 * d * d / (sigma_cells * sigma_cells));
      field.SetProbability({x, y}, static_cast<float>(p));
    }
  }
  return field;
}

}  // namespace classmate::slam
