#pragma once
// Scan-to-map matching.
//  * MatchGaussNewton: Levenberg-Marquardt-damped Gauss-Newton over
//    (x, y, theta) minimising sum_i [1 - M(S_i(eps))]^2 on the bilinearly
//    interpolated grid, plus a prior towards a predicted pose (seed 001,
//    Algorithm 1 steps 14-20 and equation (3)).
//  * MatchMultiResolution: the same, coarse grid first, then finer ones.
//  * CorrelativeSearch: exhaustive search over a window, coarse grid first,
//    then the best candidates refined on the finest grid (Olson 2009).

#include <vector>

#include "engine/common/rigid2.h"
#include "engine/slam/submap.h"

namespace classmate::slam {

struct MatchOptions {
  int max_iterations = 20;
  double translation_weight = 0.0;  ///< prior weight on |t - t_prior| (cost is weight^2 |.|^2)
  double rotation_weight = 0.0;
  Rigid2 prior;                     ///< pose the prior pulls towards
  bool bicubic = false;             ///< ProbabilityGrid::InterpolateBicubic instead of bilinear
};

struct MatchResult {
  Rigid2 pose;         ///< grid_frame_from_sensor
  double score = 0.0;  ///< mean interpolated probability at the points, in [0, 1]
};

/// Mean interpolated map value at the points placed at `pose`.
double ScorePose(const ProbabilityGrid& grid, const PointCloud& points, const Rigid2& pose);

/// `points` are in the sensor frame; returns the refined grid_from_sensor.
MatchResult MatchGaussNewton(const ProbabilityGrid& grid, const PointCloud& points, const Rigid2& initial,
                             const MatchOptions& options);

/// Runs MatchGaussNewton on the levels (given finest first), coarsest first.
MatchResult MatchMultiResolution(const std::vector<ProbabilityGrid>& levels, const PointCloud& points,
                                 const Rigid2& initial, const MatchOptions& options);
/// The same on the submap's levels.
MatchResult MatchMultiResolution(const Submap& submap, const PointCloud& points, const Rigid2& initial,
                                 const MatchOptions& options);

struct SearchWindow {
  double linear = 0.3;          ///< +- metres in x and y
  double angular = 0.17;        ///< +- radians
  double angular_step = 0.009;  ///< radians
  /// Candidates are scored mean_probability * exp(-(wt |dt|^2 + wr dtheta^2))
  /// so that the search prefers poses near `center` when the map is ambiguous
  /// (e.g. along a corridor).
  double translation_cost_weight = 0.1;  ///< 1/m^2
  double rotation_cost_weight = 0.1;     ///< 1/rad^2
};

/// Exhaustive correlative search around `center` on the coarsest of the
/// levels (finest first), refined on the finest. Score as in MatchResult
/// (nearest cell).
MatchResult CorrelativeSearch(const std::vector<ProbabilityGrid>& levels, const PointCloud& points,
                              const Rigid2& center, const SearchWindow& window);

/// Local matching with recovery: Gauss-Newton from `seeds[0]` (prior at the
/// seed); when its score is below `min_score` or `force_search`, a
/// correlative search around every seed, each refined by Gauss-Newton (prior
/// at that seed). Returns the best-scoring result. The exhaustive search
/// uses `search_points` (a thinner cloud) when given.
MatchResult MatchWithRecovery(const std::vector<ProbabilityGrid>& levels, const PointCloud& points,
                              const std::vector<Rigid2>& seeds, const MatchOptions& options,
                              const SearchWindow& window, double min_score, bool force_search,
                              bool* searched = nullptr, const PointCloud* search_points = nullptr);
MatchResult MatchWithRecovery(const Submap& submap, const PointCloud& points, const std::vector<Rigid2>& seeds,
                              const MatchOptions& options, const SearchWindow& window, double min_score,
                              bool force_search, bool* searched = nullptr,
                              const PointCloud* search_points = nullptr);

}  // namespace classmate::slam
