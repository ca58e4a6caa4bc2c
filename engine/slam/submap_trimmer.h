#pragma once
// Which submaps a map no longer needs (Cartographer's overlapping-submaps
// trimmer): going from the newest submap to the oldest, a submap's cells
// count as *fresh* where fewer than `fresh_count` newer submaps cover them.
// A submap with too little fresh area only repeats what newer ones show, so
// a robot that keeps revisiting one room does not grow its map without end.

#include <memory>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/slam/probability_grid.h"

namespace classmate::slam {

struct TrimCandidate {
  int id = -1;  ///< newer submaps have larger ids
  Rigid2 map_from_grid;
  const ProbabilityGrid* grid = nullptr;
};

/// Ids of the submaps whose fresh area is below `min_fresh_area` (m²),
/// counted on a `cell_size` raster of the map frame. Only cells a submap is
/// sure of (probability at least `min_evidence` from 0.5) count: a stray
/// return seen once is no information worth keeping a submap for.
std::vector<int> RedundantSubmaps(std::vector<TrimCandidate> submaps, int fresh_count, double min_fresh_area,
                                  double cell_size, double min_evidence = 0.1);

}  // namespace classmate::slam
