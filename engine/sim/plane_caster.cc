#include "engine/sim/plane_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace classmate::sim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

PlaneCaster::PlaneCaster(const world::World& world, double height, double cell_size)
    : cell_(cell_size) {
  for (const world::Solid& s : world.solids) {
    Prim p;
    p.object_id = s.object_id;
    p.material = s.material;
    if (s.shape == world::Solid::Shape::kCylinder) {
      if (height < s.cylinder.z_min || height > s.cylinder.z_max) continue;
      p.circle = true;
      p.center = s.cylinder.center;
      p.axis_x = {1.0, 0.0};
      p.half = {s.cylinder.radius, s.cylinder.radius};
    } else {
      if (height < s.box.z_min || height > s.box.z_max) continue;
      p.circle = false;
      p.center = s.box.center;
      p.axis_x = {std::cos(s.box.yaw), std::sin(s.box.yaw)};
      p.half = s.box.half_size;
    }
    prims_.push_back(p);
  }

  const Eigen::AlignedBox2d bounds = world.Bounds();
  origin_ = bounds.min() - Eigen::Vector2d(cell_, cell_);
  nx_ = static_cast<int>(std::ceil(bounds.sizes().x() / cell_)) + 2;
  ny_ = static_cast<int>(std::ceil(bounds.sizes().y() / cell_)) + 2;
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx_) * ny_);
  for (std::size_t i = 0; i < prims_.size(); ++i) {
    const Prim& p = prims_[i];
    const double ext = p.circle ? p.half.x() : p.half.norm();
    const int c0 = std::max(0, static_cast<int>(std::floor((p.center.x() - ext - origin_.x()) / cell_)));
    const int c1 = std::min(nx_ - 1, static_cast<int>(std::floor((p.center.x() + ext - origin_.x()) / cell_)));
    const int r0 = std::max(0, static_cast<int>(std::floor((p.center.y() - ext - origin_.y()) / cell_)));
    const int r1 = std::min(ny_ - 1, static_cast<int>(std::floor((p.center.y() + ext - origin_.y()) / cell_)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) cells[static_cast<std::size_t>(r) * nx_ + c].push_back(static_cast<std::uint32_t>(i));
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    cell_start_[i + 1] = cell_start_[i] + static_cast<std::uint32_t>(cells[i].size());
    indices_.insert(indices_.end(), cells[i].begin(), cells[i].end());
  }
}

double PlaneCaster::Intersect(const Prim& p, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  const Eigen::Vector2d rel = o - p.center;
  if (p.circle) {
    const double r = p.half.x();
    const double b = d.dot(rel);
    const double c = rel.squaredNorm() - r * r;
    if (c <= 0.0) return 0.0;  // inside
    const double disc = b * b - c;
    if (disc < 0.0 || b > 0.0) return kInf;
    return -b - std::sqrt(disc);
  }
  // Slab test in the box frame.
  const Eigen::Vector2d ax = p.axis_x, ay(-ax.y(), ax.x());
  const double ox = rel.dot(ax), oy = rel.dot(ay);
  const double dx = d.dot(ax), dy = d.dot(ay);
  double t0 = -kInf, t1 = kInf;
  const double os[2] = {ox, oy}, ds[2] = {dx, dy}, hs[2] = {p.half.x(), p.half.y()};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(ds[k]) < 1e-12) {
      if (std::abs(os[k]) > hs[k]) return kInf;
      continue;
    }
    double ta = (-hs[k] - os[k]) / ds[k], tb = (hs[k] - os[k]) / ds[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kInf;
  }
  if (t1 < 0.0) return kInf;
  return std::max(t0, 0.0);
}

PlaneHit PlaneCaster::Cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                           double max_range, const std::vector<MovingDisc>& discs) const {
  PlaneHit hit;
  hit.range = kInf;
  double best = max_range;
  auto consider = [&](double t, int object_id, world::Material m) {
    if (t <= best) {
      best = t;
      hit.range = t;
      hit.object_id = object_id;
      hit.material = m;
    }
  };
  for (const MovingDisc& disc : discs) {
    Prim p{true, disc.center, {1.0, 0.0}, {disc.radius, disc.radius}, disc.object_id,
           world::Material::kOpaque};
    consider(Intersect(p, origin, dir), disc.object_id, world::Material::kOpaque);
  }

  // Amanatides & Woo grid traversal.
  const Eigen::Vector2d q = (origin - origin_) / cell_;
  int cx = static_cast<int>(std::floor(q.x())), cy = static_cast<int>(std::floor(q.y()));
  const int step_x = dir.x() >= 0 ? 1 : -1, step_y = dir.y() >= 0 ? 1 : -1;
  const double inv_x = std::abs(dir.x()) > 1e-12 ? 1.0 / std::abs(dir.x()) : kInf;
  const double inv_y = std::abs(dir.y()) > 1e-12 ? 1.0 / std::abs(dir.y()) : kInf;
  double next_x = (step_x > 0 ? (cx + 1 - q.x()) : (q.x() - cx)) * cell_ * inv_x;
  double next_y = (step_y > 0 ? (cy + 1 - q.y()) : (q.y() - cy)) * cell_ * inv_y;
  const double delta_x = cell_ * inv_x, delta_y = cell_ * inv_y;
  // A ray starting outside the grid: clamp it in by skipping empty space.
  double t_cell_start = 0.0;
  while (t_cell_start <= best) {
    if (cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_) {
      const std::size_t cell = static_cast<std::size_t>(cy) * nx_ + cx;
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const Prim& p = prims_[indices_[k]];
        consider(Intersect(p, origin, dir), p.object_id, p.material);
      }
    } else if ((cx < 0 && step_x < 0) || (cy < 0 && step_y < 0) || (cx >= nx_ && step_x > 0) ||
               (cy >= ny_ && step_y > 0)) {
      break;  // leaving the grid for good
    }
    const double t_exit = std::min(next_x, next_y);
    if (best <= t_exit) break;
    t_cell_start = t_exit;
    if (next_x < next_y) {
      next_x += delta_x;
      cx += step_x;
    } else {
      next_y += delta_y;
      cy += step_y;
    }
  }
  return hit;
}

}  // namespace classmate::sim
