#include "engine/slam/loop_closure.h"

#include <algorithm>
#include <cmath>

#include "engine/slam/fast_correlative_matcher.h"
#include "engine/slam/global_slam.h"
#include "engine/slam/scan_matcher.h"

namespace classmate::slam {
namespace {

constexpr double kDegree = M_PI / 180.0;

}  // namespace

void LoopSubmap::SetFinished(std::shared_ptr<const Submap> submap, int depth) {
  const ProbabilityGrid& g = submap->grid(0);
  precomputation_ = std::make_shared<const PrecomputationStack>(g, depth);
  center_ = g.origin() + 0.5 * g.resolution() * Eigen::Vector2d(g.width(), g.height());
  submap_ = std::move(submap);
}

std::vector<LoopConstraint> LoopClosureSearch::Search(int id, const NodeData& node, const Rigid2& map_from_node,
                                                      std::vector<LoopCandidate>* candidates, GlobalStats* stats) {
  // Nearest finished submaps within reach of the node's estimate. A search
  // that just failed in a submap will most likely fail again from the next
  // few nodes (they see the same place): back off.
  struct Near {
    double distance;
    LoopCandidate* candidate;
  };
  std::vector<Near> near;
  for (LoopCandidate& c : *candidates) {
    const LoopSubmap& s = *c.loop;
    if (s.last_failed_node >= 0 && id - s.last_failed_node < config_.loop_retry_after_failure) continue;
    const Rigid2 map_from_grid = c.map_from_submap * c.local_from_submap.inverse();
    const double d = (map_from_grid * s.center() - map_from_node.translation()).norm();
    if (d <= config_.loop_max_distance) near.push_back({d, &c});
  }
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return a.distance < b.distance; });
  if (near.size() > static_cast<std::size_t>(config_.loop_max_candidates)) {
    near.resize(static_cast<std::size_t>(config_.loop_max_candidates));
  }
  std::vector<LoopConstraint> found;
  for (const Near& n : near) {
    LoopCandidate& c = *n.candidate;
    LoopSubmap& s = *c.loop;
    const ProbabilityGrid& grid = s.submap()->grid(0);
    // The node's pose in the submap's grid (local) frame as the graph has it.
    const Rigid2 initial = c.local_from_submap * Between(c.map_from_submap, map_from_node);
    BranchAndBoundWindow window;
    window.linear = config_.loop_linear_window;
    window.angular = config_.loop_angular_window_deg * kDegree;
    window.angular_step_range = config_.loop_angular_step_range;
    ++stats->loop_searches;
    const auto coarse = MatchBranchAndBound(grid, s.precomputation(), node.sparse, initial, window, config_.loop_min_score);
    if (!coarse) {
      s.last_failed_node = id;
      continue;
    }
    MatchOptions refine;
    refine.max_iterations = config_.matcher_iterations;
    const MatchResult refined = MatchGaussNewton(grid, node.filtered, coarse->pose, refine);
    if (refined.score < config_.loop_min_score) {
      s.last_failed_node = id;
      continue;
    }
    found.push_back({c.submap, Between(c.local_from_submap, refined.pose), refined.score, false});
    ++stats->loop_closures;
  }
  return found;
}

}  // namespace classmate::slam
