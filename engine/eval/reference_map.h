#pragma once
// The truth a 2D laser map is compared with: the world's static solids that
// cut the laser plane, on a map's cells. Children and other dynamic objects
// are not in it — a map that shows them has burned passers-by in.

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/world/world.h"

namespace classmate::eval {

/// Half the height band around the laser plane that a solid must reach into
/// to count (a thin band, so that a 0.19 m toy under a 0.2 m laser does not).
inline constexpr double kLaserBandHalfHeight = 0.01;  ///< m

/// On `limits` (the map's cells, in a frame that sits at `world_from_map` in
/// the world): 100 where a static solid overlaps [laser_height - band,
/// laser_height + band], 0 elsewhere on the floor, -1 off the floor. Cells
/// follow world::RasterizeFloorPlan (a cell is a solid's when its centre lies
/// in the footprint, or it holds the centre of a solid thinner than a cell).
OccupancyGrid ReferenceMap(const world::World& world, const MapLimits& limits, const Rigid2& world_from_map,
                           double laser_height);

}  // namespace classmate::eval
