#include "net/corridor_returns.h"

#include <cmath>

namespace classmate::net {
namespace {

bool WellFormed(const LaserScan& scan) {
  const std::size_t n = scan.ranges.size();
  if (n == 0 || n > 100000) return false;
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment)) return false;
  if (n > 1 && scan.angle_increment == 0.0f) return false;
  // A span above a full turn (plus half a beam of rounding) is not one scan.
  const double span = std::abs(static_cast<double>(scan.angle_increment)) * static_cast<double>(n - 1);
  if (span > 2.0 * M_PI + 0.5 * std::abs(scan.angle_increment)) return false;
  // A NaN or infinite range_max would make every reading invalid: a blind
  // scan must not clear the path.
  return std::isfinite(scan.range_min) && std::isfinite(scan.range_max) && scan.range_min >= 0.0f &&
         scan.range_max > scan.range_min;
}

// Even-odd rule: is p inside the polygon?
bool Inside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

CorridorReturns::CorridorReturns(const SafetyConfig& config, double half_width, double reach)
    : config_(config), half_width_(half_width), reach_(reach) {}

bool CorridorReturns::SeenBefore(const Past& now, const Eigen::Vector2d& p) const {
  if (past_.size() + 1 < static_cast<std::size_t>(config_.confirm_scans)) return false;
  const Rigid2 base_from_odom = now.odom_from_base.inverse();
  for (std::size_t k = 0; k + 1 < static_cast<std::size_t>(config_.confirm_scans); ++k) {
    const Past& past = past_[k];
    // The commanded motion misses what the base, lagging, did differently:
    // about the lag times the change of speed since.
    const double lag = config_.motion_lag * (std::abs(now.linear - past.linear) +
                                             std::abs(now.angular - past.angular) * p.norm());
    const double gap = config_.persistence_gap +
                       config_.max_thin_obstacle_speed * std::max(0.0, now.stamp - past.stamp) + lag;
    const Rigid2 now_from_then = base_from_odom * past.odom_from_base;
    bool seen = false;
    for (const auto& q : past.points) {
      if ((now_from_then * q - p).squaredNorm() <= gap * gap) {
        seen = true;
        break;
      }
    }
    if (!seen) return false;
  }
  return true;
}

bool CorridorReturns::Add(double now, const LaserScan& scan, const Rigid2& base_from_laser,
                          const Rigid2& odom_from_base, double linear, double angular) {
  if (!WellFormed(scan)) return false;
  const std::size_t n = scan.ranges.size();
  std::vector<Eigen::Vector2d> points(n);
  std::vector<bool> valid(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!scan.IsValid(i)) continue;
    const double a = scan.AngleOf(i);
    const double r = scan.ranges[i];
    points[i] = base_from_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    valid[i] = true;
  }
  // A full turn: the last beam is the first one's neighbour.
  const bool wraps = n > 2 && std::abs(scan.angle_increment) * static_cast<double>(n) >=
                                  2.0 * M_PI - 0.5 * std::abs(scan.angle_increment);
  auto near_neighbour = [&](std::size_t i) {
    const double gap2 = config_.neighbour_gap * config_.neighbour_gap;
    const bool has_prev = i > 0 || wraps, has_next = i + 1 < n || wraps;
    const std::size_t prev = i > 0 ? i - 1 : n - 1, next = i + 1 < n ? i + 1 : 0;
    return (has_prev && valid[prev] && (points[prev] - points[i]).squaredNorm() <= gap2) ||
           (has_next && valid[next] && (points[next] - points[i]).squaredNorm() <= gap2);
  };

  // The widened corridor keeps what a later scan may need to confirm a
  // return that moved (the robot turning, a thin object moving).
  constexpr double kWiden = 0.3;  // m
  Past current{now, odom_from_base, linear, angular, {}};
  confirmed_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i]) continue;
    const Eigen::Vector2d& p = points[i];
    if (std::abs(p.x()) > reach_ + kWiden || std::abs(p.y()) > half_width_ + kWiden) continue;
    // Inside the footprint is the robot itself (or a reading no obstacle
    // can give): it never counts.
    if (Inside(config_.footprint, p)) {
      ++ignored_;
      continue;
    }
    current.points.push_back(p);
    if (std::abs(p.x()) > reach_ || std::abs(p.y()) > half_width_) continue;
    if (config_.confirm_scans <= 1 || near_neighbour(i) || SeenBefore(current, p)) {
      confirmed_.push_back(p);
    } else {
      ++ignored_;
    }
  }
  if (config_.confirm_scans > 1) {
    past_.push_front(std::move(current));
    while (past_.size() + 1 > static_cast<std::size_t>(config_.confirm_scans)) past_.pop_back();
  }
  return true;
}

}  // namespace classmate::net
