#include "engine/localization/beam_em.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace classmate::localization {

void AppendBeamSamples(const RangeField& field, const Rigid2& map_from_laser, const BeamSet& beams,
                       std::vector<BeamSample>* out) {
  const Eigen::Vector2d origin(map_from_laser.x, map_from_laser.y);
  const double c = std::cos(map_from_laser.theta), s = std::sin(map_from_laser.theta);
  for (std::size_t i = 0; i < beams.ranges.size(); ++i) {
    const Eigen::Vector2d& d = beams.directions[i];
    const Eigen::Vector2d dir(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    out->push_back({beams.ranges[i], field.ExpectedRange(origin, dir, beams.z_max)});
  }
}

BeamEmResult LearnSeedBeamParams(const std::vector<BeamSample>& samples, double z_max,
                                 const SeedBeamParams& initial, int max_iterations) {
  if (samples.empty()) throw std::invalid_argument("LearnSeedBeamParams: no samples");
  BeamEmResult result;
  SeedBeamParams p = initial;
  double previous = -std::numeric_limits<double>::infinity();
  const double n = static_cast<double>(samples.size());
  for (int it = 1; it <= max_iterations; ++it) {
    const SeedBeamModel model(p);
    double e[4] = {0, 0, 0, 0}, hit_sq = 0.0, short_z = 0.0, log_lik = 0.0;
    for (const BeamSample& b : samples) {
      const double u[4] = {p.q1 * model.U1(b.z, b.z_star, z_max), p.q2 * model.U2(b.z, z_max),
                           p.q3 * model.U3(b.z, z_max), p.q4 * model.U4(b.z, z_max)};
      const double total = u[0] + u[1] + u[2] + u[3];
      if (!(total > 0.0)) continue;
      log_lik += std::log(total);
      for (int k = 0; k < 4; ++k) e[k] += u[k] / total;
      hit_sq += u[0] / total * (b.z - b.z_star) * (b.z - b.z_star);
      short_z += u[1] / total * b.z;
    }
    result.iterations = it;
    result.mean_log_likelihood = log_lik / n;
    result.params = p;
    if (log_lik - previous < 1e-6 * n) {
      result.converged = true;
      break;
    }
    previous = log_lik;
    const double sum = e[0] + e[1] + e[2] + e[3];
    // A component that explains nothing keeps a sliver of weight, so the
    // model never calls a reading impossible.
    constexpr double kFloor = 1e-4;
    p.q1 = std::max(e[0] / sum, kFloor);
    p.q2 = std::max(e[1] / sum, kFloor);
    p.q3 = std::max(e[2] / sum, kFloor);
    p.q4 = std::max(e[3] / sum, kFloor);
    const double q = p.q1 + p.q2 + p.q3 + p.q4;
    p.q1 /= q, p.q2 /= q, p.q3 /= q, p.q4 /= q;
    if (e[0] > 0.0) p.delta = std::clamp(std::sqrt(hit_sq / e[0]), 0.002, 1.0);
    if (short_z > 0.0) p.lambda = std::clamp(e[1] / short_z, 0.01, 100.0);
  }
  return result;
}

}  // namespace classmate::localization
