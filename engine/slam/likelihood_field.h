#pragma once
// A frozen map as a grid to match scans against: a likelihood field (Thrun
// et al., Probabilistic Robotics 6.4; what AMCL matches against) rather than
// the map's raw occupancy. A ray-cast map's walls are a cell or two thick,
// so a scan a few centimetres off reads free space and a branch-and-bound
// search at cell steps misses the true pose; the field falls off smoothly
// from every occupied cell, so matching has a basin to descend and the
// search a peak to find.

#include "engine/common/grid.h"
#include "engine/slam/probability_grid.h"

namespace classmate::slam {

/// Occupied cells (>= occupied_threshold percent) read kMaxProbability;
/// every other cell kMinProbability + (kMax - kMin) exp(-d^2 / 2 sigma^2),
/// d its distance to the nearest occupied cell. Cells the map does not know
/// and that lie farther than 3 sigma from an occupied cell stay unknown.
ProbabilityGrid LikelihoodField(const OccupancyGrid& map, double sigma, int occupied_threshold = 65);

}  // namespace classmate::slam
