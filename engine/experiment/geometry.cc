#include "engine/experiment/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace classmate::experiment {
namespace {

// A two-point polygon's boundary is the segment (nav's distance to a polygon's boundary).
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return nav::DistanceToBoundary({a, b}, p);
}

// > 0 when c lies left of ab, < 0 right, 0 on the line.
double Orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace

double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double o1 = Orientation(a, b, c), o2 = Orientation(a, b, d);
  const double o3 = Orientation(c, d, a), o4 = Orientation(c, d, b);
  // Strictly on opposite sides both ways: the segments cross.
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0.0;
  // Otherwise the nearest points include an end point (touching gives 0 here).
  return std::min({PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b), PointSegmentDistance(a, c, d),
                   PointSegmentDistance(b, c, d)});
}

double PolygonDistance(const nav::Polygon2& a, const nav::Polygon2& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  // One inside the other: no edges cross, yet they overlap.
  if (nav::Contains(a, b.front()) || nav::Contains(b, a.front())) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, pi = a.size() - 1; i < a.size(); pi = i++) {
    for (std::size_t j = 0, pj = b.size() - 1; j < b.size(); pj = j++) {
      best = std::min(best, SegmentDistance(a[pi], a[i], b[pj], b[j]));
      if (best == 0.0) return 0.0;
    }
  }
  return best;
}

double PolygonDiscDistance(const nav::Polygon2& polygon, const Eigen::Vector2d& centre, double radius) {
  if (polygon.empty()) return std::numeric_limits<double>::infinity();
  if (nav::Contains(polygon, centre)) return 0.0;
  return std::max(0.0, nav::DistanceToBoundary(polygon, centre) - radius);
}

nav::Polygon2 BoxPolygon(const world::Box& box) {
  const Rigid2 map_from_box(box.center.x(), box.center.y(), box.yaw);
  const Eigen::Vector2d h = box.half_size;
  return {map_from_box * Eigen::Vector2d(h.x(), h.y()), map_from_box * Eigen::Vector2d(-h.x(), h.y()),
          map_from_box * Eigen::Vector2d(-h.x(), -h.y()), map_from_box * Eigen::Vector2d(h.x(), -h.y())};
}

nav::Polygon2 PolygonAroundCircle(double radius, int sides) {
  sides = std::max(6, sides);
  const double vertex_radius = radius / std::cos(M_PI / sides);
  nav::Polygon2 polygon;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * (k + 0.5) / sides;
    polygon.emplace_back(vertex_radius * std::cos(a), vertex_radius * std::sin(a));
  }
  return polygon;
}

}  // namespace classmate::experiment
