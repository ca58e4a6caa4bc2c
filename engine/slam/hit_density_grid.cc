#include "engine/slam/hit_density_grid.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace classmate::slam {

ProbabilityGrid BuildHitDensityGrid(const std::vector<PosedReturns>& scans, double resolution,
                                    double sigma_cells, int normalise_radius, double min_peak) {
  ProbabilityGrid grid(resolution);
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  bool any = false;
  for (const PosedReturns& s : scans) {
    for (const Eigen::Vector2d& p : *s.returns) {
      const Eigen::Vector2d q = s.pose * p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
      any = true;
    }
  }
  if (!any) return grid;
  grid.GrowToInclude(lo, hi);
  grid.FreezeUpdates();  // filled by SetProbability only: no update stamps

  // Returns per cell (rows are y), blurred with a Gaussian scaled so that a
  // lone return peaks at 1: densities and `min_peak` count returns.
  cv::Mat1f density(grid.height(), grid.width(), 0.0f);
  for (const PosedReturns& s : scans) {
    for (const Eigen::Vector2d& p : *s.returns) {
      const Eigen::Array2i c = grid.CellOf(s.pose * p);
      if (grid.Contains(c)) density(c.y(), c.x()) += 1.0f;
    }
  }
  const int size = 2 * std::max(1, static_cast<int>(std::ceil(2.5 * sigma_cells))) + 1;
  const cv::Mat kernel = cv::getGaussianKernel(size, sigma_cells, CV_32F);
  const float centre = kernel.at<float>(size / 2);
  cv::sepFilter2D(density, density, CV_32F, kernel, kernel, cv::Point(-1, -1), 0.0,
                  cv::BORDER_CONSTANT);
  density /= centre * centre;
  // The largest density within normalise_radius cells (a dilation).
  cv::Mat1f peak;
  cv::dilate(density, peak,
             cv::getStructuringElement(
                 cv::MORPH_RECT, cv::Size(2 * normalise_radius + 1, 2 * normalise_radius + 1)));

  const float floor = static_cast<float>(min_peak);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const float d = density(y, x), m = peak(y, x);
      if (d <= 1e-6f || m <= 0.0f) continue;
      // A ridge seen by few returns (a passer-by, a stray reflection) stays
      // below one that many scans agree on.
      grid.SetProbability(
          {x, y}, kMinProbability + (kMaxProbability - kMinProbability) * d / std::max(m, floor));
    }
  }
  return grid;
}

}  // namespace classmate::slam
