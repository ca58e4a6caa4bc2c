#pragma once
// Which LiDAR returns in the robot's corridor count for the protective stop.
// A certified safety scanner does not stop for a single reading: an object
// must cover neighbouring beams (its minimum object size) or be seen again in
// the next scans (its "multiple evaluation", e.g. Pilz PSENscan, SICK
// "multiple sampling"), which rejects dust, sparks and the isolated spurious
// returns every LiDAR gives (seed 000's U2 and U4). This class applies both
// rules; the thresholds are SafetyConfig's (net/safety_config.h). A return
// next to one that counted in the scan before counts too (a dark surface,
// which returns one beam in ten, stays an obstacle). A return inside the
// footprint is the robot itself and never counts. Part of SafetyLayer; plain
// C++.

#include <cstdint>
#include <deque>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "net/safety_config.h"

namespace classmate::net {

class CorridorReturns {
 public:
  /// `half_width`: the corridor's half width (footprint + side margin);
  /// `reach`: m along x either way beyond which returns do not matter.
  CorridorReturns(const SafetyConfig& config, double half_width, double reach);

  /// A scan taken at `now`, the robot then at `odom_from_base` in a frame
  /// fixed to the ground (its own motion since the previous scans), driving
  /// with the commanded `linear` (m/s) and `angular` (rad/s). Returns false,
  /// changing nothing, for a malformed scan (no beams, a non-finite or zero
  /// increment, an angular span above a turn, a bad range interval).
  bool Add(double now, const LaserScan& scan, const Rigid2& base_from_laser, const Rigid2& odom_from_base,
           double linear, double angular);

  /// Drops the scans kept for matching (their poses are in another frame).
  void ForgetPast() { past_.clear(); }

  /// The latest scan's returns that count and lie in the corridor (base_link, m).
  const std::vector<Eigen::Vector2d>& confirmed() const { return confirmed_; }
  /// Returns in the corridor that did not count, over all scans.
  std::uint64_t ignored() const { return ignored_; }

 private:
  struct Past {
    double stamp;
    Rigid2 odom_from_base;
    double linear, angular;               // commanded then
    std::vector<Eigen::Vector2d> points;  // its base_link, in the widened corridor
    std::vector<bool> confirmed;          // per point: it counted
  };
  /// How far a return of `then` may lie from p and still be the same thing.
  double Gate(const Past& now, const Past& then, const Eigen::Vector2d& p) const;
  /// A return of `then` (one that counted, if `confirmed_only`) near p, after the motion since.
  bool Near(const Past& now, const Past& then, const Eigen::Vector2d& p, bool confirmed_only) const;
  bool SeenBefore(const Past& now, const Eigen::Vector2d& p) const;

  SafetyConfig config_;
  double half_width_, reach_;
  std::deque<Past> past_;  // newest first, at most confirm_scans - 1
  std::vector<Eigen::Vector2d> confirmed_;
  std::uint64_t ignored_ = 0;
};

}  // namespace classmate::net
