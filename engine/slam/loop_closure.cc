#include "engine/slam/loop_closure.h"

#include <algorithm>
#include <cmath>

#include "engine/slam/fast_correlative_matcher.h"
#include "engine/slam/global_slam.h"
#include "engine/slam/scan_matcher.h"

namespace classmate::slam {
namespace {

constexpr double kDegree = M_PI / 180.0;

// Branch and bound, then Gauss-Newton on the finest grid; nullopt unless the
// refined match scores `min_score`.
std::optional<MatchResult> Verify(const LoopSubmap& s, const NodeData& node, const Rigid2& initial,
                                  const BranchAndBoundWindow& window, double min_score, int iterations) {
  const ProbabilityGrid& grid = s.submap()->grid(0);
  const auto coarse = MatchBranchAndBound(grid, s.precomputation(), node.sparse, initial, window, min_score);
  if (!coarse) return std::nullopt;
  MatchOptions refine;
  refine.max_iterations = iterations;
  const MatchResult refined = MatchGaussNewton(grid, node.filtered, coarse->pose, refine);
  if (refined.score < min_score) return std::nullopt;
  return refined;
}

}  // namespace

void LoopSubmap::SetFinished(std::shared_ptr<const Submap> submap, int depth) {
  const ProbabilityGrid& g = submap->grid(0);
  precomputation_ = std::make_shared<const PrecomputationStack>(g, depth);
  center_ = g.origin() + 0.5 * g.resolution() * Eigen::Vector2d(g.width(), g.height());
  submap_ = std::move(submap);
}

std::vector<LoopConstraint> LoopClosureSearch::Search(int id, const NodeData& node, const Rigid2& map_from_node,
                                                      const std::vector<int>& node_submaps,
                                                      std::vector<LoopCandidate>* candidates, GlobalStats* stats) {
  const ScanDescriptor signature = ComputeScanDescriptor(node.sparse, node.base_from_laser.translation());
  std::vector<LoopConstraint> found = SearchWindowed(id, node, map_from_node, candidates, stats);
  if (!found.empty()) {
    last_closure_stamp_ = node.stamp;
    hypotheses_.clear();  // connected again: what they would correct is corrected
  } else if (node.stamp - last_closure_stamp_ > config_.global_search_after_seconds &&
             id - last_global_node_ >= config_.global_search_every_n_nodes) {
    found = SearchGlobal(id, node, signature, map_from_node, candidates, stats);
    if (!found.empty()) last_closure_stamp_ = node.stamp;
  }
  places_[id] = Place{node.stamp, signature, node.local_from_base, node_submaps};
  return found;
}

std::vector<LoopConstraint> LoopClosureSearch::SearchWindowed(int id, const NodeData& node,
                                                              const Rigid2& map_from_node,
                                                              std::vector<LoopCandidate>* candidates,
                                                              GlobalStats* stats) {
  struct Near {
    double distance;
    LoopCandidate* candidate;
  };
  std::vector<Near> near;
  for (LoopCandidate& c : *candidates) {
    const LoopSubmap& s = *c.loop;
    if (s.last_failed_node >= 0 && id - s.last_failed_node < config_.loop_retry_after_failure) continue;
    if (s.last_closed_node >= 0 && id - s.last_closed_node < config_.loop_retry_after_success) continue;
    const Rigid2 map_from_grid = c.map_from_submap * c.local_from_submap.inverse();
    const double d = (map_from_grid * s.center() - map_from_node.translation()).norm();
    if (d <= config_.loop_max_distance) near.push_back({d, &c});
  }
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return a.distance < b.distance; });
  if (near.size() > static_cast<std::size_t>(config_.loop_max_candidates)) {
    near.resize(static_cast<std::size_t>(config_.loop_max_candidates));
  }
  BranchAndBoundWindow window;
  window.linear = config_.loop_linear_window;
  window.angular = config_.loop_angular_window_deg * kDegree;
  window.angular_step_range = config_.loop_angular_step_range;
  std::vector<LoopConstraint> found;
  for (const Near& n : near) {
    LoopCandidate& c = *n.candidate;
    LoopSubmap& s = *c.loop;
    // The node's pose in the submap's grid (local) frame as the graph has it.
    const Rigid2 initial = c.local_from_submap * Between(c.map_from_submap, map_from_node);
    ++stats->loop_searches;
    const auto match = Verify(s, node, initial, window, config_.loop_min_score, config_.matcher_iterations);
    if (!match) {
      s.last_failed_node = id;
      continue;
    }
    s.last_closed_node = id;
    found.push_back({id, c.submap, Between(c.local_from_submap, match->pose), match->score, false});
    ++stats->loop_closures;
  }
  return found;
}

std::vector<LoopConstraint> LoopClosureSearch::SearchGlobal(int id, const NodeData& node,
                                                            const ScanDescriptor& signature,
                                                            const Rigid2& map_from_node,
                                                            std::vector<LoopCandidate>* candidates,
                                                            GlobalStats* stats) {
  // The older node whose signature is nearest, in a finished submap.
  std::unordered_map<int, LoopCandidate*> by_submap;
  for (LoopCandidate& c : *candidates) by_submap[c.submap] = &c;
  double best = config_.global_max_descriptor_distance;
  const Place* match_place = nullptr;
  LoopCandidate* match_submap = nullptr;
  for (const auto& [other, place] : places_) {
    if (node.stamp - place.stamp < config_.global_min_age_seconds) continue;
    const double d = DescriptorDistance(signature, place.signature);
    if (d >= best) continue;
    for (int s : place.submaps) {
      const auto it = by_submap.find(s);
      if (it == by_submap.end()) continue;
      best = d;
      match_place = &place;
      match_submap = it->second;
      break;
    }
  }
  while (!hypotheses_.empty() && id - hypotheses_.front().constraint.node > config_.global_confirm_within_nodes) {
    hypotheses_.pop_front();
  }
  if (match_place == nullptr) return {};
  last_global_node_ = id;

  // Search the whole circle within a few metres of where that node was.
  ++stats->global_searches;
  BranchAndBoundWindow window;
  window.linear = config_.global_linear_window;
  window.angular = M_PI;
  window.angular_step_range = config_.loop_angular_step_range;
  const Rigid2 initial(match_place->local_from_base.x, match_place->local_from_base.y, 0.0);
  const auto match = Verify(*match_submap->loop, node, initial, window, config_.global_min_score,
                            config_.matcher_iterations);
  if (!match) return {};
  const LoopCandidate& c = *match_submap;
  Hypothesis h;
  h.constraint = {id, c.submap, Between(c.local_from_submap, match->pose), match->score, true};
  h.correction = (c.map_from_submap * h.constraint.submap_from_node) * map_from_node.inverse();

  // A second match that implies the same correction of the trajectory
  // confirms both (compare where each correction moves this node).
  for (auto it = hypotheses_.begin(); it != hypotheses_.end(); ++it) {
    const Rigid2 a = h.correction * map_from_node, b = it->correction * map_from_node;
    if ((a.translation() - b.translation()).norm() > config_.global_agree_translation ||
        std::abs(NormalizeAngle(a.theta - b.theta)) > config_.global_agree_rotation_deg * kDegree) {
      continue;
    }
    std::vector<LoopConstraint> found = {it->constraint, h.constraint};
    hypotheses_.clear();
    stats->global_closures += 2;
    return found;
  }
  hypotheses_.push_back(h);
  return {};
}

}  // namespace classmate::slam
