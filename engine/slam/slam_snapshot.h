#pragma once
// What the SLAM engine publishes: immutable snapshots, shared by pointer.
// The engine's threads build them; whoever receives one (the console's GUI
// thread, a recorder, a test) only reads it, so no lock is needed to look at
// one. Transforms are named by the frames they map between.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/slam/global_slam.h"
#include "engine/slam/probability_grid.h"

namespace classmate::slam {

enum class SlamMode {
  kMapping,          ///< building a new map
  kLocalization,     ///< tracking on a saved, frozen map
  kContinueMapping,  ///< extending a saved map
};
const char* ModeName(SlamMode mode);

/// One submap as a view draws it: a probability grid (0 = unknown, else
/// 0.1..0.9) whose cells are laid out in its own grid frame, placed by
/// `map_from_grid`. `version` changes whenever the grid's cells change, so a
/// view re-uploads only what changed; the pose can change without it.
struct SubmapSlice {
  int id = -1;
  int version = 0;
  bool finished = false;
  Rigid2 map_from_grid;
  std::shared_ptr<const ProbabilityGrid> grid;
};

/// How well the robot is localized (localization mode; mapping reports
/// kTracking while scans match).
enum class TrackingState { kInitializing, kTracking, kLost };
const char* TrackingName(TrackingState state);

struct SnapshotStats {
  int scans = 0;
  int nodes = 0;
  int submaps = 0;
  int correlative_searches = 0;
  int rejected_matches = 0;        ///< scans placed by odometry
  int degenerate_matches = 0;      ///< matches that took odometry's motion along a degenerate axis
  int recoveries_held_along_weak_axis = 0;  ///< recoveries whose jump along the weak axis was undone
  int degenerate_nodes_unsearched = 0;  ///< their nodes that searched for no loop closure
  int loop_searches = 0;
  int loop_closures = 0;
  int global_searches = 0;
  int global_closures = 0;
  int rejected_closures = 0;       ///< confirmed pairs the graph did not agree with
  int tracking_breaks = 0;         ///< fresh submaps after a long stretch on odometry alone
  int optimizations = 0;
  int trimmed_submaps = 0;         ///< removed because newer ones cover them (bounded memory)
  int relocalizations = 0;         ///< localization mode: global relocalizations that succeeded
  double scans_per_second = 0.0;   ///< over the last few seconds, wall clock
  double latency_ms = 0.0;         ///< this scan: arrival at the engine -> this snapshot
  double latency_p99_ms = 0.0;     ///< over the last 1000 scans
  int global_queue = 0;            ///< nodes waiting for global SLAM
  std::uint64_t dropped_readings = 0;  ///< too late for the collator
  double last_optimization_seconds = 0.0;
  /// Localization with the camera (seed 000's fused model): the visual
  /// landmarks matched against (-1: the camera is not used), the frames
  /// weighed and the last frame's matches.
  int landmarks = -1;
  int camera_frames = 0;
  int visual_matches = 0;
  /// Mapping with the camera (OnlineSlamOptions::camera): its keyframes
  /// registered, the links found and the registrations that found none,
  /// frames dropped while the registration was behind, and the links in
  /// the pose graph (camera_frames: the frames offered).
  int camera_keyframes = 0;
  int camera_links = 0;
  int camera_failures = 0;
  std::uint64_t camera_frames_dropped = 0;
  int visual_constraints = 0;
};

struct SlamSnapshot {
  std::uint64_t sequence = 0;
  SlamMode mode = SlamMode::kMapping;
  TrackingState tracking = TrackingState::kInitializing;
  double match_score = -1.0;   ///< of the latest scan, -1 if not matched
  double stamp = 0.0;          ///< of the scan this snapshot follows
  Rigid2 map_from_odom;
  Rigid2 map_from_base;
  Rigid2 map_from_laser;
  /// The scan's valid returns in the map frame, placed at map_from_laser:
  /// the very points the pose was estimated from, so map, pose and scan agree.
  std::vector<Eigen::Vector2d> scan_in_map;
  /// Graph nodes at their optimised poses (null until global SLAM has one),
  /// and local SLAM's newer nodes not in the graph yet.
  std::shared_ptr<const GlobalState> global;
  std::vector<NodePose> recent_nodes;
  std::vector<SubmapSlice> submaps;
  /// The submaps composed into one occupancy grid (map_server convention),
  /// rebuilt at a bounded rate; `map_version` changes when it does.
  std::shared_ptr<const OccupancyGrid> map;
  std::uint64_t map_version = 0;
  SnapshotStats stats;
};

}  // namespace classmate::slam
