#include "engine/slam/hit_density_grid.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {
namespace {

// Separable Gaussian blur of a width x height row-major image.
std::vector<float> Blur(const std::vector<float>& in, int width, int height, double sigma) {
  const int radius = std::max(1, static_cast<int>(std::ceil(2.5 * sigma)));
  std::vector<float> kernel(static_cast<std::size_t>(2 * radius + 1));
  for (int k = -radius; k <= radius; ++k) {
    kernel[static_cast<std::size_t>(k + radius)] =
        static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)));
  }
  auto at = [width](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  };
  std::vector<float> tmp(in.size(), 0.0f), out(in.size(), 0.0f);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float v = in[at(x, y)];
      if (v == 0.0f) continue;
      for (int k = -radius; k <= radius; ++k) {
        const int u = x + k;
        if (u >= 0 && u < width) tmp[at(u, y)] += v * kernel[static_cast<std::size_t>(k + radius)];
      }
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float v = tmp[at(x, y)];
      if (v == 0.0f) continue;
      for (int k = -radius; k <= radius; ++k) {
        const int w = y + k;
        if (w >= 0 && w < height) out[at(x, w)] += v * kernel[static_cast<std::size_t>(k + radius)];
      }
    }
  }
  return out;
}

// Maximum over the (2r+1) x (2r+1) window around every cell (separable).
std::vector<float> LocalMaximum(const std::vector<float>& in, int width, int height, int r) {
  auto at = [width](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  };
  std::vector<float> tmp(in.size(), 0.0f), out(in.size(), 0.0f);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float m = 0.0f;
      for (int u = std::max(0, x - r); u <= std::min(width - 1, x + r); ++u)
        m = std::max(m, in[at(u, y)]);
      tmp[at(x, y)] = m;
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float m = 0.0f;
      for (int w = std::max(0, y - r); w <= std::min(height - 1, y + r); ++w)
        m = std::max(m, tmp[at(x, w)]);
      out[at(x, y)] = m;
    }
  }
  return out;
}

}  // namespace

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
  const int width = grid.width(), height = grid.height();
  std::vector<float> density;
  {
    std::vector<float> counts(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                              0.0f);
    for (const PosedReturns& s : scans) {
      for (const Eigen::Vector2d& p : *s.returns) {
        const Eigen::Array2i c = grid.CellOf(s.pose * p);
        if (grid.Contains(c))
          counts[static_cast<std::size_t>(c.y()) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(c.x())] += 1.0f;
      }
    }
    density = Blur(counts, width, height, sigma_cells);
  }
  const std::vector<float> peak = LocalMaximum(density, width, height, normalise_radius);
  const float floor = static_cast<float>(min_peak);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x);
      if (density[i] <= 0.0f || peak[i] <= 0.0f) continue;
      // A ridge seen by few returns (a passer-by, a stray reflection) stays
      // below one that many scans agree on.
      const float ratio = density[i] / std::max(peak[i], floor);
      grid.SetProbability({x, y}, kMinProbability + (kMaxProbability - kMinProbability) * ratio);
    }
  }
  return grid;
}

}  // namespace classmate::slam
