#include "scan_world.h"

#include <cmath>
#include <limits>

namespace classmate::net::testing {

LaserScan CastScan(const Rigid2& world_from_laser, const std::vector<Disc>& discs, int beams,
                   std::mt19937* rng, const std::vector<FalseReturn>& false_returns) {
  LaserScan scan;
  scan.angle_min = static_cast<float>(-M_PI);
  scan.angle_increment = static_cast<float>(2 * M_PI / beams);
  scan.angle_max = scan.angle_min + static_cast<float>(beams - 1) * scan.angle_increment;
  scan.range_min = 0.15f;
  scan.range_max = 12.0f;
  const Eigen::Vector2d origin = world_from_laser.translation();
  for (int i = 0; i < beams; ++i) {
    const double a = world_from_laser.theta + scan.AngleOf(static_cast<std::size_t>(i));
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = std::numeric_limits<double>::infinity();
    double keep = 1.0;
    for (const Disc& disc : discs) {
      const Eigen::Vector2d oc = disc.center - origin;
      const double along = oc.dot(d);
      const double miss2 = oc.squaredNorm() - along * along;
      if (along <= 0.0 || miss2 > disc.radius * disc.radius) continue;
      const double t = along - std::sqrt(disc.radius * disc.radius - miss2);
      if (t > 0.0 && t < best) {
        best = t;
        keep = disc.return_probability;
      }
    }
    // A dark surface: the pulse comes back with probability `keep`.
    if (keep < 1.0 && static_cast<double>((*rng)() % 1000) >= keep * 1000.0) best = LaserScan::kNoReturn;
    scan.ranges.push_back(best < 12.0 ? static_cast<float>(best) : LaserScan::kNoReturn);
  }
  for (const FalseReturn& f : false_returns) scan.ranges[static_cast<std::size_t>(f.beam)] = f.range;
  return scan;
}

BaseDescription SimulatedBase() {
  BaseDescription base;
  base.footprint = DiscFootprint(0.2);
  base.max_linear_speed = 0.6;
  base.max_angular_speed = 2.0;
  base.max_linear_decel = 5.0;
  base.command_latency = 0.05;
  return base;
}

SafetyConfig SimulatedBaseSafety(SafetyConfig policy) { return SafetyConfigFor(SimulatedBase(), policy); }

DriveResult DriveStraight(SafetyLayer* safety, double speed, double seconds, int beams,
                          const std::function<std::vector<Disc>(double t)>& world,
                          const std::function<std::vector<FalseReturn>(int scan)>& false_returns,
                          unsigned seed) {
  constexpr double kDt = 0.01;
  std::mt19937 rng(seed);
  DriveResult result;
  std::uint64_t seq = 0;
  double x = 0.0, still_since = -1.0;
  for (int step = 0; step * kDt < seconds; ++step) {
    const double t = step * kDt;
    const std::vector<Disc> discs = world(t);
    if (step % 10 == 0) {
      const int scan = step / 10;
      safety->OnScan(t, CastScan(Rigid2(x, 0.0, 0.0), discs, beams, &rng,
                                 false_returns ? false_returns(scan) : std::vector<FalseReturn>{}),
                     Rigid2());
    }
    if (step % 5 == 0) safety->OnCommand(t, ++seq, speed, 0.0, 0.15);
    const Twist out = safety->Update(t, kDt);
    x += out.linear * kDt;
    result.distance = x;
    result.final_speed = out.linear;
    result.protective = result.protective || safety->stop_cause() == StopCause::kProtective;
    for (const Disc& disc : discs) {
      result.min_clearance = std::min(result.min_clearance, (disc.center - Eigen::Vector2d(x, 0.0)).norm() - 0.2 - disc.radius);
    }
    if (out.linear == 0.0 && result.protective) {
      if (still_since < 0.0) still_since = t;
      if (t - still_since > 1.0) break;
    } else {
      still_since = -1.0;
    }
  }
  return result;
}

}  // namespace classmate::net::testing
