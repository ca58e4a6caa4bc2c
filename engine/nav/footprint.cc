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

Footprint Footprint::Padded(double padding) const {
  const std::size_t n = polygon.size();
  if (n < 3 || padding == 0.0) return *this;
  double area2 = 0.0;  // twice the signed area: > 0 counter-clockwise
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  const double side = area2 > 0.0 ? 1.0 : -1.0;
  // Outward unit normal of edge i (from vertex i to i + 1).
  const auto normal = [&](std::size_t i) {
    const Eigen::Vector2d d = (polygon[(i + 1) % n] - polygon[i]).normalized();
    return Eigen::Vector2d(side * d.y(), -side * d.x());
  };
  Footprint out;
  for (std::size_t i = 0; i < n; ++i) {
    // Where the two offset edges meet (the miter of a convex corner).
    const Eigen::Vector2d a = normal((i + n - 1) % n), b = normal(i);
    out.polygon.push_back(polygon[i] + padding * (a + b) / (1.0 + a.dot(b)));
  }
  return out;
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
    return costmap.at(cell) >= threshold;  // unknown (255) too: the footprint stays on known ground
  };
  // The outline, cell by cell, then the cells whose centres are inside.
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    bool hit = hits(limits.CellOf(polygon[i]));
    TraverseRay(limits, polygon[j], polygon[i], [&](const Eigen::Array2i& cell) { hit = hit || hits(cell); });
    if (hit) return true;
  }
  return AnyCellInside(limits, polygon, hits);
}

bool FootprintCoversCentres(const Costmap& costmap, const Rigid2& map_from_base, const Footprint& footprint,
                            int threshold) {
  const MapLimits& limits = costmap.limits;
  const Polygon2 polygon = Transformed(map_from_base, footprint.polygon);
  for (const Eigen::Vector2d& v : polygon) {
    if (!limits.Contains(limits.CellOf(v))) return true;
  }
  // The cost first (cheap, and rarely high), the containment only then.
  return AnyCellInside(limits, polygon, [&](const Eigen::Array2i& cell) { return costmap.at(cell) >= threshold; });
}

}  // namespace classmate::nav
