#include "engine/localization/beam_model.h"

#include <algorithm>
#include <cmath>

namespace classmate::localization {

BeamSet SelectBeams(const LaserScan& scan, int count, double z_max) {
  BeamSet out;
  out.z_max = z_max > 0.0 ? z_max : scan.range_max;
  const std::size_t n = scan.ranges.size();
  if (n == 0 || count <= 0) return out;
  const double step = std::max(1.0, static_cast<double>(n) / count);
  for (double k = 0.0; k < static_cast<double>(n); k += step) {
    const std::size_t i = static_cast<std::size_t>(k);
    const float r = scan.ranges[i];
    if (std::isnan(r) || (std::isfinite(r) && r < scan.range_min)) continue;
    const double a = scan.AngleOf(i);
    out.directions.emplace_back(std::cos(a), std::sin(a));
    out.ranges.push_back(std::isfinite(r) && r <= scan.range_max ? std::min<double>(r, out.z_max)
                                                                 : out.z_max);
  }
  return out;
}

double SeedBeamModel::U1(double z, double z_star, double z_max) const {
  if (!(z > 0.0 && z < z_max - p_.max_band)) return 0.0;
  const double e = (z - z_star) / p_.delta;
  return std::exp(-0.5 * e * e) / (p_.delta * std::sqrt(2.0 * M_PI));
}

double SeedBeamModel::U2(double z, double z_max) const {
  if (!(z > 0.0 && z < z_max - p_.max_band)) return 0.0;
  const double eta = 1.0 / (1.0 - std::exp(-p_.lambda * z_max));
  return eta * p_.lambda * std::exp(-p_.lambda * z);
}

double SeedBeamModel::U3(double z, double z_max) const {
  return z >= z_max - p_.max_band ? 1.0 : 0.0;
}

double SeedBeamModel::U4(double z, double z_max) const {
  return z >= 0.0 && z <= z_max ? 1.0 / z_max : 0.0;
}

std::vector<double> SeedBeamModel::Prepare(const BeamSet& beams) const {
  std::vector<double> rest(beams.ranges.size());
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const double z = beams.ranges[i];
    rest[i] = p_.q2 * U2(z, beams.z_max) + p_.q3 * U3(z, beams.z_max) + p_.q4 * U4(z, beams.z_max);
  }
  return rest;
}

double SeedBeamModel::LogLikelihood(const RangeField& field, const Rigid2& map_from_laser,
                                    const BeamSet& beams,
                                    const std::vector<double>& prepared) const {
  const Eigen::Vector2d origin(map_from_laser.x, map_from_laser.y);
  const double c = std::cos(map_from_laser.theta), s = std::sin(map_from_laser.theta);
  const bool cut = p_.u1_cutoff > 0.0;
  const double reach = p_.u1_cutoff * p_.delta;
  // The reading's end point lies in a cell whose centre is within 0.71 cells
  // of it, and the beam first meets a wall on the edge of an occupied cell,
  // within 0.71 cells of that cell's centre: a wall hit within `reach` of
  // the end point leaves the end point's cell nearer than this to a wall.
  const auto clear = static_cast<float>(reach + 1.5 * field.limits().resolution);
  double sum = 0.0;
  for (std::size_t i = 0; i < beams.ranges.size(); ++i) {
    const Eigen::Vector2d& d = beams.directions[i];
    const Eigen::Vector2d dir(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    const double z = beams.ranges[i];
    double u1 = 0.0;  // zero for a no-return: no ray to cast
    if (z < beams.z_max - p_.max_band) {
      if (!cut) {
        u1 = U1(z, field.ExpectedRange(origin, dir, beams.z_max), beams.z_max);
      } else if (field.Distance(origin + z * dir, 0.0f) <= clear) {
        // Cast no further than U1 can tell: beyond z + reach, z* makes U1 zero.
        const double limit = std::min(beams.z_max, z + reach);
        u1 = U1(z, field.ExpectedRange(origin, dir, limit), beams.z_max);
      }
    }
    sum += std::log(std::max(p_.q1 * u1 + prepared[i], 1e-300));
  }
  return p_.exponent * sum;
}

double LikelihoodFieldModel::LogLikelihood(const RangeField& field, const Rigid2& map_from_laser,
                                           const BeamSet& beams) const {
  const double c = std::cos(map_from_laser.theta), s = std::sin(map_from_laser.theta);
  const double norm = 1.0 / (p_.sigma * std::sqrt(2.0 * M_PI));
  const double uniform = p_.z_rand / beams.z_max;
  double sum = 0.0;
  for (std::size_t i = 0; i < beams.ranges.size(); ++i) {
    const double z = beams.ranges[i];
    if (z >= beams.z_max) continue;  // no return: AMCL skips max-range beams
    const Eigen::Vector2d& d = beams.directions[i];
    const Eigen::Vector2d end(map_from_laser.x + z * (c * d.x() - s * d.y()),
                              map_from_laser.y + z * (s * d.x() + c * d.y()));
    const double dist =
        std::min<double>(field.Distance(end, static_cast<float>(p_.max_distance)), p_.max_distance);
    const double e = dist / p_.sigma;
    sum += std::log(p_.z_hit * norm * std::exp(-0.5 * e * e) + uniform);
  }
  return p_.exponent * sum;
}

}  // namespace classmate::localization
