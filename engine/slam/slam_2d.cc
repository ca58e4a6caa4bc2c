#include "engine/slam/slam_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_set>

#include "engine/slam/fast_correlative_matcher.h"
#include "engine/slam/hit_density_grid.h"
#include "engine/slam/odometry_model.h"
#include "engine/slam/pose_graph.h"
#include "engine/slam/scan_matcher.h"
#include "engine/slam/submap.h"

namespace classmate::slam {
namespace {

constexpr double kDegree = M_PI / 180.0;

PointCloud ToPoints(const LaserScan& scan, double min_range, double max_range) {
  PointCloud points;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const double r = scan.ranges[i];
    if (r < min_range || r > max_range) continue;
    const double a = scan.AngleOf(i);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

// Keeps the first point of every voxel_size x voxel_size cell.
PointCloud VoxelFilter(const PointCloud& points, double voxel_size) {
  if (voxel_size <= 0.0) return points;
  std::unordered_set<std::int64_t> seen;
  PointCloud out;
  for (const Eigen::Vector2d& p : points) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / voxel_size));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / voxel_size));
    if (seen.insert((ix << 32) ^ (iy & 0xffffffff)).second) out.push_back(p);
  }
  return out;
}

}  // namespace

struct Slam2D::Impl {
  struct Node {
    double stamp = 0.0;
    Rigid2 local;
    Rigid2 odom;
    int vertex = -1;
    PointCloud returns;   // sensor frame, all valid returns (for the map)
    PointCloud filtered;  // sensor frame, voxel-filtered (for matching)
    PointCloud sparse;    // sensor frame, coarser voxel filter (for loop-closure search)
  };
  struct SubmapEntry {
    std::unique_ptr<Submap> submap;
    int vertex = -1;
    std::vector<int> nodes;  // nodes inserted into it
    Eigen::Vector2d local_center = Eigen::Vector2d::Zero();
    int last_failed_node = -1;  // latest node whose loop-closure search here failed
  };
  struct ScanRecord {
    double stamp = 0.0;
    Rigid2 local;
    int node = -1;  // latest node at or before this scan
    PointCloud filtered;  // for the final refinement; released after it
    std::optional<Rigid2> refined;  // global pose after the final scan-to-map refinement
  };

  explicit Impl(const SlamConfig& c) : config(c) {
    for (int k = 0; k < std::max(1, config.grid_levels); ++k) resolutions.push_back(config.resolution * (1 << k));
  }

  Rigid2 GlobalFromLocal() const {
    if (submaps.empty()) return Rigid2();
    const SubmapEntry& s = submaps.back();
    return graph.pose(s.vertex) * s.submap->local_from_submap().inverse();
  }

  MatchOptions LocalMatchOptions(const Rigid2& prior) const {
    MatchOptions o;
    o.max_iterations = config.matcher_iterations;
    o.translation_weight = config.matcher_translation_weight;
    o.rotation_weight = config.matcher_rotation_weight;
    o.prior = prior;
    return o;
  }

  // Scan-to-submap matching, seeded by the odometry prediction (seed 001,
  // Algorithm 1 steps 3-7 and 14-20).
  Rigid2 MatchLocal(const PointCloud& filtered, const PointCloud& sparse, const Rigid2& predicted) {
    const Submap& submap = *submaps[static_cast<std::size_t>(active.front())].submap;
    const Rigid2 motion = Between(last_local, predicted);
    const bool large_motion = motion.translation().norm() > config.correlative_large_motion ||
                              std::abs(motion.theta) > config.correlative_large_rotation_deg * kDegree;
    SearchWindow window;
    window.linear = config.correlative_linear_window;
    window.angular = config.correlative_angular_window_deg * kDegree;
    window.angular_step = config.correlative_angular_step_deg * kDegree;
    window.translation_cost_weight = config.correlative_translation_cost_weight;
    window.rotation_cost_weight = config.correlative_rotation_cost_weight;
    // Recovery seeds: the odometry prediction, constant velocity (wheels
    // slip, odometry stalls or jumps on real robots) and no motion.
    bool searched = false;
    const MatchResult result =
        MatchWithRecovery(submap, filtered, {predicted, last_local * last_motion, last_local},
                          LocalMatchOptions(predicted), window,
                          config.correlative_min_score,
                          large_motion, &searched,
                          &sparse);
    if (searched) ++stats.correlative_searches;
    // No hypothesis explains the scan (garbled or stale data, a view into
    // unmapped space): trust the odometry rather than a meaningless match.
    if (result.score < config.match_min_accept_score) {
      ++stats.rejected_matches;
      return predicted;
    }
    return result.pose;
  }

  bool MotionFilterPasses(double stamp, const Rigid2& local) const {
    if (nodes.empty()) return true;
    const Node& last = nodes.back();
    const Rigid2 d = Between(last.local, local);
    return d.translation().norm() >= config.node_min_distance ||
           std::abs(d.theta) >= config.node_min_angle_deg * kDegree || stamp - last.stamp >= config.node_max_time;
  }

  void AddNode(double stamp, const Rigid2& local, const Rigid2& odom, PointCloud returns, PointCloud filtered) {
    // Submaps: start a new one every scans_per_submap insertions; each node
    // goes into the (at most two) active submaps.
    if (active.empty() ||
        submaps[static_cast<std::size_t>(active.back())].submap->num_insertions() >= config.scans_per_submap) {
      SubmapEntry entry;
      entry.submap = std::make_unique<Submap>(local, resolutions, static_cast<float>(config.hit_probability),
                                              static_cast<float>(config.miss_probability));
      entry.vertex = graph.AddVertex(GlobalFromLocal() * local);
      submaps.push_back(std::move(entry));
      active.push_back(static_cast<int>(submaps.size()) - 1);
      ++stats.submaps;
    }
    const Rigid2 global_from_local = GlobalFromLocal();
    Node node;
    node.stamp = stamp;
    node.local = local;
    node.odom = odom;
    node.vertex = graph.AddVertex(global_from_local * local);
    node.returns = std::move(returns);
    node.sparse = VoxelFilter(node.returns, config.loop_voxel_size);
    node.filtered = std::move(filtered);
    const int id = static_cast<int>(nodes.size());

    RangeData range_data;
    range_data.origin = local.translation();
    for (const Eigen::Vector2d& p : node.returns) range_data.returns.push_back(local * p);
    for (int s : active) {
      SubmapEntry& e = submaps[static_cast<std::size_t>(s)];
      e.submap->Insert(range_data);
      e.nodes.push_back(id);
      // Local constraint: the node's pose in the submap, as local SLAM found it.
      PoseConstraint c;
      c.from = e.vertex;
      c.to = node.vertex;
      c.from_from_to = Between(e.submap->local_from_submap(), local);
      c.translation_sigma = config.local_translation_sigma;
      c.rotation_sigma = config.local_rotation_sigma;
      c.kind = "local";
      graph.AddConstraint(c);
    }
    if (!nodes.empty()) {
      // Odometry between consecutive nodes: weak, but it bridges featureless stretches.
      PoseConstraint c;
      c.from = nodes.back().vertex;
      c.to = node.vertex;
      c.from_from_to = Between(nodes.back().odom, odom);
      c.translation_sigma = config.odometry_translation_sigma;
      c.rotation_sigma = config.odometry_rotation_sigma;
      c.kind = "odometry";
      graph.AddConstraint(c);
    }
    nodes.push_back(std::move(node));

    SubmapEntry& front = submaps[static_cast<std::size_t>(active.front())];
    if (front.submap->num_insertions() >= 2 * config.scans_per_submap) {
      front.submap->Finish(config.loop_branch_depth);
      const ProbabilityGrid& g = front.submap->grid(0);
      front.local_center = g.origin() + 0.5 * g.resolution() * Eigen::Vector2d(g.width(), g.height());
      active.pop_front();
    }

    if (id % std::max(1, config.loop_every_n_nodes) == 0) SearchLoopClosures(id);
    if (++nodes_since_optimization >= config.optimize_every_n_nodes) {
      graph.Optimize(config.optimize_iterations);
      ++stats.optimizations;
      nodes_since_optimization = 0;
    }
  }

  // Loop closure (seed 001 step 12 needs them): candidates are finished
  // submaps near the node in the graph; each is verified by branch and bound
  // with a score threshold and refined by Gauss-Newton.
  void SearchLoopClosures(int id) {
    const Node& node = nodes[static_cast<std::size_t>(id)];
    const Rigid2 global_node = graph.pose(node.vertex);
    struct Candidate {
      double distance;
      int submap;
    };
    std::vector<Candidate> candidates;
    for (std::size_t s = 0; s < submaps.size(); ++s) {
      const SubmapEntry& e = submaps[s];
      if (!e.submap->finished()) continue;
      if (std::find(e.nodes.begin(), e.nodes.end(), id) != e.nodes.end()) continue;
      // A search that just failed here will most likely fail again from the
      // next few nodes (they see the same place): back off.
      if (e.last_failed_node >= 0 && id - e.last_failed_node < config.loop_retry_after_failure) continue;
      const Rigid2 global_from_submap_local = graph.pose(e.vertex) * e.submap->local_from_submap().inverse();
      const double d = (global_from_submap_local * e.local_center - global_node.translation()).norm();
      if (d <= config.loop_max_distance) candidates.push_back({d, static_cast<int>(s)});
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
    if (candidates.size() > static_cast<std::size_t>(config.loop_max_candidates)) {
      candidates.resize(static_cast<std::size_t>(config.loop_max_candidates));
    }
    for (const Candidate& cand : candidates) {
      SubmapEntry& e = submaps[static_cast<std::size_t>(cand.submap)];
      const Submap& submap = *e.submap;
      // The node's pose in the submap's grid (its local frame) as the graph has it.
      const Rigid2 initial =
          submap.local_from_submap() * Between(graph.pose(e.vertex), global_node);
      BranchAndBoundWindow window;
      window.linear = config.loop_linear_window;
      window.angular = config.loop_angular_window_deg * kDegree;
      window.angular_step_range = config.loop_angular_step_range;
      ++stats.loop_searches;
      const auto found = MatchBranchAndBound(submap, node.sparse, initial, window, config.loop_min_score);
      if (!found) {
        e.last_failed_node = id;
        continue;
      }
      MatchOptions refine;
      refine.max_iterations = config.matcher_iterations;
      const MatchResult refined = MatchGaussNewton(submap.grid(0), node.filtered, found->pose, refine);
      if (refined.score < config.loop_min_score) {
        e.last_failed_node = id;
        continue;
      }
      PoseConstraint c;
      c.from = e.vertex;
      c.to = node.vertex;
      c.from_from_to = Between(submap.local_from_submap(), refined.pose);
      c.translation_sigma = config.loop_translation_sigma;
      c.rotation_sigma = config.loop_rotation_sigma;
      c.huber_scale = config.loop_huber_scale;
      c.kind = "loop";
      graph.AddConstraint(c);
      ++stats.loop_closures;
    }
  }

  int NearestScan(double stamp) const {
    auto it = std::lower_bound(scans.begin(), scans.end(), stamp,
                               [](const ScanRecord& r, double s) { return r.stamp < s; });
    int best = -1;
    double gap = 0.5;
    for (auto c : {it, it == scans.begin() ? it : it - 1}) {
      if (c == scans.end()) continue;
      if (std::abs(c->stamp - stamp) <= gap) gap = std::abs(c->stamp - stamp), best = static_cast<int>(c - scans.begin());
    }
    return best;
  }

  SlamConfig config;
  std::vector<double> resolutions;
  OdometryBuffer odometry;
  PoseGraph graph;
  std::vector<Node> nodes;
  std::vector<SubmapEntry> submaps;
  std::deque<int> active;  // indices of submaps still receiving scans, oldest first
  std::vector<ScanRecord> scans;
  Rigid2 last_local;
  Rigid2 last_odom;
  Rigid2 last_motion;  // local motion between the last two scans
  int nodes_since_optimization = 0;
  SlamStats stats;
};

Slam2D::Slam2D(const SlamConfig& config) { config.Validate(); impl_ = std::make_unique<Impl>(config); }
Slam2D::~Slam2D() = default;

void Slam2D::AddOdometry(const OdometryReading& reading) { impl_->odometry.Add(reading); }

Rigid2 Slam2D::AddScan(const LaserScan& scan) {
  Impl& m = *impl_;
  ++m.stats.scans;
  // Odometry pose at the scan's stamp (arc model, seed 000); without
  // odometry the prediction is "no motion".
  const Rigid2 odom = m.odometry.PoseAt(scan.stamp).value_or(m.last_odom);
  const Rigid2 odom_motion = Between(m.last_odom, odom);
  PointCloud returns = ToPoints(scan, m.config.min_range, m.config.max_range);
  PointCloud filtered = VoxelFilter(returns, m.config.voxel_size);
  Rigid2 local;
  if (m.scans.empty()) {
    local = Rigid2();
  } else {
    const Rigid2 predicted = m.last_local * odom_motion;
    local = (m.active.empty() || filtered.size() < 5)
                ? predicted
                : m.MatchLocal(filtered, VoxelFilter(filtered, m.config.loop_voxel_size), predicted);
  }
  Impl::ScanRecord record{scan.stamp, local, -1, {}, std::nullopt};
  if (m.config.final_refinement_passes > 0) record.filtered = filtered;
  if (!returns.empty() && m.MotionFilterPasses(scan.stamp, local)) {
    m.AddNode(scan.stamp, local, odom, std::move(returns), std::move(filtered));
  }
  record.node = static_cast<int>(m.nodes.size()) - 1;
  m.scans.push_back(std::move(record));
  m.last_motion = Between(m.last_local, local);
  m.last_local = local;
  m.last_odom = odom;
  return m.GlobalFromLocal() * local;
}

bool Slam2D::AddRelativeConstraint(double stamp_from, double stamp_to, const Rigid2& relative,
                                   double translation_sigma, double rotation_sigma, double huber_scale) {
  Impl& m = *impl_;
  const int a = m.NearestScan(stamp_from), b = m.NearestScan(stamp_to);
  if (a < 0 || b < 0) return false;
  const Impl::ScanRecord& sa = m.scans[static_cast<std::size_t>(a)];
  const Impl::ScanRecord& sb = m.scans[static_cast<std::size_t>(b)];
  if (sa.node < 0 || sb.node < 0 || sa.node == sb.node) return false;
  const Impl::Node& na = m.nodes[static_cast<std::size_t>(sa.node)];
  const Impl::Node& nb = m.nodes[static_cast<std::size_t>(sb.node)];
  // node_a_from_node_b = (node_a_from_scan_a) * relative * (scan_b_from_node_b).
  PoseConstraint c;
  c.from = na.vertex;
  c.to = nb.vertex;
  c.from_from_to = Between(na.local, sa.local) * relative * Between(sb.local, nb.local);
  c.translation_sigma = translation_sigma;
  c.rotation_sigma = rotation_sigma;
  c.huber_scale = huber_scale;
  c.kind = "visual";
  m.graph.AddConstraint(c);
  return true;
}

void Slam2D::Finish() {
  Impl& m = *impl_;
  m.graph.Optimize(m.config.final_optimize_iterations);
  ++m.stats.optimizations;
  // Seed 001, Algorithm 1 steps 14-20 after step 12: with the graph
  // optimised, match every scan once more against the map of all nodes at
  // their optimised poses, which is sharper than the submap it was first
  // matched against.
  for (int pass = 0; pass < m.config.final_refinement_passes && !m.nodes.empty(); ++pass) {
    const std::vector<TrajectoryPose> current = Trajectory();
    std::vector<Rigid2> node_pose(m.nodes.size());
    for (std::size_t i = 0; i < m.nodes.size(); ++i) node_pose[i] = m.graph.pose(m.nodes[i].vertex);
    for (std::size_t k = 0; k < m.scans.size(); ++k) {
      const Impl::ScanRecord& s = m.scans[k];
      if (s.node >= 0 && m.nodes[static_cast<std::size_t>(s.node)].stamp == s.stamp) {
        node_pose[static_cast<std::size_t>(s.node)] = current[k].global_from_base;
      }
    }
    // The map of all nodes is a smoothed return density, not a ray-cast
    // probability grid: thousands of insertions at poses with centimetre
    // errors make a probability grid's walls thick saturated plateaus whose
    // near sides the misses erode, and every scan (the LMS sees only ahead)
    // was pulled about 2.5 cm forward (docs/slam.md, HitDensityGrid tests).
    std::vector<PosedReturns> posed;
    posed.reserve(m.nodes.size());
    for (std::size_t i = 0; i < m.nodes.size(); ++i) posed.push_back({node_pose[i], &m.nodes[i].returns});
    std::vector<ProbabilityGrid> levels;  // finest first
    for (double r : m.resolutions) {
      levels.push_back(BuildHitDensityGrid(posed, r, m.config.density_sigma_cells, m.config.density_normalise_radius,
                                        m.config.density_min_peak));
    }
    for (std::size_t k = 0; k < m.scans.size(); ++k) {
      Impl::ScanRecord& s = m.scans[k];
      if (s.filtered.size() < 5) continue;
      MatchOptions options = m.LocalMatchOptions(current[k].global_from_base);
      options.bicubic = true;  // the density grid is smooth: place its peaks between cell centres
      const MatchResult r = MatchMultiResolution(levels, s.filtered, current[k].global_from_base, options);
      if (r.score >= m.config.match_min_accept_score) s.refined = r.pose;
    }
  }
  for (Impl::ScanRecord& s : m.scans) PointCloud().swap(s.filtered);
}

std::vector<TrajectoryPose> Slam2D::Trajectory() const {
  const Impl& m = *impl_;
  std::vector<TrajectoryPose> out;
  out.reserve(m.scans.size());
  for (const Impl::ScanRecord& s : m.scans) {
    Rigid2 global = s.local;
    if (s.refined) {
      global = *s.refined;
    } else if (s.node >= 0) {
      // Scans skipped by the motion filter ride on the latest node before them.
      const Impl::Node& n = m.nodes[static_cast<std::size_t>(s.node)];
      global = m.graph.pose(n.vertex) * Between(n.local, s.local);
    }
    out.push_back({s.stamp, global});
  }
  return out;
}

OccupancyGrid Slam2D::BuildMap() const {
  const Impl& m = *impl_;
  std::vector<PlacedScan> placed;
  placed.reserve(m.nodes.size());
  // Nodes at their final poses (refined when the refinement ran).
  std::vector<Rigid2> pose(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) pose[i] = m.graph.pose(m.nodes[i].vertex);
  for (const Impl::ScanRecord& s : m.scans) {
    if (s.refined && s.node >= 0 && m.nodes[static_cast<std::size_t>(s.node)].stamp == s.stamp) {
      pose[static_cast<std::size_t>(s.node)] = *s.refined;
    }
  }
  for (std::size_t i = 0; i < m.nodes.size(); ++i) placed.push_back({pose[i], &m.nodes[i].returns});
  return BuildOccupancyMap(placed, m.config.map_resolution, m.config.map_log_odds_hit, m.config.map_log_odds_miss);
}

SlamStats Slam2D::stats() const {
  SlamStats s = impl_->stats;
  s.nodes = static_cast<int>(impl_->nodes.size());
  return s;
}

}  // namespace classmate::slam
