#include "engine/slam/probability_grid.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {

ProbabilityGrid::ProbabilityGrid(double resolution) : resolution_(resolution) {}

Eigen::Array2i ProbabilityGrid::CellOf(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_)),
          static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_))};
}

Eigen::Vector2d ProbabilityGrid::CenterOf(const Eigen::Array2i& cell) const {
  return origin_ + resolution_ * Eigen::Vector2d(cell.x() + 0.5, cell.y() + 0.5);
}

void ProbabilityGrid::SetProbability(const Eigen::Array2i& cell, float p) {
  if (!Contains(cell)) GrowToInclude(CenterOf(cell), CenterOf(cell));
  cells_[Index(cell)] = std::clamp(p, kMinProbability, kMaxProbability);
}

void ProbabilityGrid::GrowToInclude(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  constexpr int kMargin = 32;  // cells added beyond what is needed, to grow rarely
  if (empty()) {
    origin_ = Eigen::Vector2d(std::floor(lo.x() / resolution_) - kMargin, std::floor(lo.y() / resolution_) - kMargin) *
              resolution_;
    width_ = static_cast<int>(std::ceil((hi.x() - origin_.x()) / resolution_)) + kMargin;
    height_ = static_cast<int>(std::ceil((hi.y() - origin_.y()) / resolution_)) + kMargin;
    cells_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0f);
    stamps_.assign(cells_.size(), 0);
    return;
  }
  const Eigen::Array2i a = CellOf(lo), b = CellOf(hi);
  if (Contains(a) && Contains(b)) return;
  const int grow_left = a.x() < 0 ? -a.x() + kMargin : 0;
  const int grow_down = a.y() < 0 ? -a.y() + kMargin : 0;
  const int grow_right = b.x() >= width_ ? b.x() - width_ + 1 + kMargin : 0;
  const int grow_up = b.y() >= height_ ? b.y() - height_ + 1 + kMargin : 0;
  const int new_width = width_ + grow_left + grow_right;
  const int new_height = height_ + grow_down + grow_up;
  std::vector<float> cells(static_cast<std::size_t>(new_width) * static_cast<std::size_t>(new_height), 0.0f);
  std::vector<std::uint32_t> stamps(stamps_.empty() ? 0 : cells.size(), 0);
  for (int y = 0; y < height_; ++y) {
    const std::size_t src = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
    const std::size_t dst = static_cast<std::size_t>(y + grow_down) * static_cast<std::size_t>(new_width) +
                            static_cast<std::size_t>(grow_left);
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(src), width_, cells.begin() + static_cast<std::ptrdiff_t>(dst));
    if (!stamps.empty()) {
      std::copy_n(stamps_.begin() + static_cast<std::ptrdiff_t>(src), width_,
                  stamps.begin() + static_cast<std::ptrdiff_t>(dst));
    }
  }
  cells_.swap(cells);
  stamps_.swap(stamps);
  origin_ -= resolution_ * Eigen::Vector2d(grow_left, grow_down);
  width_ = new_width;
  height_ = new_height;
}

void ProbabilityGrid::Update(const Eigen::Array2i& cell, float observation_probability, std::uint32_t update_stamp) {
  if (!Contains(cell)) return;
  const std::size_t i = Index(cell);
  if (!stamps_.empty()) {
    if (stamps_[i] == update_stamp) return;
    stamps_[i] = update_stamp;
  }
  const float p = cells_[i];
  if (p == 0.0f) {
    cells_[i] = observation_probability;
    return;
  }
  const float odds = p / (1.0f - p) * (observation_probability / (1.0f - observation_probability));
  cells_[i] = std::clamp(odds / (1.0f + odds), kMinProbability, kMaxProbability);
}

double ProbabilityGrid::Interpolate(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  // Continuous cell coordinates with cell centres at integers.
  const double u = (p.x() - origin_.x()) / resolution_ - 0.5;
  const double v = (p.y() - origin_.y()) / resolution_ - 0.5;
  const double x0 = std::floor(u), y0 = std::floor(v);
  const int i = static_cast<int>(x0), j = static_cast<int>(y0);
  // The four closest cell centres R00, R10, R01, R11 (first index x, second y).
  const double m00 = Probability({i, j});
  const double m10 = Probability({i + 1, j});
  const double m01 = Probability({i, j + 1});
  const double m11 = Probability({i + 1, j + 1});
  const double fx = u - x0, fy = v - y0;  // (x - x0)/(x1 - x0), (y - y0)/(y1 - y0)
  // Seed 001, Algorithm 1 step 6:
  //   M(R) ~ fy (fx M11 + (1-fx) M01) + (1-fy) (fx M10 + (1-fx) M00)
  //   dM/dx ~ fy (M11 - M01) + (1-fy) (M10 - M00)
  //   dM/dy ~ fx (M11 - M10) + (1-fx) (M01 - M00)
  if (gradient != nullptr) {
    gradient->x() = (fy * (m11 - m01) + (1.0 - fy) * (m10 - m00)) / resolution_;
    gradient->y() = (fx * (m11 - m10) + (1.0 - fx) * (m01 - m00)) / resolution_;
  }
  return fy * (fx * m11 + (1.0 - fx) * m01) + (1.0 - fy) * (fx * m10 + (1.0 - fx) * m00);
}

double ProbabilityGrid::InterpolateBicubic(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  const double u = (p.x() - origin_.x()) / resolution_ - 0.5;
  const double v = (p.y() - origin_.y()) / resolution_ - 0.5;
  const double x0 = std::floor(u), y0 = std::floor(v);
  const int i = static_cast<int>(x0), j = static_cast<int>(y0);
  // Catmull-Rom weights of the samples at -1, 0, 1, 2 and their derivatives.
  auto weights = [](double t, double w[4], double dw[4]) {
    const double t2 = t * t, t3 = t2 * t;
    w[0] = 0.5 * (-t + 2 * t2 - t3);
    w[1] = 0.5 * (2 - 5 * t2 + 3 * t3);
    w[2] = 0.5 * (t + 4 * t2 - 3 * t3);
    w[3] = 0.5 * (-t2 + t3);
    dw[0] = 0.5 * (-1 + 4 * t - 3 * t2);
    dw[1] = 0.5 * (-10 * t + 9 * t2);
    dw[2] = 0.5 * (1 + 8 * t - 9 * t2);
    dw[3] = 0.5 * (-2 * t + 3 * t2);
  };
  double wx[4], dwx[4], wy[4], dwy[4];
  weights(u - x0, wx, dwx);
  weights(v - y0, wy, dwy);
  double m = 0.0, mx = 0.0, my = 0.0;
  for (int b = 0; b < 4; ++b) {
    for (int a = 0; a < 4; ++a) {
      const double c = Probability({i - 1 + a, j - 1 + b});
      m += wx[a] * wy[b] * c;
      mx += dwx[a] * wy[b] * c;
      my += wx[a] * dwy[b] * c;
    }
  }
  if (gradient != nullptr) *gradient = Eigen::Vector2d(mx, my) / resolution_;
  return m;
}

ProbabilityGrid ProbabilityGrid::CopyForReading() const {
  ProbabilityGrid copy(resolution_);
  copy.origin_ = origin_;
  copy.width_ = width_;
  copy.height_ = height_;
  copy.cells_ = cells_;
  return copy;
}

ProbabilityGrid ProbabilityGrid::FromOccupancy(const OccupancyGrid& map) {
  ProbabilityGrid g(map.limits.resolution);
  g.origin_ = map.limits.origin;
  g.width_ = map.limits.width;
  g.height_ = map.limits.height;
  g.cells_.assign(map.limits.num_cells(), 0.0f);
  for (std::size_t i = 0; i < map.cells.size() && i < g.cells_.size(); ++i) {
    if (map.cells[i] < 0) continue;
    g.cells_[i] = std::clamp(static_cast<float>(map.cells[i]) / 100.0f, kMinProbability, kMaxProbability);
  }
  return g;
}

ProbabilityGrid ProbabilityGrid::FromCells(const MapLimits& limits, std::vector<float> cells) {
  ProbabilityGrid g(limits.resolution);
  g.origin_ = limits.origin;
  g.width_ = limits.width;
  g.height_ = limits.height;
  cells.resize(limits.num_cells(), 0.0f);
  for (float& c : cells) {
    if (c != 0.0f) c = std::clamp(c, kMinProbability, kMaxProbability);
  }
  g.cells_ = std::move(cells);
  return g;
}

ProbabilityGrid ProbabilityGrid::Coarsened() const {
  ProbabilityGrid g(2.0 * resolution_);
  g.origin_ = origin_;
  g.width_ = (width_ + 1) / 2;
  g.height_ = (height_ + 1) / 2;
  g.cells_.assign(static_cast<std::size_t>(g.width_) * static_cast<std::size_t>(g.height_), 0.0f);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const float p = cells_[Index({x, y})];
      float& q = g.cells_[g.Index({x / 2, y / 2})];
      q = std::max(q, p);
    }
  }
  return g;
}

void ProbabilityGrid::FreezeUpdates() {
  stamps_.clear();
  stamps_.shrink_to_fit();
}

}  // namespace classmate::slam
