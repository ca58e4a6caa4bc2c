#include "engine/localization/range_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace classmate::localization {

RangeField::RangeField(const OccupancyGrid& map, int occupied_threshold, int free_threshold)
    : limits_(map.limits) {
  if (map.empty()) throw std::invalid_argument("RangeField: the map is empty");
  const int w = limits_.width, h = limits_.height;
  // distanceTransform measures to the nearest zero pixel: obstacles are 0.
  cv::Mat source(h, w, CV_8U);
  free_.assign(limits_.num_cells(), 0);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t k = limits_.Index({i, j});
      const int v = map.cells[k];
      source.at<unsigned char>(j, i) = v >= occupied_threshold ? 0 : 255;
      free_[k] = v >= 0 && v <= free_threshold ? 1 : 0;
    }
  }
  cv::Mat dist;
  cv::distanceTransform(source, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  distance_.resize(limits_.num_cells());
  const float r = static_cast<float>(limits_.resolution);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) distance_[limits_.Index({i, j})] = dist.at<float>(j, i) * r;
  }
}

double RangeField::ExpectedRange(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                 double z_max) const {
  // In cell units: sphere tracing while the beam is far from obstacles,
  // then an exact cell walk (Amanatides-Woo) near them; back to sphere
  // tracing if the walk gets far from every obstacle again.
  const double inv = 1.0 / limits_.resolution;
  const double ox = (origin.x() - limits_.origin.x()) * inv,
               oy = (origin.y() - limits_.origin.y()) * inv;
  const double t_max = z_max * inv;
  const int w = limits_.width, h = limits_.height;
  const double dx = dir.x(), dy = dir.y();
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dtx = dx != 0 ? std::abs(1.0 / dx) : kInf, dty = dy != 0 ? std::abs(1.0 / dy) : kInf;
  double t = 0.0;
  while (t < t_max) {
    const double px = ox + t * dx, py = oy + t * dy;
    int cx = static_cast<int>(std::floor(px)), cy = static_cast<int>(std::floor(py));
    if (cx < 0 || cy < 0 || cx >= w || cy >= h) return z_max;
    const double d = distance_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(w) +
                               static_cast<std::size_t>(cx)] *
                     inv;
    if (d >= 2.5) {
      // The point lies within 1/sqrt(2) cell of its cell's centre and an
      // obstacle cell reaches 1/sqrt(2) from its own: a circle of radius
      // d - sqrt(2) holds no obstacle.
      t += d - 1.5;
      continue;
    }
    // The cell walk from t.
    double tx = dx != 0 ? t + (sx > 0 ? (cx + 1 - px) : (px - cx)) * dtx : kInf;
    double ty = dy != 0 ? t + (sy > 0 ? (cy + 1 - py) : (py - cy)) * dty : kInf;
    double entered = t;
    for (;;) {
      const std::size_t k =
          static_cast<std::size_t>(cy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(cx);
      const float dk = distance_[k];
      if (dk == 0.0f) return std::min(entered * limits_.resolution, z_max);
      if (dk * inv >= 4.0) break;  // far from obstacles again
      if (tx < ty) {
        entered = tx;
        tx += dtx;
        cx += sx;
      } else {
        entered = ty;
        ty += dty;
        cy += sy;
      }
      if (entered >= t_max) return z_max;
      if (cx < 0 || cy < 0 || cx >= w || cy >= h) return z_max;
    }
    t = entered;
  }
  return z_max;
}

std::vector<Eigen::Vector2d> RangeField::FreeCells(double clearance) const {
  std::vector<Eigen::Vector2d> out;
  for (int j = 0; j < limits_.height; ++j) {
    for (int i = 0; i < limits_.width; ++i) {
      const std::size_t k = limits_.Index({i, j});
      if (free_[k] != 0 && distance_[k] >= clearance) out.push_back(limits_.CenterOf({i, j}));
    }
  }
  return out;
}

}  // namespace classmate::localization
