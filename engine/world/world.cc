#include "engine/world/world.h"

#include <algorithm>

namespace classmate::world {

const char* ToString(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kNone: return "none";
    case ObjectClass::kFloor: return "floor";
    case ObjectClass::kWall: return "wall";
    case ObjectClass::kGlass: return "glass";
    case ObjectClass::kTable: return "table";
    case ObjectClass::kChair: return "chair";
    case ObjectClass::kShelf: return "shelf";
    case ObjectClass::kCubby: return "cubby";
    case ObjectClass::kToy: return "toy";
    case ObjectClass::kMat: return "mat";
    case ObjectClass::kBook: return "book";
    case ObjectClass::kChild: return "child";
    case ObjectClass::kPoster: return "poster";
    case ObjectClass::kOther: return "other";
  }
  return "other";
}

const char* ToString(Material material) {
  switch (material) {
    case Material::kOpaque: return "opaque";
    case Material::kGlass: return "glass";
    case Material::kDark: return "dark";
  }
  return "opaque";
}

Eigen::AlignedBox2d FootprintBounds(const Solid& solid) {
  Eigen::AlignedBox2d box;
  if (solid.shape == Solid::Shape::kCylinder) {
    const Eigen::Vector2d r(solid.cylinder.radius, solid.cylinder.radius);
    box.extend(solid.cylinder.center - r);
    box.extend(solid.cylinder.center + r);
    return box;
  }
  const Box& b = solid.box;
  const Eigen::Rotation2Dd rot(b.yaw);
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      box.extend(b.center + rot * Eigen::Vector2d(sx * b.half_size.x(), sy * b.half_size.y()));
    }
  }
  return box;
}

Eigen::AlignedBox2d World::Bounds() const {
  Eigen::AlignedBox2d bounds;
  for (const auto& p : floor) bounds.extend(p);
  for (const auto& s : solids) bounds.extend(FootprintBounds(s));
  if (bounds.isEmpty()) bounds.extend(Eigen::Vector2d::Zero());
  return bounds;
}

double World::MaxHeight() const {
  double h = 0.0;
  for (const auto& s : solids) {
    h = std::max(h, s.shape == Solid::Shape::kBox ? s.box.z_max : s.cylinder.z_max);
  }
  return h;
}

bool InsideFloor(const World& world, const Eigen::Vector2d& p) {
  // Even-odd rule.
  bool inside = false;
  const auto& poly = world.floor;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace classmate::world
