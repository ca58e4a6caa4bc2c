#pragma once
// Simple polygons in a plane (map or base frame): no-go and speed zones,
// the robot's footprint. Vertices in order, either winding; the last vertex
// joins the first.

#include <vector>

#include <Eigen/Core>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"

namespace classmate::nav {

using Polygon2 = std::vector<Eigen::Vector2d>;

/// Even-odd rule; points on an edge may go either way.
bool Contains(const Polygon2& polygon, const Eigen::Vector2d& p);
/// Unsigned area (shoelace).
double Area(const Polygon2& polygon);
/// Distance from p to the polygon's boundary (0 on it).
double DistanceToBoundary(const Polygon2& polygon, const Eigen::Vector2d& p);
/// The polygon moved by `pose` (vertices in the frame `pose` maps into).
Polygon2 Transformed(const Rigid2& pose, const Polygon2& polygon);
/// Whether the polygon and the polyline (open; a virtual wall) share a
/// point: an edge crosses a segment, or a polyline vertex is inside, or the
/// polyline is closed round the polygon's first vertex (`closed`: the polyline
/// is a polygon too, a no-go zone).
bool Overlaps(const Polygon2& polygon, const std::vector<Eigen::Vector2d>& polyline, bool closed);
/// Whether two edges cross (for simplicity checks) — true for a polygon
/// whose non-adjacent edges intersect.
bool SelfIntersects(const Polygon2& polygon);

/// The cells of the polygon's bounding box on the grid, until `visit` returns true (then true).
template <typename Visit>
bool ForCellsInBox(const MapLimits& limits, const Polygon2& polygon, Visit&& visit) {
  if (polygon.size() < 3) return false;
  Eigen::Vector2d lo = polygon.front(), hi = polygon.front();
  for (const Eigen::Vector2d& v : polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Array2i a = limits.CellOf(lo).max(Eigen::Array2i(0, 0));
  const Eigen::Array2i b = limits.CellOf(hi).min(Eigen::Array2i(limits.width - 1, limits.height - 1));
  for (int y = a.y(); y <= b.y(); ++y) {
    for (int x = a.x(); x <= b.x(); ++x) {
      if (visit(Eigen::Array2i(x, y))) return true;
    }
  }
  return false;
}

/// Calls visit(cell) for every cell of `limits` whose centre lies inside.
template <typename Visit>
void ForEachCellInside(const MapLimits& limits, const Polygon2& polygon, Visit&& visit) {
  ForCellsInBox(limits, polygon, [&](const Eigen::Array2i& cell) {
    if (Contains(polygon, limits.CenterOf(cell))) visit(cell);
    return false;
  });
}

/// Whether a cell whose centre is inside the polygon satisfies `test`: the
/// cheap test first, the containment only where it holds, and no cell
/// looked at after the first that does.
template <typename Test>
bool AnyCellInside(const MapLimits& limits, const Polygon2& polygon, Test&& test) {
  return ForCellsInBox(limits, polygon, [&](const Eigen::Array2i& cell) {
    return test(cell) && Contains(polygon, limits.CenterOf(cell));
  });
}

}  // namespace classmate::nav
