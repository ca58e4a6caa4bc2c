#pragma once
// The live 3D map of issue 13: RGB-D keyframes, each a small voxel-filtered
// cloud in its camera's frame, anchored to the SLAM graph node nearest in
// time (as RTAB-Map keeps a cloud per node). The room's cloud is composed
// from them: incrementally as keyframes come, and again from scratch when
// the pose graph moves their nodes (a loop closure), so the cloud follows
// the optimised map instead of keeping the drift it was built with.
//
// Memory is bounded twice: a frame becomes a keyframe only when the robot
// has moved (keyframe_distance / keyframe_angle) and the frame adds
// something (at least `min_new_share` of its voxels are new to the map), so
// a robot driving round the same room for hours adds almost nothing; and
// the keyframes' points together never exceed `max_keyframe_points`, nor
// the composed cloud `voxel.max_voxels`. What does not fit is counted.
//
// A room changes: a chair is moved, a toy box put away. A keyframe taken
// from about where older ones were (within `replace_distance` and
// `replace_angle_deg`), that sees again most of what one of them saw
// (`replace_min_overlap`), has been accepted because it sees something that
// one did not: it replaces it. The map shows each place as it was last
// seen, and a full budget still takes the newer view of a known place.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "engine/common/coloured_point.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/rgbd/voxel_cloud.h"

namespace classmate::cloud {

struct LiveCloudConfig {
  rgbd::VoxelCloudConfig voxel = {0.02, 2, 0.3, 4.0,
                                  1'500'000};   ///< the composed cloud (and each keyframe's)
  double keyframe_distance = 0.25;              ///< m the robot moves between keyframes
  double keyframe_angle_deg = 12.0;             ///< or turns
  double min_new_share = 0.05;                  ///< of a keyframe's voxels that the map lacks
  std::size_t max_keyframe_points = 4'000'000;  ///< 16 bytes each: 64 MB
  double reposition_tolerance = 0.01;  ///< m (and 0.5 deg): a node moved more: compose again
  /// A new keyframe replaces the older ones whose robot pose is within this
  /// distance and heading of its own (they looked at the same place).
  double replace_distance = 0.5;       ///< m
  double replace_angle_deg = 30.0;
  /// ... and only those of whose points at least this share fall where the
  /// new one has points too (on voxels `replace_overlap_voxel` wide): a view
  /// of the same things, not one that also saw what the new one does not.
  double replace_min_overlap = 0.8;
  double replace_overlap_voxel = 0.06;  ///< m
};

/// Where a keyframe's node is now (map_from_base), if it still is.
using NodeLookup = std::function<std::optional<Rigid2>(int node)>;

struct LiveCloudStats {
  int keyframes = 0;
  std::uint64_t frames_offered = 0;
  std::uint64_t frames_too_close = 0;    ///< the robot had not moved enough
  std::uint64_t frames_nothing_new = 0;  ///< it had, but the frame added too little
  std::uint64_t frames_no_room = 0;      ///< max_keyframe_points reached, even with the older views replaced
  std::uint64_t keyframes_replaced = 0;  ///< older views of a place a newer keyframe replaced
  std::uint64_t recompositions = 0;      ///< the graph moved the keyframes
  std::size_t keyframe_points = 0;
  std::size_t points = 0;            ///< in the composed cloud
  std::uint64_t dropped_points = 0;  ///< the composed cloud was full
};

class LiveCloud {
 public:
  explicit LiveCloud(LiveCloudConfig config = {});

  /// Offers a frame seen from `map_from_base` (the estimate at its stamp),
  /// with the camera at `base_from_camera`. `anchor` is the graph node it
  /// hangs on (-1: none, the pose is final, e.g. on a frozen map) and
  /// `map_from_anchor` that node's pose now. `exclude` (map frame) are
  /// people to leave out. True when it became a keyframe.
  bool Offer(const RgbdFrame& frame, const Eigen::Isometry3d& base_from_camera,
             const Rigid2& map_from_base, int anchor, const Rigid2& map_from_anchor,
             const std::vector<rgbd::ExcludedDisc>& exclude = {});
  /// Moves the keyframes with their nodes; composes the cloud again if any
  /// moved more than the tolerance. True if it did.
  bool Reposition(const NodeLookup& lookup);
  /// The keyframes keep where they are now, anchored to nothing (the graph
  /// they hung on is gone, but its map frame stays).
  void Detach();
  void Clear();

  std::vector<ColouredPoint> Points() const { return composed_.Points(); }
  /// Changes whenever Points() would.
  std::uint64_t version() const { return version_; }
  LiveCloudStats stats() const;
  /// The keyframes' camera poses in the map, oldest first.
  std::vector<Eigen::Isometry3d> KeyframePoses() const;

 private:
  struct Keyframe {
    int anchor = -1;
    Rigid2 anchor_from_base;  // with anchor >= 0
    Rigid2 map_from_base;     // where it is placed now
    Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
    std::vector<ColouredPoint> points;  // camera frame, voxel-filtered
    // Where its points were placed when added to the composed cloud (the
    // graph may have moved it since, by less than the tolerance).
    Eigen::Isometry3d composed_from = Eigen::Isometry3d::Identity();
  };
  Eigen::Isometry3d MapFromCamera(const Keyframe& k) const;
  /// Whether `old` was taken from about `map_from_base` (the same place)...
  bool SamePlace(const Keyframe& old, const Rigid2& map_from_base) const;
  /// ... and most of its points fall where the new keyframe's, in `view`, do.
  bool SeenAgain(const rgbd::VoxelCloud& view, const Keyframe& old) const;
  void Compose();

  LiveCloudConfig config_;
  std::vector<Keyframe> keyframes_;
  rgbd::VoxelCloud composed_;
  std::optional<Rigid2> last_keyframe_pose_;
  std::uint64_t version_ = 0;
  LiveCloudStats stats_;
};

}  // namespace classmate::cloud
