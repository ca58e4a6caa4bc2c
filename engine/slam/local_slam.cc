#include "engine/slam/local_slam.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_set>

#include "engine/common/scan_points.h"
#include "engine/slam/localizability.h"
#include "engine/slam/scan_matcher.h"

namespace classmate::slam {
namespace {

constexpr double kDegree = M_PI / 180.0;
// Normals a scan needs before its least-constrained direction means anything
// (ScanLocalizability's default).
constexpr int kMinNormals = 20;

}  // namespace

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

LocalSlam::LocalSlam(const SlamConfig& config, int first_node_id, int first_submap_id)
    : config_(config), next_submap_id_(first_submap_id), next_node_id_(first_node_id) {
  for (int k = 0; k < std::max(1, config_.grid_levels); ++k) resolutions_.push_back(config_.resolution * (1 << k));
}

void LocalSlam::AddOdometry(const OdometryReading& reading) {
  if (path_.empty() || reading.stamp > path_.back().first) {
    const double path =
        path_.empty() ? 0.0
                      : path_.back().second + Between(last_reading_pose_, reading.odom_from_base).translation().norm();
    path_.emplace_back(reading.stamp, path);
    last_reading_pose_ = reading.odom_from_base;
  }
  odometry_.Add(reading);
}

double LocalSlam::PathAt(double stamp) {
  // Scans come in stamp order: readings before the one preceding `stamp`
  // are no longer needed.
  while (path_.size() > 2 && path_[1].first <= stamp) path_.pop_front();
  if (path_.empty()) return 0.0;
  if (stamp <= path_.front().first || path_.size() == 1) return path_.front().second;
  const auto& [t0, p0] = path_[0];
  const auto& [t1, p1] = path_[1];
  if (stamp >= t1) return p1;
  return p0 + (p1 - p0) * (stamp - t0) / (t1 - t0);
}

LocalResult LocalSlam::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  ++stats_.scans;
  LocalResult result;
  result.stamp = scan.stamp;
  result.base_from_laser = base_from_laser;
  // Odometry pose at the scan's stamp (arc model, seed 000); without
  // odometry the prediction is "no motion".
  const std::optional<Rigid2> odom_at_scan = odometry_.PoseAt(scan.stamp);
  const Rigid2 odom = odom_at_scan.value_or(last_odom_);
  result.odom_from_base = odom;
  PointCloud returns = ScanPoints(scan, Rigid2(), config_.min_range, config_.max_range);
  PointCloud in_base;
  in_base.reserve(returns.size());
  for (const Eigen::Vector2d& p : returns) in_base.push_back(base_from_laser * p);
  PointCloud filtered = VoxelFilter(in_base, config_.voxel_size);

  // Odometry's path at the scan: how far it carried the robot since the
  // last matched scan and since the last node.
  const double path = PathAt(scan.stamp);
  Rigid2 local;
  Eigen::Vector2d weak_axis = Eigen::Vector2d::Zero();
  if (!first_scan_) {
    const Rigid2 predicted = last_local_ * Between(last_odom_, odom);
    local = predicted;
    // Odometry alone carried the robot far (the laser was dark, or saw
    // nothing to match): its error may now exceed any window the match
    // could search, and a scan matched or inserted at the wrong pose would
    // corrupt the submap the robot left. Start afresh from odometry's
    // prediction; global SLAM re-attaches the new segment when a verified
    // loop closure says where it is.
    if (!active_.empty() && path - path_at_match_ >= config_.break_unmatched_distance) pending_break_ = true;
    if (pending_break_) {
      result.used_odometry = true;
      tracking_jump_ = std::numeric_limits<double>::infinity();
    } else if (!active_.empty() && filtered.size() >= 5) {
      local = MatchLocal(filtered, VoxelFilter(filtered, config_.loop_voxel_size), predicted, &result.score,
                         &result.used_odometry, &weak_axis);
    } else {
      result.used_odometry = true;
    }
    if (!result.used_odometry) path_at_match_ = path;
  }
  if (first_scan_) path_at_match_ = path_at_node_ = path;
  first_scan_ = false;
  result.local_from_base = local;
  if (!returns.empty() && (pending_break_ || MotionFilterPasses(scan.stamp, local))) {
    auto node = std::make_shared<NodeData>();
    node->id = next_node_id_++;
    node->stamp = scan.stamp;
    node->local_from_base = local;
    node->odom_from_base = odom;
    node->has_odometry = odom_at_scan.has_value();
    node->base_from_laser = base_from_laser;
    node->sparse = VoxelFilter(in_base, config_.loop_voxel_size);
    node->filtered = filtered;
    node->returns = returns;
    node->tracking_jump = tracking_jump_;
    node->after_break = pending_break_;
    node->odom_path = path - path_at_node_;
    node->weak_axis = weak_axis;
    path_at_node_ = path;
    tracking_jump_ = 0.0;
    InsertionResult insertion;
    if (pending_break_) {
      FinishActive(&insertion);
      pending_break_ = false;
      path_at_match_ = path;
      ++stats_.tracking_breaks;
    }
    Insert(std::move(node), &insertion);
    result.insertion = std::move(insertion);
  }
  if (config_.final_refinement_passes > 0) result.filtered = std::move(filtered);
  result.returns = std::move(returns);
  last_motion_ = Between(last_local_, local);
  last_local_ = local;
  last_odom_ = odom;
  return result;
}

// Scan-to-submap matching, seeded by the odometry prediction (seed 001,
// Algorithm 1 steps 3-7 and 14-20).
Rigid2 LocalSlam::MatchLocal(const PointCloud& filtered, const PointCloud& sparse, const Rigid2& predicted,
                             double* score, bool* used_odometry, Eigen::Vector2d* weak_axis) {
  const Submap& submap = *active_.front().submap;
  const Rigid2 motion = Between(last_local_, predicted);
  const bool large_motion = IsLargeMotion(config_, motion);
  const SearchWindow window = RecoveryWindow(config_);
  const MatchOptions options = ScanMatchOptions(config_, predicted);
  // Recovery seeds: the odometry prediction, constant velocity (wheels
  // slip, odometry stalls or jumps on real robots) and no motion.
  bool searched = false;
  MatchResult result =
      MatchWithRecovery(submap, filtered, {predicted, last_local_ * last_motion_, last_local_}, options, window,
                        config_.correlative_min_score, large_motion, &searched, &sparse);
  // The scan's normals, computed once for the checks below that need them.
  std::optional<Localizability> localizability;
  const auto scan_localizability = [&]() -> const Localizability& {
    if (!localizability) localizability = ScanLocalizability(filtered, config_.localizability_radius, kMinNormals);
    return *localizability;
  };
  if (searched) ++stats_.correlative_searches;
  if (searched && config_.recovery_weak_axis_weight > 0.0) {
    bool held = false;
    result = HoldWeakAxisToPrior(submap.grids().front(), filtered, result, predicted, scan_localizability(),
                                 config_.recovery_weak_axis_weight, config_.resolution, &held);
    if (held) ++stats_.recoveries_held_along_weak_axis;
  }
  *score = result.score;
  // No hypothesis explains the scan (garbled or stale data, a view into
  // unmapped space): trust the odometry rather than a meaningless match.
  if (result.score < config_.match_min_accept_score) {
    ++stats_.rejected_matches;
    *used_odometry = true;
    tracking_jump_ = std::numeric_limits<double>::infinity();
    return predicted;
  }
  // A bare corridor: the walls say where the robot is across it and how it
  // is turned, not how far along it; the grid's cell texture gives the
  // matcher false minima along it. Take that component from the prediction.
  *weak_axis = config_.degenerate_weak_share > 0.0 ? DegenerateAxis(scan_localizability(), config_.degenerate_weak_share)
                                                    : Eigen::Vector2d::Zero();
  const Rigid2 pose = KeepPriorAlong(result.pose, predicted, *weak_axis);
  if (weak_axis->squaredNorm() > 0.0) ++stats_.degenerate_matches;
  tracking_jump_ = std::max(tracking_jump_, (pose.translation() - predicted.translation()).norm());
  return pose;
}

MatchResult HoldWeakAxisToPrior(const ProbabilityGrid& grid, const PointCloud& points, const MatchResult& matched,
                                const Rigid2& prior, const Localizability& l, double weight, double min_move,
                                bool* held) {
  if (held != nullptr) *held = false;
  if (!(weight > 0.0)) return matched;
  if (l.normals < kMinNormals) return matched;  // clutter: no axis to speak of
  const Rigid2 along = KeepPriorAlong(matched.pose, prior, l.weak_axis);
  const double moved2 = (matched.pose.translation() - along.translation()).squaredNorm();
  if (!(moved2 > min_move * min_move)) return matched;  // the refinement's, not a seed's
  const double score = ScorePose(grid, points, along);
  if (score < matched.score * std::exp(-weight * moved2)) return matched;
  if (held != nullptr) *held = true;
  return {along, score};
}

MatchOptions ScanMatchOptions(const SlamConfig& config, const Rigid2& prior) {
  MatchOptions o;
  o.max_iterations = config.matcher_iterations;
  o.translation_weight = config.matcher_translation_weight;
  o.rotation_weight = config.matcher_rotation_weight;
  o.prior = prior;
  return o;
}

SearchWindow RecoveryWindow(const SlamConfig& config) {
  SearchWindow w;
  w.linear = config.correlative_linear_window;
  w.angular = config.correlative_angular_window_deg * kDegree;
  w.angular_step = config.correlative_angular_step_deg * kDegree;
  w.translation_cost_weight = config.correlative_translation_cost_weight;
  w.rotation_cost_weight = config.correlative_rotation_cost_weight;
  return w;
}

bool IsLargeMotion(const SlamConfig& config, const Rigid2& motion) {
  return motion.translation().norm() > config.correlative_large_motion ||
         std::abs(motion.theta) > config.correlative_large_rotation_deg * kDegree;
}

bool LocalSlam::MotionFilterPasses(double stamp, const Rigid2& local) const {
  if (!have_node_) return true;
  const Rigid2 d = Between(last_node_local_, local);
  return d.translation().norm() >= config_.node_min_distance ||
         std::abs(d.theta) >= config_.node_min_angle_deg * kDegree || stamp - last_node_stamp_ >= config_.node_max_time;
}

void LocalSlam::FinishActive(InsertionResult* result) {
  for (ActiveSubmap& a : active_) {
    a.submap->Finish();
    result->finished.emplace_back(a.id, std::move(a.submap));
  }
  active_.clear();
}

void LocalSlam::Insert(std::shared_ptr<NodeData> node, InsertionResult* result) {
  // Submaps: start a new one every scans_per_submap insertions; each node
  // goes into the (at most two) active submaps.
  if (active_.empty() || active_.back().submap->num_insertions() >= config_.scans_per_submap) {
    active_.push_back({next_submap_id_++,
                       std::make_shared<Submap>(node->local_from_base, resolutions_,
                                                static_cast<float>(config_.hit_probability),
                                                static_cast<float>(config_.miss_probability))});
    ++stats_.submaps;
  }
  const Rigid2 local_from_laser = node->local_from_base * node->base_from_laser;
  RangeData range_data;
  range_data.origin = local_from_laser.translation();
  range_data.returns.reserve(node->returns.size());
  for (const Eigen::Vector2d& p : node->returns) range_data.returns.push_back(local_from_laser * p);

  for (ActiveSubmap& a : active_) {
    a.submap->Insert(range_data);
    result->submaps.push_back({a.id, a.submap->local_from_submap()});
  }
  if (active_.front().submap->num_insertions() >= 2 * config_.scans_per_submap) {
    active_.front().submap->Finish();
    result->finished.emplace_back(active_.front().id, std::move(active_.front().submap));
    active_.pop_front();
  }
  have_node_ = true;
  last_node_stamp_ = node->stamp;
  last_node_local_ = node->local_from_base;
  ++stats_.nodes;
  result->node = std::move(node);
}

}  // namespace classmate::slam
