#include "engine/localization/motion_model.h"

#include <algorithm>
#include <cmath>

namespace classmate::localization {

namespace {
double Sinc(double x) { return std::abs(x) < 1e-6 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }
}  // namespace

Rigid2 ExactArcMotion(double v, double w, double dt) {
  const double dtheta = w * dt, half = 0.5 * dtheta;
  const double chord = v * dt * Sinc(half);
  return {chord * std::cos(half), chord * std::sin(half), NormalizeAngle(dtheta)};
}

Eigen::Vector2d ArcVelocities(const Rigid2& a_from_b, double dt) {
  // The chord of an arc of length d turning by dtheta has length
  // d sinc(dtheta / 2) and points along dtheta / 2.
  const double dtheta = a_from_b.theta;
  const double chord = std::hypot(a_from_b.x, a_from_b.y);
  const double half = 0.5 * dtheta;
  double d = chord / Sinc(half);
  // Backwards when the chord points behind the robot's mean heading.
  if (a_from_b.x * std::cos(half) + a_from_b.y * std::sin(half) < 0.0) d = -d;
  return {d / dt, dtheta / dt};
}

Rigid2 SampleArcMotion(const Rigid2& pose, const Rigid2& a_from_b, double dt,
                       const ArcMotionNoise& noise, std::mt19937_64* rng) {
  if (dt <= 0.0) return pose * a_from_b;
  const Eigen::Vector2d vw = ArcVelocities(a_from_b, dt);
  const double v = vw.x(), w = vw.y();
  std::normal_distribution<double> unit(0.0, 1.0);
  const double sv = std::max(std::sqrt(noise.a1 * v * v + noise.a2 * w * w), noise.min_linear);
  const double sw = std::max(std::sqrt(noise.a3 * v * v + noise.a4 * w * w), noise.min_angular);
  const double sg = std::sqrt(noise.a5 * v * v + noise.a6 * w * w);
  const double v_hat = v + sv * unit(*rng);
  const double w_hat = w + sw * unit(*rng);
  const double gamma = sg * unit(*rng);
  Rigid2 motion = ExactArcMotion(v_hat, w_hat, dt);
  motion.y += noise.lateral * std::abs(v_hat * dt) * unit(*rng);
  motion.theta = NormalizeAngle(motion.theta + gamma * dt);
  return pose * motion;
}

}  // namespace classmate::localization
