#pragma once
// Identities and velocities for obstacles across frames: one constant-
// velocity Kalman filter per track (state x, y, vx, vy in the map), greedy
// association of detections to predicted tracks by Mahalanobis distance
// within a gate plus a footprint-size term, cheapest first, in Deep SORT's
// matching cascade: confirmed tracks before new ones (a child's track is
// not lost to a track born from noise beside it), then the most recently
// seen first. A body seen in pieces (a child half hidden by a post or a
// chair leg) is one track: a piece left over beside a track's matched
// detection joins it when together they stay body-sized, and leftover
// pieces of one new body start one track. A track is confirmed after
// `confirm_hits` updates and leaves the output after `max_unseen` seconds
// without one; a confirmed one is then kept aside for `reacquire_seconds`
// and taken back, with its identity, by a new body where it could have
// walked to meanwhile (a child that reappears from behind another). Its
// class is the detector's vote summed over the track's life (scores), so
// one bad frame does not turn a child into a chair; its box is the last
// one seen. Static obstacles (furniture) are tracked too: their velocity
// stays near 0. What the static map holds is left out before tracking
// (PerceptionPipeline, mapped_structure.h).

#include <vector>

#include "engine/perception/obstacle.h"

namespace classmate::perception {

struct TrackerConfig {
  double process_noise = 2.0;  ///< m/s^2, white acceleration (a child starts and stops)
  /// m, a box centre's error: a child's box moves as more or less of it is
  /// in view, and its laser cluster is the near side of its body
  double measurement_noise = 0.15;
  double gate = 3.0;  ///< Mahalanobis distance (sigmas)
  /// m: a footprint size difference of this much costs as much as one sigma
  /// of distance when detections are paired with tracks
  double size_noise = 0.15;
  double max_gate = 1.0;  ///< m, never associate further
  int confirm_hits = 2;
  double max_unseen = 1.0;  ///< s
  double max_speed = 3.0;   ///< m/s, velocities are clamped to this
  /// m: a detection left over this close to a track's matched one is
  /// another piece of the same body, if together they stay within
  /// `max_body` (m: a child's footprint, 0.3..0.5 m, with margin)
  double absorb_radius = 0.35;
  double max_body = 0.6;
  /// s a lost confirmed track can be taken back; a new body takes it when
  /// it lies within reacquire_radius + reacquire_speed x (time since the
  /// track was last seen) of its predicted position when it was dropped
  /// (m, m/s: a child walks on slowly behind what hides it, or stands)
  double reacquire_seconds = 3.0;
  double reacquire_radius = 0.3;
  double reacquire_speed = 0.5;
};

struct Track {
  int id = -1;
  Obstacle obstacle;  ///< the last detection, moved to the filtered position; velocity filled
  Eigen::Vector4d state = Eigen::Vector4d::Zero();  ///< x, y, vx, vy
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
  double first_seen = 0.0, last_seen = 0.0;
  int hits = 0;
  std::vector<float> class_votes;  ///< summed detector scores per class
};

class Tracker {
 public:
  explicit Tracker(TrackerConfig config = {}) : config_(config) {}

  /// Predicts every track to `stamp`, associates `detections` and updates.
  /// Returns the confirmed tracks' obstacles (with track_id, velocity, and
  /// the voted class).
  std::vector<Obstacle> Update(double stamp, const std::vector<Obstacle>& detections);
  const std::vector<Track>& tracks() const { return tracks_; }
  void Clear() {
    tracks_.clear();
    lost_.clear();
  }

 private:
  void Predict(Track& t, double dt) const;
  void Correct(Track& t, const Obstacle& d, double stamp) const;
  /// The detection index per track (-1: none).
  std::vector<int> Associate(const std::vector<Obstacle>& detections) const;
  /// A new track for `body`, or a lost one taken back.
  void StartTrack(const Obstacle& body, double stamp);
  TrackerConfig config_;
  std::vector<Track> tracks_;
  std::vector<Track> lost_;  ///< confirmed, unseen longer than max_unseen
  double last_stamp_ = -1.0;
  int next_id_ = 0;
};

}  // namespace classmate::perception
