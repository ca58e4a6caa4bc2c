#pragma once
// Composes submaps into one occupancy grid in the map frame: every submap's
// probability of a cell is evidence, so their log-odds add up (a wall seen
// from many submaps is certain, a child seen standing in one submap and gone
// in the later ones is not). Cells no submap observed stay unknown.

#include <vector>

#include "engine/common/grid.h"
#include "engine/common/map_archive.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::slam {

/// Grid over the union of the submaps at `resolution`, cells in percent
/// (OccupancyGrid). Each submap is sampled at the map cell centres (nearest
/// submap cell).
OccupancyGrid ComposeSubmaps(const std::vector<SubmapSlice>& submaps, double resolution);

/// The same for a saved map's submaps.
OccupancyGrid ComposeArchive(const MapArchive& archive, double resolution);

}  // namespace classmate::slam
