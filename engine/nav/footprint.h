#pragma once
// The robot's footprint: a polygon in base_link (x forward, y left), as
// Nav2's `footprint` parameter. The planner keeps the centre at least the
// inscribed radius from obstacles (the inflation layer's 253); the
// controller checks the polygon itself.

#include "engine/nav/costmap.h"
#include "engine/nav/polygon.h"

namespace classmate::nav {

struct Footprint {
  Polygon2 polygon;  ///< base frame

  /// A rectangle from -back to +front along x and +-half_width along y.
  static Footprint Rectangle(double front, double back, double half_width);
  /// A circle of `radius` as a regular polygon of `sides` (>= 6).
  static Footprint Circle(double radius, int sides = 16);

  /// Distance from base_link to the nearest edge (the largest circle that fits).
  double InscribedRadius() const;
  /// Distance from base_link to the farthest vertex.
  double CircumscribedRadius() const;
};

/// Whether the footprint at `map_from_base` covers a cell whose cost is at
/// least `threshold` (default: lethal), or leaves the grid.
bool FootprintCollides(const Costmap& costmap, const Rigid2& map_from_base, const Footprint& footprint,
                       int threshold = kLethalObstacle);

}  // namespace classmate::nav
