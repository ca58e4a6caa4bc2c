#include "engine/sim/clearance_map.h"

#include <algorithm>
#include <cmath>

#include "engine/world/floor_plan.h"

namespace classmate::sim {
namespace {

double ZMin(const world::Solid& s) {
  return s.shape == world::Solid::Shape::kBox ? s.box.z_min : s.cylinder.z_min;
}
double ZMax(const world::Solid& s) {
  return s.shape == world::Solid::Shape::kBox ? s.box.z_max : s.cylinder.z_max;
}

}  // namespace

ClearanceMap::ClearanceMap(const world::World& w, double resolution, double z_min, double z_max)
    : resolution_(resolution) {
  const Eigen::AlignedBox2d bounds = w.Bounds();
  const double margin = 3.0 * resolution;
  origin_ = bounds.min() - Eigen::Vector2d(margin, margin);
  width_ = static_cast<int>(std::ceil((bounds.sizes().x() + 2 * margin) / resolution));
  height_ = static_cast<int>(std::ceil((bounds.sizes().y() + 2 * margin) / resolution));
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  constexpr float kFar = 1e6f;
  dist_.assign(n, kFar);

  // Blocked cells: off the floor, or overlapping a solid in the band. Solids
  // are grown by half a cell diagonal so thin legs are never missed.
  std::vector<char> blocked(n, 0);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c)
      if (!world::InsideFloor(w, CellCenter(c, r))) blocked[static_cast<std::size_t>(r) * width_ + c] = 1;
  const double grow = resolution * 0.7072;
  for (world::Solid s : w.solids) {
    if (ZMax(s) <= z_min || ZMin(s) >= z_max) continue;
    Eigen::Vector2d lo, hi;
    if (s.shape == world::Solid::Shape::kCylinder) {
      s.cylinder.radius += grow;
      const Eigen::Vector2d rr(s.cylinder.radius, s.cylinder.radius);
      lo = s.cylinder.center - rr;
      hi = s.cylinder.center + rr;
    } else {
      s.box.half_size += Eigen::Vector2d(grow, grow);
      const double ext = s.box.half_size.norm();
      lo = s.box.center - Eigen::Vector2d(ext, ext);
      hi = s.box.center + Eigen::Vector2d(ext, ext);
    }
    int c0, r0, c1, r1;
    CellOf(lo, &c0, &r0);
    CellOf(hi, &c1, &r1);
    for (int r = std::max(r0, 0); r <= std::min(r1, height_ - 1); ++r)
      for (int c = std::max(c0, 0); c <= std::min(c1, width_ - 1); ++c)
        if (world::FootprintContains(s, CellCenter(c, r))) blocked[static_cast<std::size_t>(r) * width_ + c] = 1;
  }

  // Two-pass chamfer distance transform (weights 1 and sqrt 2, in cells).
  for (std::size_t i = 0; i < n; ++i) if (blocked[i]) dist_[i] = 0.0f;
  const float d1 = 1.0f, d2 = 1.41421356f;
  auto at = [&](int c, int r) -> float& { return dist_[static_cast<std::size_t>(r) * width_ + c]; };
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      float& d = at(c, r);
      if (c > 0) d = std::min(d, at(c - 1, r) + d1);
      if (r > 0) {
        d = std::min(d, at(c, r - 1) + d1);
        if (c > 0) d = std::min(d, at(c - 1, r - 1) + d2);
        if (c + 1 < width_) d = std::min(d, at(c + 1, r - 1) + d2);
      }
    }
  }
  for (int r = height_ - 1; r >= 0; --r) {
    for (int c = width_ - 1; c >= 0; --c) {
      float& d = at(c, r);
      if (c + 1 < width_) d = std::min(d, at(c + 1, r) + d1);
      if (r + 1 < height_) {
        d = std::min(d, at(c, r + 1) + d1);
        if (c + 1 < width_) d = std::min(d, at(c + 1, r + 1) + d2);
        if (c > 0) d = std::min(d, at(c - 1, r + 1) + d2);
      }
    }
  }
  // Cells to metres; the obstacle starts half a cell before the blocked centre.
  for (float& d : dist_) {
    d = d >= kFar ? kFar : std::max(0.0f, static_cast<float>((d - 0.5) * resolution));
  }
}

bool ClearanceMap::CellOf(const Eigen::Vector2d& p, int* col, int* row) const {
  const Eigen::Vector2d q = (p - origin_) / resolution_;
  *col = static_cast<int>(std::floor(q.x()));
  *row = static_cast<int>(std::floor(q.y()));
  return *col >= 0 && *row >= 0 && *col < width_ && *row < height_;
}

double ClearanceMap::Clearance(const Eigen::Vector2d& p) const {
  int c, r;
  if (!CellOf(p, &c, &r)) return 0.0;
  return at(c, r);
}

bool ClearanceMap::SegmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                double radius) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * resolution_))));
  for (int i = 0; i <= steps; ++i) {
    if (Clearance(a + (b - a) * (static_cast<double>(i) / steps)) < radius) return false;
  }
  return true;
}

}  // namespace classmate::sim
