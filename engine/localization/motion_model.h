#pragma once
// Seed 000's odometry arc motion model as a sampler for a particle filter.
// Between two odometry poses the robot is taken to move on one circular arc
// at the interval's averaged velocities v = (v_1 + v_t)/2, w = (w_1 + w_t)/2
// (the arc through both poses has exactly these); the sampled motion
// perturbs v and w with noise that grows with both (Thrun et al.,
// Probabilistic Robotics 5.3, the velocity model's alpha_1..alpha_6), plus a
// final heading slip and a sideways slip that no arc explains.

#include <random>

#include "engine/common/rigid2.h"

namespace classmate::localization {

struct ArcMotionNoise {
  // Variances of the sampled velocities, as in Probabilistic Robotics Table 5.3:
  // var(v) = a1 v^2 + a2 w^2,  var(w) = a3 v^2 + a4 w^2,  var(gamma) = a5 v^2 + a6 w^2.
  double a1 = 0.02, a2 = 0.01;
  double a3 = 0.05, a4 = 0.2;
  double a5 = 0.005, a6 = 0.01;
  /// Floor on the standard deviations per second of motion, so a robot
  /// standing still still spreads its particles a little (wheel slip,
  /// being pushed by a child). m/s, rad/s.
  double min_linear = 0.005, min_angular = 0.005;
  /// Sideways slip, m per m travelled (a differential drive cannot move
  /// sideways, but its odometry does not see a skid).
  double lateral = 0.02;
};

/// The motion on a circular arc at v, w for dt seconds, exactly (the chord
/// of an arc of length d turning by dtheta is d sinc(dtheta/2) long).
Rigid2 ExactArcMotion(double v, double w, double dt);

/// The averaged velocities of the arc from one odometry pose to the next
/// over `dt` seconds (dt > 0): (v, w) with odom_from_b = odom_from_a * ArcMotion(v, w, dt).
Eigen::Vector2d ArcVelocities(const Rigid2& a_from_b, double dt);

/// One sample of where a particle at `pose` is after the odometry moved by
/// `a_from_b` in `dt` seconds.
Rigid2 SampleArcMotion(const Rigid2& pose, const Rigid2& a_from_b, double dt,
                       const ArcMotionNoise& noise, std::mt19937_64* rng);

}  // namespace classmate::localization
