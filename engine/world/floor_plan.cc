#include "engine/world/floor_plan.h"

#include <algorithm>
#include <cmath>

namespace classmate::world {

bool FloorPlan::CellOf(const Eigen::Vector2d& p, int* col, int* row) const {
  const Eigen::Vector2d q = (p - origin) / resolution;
  *col = static_cast<int>(std::floor(q.x()));
  *row = static_cast<int>(std::floor(q.y()));
  return *col >= 0 && *row >= 0 && *col < width && *row < height;
}

Eigen::Vector2d FloorPlan::CellCenter(int col, int row) const {
  return origin + resolution * Eigen::Vector2d(col + 0.5, row + 0.5);
}

bool FootprintContains(const Solid& solid, const Eigen::Vector2d& p) {
  if (solid.shape == Solid::Shape::kCylinder) {
    return (p - solid.cylinder.center).squaredNorm() <= solid.cylinder.radius * solid.cylinder.radius;
  }
  const Box& b = solid.box;
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-b.yaw) * (p - b.center);
  return std::abs(local.x()) <= b.half_size.x() && std::abs(local.y()) <= b.half_size.y();
}

namespace {
double ZMin(const Solid& s) { return s.shape == Solid::Shape::kBox ? s.box.z_min : s.cylinder.z_min; }
double ZMax(const Solid& s) { return s.shape == Solid::Shape::kBox ? s.box.z_max : s.cylinder.z_max; }
}  // namespace

FloorPlan RasterizeFloorPlan(const World& world, double resolution, double z_min, double z_max) {
  FloorPlan plan;
  plan.resolution = resolution;
  const Eigen::AlignedBox2d bounds = world.Bounds();
  const double margin = 2.0 * resolution;
  plan.origin = bounds.min() - Eigen::Vector2d(margin, margin);
  plan.width = static_cast<int>(std::ceil((bounds.sizes().x() + 2 * margin) / resolution));
  plan.height = static_cast<int>(std::ceil((bounds.sizes().y() + 2 * margin) / resolution));
  plan.cells.assign(static_cast<std::size_t>(plan.width) * plan.height, FloorPlan::kOutside);

  for (int r = 0; r < plan.height; ++r) {
    for (int c = 0; c < plan.width; ++c) {
      if (InsideFloor(world, plan.CellCenter(c, r))) {
        plan.cells[static_cast<std::size_t>(r) * plan.width + c] = FloorPlan::kFree;
      }
    }
  }

  // Tallest solid wins a cell, so walls draw over the furniture against them.
  std::vector<double> top(plan.cells.size(), -1.0);
  for (const Solid& s : world.solids) {
    if (ZMax(s) < z_min || ZMin(s) > z_max) continue;
    Eigen::AlignedBox2d box;
    if (s.shape == Solid::Shape::kCylinder) {
      const Eigen::Vector2d r(s.cylinder.radius, s.cylinder.radius);
      box.extend(s.cylinder.center - r);
      box.extend(s.cylinder.center + r);
    } else {
      const Eigen::Rotation2Dd rot(s.box.yaw);
      for (const double sx : {-1.0, 1.0})
        for (const double sy : {-1.0, 1.0})
          box.extend(s.box.center + rot * Eigen::Vector2d(sx * s.box.half_size.x(), sy * s.box.half_size.y()));
    }
    int c0, r0, c1, r1;
    plan.CellOf(box.min(), &c0, &r0);
    plan.CellOf(box.max(), &c1, &r1);
    c0 = std::max(c0, 0);
    r0 = std::max(r0, 0);
    c1 = std::min(c1, plan.width - 1);
    r1 = std::min(r1, plan.height - 1);
    // A solid thinner than a cell (a chair leg) still marks the cell holding its centre.
    int centre_c, centre_r;
    plan.CellOf(box.center(), &centre_c, &centre_r);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * plan.width + c;
        const bool covered = FootprintContains(s, plan.CellCenter(c, r)) ||
                             (c == centre_c && r == centre_r);
        if (ZMax(s) > top[i] && covered) {
          top[i] = ZMax(s);
          plan.cells[i] = s.object_id;
        }
      }
    }
  }
  return plan;
}

}  // namespace classmate::world
