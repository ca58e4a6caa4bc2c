#pragma once
// Exact distances between the robot's footprint and what it may touch: a
// polygon (a box, a no-go zone) or a disc (a cylinder, a child). Plain
// geometry in one frame, no grid, so that a ground-truth contact does not
// depend on a raster's resolution.

#include <Eigen/Core>

#include "engine/nav/polygon.h"
#include "engine/world/world.h"

namespace classmate::experiment {

/// Distance between segments ab and cd (0 when they cross or touch).
double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);
/// 0 when two simple polygons overlap or touch, else the gap between them.
double PolygonDistance(const nav::Polygon2& a, const nav::Polygon2& b);
/// 0 when the disc overlaps the polygon, else the gap between them.
double PolygonDiscDistance(const nav::Polygon2& polygon, const Eigen::Vector2d& centre, double radius);
/// Whether two simple polygons share a point.
inline bool PolygonsOverlap(const nav::Polygon2& a, const nav::Polygon2& b) { return PolygonDistance(a, b) == 0.0; }
/// The footprint of an upright box, as a polygon in the map.
nav::Polygon2 BoxPolygon(const world::Box& box);
/// A regular polygon whose edges touch a circle of `radius` (so it holds the
/// whole disc): a disc-shaped robot as a footprint polygon.
nav::Polygon2 PolygonAroundCircle(double radius, int sides = 24);

}  // namespace classmate::experiment
