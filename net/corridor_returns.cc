#include "net/corridor_returns.h"

#include <algorithm>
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

double CorridorReturns::Gate(const Past& now, const Past& then, const Eigen::Vector2d& p) const {
  // The commanded motion misses what the base, lagging, did differently:
  // about the lag times the change of speed since.
  const double lag = config_.motion_lag * (std::abs(now.linear - then.linear) +
                                           std::abs(now.angular - then.angular) * p.norm());
  return config_.persistence_gap + config_.max_thin_obstacle_speed * std::max(0.0, now.stamp - then.stamp) + lag;
}

bool CorridorReturns::Near(const Past& now, const Past& then, const Eigen::Vector2d& p, bool confirmed_only) const {
  const double gap = Gate(now, then, p);
  const Rigid2 now_from_then = now.odom_from_base.inverse() * then.odom_from_base;
  for (std::size_t j = 0; j < then.points.size(); ++j) {
    if (confirmed_only && !then.confirmed[j]) continue;
    if ((now_from_then * then.points[j] - p).squaredNorm() <= gap * gap) return true;
  }
  return false;
}

bool CorridorReturns::SeenBefore(const Past& now, const Eigen::Vector2d& p) const {
  if (past_.size() + 1 < static_cast<std::size_t>(config_.confirm_scans)) return false;
  for (std::size_t k = 0; k + 1 < static_cast<std::size_t>(config_.confirm_scans); ++k) {
    if (!Near(now, past_[k], p, false)) return false;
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
  // Two beams on one surface lie about a beam spacing apart (more at a
  // slant): a spurious return next to a real one a hand's width away does
  // not borrow its neighbour's standing.
  const double spacing = std::abs(static_cast<double>(scan.angle_increment));
  auto near_neighbour = [&](std::size_t i) {
    const double gap = std::max(config_.neighbour_gap, 3.0 * spacing * static_cast<double>(scan.ranges[i]));
    const double gap2 = gap * gap;
    const bool has_prev = i > 0 || wraps, has_next = i + 1 < n || wraps;
    const std::size_t prev = i > 0 ? i - 1 : n - 1, next = i + 1 < n ? i + 1 : 0;
    return (has_prev && valid[prev] && (points[prev] - points[i]).squaredNorm() <= gap2) ||
           (has_next && valid[next] && (points[next] - points[i]).squaredNorm() <= gap2);
  };

  // Returns are judged in a widened corridor, so that what the robot
  // meets by turning, and a thin object moving in, are known already.
  constexpr double kWiden = 0.3;  // m
  // What counted in a scan not long before vouches for returns next to it.
  constexpr double kRecent = 0.25;  // s
  const bool recent = !past_.empty() && now - past_.front().stamp <= kRecent;
  Past current{now, odom_from_base, linear, angular, {}, {}};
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
    // Counts: an object of two beams; or a return next to one that counted
    // in the scan before (the surface it belongs to goes on); or one seen in
    // each of the scans before.
    const bool counts = config_.confirm_scans <= 1 || near_neighbour(i) ||
                        (recent && Near(current, past_.front(), p, true)) || SeenBefore(current, p);
    current.points.push_back(p);
    current.confirmed.push_back(counts);
    if (std::abs(p.x()) > reach_ || std::abs(p.y()) > half_width_) continue;
    if (counts) {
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
