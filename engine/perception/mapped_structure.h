#pragma once
// What the static map already holds. A laser cluster cut from a wall by a
// child standing in front of it, or the leg of a mapped chair, is not news:
// tracked, it takes over the identity of a child that walks past (the
// child's track follows the shadow's edge along the wall). People trackers
// on 2D lidars remove such returns against the map before tracking; here
// an unrecognised obstacle whose footprint lies mostly on occupied map
// cells is left out of tracking (it is still reported as an obstacle).
// Chairs and tables stand on a few mapped legs and their boxes stay.

#include "engine/common/grid.h"
#include "engine/perception/obstacle.h"

namespace classmate::perception {

struct MappedStructureConfig {
  std::int8_t occupied = 65;  ///< % in the map: map_server's occupied threshold
  /// A footprint sample within this many cells of an occupied one is on it
  /// (the map and the pose each err by about a cell).
  int tolerance_cells = 1;
  double fraction = 0.6;  ///< share of the footprint's samples that must be on the map
};

/// Whether most of `o`'s footprint lies on what `map` holds as occupied.
bool OnMappedStructure(const Obstacle& o, const OccupancyGrid& map,
                       const MappedStructureConfig& config = {});

}  // namespace classmate::perception
