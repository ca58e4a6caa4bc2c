#pragma once
// Global SLAM: the pose graph of nodes and submaps, loop-closure search and
// optimisation (seed 001, Algorithm 1 step 12; Cartographer's PoseGraph2D).
// It consumes local SLAM's insertion results in order and never calls back
// into local SLAM, so it can run on a worker of its own (OnlineSlam) or
// inline (Slam2D, batch). Not thread-safe: one thread calls it; what other
// threads may read is the immutable GlobalState it publishes.
//
// Frames: `map` is the optimised frame (the map the console shows);
// `map_from_local` aligns local SLAM's drifting frame with it.

#include <memory>
#include <optional>
#include <vector>

#include "engine/common/map_archive.h"
#include "engine/common/rigid2.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/pose_graph.h"
#include "engine/slam/slam_config.h"

namespace classmate::slam {

/// Standard deviations of an odometry constraint between consecutive nodes.
struct OdometrySigmas {
  double translation = 0.0;  ///< metres
  double rotation = 0.0;     ///< radians
};

/// The odometry constraint between consecutive nodes `chord` metres apart,
/// odometry having driven `path` metres between them. Normally
/// `sigma + sigma_per_m * chord` for each (odometry_*_sigma*). Across a
/// break in local tracking (NodeData::after_break) the one link stands for
/// the chain of node-to-node links odometry would have given had scans come
/// every node_min_distance along the path: the rotation sigma is that of the
/// chain composed, sqrt(n) times one link's, and the translation sigma adds
/// the lateral error the chain's heading error makes, path * sigma_theta /
/// sqrt(3) (a random walk of heading). The graph is then as sure of
/// odometry across a dark stretch as over the same drive with scans.
OdometrySigmas OdometryLinkSigmas(const SlamConfig& config, double chord, double path, bool across_break);

struct GlobalStats {
  int nodes = 0;                 ///< nodes in the graph
  int submaps = 0;               ///< submaps in the graph
  int loop_searches = 0;         ///< windowed branch-and-bound searches run
  int loop_closures = 0;         ///< accepted loop-closure constraints
  int degenerate_nodes_unsearched = 0;  ///< nodes whose degenerate scan searched for none (loop_from_degenerate_scans)
  int global_searches = 0;       ///< whole-submap, full-rotation searches run
  int global_closures = 0;       ///< of which accepted (confirmed and verified)
  /// Confirmed pairs of global or across-break matches the graph did not
  /// agree with (consistency_check.h).
  int rejected_closures = 0;
  int optimizations = 0;
  double last_optimization_seconds = 0.0;
  int trimmed_submaps = 0;       ///< removed by the trimmer (bounded memory)
  int trimmed_nodes = 0;
  int constraints = 0;           ///< in the graph
  int visual_constraints = 0;    ///< relative constraints added (the camera's links)
  double busy_seconds = 0.0;     ///< wall time spent adding nodes and optimising
};

struct NodePose {
  int id = -1;
  double stamp = 0.0;
  Rigid2 map_from_base;
};

/// What global SLAM publishes after each node: immutable, shared.
struct GlobalState {
  int last_node = -1;           ///< newest node processed
  Rigid2 map_from_local;        ///< for local SLAM's newest poses
  std::vector<NodePose> nodes;  ///< every node in the graph, in id order
  /// map_from_submap (the submap's grid frame is local SLAM's frame at the
  /// time: map_from_grid = map_from_submap * local_from_submap^-1).
  std::vector<std::pair<int, Rigid2>> submaps;
  /// Nodes the trimmer removed, at their last optimised pose (shared between
  /// states; it only grows).
  std::shared_ptr<const std::vector<NodePose>> trimmed_nodes;
  GlobalStats stats;
};

class GlobalSlam {
 public:
  /// `map_from_local` places the first node (the map frame's anchor).
  explicit GlobalSlam(const SlamConfig& config, const Rigid2& map_from_local = Rigid2());
  ~GlobalSlam();
  GlobalSlam(const GlobalSlam&) = delete;
  GlobalSlam& operator=(const GlobalSlam&) = delete;

  /// Adds the node, its local and odometry constraints and the finished
  /// submaps; searches loop closures for it; optimises every
  /// `optimize_every_n_nodes`.
  void AddInsertion(const InsertionResult& insertion);

  /// A relative-pose constraint between two nodes (e.g. RGB-D registration):
  /// `relative` is node_to's base in node_from's base frame. False if a node
  /// is unknown.
  bool AddRelativeConstraint(int node_from, int node_to, const Rigid2& relative, double translation_sigma,
                             double rotation_sigma, double huber_scale);

  void Optimize(int max_iterations);

  bool HasNode(int node) const;
  /// map_from_base of a node. @throws std::out_of_range
  Rigid2 NodePose(int node) const;
  Rigid2 MapFromLocal() const;
  /// The grid of a finished submap in the graph, or null.
  std::shared_ptr<const Submap> FinishedSubmap(int id) const;

  /// Loads a saved map (before the first insertion): its submaps, nodes and
  /// constraints join the graph, its nodes are revisit candidates, and the
  /// new trajectory starts at `map_from_local` (ids after the saved ones;
  /// next_node_id / next_submap_id say which). The new trajectory's first
  /// submap is held fixed until a loop closure connects it to the map.
  /// @throws std::invalid_argument for an inconsistent archive.
  void Restore(const MapArchive& archive);
  int next_node_id() const;
  int next_submap_id() const;

  /// The graph and the finished submaps' grids as plain data. Submaps not
  /// finished yet are left out: the caller adds what local SLAM holds.
  MapArchive Export() const;
  GlobalState State() const;
  const GlobalStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::slam
