#include "engine/nav/footprint.h"

#include <algorithm>
#include <cmath>

namespace classmate::nav {

Footprint Footprint::Rectangle(double front, double back, double half_width) {
  return {{{front, half_width}, {-back, half_width}, {-back, -half_width}, {front, -half_width}}};
}

Footprint Footprint::Circle(double radius, int sides) {
  Footprint f;
  sides = std::max(6, sides);
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    f.polygon.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return f;
}

double Footprint::InscribedRadius() const {
  return polygon.size() < 3 ? 0.0 : DistanceToBoundary(polygon, Eigen::Vector2d::Zero());
}

double Footprint::CircumscribedRadius() const {
  double r = 0.0;
  for (const Eigen::Vector2d& v : polygon) r = std::max(r, v.norm());
  return r;
}

bool FootprintCollides(const Costmap& costmap, const Rigid2& map_from_base, const Footprint& footprint,
                       int threshold) {
  const MapLimits& limits = costmap.limits;
  const Polygon2 polygon = Transformed(map_from_base, footprint.polygon);
  const auto hits = [&](const Eigen::Array2i& cell) {
    if (!limits.Contains(cell)) return true;
    const int c = costmap.at(cell);
    return c != kNoInformation && c >= threshold;
  };
  // The outline, cell by cell, then the cells whose centres are inside.
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    bool hit = hits(limits.CellOf(polygon[i]));
    TraverseRay(limits, polygon[j], polygon[i], [&](const Eigen::Array2i& cell) { hit = hit || hits(cell); });
    if (hit) return true;
  }
  bool inside_hit = false;
  ForEachCellInside(limits, polygon, [&](const Eigen::Array2i& cell) { inside_hit = inside_hit || hits(cell); });
  return inside_hit;
}

}  // namespace classmate::nav
