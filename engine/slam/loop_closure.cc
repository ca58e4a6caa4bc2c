#include "engine/slam/loop_closure.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
                                                      std::vector<LoopCandidate>* candidates,
                                                      const Verifier& verify, GlobalStats* stats) {
  const ScanDescriptor signature = ComputeScanDescriptor(node.sparse, node.base_from_laser.translation());
  if (have_previous_) {
    const double step = Between(previous_local_, node.local_from_base).translation().norm();
    travelled_since_revisit_ += step;
    travelled_ += step;
  }
  if (node.tracking_jump > config_.loop_window_reset_jump) travelled_since_revisit_ = std::numeric_limits<double>::infinity();
  have_previous_ = true;
  previous_local_ = node.local_from_base;
  for (int s : node_submaps) newest_node_[s] = id;

  while (!hypotheses_.empty() && id - hypotheses_.front().constraint.node > config_.global_confirm_within_nodes) {
    hypotheses_.pop_front();
  }
  std::vector<Match> across;
  std::vector<LoopConstraint> found = SearchWindowed(id, node, map_from_node, candidates, &across, stats);
  // A closure with a submap the robot left long ago that finds the graph's
  // estimate right (within the smallest window) is a revisit: no drift is
  // left to cover. (Closures with the submaps just behind it say nothing of
  // drift; one that corrects much says the estimate is not right yet.)
  bool revisit = false;
  for (const LoopConstraint& c : found) {
    revisit = revisit ||
              (id - NewestNodeIn(c.submap) >= config_.loop_old_submap_nodes && c.correction <= config_.loop_window_base);
  }
  // Matches that would move a segment hanging on odometry (after a break)
  // are trusted as global ones are: confirmed by a second, then verified.
  for (const Match& m : across) {
    const std::vector<LoopConstraint> pair = Confirm(m.constraint, m.map_from_submap, map_from_node);
    if (pair.empty()) continue;
    if (verify(pair)) {
      stats->loop_closures += static_cast<int>(pair.size());
      revisit = true;
      break;
    }
    ++stats->rejected_closures;
  }
  if (!revisit && node.stamp - last_revisit_stamp_ > config_.global_search_after_seconds &&
      id - last_global_node_ >= config_.global_search_every_n_nodes) {
    const std::vector<LoopConstraint> global = SearchGlobal(id, node, signature, map_from_node, candidates, stats);
    if (!global.empty()) {
      revisit = verify(global);
      if (revisit) {
        stats->global_closures += static_cast<int>(global.size());
      } else {
        ++stats->rejected_closures;
      }
    }
  }
  if (revisit) {
    last_revisit_stamp_ = node.stamp;
    travelled_since_revisit_ = 0.0;
    hypotheses_.clear();  // what they would correct is corrected
  }
  places_[id] = Place{node.stamp, signature, node.local_from_base, node_submaps};
  return found;
}

void LoopClosureSearch::AddSavedPlace(int id, const ScanDescriptor& signature, const Rigid2& local_from_base,
                                      const std::vector<int>& submaps) {
  places_[id] = Place{-std::numeric_limits<double>::infinity(), signature, local_from_base, submaps};
  for (int s : submaps) newest_node_[s] = std::max(newest_node_[s], id);
}

const ScanDescriptor* LoopClosureSearch::Signature(int id) const {
  const auto it = places_.find(id);
  return it == places_.end() ? nullptr : &it->second.signature;
}

int LoopClosureSearch::NewestNodeIn(int submap) const {
  const auto it = newest_node_.find(submap);
  return it == newest_node_.end() ? -1 : it->second;
}

std::vector<LoopConstraint> LoopClosureSearch::SearchWindowed(int id, const NodeData& node,
                                                              const Rigid2& map_from_node,
                                                              std::vector<LoopCandidate>* candidates,
                                                              std::vector<Match>* across, GlobalStats* stats) {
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
  const double d = travelled_since_revisit_;
  window.linear = std::min(config_.loop_linear_window, config_.loop_window_base + config_.loop_window_growth * d);
  window.angular = std::min(config_.loop_angular_window_deg,
                            config_.loop_angular_window_base_deg + config_.loop_angular_window_growth_deg * d) *
                   kDegree;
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
    const LoopConstraint closure{id, c.submap, Between(c.local_from_submap, match->pose), match->score, false, false,
                                 (match->pose.translation() - initial.translation()).norm()};
    if (c.across_break) {
      across->push_back({closure, c.map_from_submap});
      continue;
    }
    found.push_back(closure);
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
  const LoopConstraint closure{id, c.submap, Between(c.local_from_submap, match->pose), match->score, true, false, 0.0};
  return Confirm(closure, c.map_from_submap, map_from_node);
}

std::vector<LoopConstraint> LoopClosureSearch::Confirm(const LoopConstraint& match, const Rigid2& map_from_submap,
                                                       const Rigid2& map_from_node) {
  Hypothesis h;
  h.constraint = match;
  h.correction = (map_from_submap * match.submap_from_node) * map_from_node.inverse();
  h.travelled = travelled_;
  // Compare where each correction moves this node; the two matches must come
  // from places apart, so that one aliased view repeated does not confirm itself.
  for (auto it = hypotheses_.begin(); it != hypotheses_.end(); ++it) {
    if (travelled_ - it->travelled < config_.global_confirm_separation) continue;
    const Rigid2 a = h.correction * map_from_node, b = it->correction * map_from_node;
    if ((a.translation() - b.translation()).norm() > config_.global_agree_translation ||
        std::abs(NormalizeAngle(a.theta - b.theta)) > config_.global_agree_rotation_deg * kDegree) {
      continue;
    }
    std::vector<LoopConstraint> confirmed = {it->constraint, h.constraint};
    for (LoopConstraint& c : confirmed) {
      c.confirmed = true;
      c.correction = (a.translation() - map_from_node.translation()).norm();
    }
    hypotheses_.clear();
    return confirmed;
  }
  hypotheses_.push_back(h);
  return {};
}

}  // namespace classmate::slam
