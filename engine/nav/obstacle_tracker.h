#pragma once
// Tracks what the laser sees that the map does not hold. Returns within
// `map_tolerance` of an occupied map cell are the map; the rest are split
// into clusters where consecutive returns are more than `cluster_gap`
// apart (scan order, as leg and person detectors for 2D lidars do), and the
// clusters are associated with the tracks' predicted positions (nearest
// first, within a gate) and filtered with an alpha-beta filter for
// position and velocity. A track seen moving faster than `dynamic_speed`
// for `dynamic_hits` scans is marked dynamic for good. Tracks unseen for
// `max_unseen` seconds are dropped.

#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/nav/tracked_obstacle.h"

namespace classmate::nav {

struct TrackerConfig {
  double map_tolerance = 0.12;   ///< m: a return this close to an occupied map cell is the map
  int occupied_threshold = 65;   ///< % in the map
  double cluster_gap = 0.15;     ///< m between consecutive returns of one cluster
  int min_cluster_points = 2;
  double max_cluster_radius = 0.5;  ///< m; larger clusters are structure, not tracked
  double max_range = 6.0;        ///< m
  double gate = 0.5;             ///< m between a prediction and a cluster centre
  double alpha = 0.6;            ///< position gain
  double beta = 0.25;            ///< velocity gain
  double max_speed = 3.0;        ///< m/s, velocities are clamped to this
  double dynamic_speed = 0.15;   ///< m/s
  int dynamic_hits = 3;
  double max_unseen = 0.8;       ///< s
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(TrackerConfig config = {}) : config_(config) {}

  void SetMap(const OccupancyGrid& map) { map_ = map; }
  void Update(double stamp, const Rigid2& map_from_laser, const LaserScan& scan);
  const std::vector<TrackedObstacle>& tracks() const { return tracks_; }

 private:
  struct Cluster {
    Eigen::Vector2d centre;
    double radius;
  };
  bool ExplainedByMap(const Eigen::Vector2d& p) const;
  std::vector<Cluster> Clusters(const Rigid2& map_from_laser, const LaserScan& scan) const;

  TrackerConfig config_;
  OccupancyGrid map_;
  std::vector<TrackedObstacle> tracks_;
  std::vector<double> last_seen_;
  std::vector<int> fast_hits_;
  double last_stamp_ = -1.0;
  int next_id_ = 0;
};

}  // namespace classmate::nav
