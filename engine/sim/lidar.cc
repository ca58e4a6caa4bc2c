#include "engine/sim/lidar.h"

#include <cmath>
#include <limits>

namespace classmate::sim {

LidarProfile LidarProfile::RplidarA1() { return LidarProfile{}; }

LidarProfile LidarProfile::Vlp16Ring() {
  LidarProfile p;
  p.name = "vlp16_ring";
  p.beams = 1800;
  p.rate_hz = 10.0;
  p.range_min = 0.4;
  p.range_max = 100.0;
  p.range_noise_stddev = 0.015;  // +-3 cm typical accuracy
  p.range_noise_proportional = 0.0;
  return p;
}

bool LidarProfile::ByName(const std::string& name, LidarProfile* out) {
  if (name == "rplidar_a1") {
    *out = RplidarA1();
  } else if (name == "vlp16_ring") {
    *out = Vlp16Ring();
  } else {
    return false;
  }
  return true;
}

Lidar::Lidar(const world::World& world, const LidarProfile& profile, double mount_height,
             const Random& rng)
    : world_(world), profile_(profile), height_(mount_height), caster_(world, mount_height), rng_(rng) {
  const double inc = 2.0 * M_PI / profile_.beams;
  for (int i = 0; i < profile_.beams; ++i) {
    const double a = -M_PI + i * inc;
    dirs_.emplace_back(std::cos(a), std::sin(a));
  }
}

void Lidar::Scan(double stamp, const Rigid2& map_from_laser,
                 const std::vector<MovingDisc>& children, LaserScan* scan, ScanTruth* truth) {
  const auto n = static_cast<std::size_t>(profile_.beams);
  const auto nan = std::numeric_limits<float>::quiet_NaN();
  scan->stamp = stamp;
  scan->angle_increment = static_cast<float>(2.0 * M_PI / profile_.beams);
  scan->angle_min = static_cast<float>(-M_PI);
  scan->angle_max = scan->angle_min + static_cast<float>(n - 1) * scan->angle_increment;
  scan->time_increment = 0.0f;
  scan->scan_time = static_cast<float>(1.0 / profile_.rate_hz);
  scan->range_min = static_cast<float>(profile_.range_min);
  scan->range_max = static_cast<float>(profile_.range_max);
  scan->ranges.resize(n);
  scan->intensities.clear();
  truth->map_from_laser = map_from_laser;
  truth->object_ids.resize(n);
  truth->classes.resize(n);
  truth->true_ranges.resize(n);
  truth->outcomes.resize(n);

  const Eigen::Vector2d origin = map_from_laser.translation();
  const double c = std::cos(map_from_laser.theta), s = std::sin(map_from_laser.theta);
  const LidarProfile& p = profile_;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d(c * dirs_[i].x() - s * dirs_[i].y(), s * dirs_[i].x() + c * dirs_[i].y());
    const PlaneHit hit = caster_.Cast(origin, d, p.range_max, children);
    const bool has_hit = hit.object_id >= 0;
    truth->object_ids[i] = has_hit ? static_cast<std::uint16_t>(hit.object_id) : ScanTruth::kNoObject;
    truth->classes[i] = static_cast<std::uint8_t>(
        has_hit ? world_.objects[static_cast<std::size_t>(hit.object_id)].cls : world::ObjectClass::kNone);
    truth->true_ranges[i] = static_cast<float>(hit.range);

    // Draw every random number for every beam so that the stream does not
    // depend on what was hit (keeps sessions comparable across worlds).
    const double u_fail = rng_.Uniform(), u_short = rng_.Uniform(), u_random = rng_.Uniform();
    const double u_value = rng_.Uniform();
    const double g = rng_.Gaussian();

    double range;
    BeamOutcome outcome;
    const double fail_p = !has_hit ? 0.0
                          : hit.material == world::Material::kGlass ? p.glass_failure_probability
                          : hit.material == world::Material::kDark  ? p.dark_failure_probability
                                                                    : p.opaque_failure_probability;
    if (u_random < p.random_return_probability) {
      // U4: uniform random reading.
      range = p.range_min + u_value * (p.range_max - p.range_min);
      outcome = BeamOutcome::kRandom;
    } else if (has_hit && u_fail < fail_p) {
      // U3: the surface did not send the pulse back.
      range = std::numeric_limits<double>::infinity();
      outcome = BeamOutcome::kFailure;
    } else if (u_short < p.short_return_probability) {
      // U2: a short reading, exponentially distributed, before the true surface.
      const double limit = has_hit ? hit.range : p.range_max;
      const double cdf_limit = 1.0 - std::exp(-p.short_return_lambda * limit);
      range = -std::log1p(-u_value * cdf_limit) / p.short_return_lambda;
      outcome = BeamOutcome::kShort;
    } else if (!has_hit) {
      range = std::numeric_limits<double>::infinity();
      outcome = BeamOutcome::kNothing;
    } else {
      // U1: Gaussian noise around the true range.
      const double sigma = p.range_noise_stddev + p.range_noise_proportional * hit.range;
      range = hit.range + sigma * g;
      outcome = BeamOutcome::kHit;
    }
    if (std::isfinite(range) && range < p.range_min) {
      scan->ranges[i] = nan;
      outcome = outcome == BeamOutcome::kHit ? BeamOutcome::kTooNear : outcome;
    } else if (std::isfinite(range) && range > p.range_max) {
      scan->ranges[i] = LaserScan::kNoReturn;
      if (outcome == BeamOutcome::kHit) outcome = BeamOutcome::kNothing;
    } else {
      scan->ranges[i] = static_cast<float>(range);
    }
    truth->outcomes[i] = static_cast<std::uint8_t>(outcome);
  }
}

}  // namespace classmate::sim
