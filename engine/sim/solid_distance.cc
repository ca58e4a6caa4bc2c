#include "engine/sim/solid_distance.h"

#include <algorithm>
#include <cmath>

#include "engine/common/segment_distance.h"

namespace classmate::sim {
SolidDistance::SolidDistance(const world::World& world, double z_min, double z_max) : world_(&world) {
  for (const world::Solid& s : world.solids) {
    Shape shape{s.shape, Eigen::Vector2d::Zero()};
    if (s.shape == world::Solid::Shape::kCylinder) {
      if (s.cylinder.z_max <= z_min || s.cylinder.z_min >= z_max) continue;
      shape.centre = s.cylinder.center;
      shape.radius = s.cylinder.radius;
    } else {
      if (s.box.z_max <= z_min || s.box.z_min >= z_max) continue;
      shape.centre = s.box.center;
      shape.yaw = s.box.yaw;
      shape.half_size = s.box.half_size;
      shape.radius = s.box.half_size.norm();
    }
    shapes_.push_back(shape);
  }
}

double SolidDistance::Distance(const Eigen::Vector2d& p, double search) const {
  double best = search;
  const std::vector<Eigen::Vector2d>& floor = world_->floor;
  if (floor.size() >= 3) {
    if (!world::InsideFloor(*world_, p)) return 0.0;
    for (std::size_t i = 0, j = floor.size() - 1; i < floor.size(); j = i++) {
      best = std::min(best, PointSegmentDistance(p, floor[j], floor[i]));
    }
  }
  for (const Shape& s : shapes_) {
    const Eigen::Vector2d d = p - s.centre;
    if (d.norm() - s.radius >= best) continue;
    if (s.kind == world::Solid::Shape::kCylinder) {
      best = std::min(best, std::max(0.0, d.norm() - s.radius));
      continue;
    }
    // In the box's frame: the distance outside the rectangle (0 inside).
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const Eigen::Vector2d local(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y());
    const Eigen::Vector2d out = (local.cwiseAbs() - s.half_size).cwiseMax(0.0);
    best = std::min(best, out.norm());
  }
  return best;
}

}  // namespace classmate::sim
