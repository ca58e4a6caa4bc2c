#include "engine/experiment/static_obstacles.h"

#include <algorithm>

#include "engine/experiment/geometry.h"

namespace classmate::experiment {

StaticObstacles::StaticObstacles(const world::World& world, double z_min, double z_max) {
  for (const world::Object& o : world.objects) names_.push_back(o.name);
  for (const world::Solid& s : world.solids) {
    const bool cylinder = s.shape == world::Solid::Shape::kCylinder;
    const double lo = cylinder ? s.cylinder.z_min : s.box.z_min;
    const double hi = cylinder ? s.cylinder.z_max : s.box.z_max;
    if (hi <= z_min || lo >= z_max) continue;  // the simulator's band (sim::ClearanceMap)
    Shape shape;
    shape.object_id = s.object_id;
    if (cylinder) {
      shape.disc = true;
      shape.centre = s.cylinder.center;
      shape.radius = s.cylinder.radius;
    } else {
      shape.centre = s.box.center;
      shape.radius = s.box.half_size.norm();
      shape.polygon = BoxPolygon(s.box);
    }
    shapes_.push_back(std::move(shape));
  }
}

NearestSolid StaticObstacles::Nearest(const nav::Polygon2& body, double search) const {
  NearestSolid nearest{search, -1};
  if (body.empty()) return nearest;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : body) centre += v / static_cast<double>(body.size());
  double body_radius = 0.0;
  for (const Eigen::Vector2d& v : body) body_radius = std::max(body_radius, (v - centre).norm());
  for (const Shape& s : shapes_) {
    // Bounding circles first: most solids are far away.
    if ((s.centre - centre).norm() - s.radius - body_radius >= nearest.distance) continue;
    const double d = s.disc ? PolygonDiscDistance(body, s.centre, s.radius) : PolygonDistance(body, s.polygon);
    if (d < nearest.distance) nearest = {d, s.object_id};
  }
  return nearest;
}

std::string StaticObstacles::NameOf(int object_id) const {
  if (object_id >= 0 && object_id < static_cast<int>(names_.size()) && !names_[object_id].empty()) {
    return names_[object_id];
  }
  return "object " + std::to_string(object_id);
}

}  // namespace classmate::experiment
