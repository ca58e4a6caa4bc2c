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

  /// The polygon grown by `padding` m outwards on every edge (Nav2's
  /// footprint_padding; a convex polygon, either orientation).
  Footprint Padded(double padding) const;
  /// Distance from base_link to the nearest edge (the largest circle that fits).
  double InscribedRadius() const;
  /// Distance from base_link to the farthest vertex.
  double CircumscribedRadius() const;
};

/// Whether the footprint at `map_from_base` covers a cell whose cost is at
/// least `threshold` (default: lethal; unknown, 255, always counts), or
/// leaves the grid: the footprint stays on known ground.
bool FootprintCollides(const Costmap& costmap, const Rigid2& map_from_base, const Footprint& footprint,
                       int threshold = kLethalObstacle);

/// The same as the costmap's inflation sees it: a cell counts when its
/// centre lies inside the footprint (costs are distances between cell
/// centres), and a vertex off the grid counts. A pose the planner finds
/// passable (centre cost below inscribed) for a round footprint is then
/// free here too; the area test above refuses poses up to half a cell
/// diagonal farther out, and a controller using it could not follow the
/// planner's path past a zone's corner or between two obstacles.
bool FootprintCoversCentres(const Costmap& costmap, const Rigid2& map_from_base, const Footprint& footprint,
                            int threshold = kLethalObstacle);

}  // namespace classmate::nav
