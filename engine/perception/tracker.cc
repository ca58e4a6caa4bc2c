#include "engine/perception/tracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>

namespace classmate::perception {

void Tracker::Predict(Track& t, double dt) const {
  if (dt <= 0.0) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  const double q = config_.process_noise * config_.process_noise;
  // Discrete white-acceleration noise per axis.
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt;
  for (int a = 0; a < 2; ++a) {
    Q(a, a) = 0.25 * dt4 * q;
    Q(a, a + 2) = Q(a + 2, a) = 0.5 * dt3 * q;
    Q(a + 2, a + 2) = dt2 * q;
  }
  t.state = F * t.state;
  t.covariance = F * t.covariance * F.transpose() + Q;
}

std::vector<Obstacle> Tracker::Update(double stamp, const std::vector<Obstacle>& detections) {
  const double dt = last_stamp_ < 0.0 ? 0.0 : stamp - last_stamp_;
  last_stamp_ = stamp;
  for (Track& t : tracks_) Predict(t, dt);

  const double r2 = config_.measurement_noise * config_.measurement_noise;
  const Eigen::Matrix2d R = r2 * Eigen::Matrix2d::Identity();
  // Candidate pairs by Mahalanobis distance, nearest first.
  struct Pair {
    double d;
    std::size_t track, detection;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Eigen::Matrix2d S = tracks_[i].covariance.topLeftCorner<2, 2>() + R;
    const Eigen::Matrix2d S_inv = S.inverse();
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const Eigen::Vector2d y = detections[j].centre2d() - tracks_[i].state.head<2>();
      if (y.norm() > config_.max_gate) continue;
      const double m = std::sqrt(y.dot(S_inv * y));
      if (m > config_.gate) continue;
      // Like with like: a child's track is not taken over by a chair leg
      // beside it (the footprints' sizes differ by more than the noise).
      const double size_t = tracks_[i].obstacle.size().head<2>().maxCoeff();
      const double size_d = detections[j].size().head<2>().maxCoeff();
      pairs.push_back({m + std::abs(size_t - size_d) / config_.size_noise, i, j});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [&](const Pair& a, const Pair& b) {
    const bool ca = tracks_[a.track].hits >= config_.confirm_hits,
               cb = tracks_[b.track].hits >= config_.confirm_hits;
    if (ca != cb) return ca;
    return a.d < b.d;
  });
  std::vector<bool> track_used(tracks_.size(), false), det_used(detections.size(), false);
  for (const Pair& p : pairs) {
    if (track_used[p.track] || det_used[p.detection]) continue;
    track_used[p.track] = det_used[p.detection] = true;
    Track& t = tracks_[p.track];
    const Obstacle& d = detections[p.detection];
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1.0;
    const Eigen::Matrix2d S = H * t.covariance * H.transpose() + R;
    const Eigen::Matrix<double, 4, 2> K = t.covariance * H.transpose() * S.inverse();
    t.state += K * (d.centre2d() - H * t.state);
    t.covariance = (Eigen::Matrix4d::Identity() - K * H) * t.covariance;
    const double speed = t.state.tail<2>().norm();
    if (speed > config_.max_speed) t.state.tail<2>() *= config_.max_speed / speed;
    t.obstacle = d;
    t.last_seen = stamp;
    ++t.hits;
    if (d.cls >= 0) {
      if (t.class_votes.size() <= static_cast<std::size_t>(d.cls))
        t.class_votes.resize(static_cast<std::size_t>(d.cls) + 1, 0.0f);
      t.class_votes[static_cast<std::size_t>(d.cls)] += d.confidence;
    }
  }
  for (std::size_t j = 0; j < detections.size(); ++j) {
    if (det_used[j]) continue;
    Track t;
    t.id = next_id_++;
    t.obstacle = detections[j];
    t.state << detections[j].centre2d(), 0.0, 0.0;
    t.covariance =
        Eigen::Vector4d(r2, r2, 1.0, 1.0).asDiagonal();  // a new track may move at ~1 m/s
    t.first_seen = t.last_seen = stamp;
    t.hits = 1;
    if (detections[j].cls >= 0) {
      t.class_votes.assign(static_cast<std::size_t>(detections[j].cls) + 1, 0.0f);
      t.class_votes[static_cast<std::size_t>(detections[j].cls)] = detections[j].confidence;
    }
    tracks_.push_back(std::move(t));
  }
  tracks_.erase(
      std::remove_if(tracks_.begin(), tracks_.end(),
                     [&](const Track& t) { return stamp - t.last_seen > config_.max_unseen; }),
      tracks_.end());

  std::vector<Obstacle> out;
  for (const Track& t : tracks_) {
    if (t.hits < config_.confirm_hits) continue;
    Obstacle o = t.obstacle;
    const Eigen::Vector2d shift = t.state.head<2>() - o.centre2d();
    o.min.head<2>() += shift;
    o.max.head<2>() += shift;
    o.velocity = t.state.tail<2>();
    o.track_id = t.id;
    if (!t.class_votes.empty()) {
      const auto best = std::max_element(t.class_votes.begin(), t.class_votes.end());
      if (*best > 0.0f) {
        o.cls = static_cast<int>(best - t.class_votes.begin());
        float total = 0.0f;
        for (const float v : t.class_votes) total += v;
        o.confidence =
            o.cls == t.obstacle.cls ? t.obstacle.confidence : *best / std::max(total, 1e-6f);
      }
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace classmate::perception
