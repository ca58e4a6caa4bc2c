#pragma once
// Nav2's layered costmap on the map that SLAM (or localization) publishes:
//   static layer    the occupancy map: >= occupied_threshold % lethal,
//                   <= free_threshold % free, unknown no-information;
//   obstacle layer  live scans mark their returns (a lone one only when it
//                   comes again) and clear the cells their beams cross (a
//                   child who walks away is cleared again); a mark no
//                   scan renews expires after obstacle_persistence;
//                   a beam without a return (glass, dark) clears nothing;
//   depth layer     what the RGB-D camera sees above or below the laser's
//                   plane and within the body's height (depth_obstacle_layer.h);
//   keepout layer   no-go polygons and virtual walls, lethal;
//   inflation       distance to the nearest lethal (or unknown) cell: 253 within the
//                   footprint's inscribed radius, then Nav2's exponential
//                   decay 252·exp(−k·(d − r_inscribed)) to inflation_radius;
//   speed layer     the lowest speed limit of the speed zones over a cell
//                   (not a cost; the controller reads it).
// Unlike Nav2's keepout filter, no-go zones are inflated like obstacles, so
// the footprint, not only the centre, stays out of them. Not thread-safe: the
// navigator's thread owns it.

#include <string>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/nav/costmap.h"
#include "engine/nav/depth_obstacle_layer.h"
#include "engine/nav/footprint.h"
#include "engine/nav/inflation.h"
#include "engine/nav/zones.h"

namespace classmate::nav {

struct CostmapConfig {
  Footprint footprint = Footprint::Rectangle(0.2, 0.2, 0.2);
  /// m the footprint is grown by for everything the navigator checks (Nav2's
  /// footprint_padding): the robot's safety layer stops it when an obstacle
  /// lies ahead within 5 cm beside its body (net::SafetyConfig's
  /// corridor_side_margin), so a way that leaves less is no way.
  double footprint_padding = 0.05;
  double inflation_radius = 0.6;      ///< m from an obstacle where the cost reaches 0
  double cost_scaling_factor = 6.0;   ///< 1/m, Nav2's exponential decay rate
  int occupied_threshold = 65;        ///< % and above: lethal
  int free_threshold = 25;            ///< % and below: free
  bool unknown_is_free = false;       ///< Nav2's track_unknown_space = false: unknown and unsure cells are free
  /// Unknown cells are inflated like lethal ones (Nav2's inflate_unknown), so
  /// the footprint keeps off space SLAM never saw: a glass pane returns
  /// nothing and stays an unknown line in the map. (No unknown cells remain
  /// with unknown_is_free.)
  bool inflate_unknown = true;
  double obstacle_max_range = 4.0;    ///< m; farther returns do not mark
  /// A return marks when a neighbouring beam's return lies within this (or
  /// three beam spacings at its range, if more) of it, or when the scan
  /// before had a return that marked nothing in the same cell or next to it:
  /// a lone return that does not come back (seed 000's short readings,
  /// 0.2 % of the beams) marks nothing, as in the robot's safety layer.
  double neighbour_gap = 0.05;        ///< m
  DepthConfig depth;                  ///< the depth layer
  double raytrace_max_range = 5.0;    ///< m; beams clear at most this far (a beam without a return clears nothing)
  /// s a laser mark no later scan renews is kept (0: until a beam clears
  /// it), as the decay of Nav2's spatio-temporal voxel layer: a child leaves
  /// marks where no beam reaches again (behind a leg, another child, the
  /// robot's own mast) that would otherwise close a way, or a goal, for good.
  double obstacle_persistence = 5.0;
  /// Inflate again only around what changed since the last update
  /// (inflation.h; the same costmap, cell for cell). False: the whole map
  /// every update (for comparing the cost).
  bool incremental_inflation = true;
};

class LayeredCostmap {
 public:
  explicit LayeredCostmap(CostmapConfig config = {});

  /// The static layer; its limits become every layer's. Obstacles seen
  /// before are kept where the new grid covers them.
  void SetStaticMap(const OccupancyGrid& map);
  void SetZones(const ZoneSet& zones);
  /// Marks and clears with one scan taken at `map_from_laser`.
  void AddScan(const Rigid2& map_from_laser, const LaserScan& scan);
  /// Marks and clears the depth layer with one RGB-D frame taken at
  /// `map_from_camera` (optical frame; z up from the floor), leaving `exclude` alone.
  void AddDepth(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame,
                const std::vector<DepthExclusion>& exclude = {});
  /// Depth marks seen before, by another layer (DepthObstacleLayer::AddMarks).
  void AddDepthMarks(const std::vector<DepthMark>& marks) { depth_.AddMarks(marks); }
  void ClearObstacles();
  /// Composes the layers and inflates; returns the master costmap.
  const Costmap& Update();
  /// The same without the keepout layer (static and obstacles only): what a
  /// robot found inside a no-go zone drives on to leave it. Call after Update.
  const Costmap& UpdateWithoutKeepout();
  const Costmap& without_keepout() const { return escape_; }

  const Costmap& costmap() const { return master_; }
  const MapLimits& limits() const { return master_.limits; }
  const CostmapConfig& config() const { return config_; }
  /// config().footprint grown by config().footprint_padding: what the planner and the controller keep clear.
  const Footprint& footprint() const { return footprint_; }
  double inscribed_radius() const { return inscribed_; }          ///< of footprint()
  double circumscribed_radius() const { return circumscribed_; }  ///< of footprint()
  const ZoneSet& zones() const { return zones_; }
  /// Keepout layer before inflation: 1 where a zone or virtual wall is.
  const std::vector<std::uint8_t>& keepout() const { return keepout_; }
  /// The same as a grid: lethal where a zone or virtual wall is, else free.
  const Costmap& keepout_grid() const { return keepout_grid_; }
  /// The speed limit at p, m/s; +inf where no speed zone is.
  double SpeedLimitAt(const Eigen::Vector2d& p) const;
  /// The no-go zone whose polygon holds p, or nullptr.
  const NoGoZone* NoGoZoneAt(const Eigen::Vector2d& p) const;
  /// Speed layer, one value per cell (+inf: no limit).
  const std::vector<float>& speed_limits() const { return speed_; }
  const DepthObstacleLayer& depth() const { return depth_; }
  /// What makes p impassable, for messages: the nearest source within the
  /// footprint's inscribed radius, with its layer ("a laser mark at (x, y)",
  /// "the map", "a depth mark", "unknown space", "a no-go zone"); empty
  /// when nothing is that near.
  std::string WhatBlocks(const Eigen::Vector2d& p) const;

 private:
  void RasterizeZones();
  void Compose(bool with_keepout, Costmap* out) const;

  CostmapConfig config_;
  Footprint footprint_;
  double inscribed_ = 0.0, circumscribed_ = 0.0;
  OccupancyGrid static_map_;
  ZoneSet zones_;
  std::vector<std::uint8_t> obstacles_;  ///< kLethalObstacle, kFreeSpace (cleared) or kNoInformation
  std::vector<double> marked_at_;        ///< scan stamp of a cell's last mark
  double last_expiry_ = -1e18;
  std::vector<Eigen::Array2i> lone_hits_;  ///< the last scan's returns that marked nothing
  DepthObstacleLayer depth_;
  std::vector<std::uint8_t> keepout_;
  Costmap keepout_grid_;
  std::vector<float> speed_;
  Costmap master_;
  Costmap escape_;
  mutable Inflation inflate_master_, inflate_escape_;  ///< Compose's, with and without keepout
};

}  // namespace classmate::nav
