#pragma once
// Branch-and-bound correlative scan matcher over a large search window
// (Olson 2009; Hess et al. 2016, Algorithm 3), used to verify loop-closure
// candidates. Scores are mean hit probabilities of the scan's points on a
// finished submap's precomputation grids; a match below `min_score` is
// rejected.

#include <optional>

#include "engine/slam/scan_matcher.h"
#include "engine/slam/submap.h"

namespace classmate::slam {

struct BranchAndBoundWindow {
  double linear = 4.0;              ///< +- metres
  double angular = 0.44;            ///< +- radians
  double angular_step_range = 10.0; ///< metres: angular step = resolution / this
};

/// Searches `grid` (with its precomputation stack) around `initial`
/// (grid_frame_from_sensor). Returns nullopt when no pose scores at least
/// `min_score`.
std::optional<MatchResult> MatchBranchAndBound(const ProbabilityGrid& grid, const PrecomputationStack& stack,
                                               const PointCloud& points, const Rigid2& initial,
                                               const BranchAndBoundWindow& window, double min_score);

}  // namespace classmate::slam
