#include "engine/world/floor_plan.h"

#include <algorithm>
#include <cmath>

namespace classmate::world {

bool FloorPlan::CellOf(const Eigen::Vector2d& p, int* col, int* row) const {
  const Eigen::Array2i cell = limits.CellOf(p);
  *col = cell.x();
  *row = cell.y();
  return limits.Contains(cell);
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

// The solid's footprint bounds in the grid frame.
Eigen::AlignedBox2d GridBounds(const Solid& s, const Rigid2& grid_from_world) {
  Eigen::AlignedBox2d box;
  if (s.shape == Solid::Shape::kCylinder) {
    const Eigen::Vector2d c = grid_from_world * s.cylinder.center;
    const Eigen::Vector2d r(s.cylinder.radius, s.cylinder.radius);
    box.extend(c - r);
    box.extend(c + r);
  } else {
    const Eigen::Rotation2Dd rot(s.box.yaw);
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0})
        box.extend(grid_from_world *
                   Eigen::Vector2d(s.box.center + rot * Eigen::Vector2d(sx * s.box.half_size.x(), sy * s.box.half_size.y())));
  }
  return box;
}

}  // namespace

MapLimits CoveringLimits(const World& world, double resolution, double margin) {
  const Eigen::AlignedBox2d bounds = world.Bounds();
  return MapLimits(resolution, bounds.min() - Eigen::Vector2d(margin, margin),
                   static_cast<int>(std::ceil((bounds.sizes().x() + 2 * margin) / resolution)),
                   static_cast<int>(std::ceil((bounds.sizes().y() + 2 * margin) / resolution)));
}

FloorPlan RasterizeFloorPlan(const World& world, double resolution, double z_min, double z_max) {
  return RasterizeFloorPlan(world, CoveringLimits(world, resolution, 2.0 * resolution), Rigid2(), z_min, z_max);
}

FloorPlan RasterizeFloorPlan(const World& world, const MapLimits& limits, const Rigid2& world_from_grid,
                             double z_min, double z_max) {
  FloorPlan plan;
  plan.limits = limits;
  plan.cells.assign(limits.num_cells(), FloorPlan::kOutside);
  auto world_point = [&](int c, int r) { return world_from_grid * plan.CellCenter(c, r); };

  for (int r = 0; r < limits.height; ++r) {
    for (int c = 0; c < limits.width; ++c) {
      if (InsideFloor(world, world_point(c, r))) plan.cells[limits.Index({c, r})] = FloorPlan::kFree;
    }
  }

  // Tallest solid wins a cell, so walls draw over the furniture against them.
  const Rigid2 grid_from_world = world_from_grid.inverse();
  std::vector<double> top(plan.cells.size(), -1.0);
  for (const Solid& s : world.solids) {
    if (ZMax(s) < z_min || ZMin(s) > z_max) continue;
    const Eigen::AlignedBox2d box = GridBounds(s, grid_from_world);
    const Eigen::Array2i lo = limits.CellOf(box.min()).max(Eigen::Array2i(0, 0));
    const Eigen::Array2i hi = limits.CellOf(box.max()).min(Eigen::Array2i(limits.width - 1, limits.height - 1));
    // A solid thinner than a cell (a chair leg) still marks the cell holding its centre.
    const Eigen::Array2i centre = limits.CellOf(box.center());
    for (int r = lo.y(); r <= hi.y(); ++r) {
      for (int c = lo.x(); c <= hi.x(); ++c) {
        const std::size_t i = limits.Index({c, r});
        const bool covered = FootprintContains(s, world_point(c, r)) || (c == centre.x() && r == centre.y());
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
