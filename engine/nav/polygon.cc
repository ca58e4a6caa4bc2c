#include "engine/nav/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/common/segment_distance.h"

namespace classmate::nav {
namespace {

double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return PointSegmentDistance(p, a, b);
}

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool SegmentsCross(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                   const Eigen::Vector2d& q2) {
  const double d1 = Cross(q1, q2, p1), d2 = Cross(q1, q2, p2);
  const double d3 = Cross(p1, p2, q1), d4 = Cross(p1, p2, q2);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

}  // namespace

bool Contains(const Polygon2& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return n >= 3 && inside;
}

double Area(const Polygon2& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    twice += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  }
  return std::abs(twice) / 2.0;
}

double DistanceToBoundary(const Polygon2& polygon, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    best = std::min(best, SegmentDistance(polygon[j], polygon[i], p));
  }
  return best;
}

Polygon2 Transformed(const Rigid2& pose, const Polygon2& polygon) {
  Polygon2 out;
  out.reserve(polygon.size());
  for (const Eigen::Vector2d& v : polygon) out.push_back(pose * v);
  return out;
}

bool Overlaps(const Polygon2& polygon, const std::vector<Eigen::Vector2d>& polyline, bool closed) {
  if (polygon.size() < 3 || polyline.empty()) return false;
  for (const Eigen::Vector2d& q : polyline) {
    if (Contains(polygon, q)) return true;
  }
  if (closed && polyline.size() >= 3 && Contains(polyline, polygon.front())) return true;
  const std::size_t n = polygon.size(), m = polyline.size();
  const std::size_t segments = closed ? m : m - 1;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < segments; ++j) {
      if (SegmentsCross(polygon[i], polygon[(i + 1) % n], polyline[j], polyline[(j + 1) % m])) return true;
    }
  }
  return false;
}

bool SelfIntersects(const Polygon2& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (SegmentsCross(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) return true;
    }
  }
  return false;
}

}  // namespace classmate::nav
