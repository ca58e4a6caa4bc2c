#pragma once
// A generated log for the loop-closure tests: a ring corridor with alcoves
// and pillars (so that places differ), a robot driving round it on the
// corridor's centre line, a 360-beam laser ray-cast against the walls, and
// odometry that follows the truth except where the test makes it drift.
// Noise-free and deterministic.

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::slam::testing {

struct Segment {
  Eigen::Vector2d a, b;
};

/// The walls: a 24 m x 16 m ring corridor, 2.4 m wide, with alcoves and
/// pillars at irregular places along it.
inline std::vector<Segment> RingCorridor() {
  std::vector<Segment> w;
  auto box = [&w](double x0, double y0, double x1, double y1) {
    w.push_back({{x0, y0}, {x1, y0}});
    w.push_back({{x1, y0}, {x1, y1}});
    w.push_back({{x1, y1}, {x0, y1}});
    w.push_back({{x0, y1}, {x0, y0}});
  };
  // Outer wall with alcoves (notches outward) at irregular places.
  const std::vector<Eigen::Vector2d> outer = {
      {0, 0},    {5, 0},    {5, -1.5}, {6.5, -1.5}, {6.5, 0},  {15, 0},   {15, -1}, {17.5, -1}, {17.5, 0},
      {24, 0},   {24, 6},   {25.2, 6}, {25.2, 7.5}, {24, 7.5}, {24, 16},  {13, 16}, {13, 17.8}, {11.8, 17.8},
      {11.8, 16}, {3, 16},  {3, 17},   {1.5, 17},   {1.5, 16}, {0, 16},   {0, 10},  {-1.3, 10}, {-1.3, 8},
      {0, 8}};
  for (std::size_t i = 0; i < outer.size(); ++i) w.push_back({outer[i], outer[(i + 1) % outer.size()]});
  box(2.4, 2.4, 21.6, 13.6);  // the inner block
  // Pillars and crates in the corridor, none alike in where they stand.
  box(9.0, 0.3, 9.5, 0.8);
  box(23.3, 3.0, 23.8, 3.4);
  box(19.0, 15.2, 19.6, 15.8);
  box(0.5, 12.5, 0.9, 13.5);
  box(8.0, 2.4, 8.6, 2.0);
  box(16.0, 13.6, 17.2, 14.0);
  return w;
}

/// The robot's path: the corridor's centre line (a rectangle 1.2 m inside
/// the outer wall) with corners rounded at 0.8 m, by arc length.
class RingPath {
 public:
  RingPath() {
    const double x0 = 1.2, y0 = 1.2, x1 = 22.8, y1 = 14.8, r = 0.8;
    straight_x_ = (x1 - x0) - 2 * r;
    straight_y_ = (y1 - y0) - 2 * r;
    corner_ = 0.5 * M_PI * r;
    r_ = r;
    x0_ = x0;
    y0_ = y0;
    length_ = 2 * straight_x_ + 2 * straight_y_ + 4 * corner_;
  }
  double length() const { return length_; }

  /// map_from_base at arc length s (any s: it wraps), driving counter-clockwise.
  Rigid2 At(double s) const {
    s = std::fmod(s, length_);
    if (s < 0) s += length_;
    // Legs: +x along y0, +y along x1, -x along y1, -y along x0; a corner after each.
    Eigen::Vector2d start(x0_ + r_, y0_);
    double heading = 0.0;
    const double legs[4] = {straight_x_, straight_y_, straight_x_, straight_y_};
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
      if (s < legs[leg]) return {start.x() + dir.x() * s, start.y() + dir.y() * s, heading};
      s -= legs[leg];
      const Eigen::Vector2d corner_start = start + dir * legs[leg];
      const Eigen::Vector2d left(-dir.y(), dir.x());
      const Eigen::Vector2d centre = corner_start + left * r_;
      if (s < corner_) {
        const double a = s / r_;
        const Eigen::Vector2d p = centre - left * (r_ * std::cos(a)) + dir * (r_ * std::sin(a));
        return {p.x(), p.y(), NormalizeAngle(heading + a)};
      }
      s -= corner_;
      heading = NormalizeAngle(heading + 0.5 * M_PI);
      start = centre + dir * r_;
    }
    return At(0.0);
  }

 private:
  double straight_x_, straight_y_, corner_, r_, x0_, y0_, length_;
};

/// 360 beams, 0.1-12 m, ray-cast against the walls from map_from_laser.
inline LaserScan CastScan(const std::vector<Segment>& walls, const Rigid2& map_from_laser, double stamp) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = static_cast<float>(-M_PI);
  scan.angle_increment = static_cast<float>(2 * M_PI / 360);
  scan.angle_max = scan.angle_min + 359 * scan.angle_increment;
  scan.range_min = 0.1f;
  scan.range_max = 12.0f;
  scan.ranges.assign(360, LaserScan::kNoReturn);
  const Eigen::Vector2d o = map_from_laser.translation();
  for (int i = 0; i < 360; ++i) {
    const double a = map_from_laser.theta + scan.AngleOf(static_cast<std::size_t>(i));
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = scan.range_max;
    for (const Segment& w : walls) {
      // o + t d = a + u (b - a), t > 0, 0 <= u <= 1.
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d f = w.a - o;
      const double t = (f.x() * (-e.y()) - f.y() * (-e.x())) / den;
      const double u = (d.x() * f.y() - d.y() * f.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    if (best < scan.range_max) scan.ranges[static_cast<std::size_t>(i)] = static_cast<float>(best);
  }
  return scan;
}

/// One drive: `laps` times round the ring at 0.5 m/s, odometry at 50 Hz and
/// scans at 10 Hz. Where `dark(s)` holds (s: metres driven) no scan comes and
/// odometry's heading drifts by `drift_deg_per_m` per metre (as
/// scripts/perturb_carmen.py does to a real log); elsewhere odometry follows
/// the truth increment by increment (the drift stays in the odom frame).
struct Drive {
  std::vector<OdometryReading> odometry;
  std::vector<LaserScan> scans;
  std::vector<Rigid2> truth;  ///< map_from_base at each scan
};

inline Drive DriveRing(double laps, const std::function<bool(double)>& dark, double drift_deg_per_m) {
  const RingPath path;
  const std::vector<Segment> walls = RingCorridor();
  const double speed = 0.5, dt = 0.02;
  Drive d;
  Rigid2 odom;
  Rigid2 previous = path.At(0.0);
  const int steps = static_cast<int>(laps * path.length() / speed / dt);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt, s = speed * t;
    const Rigid2 truth = path.At(s);
    Rigid2 step = Between(previous, truth);
    if (dark(s)) step.theta += drift_deg_per_m * M_PI / 180.0 * step.translation().norm();
    odom = odom * step;
    previous = truth;
    d.odometry.push_back({t, odom, speed, 0.0});
    if (k % 5 == 0 && !dark(s)) {
      d.scans.push_back(CastScan(walls, truth, t));
      d.truth.push_back(truth);
    }
  }
  return d;
}

/// Feeds a drive the way the collator orders it: the odometry up to the
/// first reading after each scan, then the scan.
inline void FeedDrive(const Drive& d, const std::function<void(const OdometryReading&)>& add_odometry,
                      const std::function<void(const LaserScan&)>& add_scan) {
  std::size_t o = 0;
  for (const LaserScan& scan : d.scans) {
    while (o < d.odometry.size() && d.odometry[o].stamp <= scan.stamp) add_odometry(d.odometry[o++]);
    if (o < d.odometry.size()) add_odometry(d.odometry[o]);
    add_scan(scan);
  }
}

}  // namespace classmate::slam::testing
