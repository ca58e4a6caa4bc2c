#include "engine/nav/obstacle_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace classmate::nav {

bool ObstacleTracker::ExplainedByMap(const Eigen::Vector2d& p) const {
  const MapLimits& limits = map_.limits;
  if (map_.empty()) return false;
  const int r = static_cast<int>(std::ceil(config_.map_tolerance / limits.resolution));
  const Eigen::Array2i c = limits.CellOf(p);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const Eigen::Array2i n(c.x() + dx, c.y() + dy);
      if (map_.at(n) < config_.occupied_threshold) continue;
      if ((limits.CenterOf(n) - p).norm() <= config_.map_tolerance + 0.5 * limits.resolution) return true;
    }
  }
  return false;
}

std::vector<ObstacleTracker::Cluster> ObstacleTracker::Clusters(const Rigid2& map_from_laser,
                                                                const LaserScan& scan) const {
  std::vector<Cluster> clusters;
  std::vector<Eigen::Vector2d> current;
  const auto flush = [&] {
    if (static_cast<int>(current.size()) >= config_.min_cluster_points) {
      Eigen::Vector2d lo = current.front(), hi = current.front(), sum = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : current) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        sum += p;
      }
      const double radius = 0.5 * (hi - lo).norm();
      if (radius <= config_.max_cluster_radius) {
        // The centre lies behind the visible surface: half a radius further along the beam.
        const Eigen::Vector2d mean = sum / static_cast<double>(current.size());
        const Eigen::Vector2d away = (mean - map_from_laser.translation()).normalized();
        clusters.push_back({mean + away * std::max(radius, 0.05) * 0.5, std::max(radius, 0.05)});
      }
    }
    current.clear();
  };
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i) || scan.ranges[i] > config_.max_range) {
      flush();
      continue;
    }
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d p = map_from_laser * Eigen::Vector2d(scan.ranges[i] * std::cos(a), scan.ranges[i] * std::sin(a));
    if (ExplainedByMap(p)) {
      flush();
      continue;
    }
    if (!current.empty() && (p - current.back()).norm() > config_.cluster_gap) flush();
    current.push_back(p);
  }
  flush();
  return clusters;
}

void ObstacleTracker::Update(double stamp, const Rigid2& map_from_laser, const LaserScan& scan) {
  const double dt = last_stamp_ < 0.0 ? 0.0 : std::max(0.0, stamp - last_stamp_);
  last_stamp_ = stamp;
  const std::vector<Cluster> clusters = Clusters(map_from_laser, scan);
  // Nearest pairs first, each track and cluster used once.
  struct Pair {
    double d;
    std::size_t track, cluster;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const Eigen::Vector2d predicted = tracks_[t].PredictedAt(dt);
    const double gate = config_.gate + tracks_[t].velocity.norm() * dt;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const double d = (clusters[c].centre - predicted).norm();
      if (d <= gate) pairs.push_back({d, t, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<bool> track_used(tracks_.size(), false), cluster_used(clusters.size(), false);
  for (const Pair& p : pairs) {
    if (track_used[p.track] || cluster_used[p.cluster]) continue;
    track_used[p.track] = cluster_used[p.cluster] = true;
    TrackedObstacle& t = tracks_[p.track];
    const Eigen::Vector2d predicted = t.PredictedAt(dt);
    const Eigen::Vector2d residual = clusters[p.cluster].centre - predicted;
    t.position = predicted + config_.alpha * residual;
    if (dt > 1e-6) t.velocity += config_.beta * residual / dt;
    if (t.velocity.norm() > config_.max_speed) t.velocity *= config_.max_speed / t.velocity.norm();
    t.radius = 0.7 * t.radius + 0.3 * clusters[p.cluster].radius;
    t.age += dt;
    ++t.hits;
    last_seen_[p.track] = stamp;
    fast_hits_[p.track] = t.velocity.norm() > config_.dynamic_speed ? fast_hits_[p.track] + 1 : 0;
    if (fast_hits_[p.track] >= config_.dynamic_hits) t.dynamic = true;
  }
  // Unmatched tracks coast; old ones go.
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (track_used[t]) continue;
    tracks_[t].position = tracks_[t].PredictedAt(dt);
    tracks_[t].age += dt;
  }
  std::vector<TrackedObstacle> kept;
  std::vector<double> kept_seen;
  std::vector<int> kept_fast;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (stamp - last_seen_[t] > config_.max_unseen) continue;
    kept.push_back(tracks_[t]);
    kept_seen.push_back(last_seen_[t]);
    kept_fast.push_back(fast_hits_[t]);
  }
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (cluster_used[c]) continue;
    TrackedObstacle t;
    t.id = next_id_++;
    t.position = clusters[c].centre;
    t.radius = clusters[c].radius;
    t.hits = 1;
    kept.push_back(t);
    kept_seen.push_back(stamp);
    kept_fast.push_back(0);
  }
  tracks_ = std::move(kept);
  last_seen_ = std::move(kept_seen);
  fast_hits_ = std::move(kept_fast);
}

}  // namespace classmate::nav
