#include "engine/perception/tracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>

namespace classmate::perception {
namespace {

// Whether `a` and `b` together fit in a body `max_body` wide.
bool BodySized(const Obstacle& a, const Obstacle& b, double max_body) {
  const Eigen::Vector2d lo = a.min.head<2>().cwiseMin(b.min.head<2>());
  const Eigen::Vector2d hi = a.max.head<2>().cwiseMax(b.max.head<2>());
  return (hi - lo).maxCoeff() <= max_body;
}

// `piece` joins `body`: the box grows, the best recognition labels it.
void Join(Obstacle* body, const Obstacle& piece) {
  body->min = body->min.cwiseMin(piece.min);
  body->max = body->max.cwiseMax(piece.max);
  body->sources |= piece.sources;
  body->points += piece.points;
  if (piece.cls >= 0 && piece.confidence > body->confidence) {
    body->cls = piece.cls;
    body->confidence = piece.confidence;
    body->has_image_box = piece.has_image_box;
    body->image_box = piece.image_box;
  }
}

void Vote(Track* t, const Obstacle& d) {
  if (d.cls < 0) return;
  const auto c = static_cast<std::size_t>(d.cls);
  if (t->class_votes.size() <= c) t->class_votes.resize(c + 1, 0.0f);
  t->class_votes[c] += d.confidence;
}

}  // namespace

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

void Tracker::Correct(Track& t, const Obstacle& d, double stamp) const {
  const double r2 = config_.measurement_noise * config_.measurement_noise;
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Eigen::Matrix2d S = H * t.covariance * H.transpose() + r2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> K = t.covariance * H.transpose() * S.inverse();
  t.state += K * (d.centre2d() - H * t.state);
  t.covariance = (Eigen::Matrix4d::Identity() - K * H) * t.covariance;
  const double speed = t.state.tail<2>().norm();
  if (speed > config_.max_speed) t.state.tail<2>() *= config_.max_speed / speed;
  t.obstacle = d;
  t.last_seen = stamp;
  ++t.hits;
  Vote(&t, d);
}

std::vector<int> Tracker::Associate(const std::vector<Obstacle>& detections) const {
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
  // The cascade: confirmed tracks first, then the ones seen most recently
  // (a track that coasted, with its grown covariance, does not take the
  // detection of one seen a step ago), then the cheapest pair.
  std::stable_sort(pairs.begin(), pairs.end(), [&](const Pair& a, const Pair& b) {
    const Track &ta = tracks_[a.track], &tb = tracks_[b.track];
    const bool ca = ta.hits >= config_.confirm_hits, cb = tb.hits >= config_.confirm_hits;
    if (ca != cb) return ca;
    if (ta.last_seen != tb.last_seen) return ta.last_seen > tb.last_seen;
    return a.d < b.d;
  });
  std::vector<int> assigned(tracks_.size(), -1);
  std::vector<bool> det_used(detections.size(), false);
  for (const Pair& p : pairs) {
    if (assigned[p.track] >= 0 || det_used[p.detection]) continue;
    assigned[p.track] = static_cast<int>(p.detection);
    det_used[p.detection] = true;
  }
  return assigned;
}

void Tracker::StartTrack(const Obstacle& body, double stamp) {
  const double r2 = config_.measurement_noise * config_.measurement_noise;
  // A track lost behind something, where this body could have walked to
  // since it was last seen: the same one, back.
  std::size_t revive = lost_.size();
  double revive_d = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < lost_.size(); ++l) {
    const double d = (lost_[l].state.head<2>() - body.centre2d()).norm();
    const double reach =
        config_.reacquire_radius + config_.reacquire_speed * (stamp - lost_[l].last_seen);
    if (d <= reach && d < revive_d) {
      revive = l;
      revive_d = d;
    }
  }
  Track t;
  if (revive < lost_.size()) {
    t = std::move(lost_[revive]);
    lost_.erase(lost_.begin() + static_cast<std::ptrdiff_t>(revive));
  } else {
    t.id = next_id_++;
    t.first_seen = stamp;
  }
  t.obstacle = body;
  t.state << body.centre2d(), 0.0, 0.0;
  t.covariance =
      Eigen::Vector4d(r2, r2, 1.0, 1.0).asDiagonal();  // a new track may move at ~1 m/s
  t.last_seen = stamp;
  ++t.hits;
  Vote(&t, body);
  tracks_.push_back(std::move(t));
}

std::vector<Obstacle> Tracker::Update(double stamp, const std::vector<Obstacle>& detections) {
  const double dt = last_stamp_ < 0.0 ? 0.0 : stamp - last_stamp_;
  last_stamp_ = stamp;
  for (Track& t : tracks_) Predict(t, dt);

  const std::vector<int> assigned = Associate(detections);
  std::vector<bool> det_used(detections.size(), false);
  std::vector<Obstacle> measured(tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (assigned[i] < 0) continue;
    measured[i] = detections[static_cast<std::size_t>(assigned[i])];
    det_used[static_cast<std::size_t>(assigned[i])] = true;
  }
  // One body, several pieces: a child half hidden by a post is two laser
  // clusters, and the piece left over would start a track of its own that
  // takes the child's identity when the other piece is lost. A piece within
  // `absorb_radius` of a track's matched detection, whose union with it
  // stays body-sized, is part of it.
  for (std::size_t j = 0; j < detections.size(); ++j) {
    if (det_used[j]) continue;
    const Obstacle& d = detections[j];
    int best = -1;
    double best_d = config_.absorb_radius;
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      if (assigned[i] < 0) continue;
      const double gap = (d.centre2d() - measured[i].centre2d()).norm();
      if (gap > best_d || !BodySized(measured[i], d, config_.max_body)) continue;
      best = static_cast<int>(i);
      best_d = gap;
    }
    if (best < 0) continue;
    Join(&measured[static_cast<std::size_t>(best)], d);
    det_used[j] = true;
  }
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (assigned[i] >= 0) Correct(tracks_[i], measured[i], stamp);
  }
  // What is left starts tracks; the pieces of one new body start one.
  for (std::size_t j = 0; j < detections.size(); ++j) {
    if (det_used[j]) continue;
    det_used[j] = true;
    Obstacle body = detections[j];
    for (std::size_t k = j + 1; k < detections.size(); ++k) {
      if (det_used[k] ||
          (detections[k].centre2d() - detections[j].centre2d()).norm() > config_.absorb_radius ||
          !BodySized(body, detections[k], config_.max_body))
        continue;
      Join(&body, detections[k]);
      det_used[k] = true;
    }
    StartTrack(body, stamp);
  }
  // Unseen too long: out of the output; confirmed ones wait in `lost_` to
  // be taken back.
  for (Track& t : tracks_) {
    if (stamp - t.last_seen > config_.max_unseen && t.hits >= config_.confirm_hits)
      lost_.push_back(std::move(t));
  }
  tracks_.erase(
      std::remove_if(tracks_.begin(), tracks_.end(),
                     [&](const Track& t) { return stamp - t.last_seen > config_.max_unseen; }),
      tracks_.end());
  lost_.erase(std::remove_if(lost_.begin(), lost_.end(),
                             [&](const Track& t) {
                               return stamp - t.last_seen > config_.reacquire_seconds;
                             }),
              lost_.end());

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
