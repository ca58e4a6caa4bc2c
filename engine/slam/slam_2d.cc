#include "engine/slam/slam_2d.h"

#include <limits>
#include <optional>

#include "engine/slam/global_slam.h"
#include "engine/slam/hit_density_grid.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/localizability.h"
#include "engine/slam/sensor_pipeline.h"
#include "engine/slam/occupancy_map.h"
#include "engine/slam/scan_matcher.h"

namespace classmate::slam {

namespace {

// The batch engine keeps every node for its final map and refinement:
// nothing is trimmed (the online engine bounds its memory instead).
SlamConfig Untrimmed(SlamConfig c) {
  c.trim_fresh_submaps = 0;
  return c;
}

// The batch engine has no latency to bound: a scan waits for the odometry
// reading after it however long odometry pauses, so its odometry pose is
// interpolated, never extrapolated, as before the collator came in.
// collator_window is the online engines' latency budget; applied here, every
// odometry pause longer than it extrapolated the scans in it (the intel log
// pauses over 0.3 s 3750 times, up to 3.1 s: 122 scans extrapolated,
// trans_mean 0.0165 -> 0.022 m). Scans still waiting at the end of the data
// are processed by Finish.
constexpr double kBatchCollatorWindow = std::numeric_limits<double>::infinity();

}  // namespace

struct Slam2D::Impl {
  Impl(const SlamConfig& c, const Rigid2& start)
      : config(c),
        local(c),
        global(Untrimmed(c), start),
        pipeline(
            kBatchCollatorWindow, [this](const OdometryReading& o) { local.AddOdometry(o); },
            [this](const LaserScan& s, const Rigid2& base_from_laser) {
              OnLocalResult(local.AddScan(s, base_from_laser));
            }) {
    for (int k = 0; k < std::max(1, config.grid_levels); ++k) resolutions.push_back(config.resolution * (1 << k));
  }

  void OnLocalResult(LocalResult&& r) {
    if (r.insertion) {
      nodes.push_back(r.insertion->node);
      global.AddInsertion(*r.insertion);
    }
    const int node = nodes.empty() ? -1 : nodes.back()->id;
    trajectory.Add(r.stamp, r.local_from_base, node, nodes.empty() ? Rigid2() : nodes.back()->local_from_base);
    // Kept for the final refinement only.
    scan_points.push_back(std::move(r.filtered));
    refined.emplace_back();
  }

  std::optional<Rigid2> MapFromNode(int id) const {
    if (!global.HasNode(id)) return std::nullopt;
    return global.NodePose(id);
  }

  std::vector<TrajectoryPose> Poses() const {
    std::vector<TrajectoryPose> poses =
        trajectory.Poses([this](int id) { return MapFromNode(id); }, global.MapFromLocal());
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (refined[k]) poses[k].map_from_base = *refined[k];
    }
    return poses;
  }

  // Seed 001, Algorithm 1 steps 14-20 after step 12: with the graph
  // optimised, match every scan once more against the map of all nodes at
  // their optimised poses, which is sharper than the submap it was first
  // matched against.
  void Refine() {
    const std::vector<TrajectoryPose> current = Poses();
    // Node poses as the scans that made them now have them.
    std::vector<Rigid2> node_pose(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) node_pose[i] = global.NodePose(nodes[i]->id);
    for (std::size_t k = 0; k < current.size(); ++k) {
      const int n = trajectory.node_of(static_cast<int>(k));
      if (n >= 0 && nodes[static_cast<std::size_t>(n)]->stamp == current[k].stamp) {
        node_pose[static_cast<std::size_t>(n)] = current[k].map_from_base;
      }
    }
    // The map of all nodes is a smoothed return density, not a ray-cast
    // probability grid: thousands of insertions at poses with centimetre
    // errors make a probability grid's walls thick saturated plateaus whose
    // near sides the misses erode, and every scan (the LMS sees only ahead)
    // was pulled about 2.5 cm forward (docs/slam.md, HitDensityGrid tests).
    std::vector<PosedReturns> posed;
    posed.reserve(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      posed.push_back({node_pose[i] * nodes[i]->base_from_laser, &nodes[i]->returns});
    }
    std::vector<ProbabilityGrid> levels;  // finest first
    for (double r : resolutions) {
      levels.push_back(BuildHitDensityGrid(posed, r, config.density_sigma_cells, config.density_normalise_radius,
                                           config.density_min_peak));
    }
    MatchOptions options = ScanMatchOptions(config, Rigid2());
    options.bicubic = true;  // the density grid is smooth: place its peaks between cell centres
    for (std::size_t k = 0; k < current.size(); ++k) {
      if (scan_points[k].size() < 5) continue;
      options.prior = current[k].map_from_base;
      const MatchResult r = MatchMultiResolution(levels, scan_points[k], current[k].map_from_base, options);
      // Along a corridor the map cannot place the scan either: keep the graph's answer there.
      const Eigen::Vector2d weak =
          DegenerateAxis(scan_points[k], config.degenerate_weak_share, config.localizability_radius);
      if (r.score >= config.match_min_accept_score) refined[k] = KeepPriorAlong(r.pose, current[k].map_from_base, weak);
    }
  }

  SlamConfig config;
  std::vector<double> resolutions;
  LocalSlam local;
  GlobalSlam global;
  SensorPipeline pipeline;
  std::vector<std::shared_ptr<const NodeData>> nodes;  // kept for BuildMap and the refinement
  ScanTrajectory trajectory;
  std::vector<PointCloud> scan_points;  // base frame, per scan, for the refinement
  std::vector<std::optional<Rigid2>> refined;
};

Slam2D::Slam2D(const SlamConfig& config, const Rigid2& map_from_base_at_start) {
  config.Validate();  // before anything is sized from it
  impl_ = std::make_unique<Impl>(config, map_from_base_at_start);
}
Slam2D::~Slam2D() = default;

void Slam2D::AddOdometry(const OdometryReading& reading) { impl_->pipeline.AddOdometry(reading); }

void Slam2D::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  impl_->pipeline.AddScan(scan, base_from_laser);
}

bool Slam2D::AddRelativeConstraint(double stamp_from, double stamp_to, const Rigid2& relative,
                                   double translation_sigma, double rotation_sigma, double huber_scale) {
  Impl& m = *impl_;
  const std::optional<ScanTrajectory::NodeLink> link = m.trajectory.BetweenNodes(stamp_from, stamp_to, relative);
  if (!link) return false;
  return m.global.AddRelativeConstraint(link->from, link->to, link->from_from_to, translation_sigma, rotation_sigma,
                                        huber_scale);
}

void Slam2D::Flush() { impl_->pipeline.Flush(); }

void Slam2D::Finish() {
  Impl& m = *impl_;
  m.pipeline.Flush();
  m.global.Optimize(m.config.final_optimize_iterations);
  for (int pass = 0; pass < m.config.final_refinement_passes && !m.nodes.empty(); ++pass) m.Refine();
  for (PointCloud& p : m.scan_points) PointCloud().swap(p);
}

std::vector<TrajectoryPose> Slam2D::Trajectory() const { return impl_->Poses(); }

OccupancyGrid Slam2D::BuildMap() const {
  const Impl& m = *impl_;
  // Nodes at their final poses (refined when the refinement ran).
  std::vector<Rigid2> pose(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) pose[i] = m.global.NodePose(m.nodes[i]->id);
  const std::vector<TrajectoryPose> scans = m.Poses();
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const int n = m.trajectory.node_of(static_cast<int>(k));
    if (m.refined[k] && n >= 0 && m.nodes[static_cast<std::size_t>(n)]->stamp == scans[k].stamp) {
      pose[static_cast<std::size_t>(n)] = *m.refined[k];
    }
  }
  std::vector<PlacedScan> placed;
  placed.reserve(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    placed.push_back({pose[i] * m.nodes[i]->base_from_laser, &m.nodes[i]->returns});
  }
  return BuildOccupancyMap(placed, m.config.map_resolution, m.config.map_log_odds_hit, m.config.map_log_odds_miss);
}

SlamStats Slam2D::stats() const {
  const Impl& m = *impl_;
  const LocalStats& l = m.local.stats();
  const GlobalStats& g = m.global.stats();
  SlamStats s;
  s.scans = l.scans;
  s.nodes = l.nodes;
  s.submaps = l.submaps;
  s.correlative_searches = l.correlative_searches;
  s.rejected_matches = l.rejected_matches;
  s.degenerate_matches = l.degenerate_matches;
  s.recoveries_held_along_weak_axis = l.recoveries_held_along_weak_axis;
  s.loop_searches = g.loop_searches;
  s.loop_closures = g.loop_closures;
  s.degenerate_nodes_unsearched = g.degenerate_nodes_unsearched;
  s.global_searches = g.global_searches;
  s.global_closures = g.global_closures;
  s.rejected_closures = g.rejected_closures;
  s.tracking_breaks = l.tracking_breaks;
  s.optimizations = g.optimizations;
  s.dropped_readings = m.pipeline.dropped();
  return s;
}

}  // namespace classmate::slam
