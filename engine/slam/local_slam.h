#pragma once
// Local SLAM: the sensor path of the 2D LiDAR SLAM (Cartographer's local
// trajectory builder). Every scan is matched against the active submap
// (multi-resolution Gauss-Newton on bilinear grids seeded by the odometry arc
// model, with a correlative search when the match is poor or the motion
// large); scans that pass the motion filter become nodes and are inserted
// into the (at most two) active submaps. Its cost per scan is bounded: no
// loop search and no optimisation happen here.
//
// Frames: `local` is the frame local SLAM works in (it drifts; the first
// scan's base_link is its origin), `odom` the wheel odometry frame, `base`
// base_link, `laser` the scan's frame. `base_from_laser` comes with each scan.
// Not thread-safe: one thread (the runtime's local thread) calls it.

#include <deque>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/slam/localizability.h"
#include "engine/slam/odometry_model.h"
#include "engine/slam/scan_matcher.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/submap.h"

namespace classmate::slam {

/// What local SLAM keeps of a scan that became a graph node; immutable once
/// made, shared with global SLAM.
struct NodeData {
  int id = -1;
  double stamp = 0.0;
  Rigid2 local_from_base;
  Rigid2 odom_from_base;
  bool has_odometry = false;
  Rigid2 base_from_laser;
  PointCloud returns;   ///< laser frame: every valid return in range (maps)
  PointCloud filtered;  ///< base frame, voxel-filtered (matching)
  PointCloud sparse;    ///< base frame, coarser voxel filter (loop-closure search)
  /// Since the previous node, the largest distance by which a match moved a
  /// scan away from its odometry prediction (infinite when a scan was placed
  /// by odometry because nothing matched): how much local tracking may have
  /// jumped, odometry glitches included.
  double tracking_jump = 0.0;
  /// Local tracking broke before this node (odometry alone carried the robot
  /// break_unmatched_distance metres without a matched scan): it starts a
  /// fresh submap, and only odometry links it to the nodes before.
  bool after_break = false;
  /// Metres odometry drove from the previous node to this one along its
  /// path (the sum of its readings' steps: across a dark stretch the whole
  /// drive, not the chord between its ends).
  double odom_path = 0.0;
  /// Unit vector in the base frame along which this node's scan could not
  /// place it (localizability.h): its position along it came from the
  /// prediction. Zero: the scan placed it in every direction.
  Eigen::Vector2d weak_axis = Eigen::Vector2d::Zero();
};

/// A submap as global SLAM needs to know it.
struct SubmapRef {
  int id = -1;
  Rigid2 local_from_submap;
};

/// A node and where it went.
struct InsertionResult {
  std::shared_ptr<const NodeData> node;
  std::vector<SubmapRef> submaps;  ///< active submaps it was inserted into, oldest first
  /// Submaps this insertion finished: immutable from now on.
  std::vector<std::pair<int, std::shared_ptr<const Submap>>> finished;
};

/// Local SLAM's answer for one scan.
struct LocalResult {
  double stamp = 0.0;
  Rigid2 local_from_base;
  Rigid2 odom_from_base;
  Rigid2 base_from_laser;
  double score = -1.0;   ///< mean hit probability of the match; -1 when not matched
  bool used_odometry = false;  ///< no match was good enough: placed by odometry
  PointCloud returns;    ///< laser frame: the valid returns in range
  PointCloud filtered;   ///< base frame (the batch refinement matches it again)
  std::optional<InsertionResult> insertion;  ///< set when the scan became a node
};

/// An active submap as the sensor thread sees it.
struct ActiveSubmap {
  int id = -1;
  std::shared_ptr<Submap> submap;
};

struct LocalStats {
  int scans = 0;
  int nodes = 0;
  int submaps = 0;
  int correlative_searches = 0;  ///< matches that fell back to the correlative search
  int rejected_matches = 0;      ///< scans placed by odometry because no match was good enough
  int tracking_breaks = 0;       ///< fresh submaps started after a long unmatched stretch
  int degenerate_matches = 0;    ///< matches whose translation along a degenerate axis came from the prediction
  int recoveries_held_along_weak_axis = 0;  ///< recoveries whose jump along the scan's weak axis was undone
};

class LocalSlam {
 public:
  /// Node and submap ids start at the given values (a resumed map's ids
  /// continue after its own).
  explicit LocalSlam(const SlamConfig& config, int first_node_id = 0, int first_submap_id = 0);

  /// Odometry in stamp order (older readings are ignored).
  void AddOdometry(const OdometryReading& reading);

  /// Processes one scan (stamps increasing). For interpolated odometry,
  /// add the reading at or after the scan's stamp first.
  LocalResult AddScan(const LaserScan& scan, const Rigid2& base_from_laser);

  /// Active submaps, oldest first.
  const std::deque<ActiveSubmap>& active_submaps() const { return active_; }
  const LocalStats& stats() const { return stats_; }
  /// The local pose of the last scan.
  const Rigid2& last_local_from_base() const { return last_local_; }

 private:
  /// `weak_axis` (base frame) is set when the scan could not place the
  /// robot along some direction, zero otherwise.
  Rigid2 MatchLocal(const PointCloud& filtered, const PointCloud& sparse, const Rigid2& predicted, double* score,
                    bool* used_odometry, Eigen::Vector2d* weak_axis);
  bool MotionFilterPasses(double stamp, const Rigid2& local) const;
  /// Inserts the node into the active submaps (starting and finishing
  /// submaps as they fill) and says so in `result`.
  void Insert(std::shared_ptr<NodeData> node, InsertionResult* result);
  /// Finishes every active submap, into `result` (the next node starts a
  /// fresh one).
  void FinishActive(InsertionResult* result);
  /// Metres along odometry's path at `stamp` (scans' stamps, increasing).
  double PathAt(double stamp);

  SlamConfig config_;
  std::vector<double> resolutions_;
  OdometryBuffer odometry_;
  std::deque<ActiveSubmap> active_;
  int next_submap_id_ = 0;
  int next_node_id_ = 0;
  bool first_scan_ = true;
  bool have_node_ = false;
  double tracking_jump_ = 0.0;  // since the last node
  // Metres along odometry's path from the first reading, at each recent
  // reading (stamp, path): PathAt interpolates it at a scan's stamp.
  std::deque<std::pair<double, double>> path_;
  Rigid2 last_reading_pose_;
  double path_at_match_ = 0.0;  // PathAt the last matched scan (or break)
  double path_at_node_ = 0.0;   // PathAt the last node
  bool pending_break_ = false;  // the next node starts a fresh submap
  double last_node_stamp_ = 0.0;
  Rigid2 last_node_local_;
  Rigid2 last_local_;
  Rigid2 last_odom_;
  Rigid2 last_motion_;  // local motion between the last two scans
  LocalStats stats_;
};

/// Keeps the first point of every voxel_size x voxel_size cell.
PointCloud VoxelFilter(const PointCloud& points, double voxel_size);

/// What every scan match (local SLAM, localization, the batch refinement)
/// takes from the configuration: Gauss-Newton options pulling towards `prior`,
/// the correlative recovery window, and whether a predicted `motion` is large
/// enough to search at once.
MatchOptions ScanMatchOptions(const SlamConfig& config, const Rigid2& prior);
SearchWindow RecoveryWindow(const SlamConfig& config);
bool IsLargeMotion(const SlamConfig& config, const Rigid2& motion);

/// Judges a recovery's match only along what the scan can tell. The match
/// `matched` is compared with the same pose moved back to `prior` (the
/// odometry's prediction) along the direction the scan's normals constrain
/// least (`l`, ScanLocalizability of `points`). The scan's evidence for the move is the ratio
/// of the two scores; the prediction's, a Gaussian exp(-weight d^2) in the
/// distance d moved (weight in 1/m^2). The pose kept is the one they favour
/// together: along a corridor seen without its ends the grid's few percent
/// do not outweigh a metre of odometry; where the scan pins the position
/// down (a real wheel stall), moving it back costs most of the score, and
/// the match stands. A move of `min_move` or less (local SLAM: one cell) is
/// the refinement's sub-cell placement, not a seed's jump, and is left alone.
/// weight 0: off. `held` says whether the prior's pose won.
MatchResult HoldWeakAxisToPrior(const ProbabilityGrid& grid, const PointCloud& points, const MatchResult& matched,
                                const Rigid2& prior, const Localizability& l, double weight, double min_move,
                                bool* held = nullptr);

}  // namespace classmate::slam
