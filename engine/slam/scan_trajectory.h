#pragma once
// One pose per scan, at the scan's own stamp, in the map frame: a scan rides
// on the latest graph node at or before it (its node, if it became one),
// composed with the local-SLAM motion since that node. Used by the batch
// and the online engine alike.

#include <functional>
#include <optional>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate::slam {

struct TrajectoryPose {
  double stamp = 0.0;
  Rigid2 map_from_base;
};

/// The trajectory's pose at `stamp` (poses sorted by stamp), interpolated
/// between the two around it; none across a gap over `max_gap` seconds, nor
/// outside the trajectory.
std::optional<Rigid2> InterpolatePose(const std::vector<TrajectoryPose>& poses, double stamp,
                                      double max_gap = 0.5);

class ScanTrajectory {
 public:
  /// A scan processed by local SLAM; `node` is the latest node at or before
  /// it (-1: none yet) and `node_local_from_base` that node's local pose.
  void Add(double stamp, const Rigid2& local_from_base, int node, const Rigid2& node_local_from_base);

  /// `map_from_node(id)` gives a node's optimised pose, or nullopt when the
  /// graph does not (yet) hold it; such scans use `map_from_local`.
  std::vector<TrajectoryPose> Poses(const std::function<std::optional<Rigid2>(int)>& map_from_node,
                                    const Rigid2& map_from_local) const;

  std::size_t size() const { return records_.size(); }
  /// Index of the scan nearest `stamp` within `max_gap` seconds, or -1.
  int Nearest(double stamp, double max_gap) const;
  int node_of(int scan) const { return records_[static_cast<std::size_t>(scan)].node; }
  /// The scan's pose in its node's base frame.
  Rigid2 node_from_scan(int scan) const;
  /// Local SLAM's pose at `stamp`, interpolated between the scans around it;
  /// none across a gap over `max_gap` seconds, nor outside the trajectory.
  std::optional<Rigid2> LocalPoseAt(double stamp, double max_gap = 0.5) const;

  /// A relative pose between the robot at two stamps (`relative`: its base
  /// at `stamp_to` in its base at `stamp_from`) as one between the graph
  /// nodes of the scans nearest them, moved from the stamps onto those scans
  /// by local SLAM's motion. None when a stamp has no scan within `max_gap`,
  /// a scan has no node yet, or both fall on one node.
  struct NodeLink {
    int from = -1, to = -1;
    Rigid2 from_from_to;  ///< node `to`'s base in node `from`'s
  };
  std::optional<NodeLink> BetweenNodes(double stamp_from, double stamp_to, const Rigid2& relative,
                                       double max_gap = 0.5) const;

 private:
  struct Record {
    double stamp;
    Rigid2 local_from_base;
    int node;
    Rigid2 node_from_scan;
  };
  std::vector<Record> records_;
};

}  // namespace classmate::slam
