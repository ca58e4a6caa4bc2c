#pragma once
// Loop-closure search of global SLAM: which finished submaps a new node is
// matched against, and how. Internal to engine/slam (GlobalSlam's helper).
//
//  * Windowed: the nearest finished submaps within reach of the graph's
//    estimate, branch and bound over a window around it (Hess et al. 2016),
//    verified by score, refined by Gauss-Newton. The window grows with the
//    distance travelled since the last revisit (a closure with an old
//    submap), as the drift it must cover does. A submap whose search failed
//    (or, optionally, succeeded) rests for a few nodes: the next nodes see
//    the same place, so the search cost does not grow with the number of
//    revisits.
//  * Global: when no revisit has closed for a while — the map may have drifted
//    beyond any window — the node's place signature is compared with every
//    older node's, and the best match is searched over the full circle
//    around that node. Two matches that imply the same correction of the
//    trajectory close the loop; one alone is not trusted.
//  * Across a break in local tracking (NodeData::after_break): the segment
//    since the break hangs on odometry alone, so a windowed match with a
//    submap of an older segment would move all of it; such matches are
//    trusted only as global ones are.
// A confirmed pair goes to GlobalSlam's verifier, which puts it into the
// graph only if the optimised graph agrees with it (consistency_check.h).

#include <deque>
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/scan_descriptor.h"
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
  int last_closed_node = -1;  ///< latest node that closed a loop here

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
  /// The submap is older than a break in local tracking the node is after
  /// (the node's segment hangs on odometry alone): a match with it moves
  /// the whole segment, so it must be confirmed and verified as a global one.
  bool across_break = false;
};

struct LoopConstraint {
  int node = -1;
  int submap = -1;
  Rigid2 submap_from_node;  ///< measured
  double score = 0.0;
  bool global = false;      ///< found by the global search
  /// A global (or across-break) match confirmed by a second one that agrees with it.
  bool confirmed = false;
  double correction = 0.0;  ///< metres between the match and the graph's estimate
};

class LoopClosureSearch {
 public:
  explicit LoopClosureSearch(const SlamConfig& config) : config_(config) {}

  /// Puts a confirmed pair of matches into the graph if the graph agrees
  /// with them; says whether it did (GlobalSlam's check).
  using Verifier = std::function<bool(const std::vector<LoopConstraint>&)>;

  /// Searches closures for node `id` (at `map_from_node` in the graph)
  /// against `candidates` (every finished submap not holding the node).
  /// Returns the windowed closures to add. A confirmed pair of global or
  /// across-break matches (this node's and an earlier node's) goes to
  /// `verify` instead, which adds it or not. Remembers the node's signature.
  std::vector<LoopConstraint> Search(int id, const NodeData& node, const Rigid2& map_from_node,
                                     const std::vector<int>& node_submaps, std::vector<LoopCandidate>* candidates,
                                     const Verifier& verify, GlobalStats* stats);

  /// Forgets a node (trimmed from the graph).
  void ForgetNode(int id) { places_.erase(id); }

  /// A node of a saved map: a revisit candidate however old its stamp.
  void AddSavedPlace(int id, const ScanDescriptor& signature, const Rigid2& local_from_base,
                     const std::vector<int>& submaps);
  /// The place signature of a node (for saving), if it is known.
  const ScanDescriptor* Signature(int id) const;

 private:
  /// A match and the graph's estimate of its submap when it was found.
  struct Match {
    LoopConstraint constraint;
    Rigid2 map_from_submap;
  };
  /// Closures to add at once; matches with submaps across a break go to
  /// `across` (they need confirmation).
  std::vector<LoopConstraint> SearchWindowed(int id, const NodeData& node, const Rigid2& map_from_node,
                                             std::vector<LoopCandidate>* candidates, std::vector<Match>* across,
                                             GlobalStats* stats);
  std::vector<LoopConstraint> SearchGlobal(int id, const NodeData& node, const ScanDescriptor& signature,
                                           const Rigid2& map_from_node, std::vector<LoopCandidate>* candidates,
                                           GlobalStats* stats);
  /// A global match is kept until a second one that implies the same
  /// correction comes from a node far enough along; then both are returned,
  /// confirmed.
  std::vector<LoopConstraint> Confirm(const LoopConstraint& match, const Rigid2& map_from_submap,
                                      const Rigid2& map_from_node);

  /// The newest node in a submap (nodes are numbered in order).
  int NewestNodeIn(int submap) const;

  struct Place {
    double stamp = 0.0;
    ScanDescriptor signature;
    Rigid2 local_from_base;  ///< = the node's pose in its submaps' grid frame
    std::vector<int> submaps;
  };
  /// A verified match waiting for a second one that agrees.
  struct Hypothesis {
    LoopConstraint constraint;
    Rigid2 correction;  ///< map_from_node as matched * (as the graph has it)^-1
    double travelled = 0.0;  ///< travelled_ when it was found
  };

  SlamConfig config_;
  std::unordered_map<int, Place> places_;
  std::deque<Hypothesis> hypotheses_;
  double last_revisit_stamp_ = -1e300;
  double travelled_since_revisit_ = 0.0;  ///< metres of node-to-node motion
  double travelled_ = 0.0;                ///< metres in all
  bool have_previous_ = false;
  Rigid2 previous_local_;
  std::unordered_map<int, int> newest_node_;  ///< submap -> newest node inserted into it
  int last_global_node_ = -1000000;
};

}  // namespace classmate::slam
