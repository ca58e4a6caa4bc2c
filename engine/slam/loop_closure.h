#pragma once
// Loop-closure search of global SLAM: which finished submaps a new node is
// matched against, and how (Hess et al. 2016: branch and bound over a window
// around the graph's estimate, verified by score, refined by Gauss-Newton).
// Internal to engine/slam (GlobalSlam's helper).

#include <memory>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/submap.h"

namespace classmate::slam {

struct GlobalStats;

/// A finished submap as loop closure needs it, with its search bookkeeping.
class LoopSubmap {
 public:
  /// Builds the branch-and-bound precomputation of `depth` levels.
  void SetFinished(std::shared_ptr<const Submap> submap, int depth);
  bool finished() const { return submap_ != nullptr; }
  const std::shared_ptr<const Submap>& submap() const { return submap_; }
  const PrecomputationStack& precomputation() const { return *precomputation_; }
  /// Centre of the grid in the submap's grid (local) frame.
  const Eigen::Vector2d& center() const { return center_; }

  int last_failed_node = -1;  ///< latest node whose search here failed

 private:
  std::shared_ptr<const Submap> submap_;
  std::shared_ptr<const PrecomputationStack> precomputation_;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
};

struct LoopCandidate {
  int submap = -1;
  LoopSubmap* loop = nullptr;
  Rigid2 map_from_submap;    ///< current graph estimate
  Rigid2 local_from_submap;  ///< the submap's pose in its grid frame
};

struct LoopConstraint {
  int submap = -1;
  Rigid2 submap_from_node;  ///< measured
  double score = 0.0;
  bool global = false;      ///< found by the whole-submap search
};

class LoopClosureSearch {
 public:
  explicit LoopClosureSearch(const SlamConfig& config) : config_(config) {}

  /// Matches node `id` (at `map_from_node` in the graph) against the
  /// candidates it picks from `candidates`; returns the verified closures.
  std::vector<LoopConstraint> Search(int id, const NodeData& node, const Rigid2& map_from_node,
                                     std::vector<LoopCandidate>* candidates, GlobalStats* stats);

 private:
  SlamConfig config_;
};

}  // namespace classmate::slam
