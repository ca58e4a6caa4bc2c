#pragma once
// Nav2's layered costmap on the map that SLAM (or localization) publishes:
//   static layer    the occupancy map: >= occupied_threshold % lethal,
//                   <= free_threshold % free, unknown no-information;
//   obstacle layer  live scans mark their returns and clear the cells their
//                   beams cross (a child who walks away is cleared again);
//   keepout layer   no-go polygons and virtual walls, lethal;
//   inflation       distance to the nearest lethal cell: 253 within the
//                   footprint's inscribed radius, then Nav2's exponential
//                   decay 252·exp(−k·(d − r_inscribed)) to inflation_radius;
//   speed layer     the lowest speed limit of the speed zones over a cell
//                   (not a cost; the controller reads it).
// Unlike Nav2's keepout filter, no-go zones are inflated like obstacles, so
// the footprint, not only the centre, stays out of them. Not thread-safe: the
// navigator's thread owns it.

#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/nav/costmap.h"
#include "engine/nav/footprint.h"
#include "engine/nav/zones.h"

namespace classmate::nav {

struct CostmapConfig {
  Footprint footprint = Footprint::Rectangle(0.2, 0.2, 0.2);
  double inflation_radius = 0.6;      ///< m from an obstacle where the cost reaches 0
  double cost_scaling_factor = 6.0;   ///< 1/m, Nav2's exponential decay rate
  int occupied_threshold = 65;        ///< % and above: lethal
  int free_threshold = 25;            ///< % and below: free
  bool unknown_is_free = false;       ///< Nav2's track_unknown_space = false
  double obstacle_max_range = 4.0;    ///< m; farther returns do not mark
  double raytrace_max_range = 5.0;    ///< m; beams clear at most this far (no-return beams too)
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
  const ZoneSet& zones() const { return zones_; }
  /// Keepout layer before inflation: 1 where a zone or virtual wall is.
  const std::vector<std::uint8_t>& keepout() const { return keepout_; }
  /// The speed limit at p, m/s; +inf where no speed zone is.
  double SpeedLimitAt(const Eigen::Vector2d& p) const;
  /// The no-go zone whose polygon holds p, or nullptr.
  const NoGoZone* NoGoZoneAt(const Eigen::Vector2d& p) const;
  /// Speed layer, one value per cell (+inf: no limit).
  const std::vector<float>& speed_limits() const { return speed_; }

 private:
  void RasterizeZones();
  void Compose(bool with_keepout, Costmap* out) const;

  CostmapConfig config_;
  OccupancyGrid static_map_;
  ZoneSet zones_;
  std::vector<std::uint8_t> obstacles_;  ///< kLethalObstacle, kFreeSpace (cleared) or kNoInformation
  std::vector<std::uint8_t> keepout_;
  std::vector<float> speed_;
  Costmap master_;
  Costmap escape_;
};

}  // namespace classmate::nav
