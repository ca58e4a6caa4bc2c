#pragma once
// A grid for matching scans against many scans at once: the density of laser
// returns, smoothed and normalised to its local maximum. Unlike a
// ray-cast probability grid it has no flat saturated plateau and no erosion
// of a wall's near side by misses, so its ridge lies where the returns
// cluster and a scan that sees walls from one side only is not pulled
// towards them (docs/slam.md, pipeline step 7).

#include <vector>

#include "engine/common/rigid2.h"
#include "engine/slam/probability_grid.h"
#include "engine/slam/submap.h"

namespace classmate::slam {

/// Returns of one scan in its sensor frame, with the scan's pose.
struct PosedReturns {
  Rigid2 pose;
  const PointCloud* returns = nullptr;
};

/// Counts returns per cell, blurs the counts with a Gaussian of
/// `sigma_cells`, divides every cell by the largest blurred count within
/// `normalise_radius` cells, or by `min_peak` when that is larger (in
/// returns: a ridge of fewer returns reads lower), and maps the ratio to
/// [kMinProbability, kMaxProbability]. Cells no return came near stay unknown.
ProbabilityGrid BuildHitDensityGrid(const std::vector<PosedReturns>& scans, double resolution,
                                    double sigma_cells, int normalise_radius,
                                    double min_peak = 0.0);

}  // namespace classmate::slam
