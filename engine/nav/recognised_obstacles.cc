#include "engine/nav/recognised_obstacles.h"

#include <cmath>

namespace classmate::nav {

std::vector<TrackedObstacle> MergeRecognition(const std::vector<TrackedObstacle>& laser_tracks,
                                              const std::vector<RecognisedObstacle>& recognised,
                                              double now, const RecognitionMergeConfig& config) {
  std::vector<TrackedObstacle> out = laser_tracks;
  std::vector<const RecognisedObstacle*> fresh;
  for (const RecognisedObstacle& r : recognised) {
    if (std::abs(now - r.stamp) <= config.max_age) fresh.push_back(&r);
  }
  if (fresh.empty()) return out;
  std::vector<bool> matched(fresh.size(), false);
  for (TrackedObstacle& o : out) {
    // The nearest recognition whose disc touches the track's (within `gap`).
    int best = -1;
    double best_gap = config.gap;
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      const RecognisedObstacle& r = *fresh[i];
      const Eigen::Vector2d at = r.position + (now - r.stamp) * r.velocity;
      const double g = (at - o.position).norm() - o.radius - r.radius;
      if (g <= best_gap) {
        best_gap = g;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) continue;
    matched[static_cast<std::size_t>(best)] = true;
    // A person anywhere in the cluster makes it a person: a child leaning on
    // a chair is recognised as both.
    if (fresh[static_cast<std::size_t>(best)]->person) {
      o.recognition = Recognition::kPerson;
    } else if (o.recognition == Recognition::kUnknown) {
      o.recognition = Recognition::kObject;
    }
  }
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    const RecognisedObstacle& r = *fresh[i];
    if (matched[i] || !r.person) continue;
    TrackedObstacle o;
    o.id = kRecognisedIdBase - static_cast<int>(i);
    o.position = r.position + (now - r.stamp) * r.velocity;
    o.velocity = r.velocity;
    o.radius = r.radius;
    o.dynamic = r.velocity.norm() > 0.2;
    o.recognition = Recognition::kPerson;
    out.push_back(o);
  }
  return out;
}

}  // namespace classmate::nav
