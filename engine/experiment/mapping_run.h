#pragma once
// The mapping phase of a navigation experiment: the map the navigator uses
// comes from SLAM, never from the world file. The simulated robot drives a
// tour of coverage waypoints (every `waypoint_spacing` metres of free
// space, nearest first, then back to the start) with the simulator's route
// driver (a test driver that plans on ground truth: it only explores),
// while OnlineSlam, anchored at the world's start pose so that the map frame
// is the world's, maps. The room is mapped empty (no children), as before
// class. Deterministic: the drive does not depend on SLAM, and OnlineSlam
// ends where it would streamed live (docs/slam.md).

#include <cstdint>
#include <functional>
#include <optional>
#include <memory>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/map_archive.h"
#include "engine/nav/depth_obstacle_layer.h"
#include "engine/sim/simulator.h"
#include "engine/slam/slam_config.h"
#include "engine/world/world.h"

namespace classmate::experiment {

struct MappingOptions {
  std::uint64_t seed = 1;         ///< the simulator's seed while mapping
  double waypoint_spacing = 1.5;  ///< m between coverage waypoints
  double waypoint_clearance = 0.3;  ///< m beyond the robot's radius that a waypoint keeps from obstacles
  double speed = 0.3;             ///< m/s of the route driver
  double max_duration = 900.0;    ///< s of simulated driving at most
  /// The RGB-D camera runs while mapping and its frames build a depth layer
  /// (nav::DepthObstacleLayer) at the poses SLAM gives live, as the
  /// console's navigator, fed all along, would hold it when a mission starts.
  bool camera = true;
  nav::DepthConfig depth;
  /// Called with every camera frame of the drive and the odometry pose
  /// then (with `camera` on); PlaceOnMap() puts it on the finished map.
  std::function<void(const RgbdFrame& frame, const Rigid2& odom_from_base)> on_frame;
};

/// A graph node of the finished map with the odometry pose at its scan.
struct PlacedNode {
  double stamp = 0.0;
  Rigid2 map_from_base;
  Rigid2 odom_from_base;
};

struct MappingResult {
  std::shared_ptr<const MapArchive> archive;
  std::shared_ptr<const OccupancyGrid> grid;  ///< the archive composed (slam::ComposeArchive)
  /// The map frame in the world: the rigid motion that best aligns the map's
  /// nodes to the robot's true poses at their stamps (eval::AlignRigid). The
  /// map is anchored at the world's start pose, so this is close to the
  /// identity; what is left is SLAM's error, which the trials set aside by
  /// giving the navigator its goals where the map has them.
  Rigid2 world_from_map;
  double alignment_rms = 0.0;  ///< m: the nodes' position error after the alignment
  double sim_seconds = 0.0;
  int scans = 0;
  int waypoints = 0;
  int waypoints_reached = 0;
  bool from_cache = false;
  /// What the camera saw above or below the laser's plane (table tops,
  /// toys), on the map; empty with MappingOptions::camera off.
  std::shared_ptr<const std::vector<nav::DepthMark>> depth_marks;
  /// The map's nodes in stamp order, for PlaceOnMap().
  std::vector<PlacedNode> nodes;
};

/// map_from_base at `stamp` of the mapping drive: the optimised pose of the
/// node before it, moved on by the odometry since (`odom_from_base` at
/// `stamp`); nullopt before the first node.
std::optional<Rigid2> PlaceOnMap(const std::vector<PlacedNode>& nodes, double stamp, const Rigid2& odom_from_base);

/// @throws std::runtime_error when the map comes out empty.
MappingResult MapWorld(const world::World& world, const sim::SimConfig& config, const slam::SlamConfig& slam,
                       const MappingOptions& options);

/// Known-free cells of `map` (<= 25 %) among the cells ground truth holds
/// free for a disc of `radius`, as a fraction (how much of the room the map covers).
/// The depth marks as text (a header line, then "x y z_lo z_hi" per mark) and
/// back; @throws std::runtime_error on a file that is not one, or cut short.
std::string DepthMarksText(const std::vector<nav::DepthMark>& marks);
std::vector<nav::DepthMark> ParseDepthMarks(const std::string& text);

double MapCoverage(const OccupancyGrid& map, const world::World& world, double radius, double body_height);

}  // namespace classmate::experiment
