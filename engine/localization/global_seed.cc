#include "engine/localization/global_seed.h"

#include <algorithm>

#include "engine/common/scan_points.h"
#include "engine/slam/fast_correlative_matcher.h"
#include "engine/slam/likelihood_field.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/scan_matcher.h"
#include "engine/slam/submap.h"

namespace classmate::localization {

GlobalSeed::GlobalSeed(const OccupancyGrid& map, const GlobalSeedOptions& options) : options_(options) {
  levels_.push_back(slam::LikelihoodField(map, options_.field_sigma));
  for (int k = 1; k < 3; ++k) levels_.push_back(levels_.back().Coarsened());
  // Deep enough that the coarsest level covers the map in a handful of cells.
  int depth = 0;
  while (depth < 10 && (std::max(levels_.front().width(), levels_.front().height()) >> depth) > 8) ++depth;
  stack_ = std::make_unique<slam::PrecomputationStack>(levels_.front(), depth);
}

GlobalSeed::~GlobalSeed() = default;

std::optional<Rigid2> GlobalSeed::Search(const LaserScan& scan, const Rigid2& base_from_laser) const {
  const MapLimits limits = levels_.front().limits();
  const Eigen::Vector2d centre = limits.origin + 0.5 * (limits.max() - limits.origin);
  return SearchNear(scan, base_from_laser, Rigid2(centre.x(), centre.y(), 0.0),
                    0.5 * (limits.max() - limits.origin).maxCoeff() + limits.resolution, M_PI);
}

std::optional<Rigid2> GlobalSeed::SearchNear(const LaserScan& scan, const Rigid2& base_from_laser,
                                             const Rigid2& around, double linear, double angular) const {
  const std::vector<Eigen::Vector2d> points = ScanPoints(scan, base_from_laser);
  if (points.size() < 10) return std::nullopt;
  const slam::PointCloud sparse = slam::VoxelFilter(points, options_.voxel);
  slam::BranchAndBoundWindow window;
  window.linear = linear;
  window.angular = angular;
  const auto coarse =
      slam::MatchBranchAndBound(levels_.front(), *stack_, sparse, around, window, options_.min_score);
  if (!coarse) return std::nullopt;
  const slam::MatchResult refined =
      slam::MatchMultiResolution(levels_, slam::VoxelFilter(points, 0.05), coarse->pose, {});
  if (refined.score < options_.min_score) return std::nullopt;
  return refined.pose;
}

}  // namespace classmate::localization
