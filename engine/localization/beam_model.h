#pragma once
// The laser observation models of the particle filter.
//
// SeedBeamModel is seed 000's: a beam's probability is the weighted sum of
// four error sources, U = q1 U1 + q2 U2 + q3 U3 + q4 U4 with, for a reading
// z and the range z* the map expects along the beam,
//   U1 = N(z; z*, delta)        for 0 < z < z_max   basic measurement error
//   U2 = eta lambda e^{-lambda z}  for 0 < z < z_max   dynamic obstacles (children)
//   U3 = 1                      for z = z_max       failure (no return)
//   U4 = 1 / z_max              for 0 <= z <= z_max random returns
// and q = (0.4, 0.3, 0.2, 0.1). eta normalises U2 over (0, z_max). The seed
// prints U3's condition as "z_t <= z_max", which would make it 1 for every
// reading; we read it as Probabilistic Robotics' point mass at z_max (the
// seed's U-model is that book's beam model). Unlike the book, and as the
// seed writes it, U2 is not cut off at z*. The beams of one scan are taken
// as independent, tempered by `exponent` (their errors are correlated: a
// map a few centimetres off moves every beam alike).
//
// LikelihoodFieldModel is what ROS AMCL's default model computes (the
// book's 6.4): the distance from each beam's end point to the nearest
// obstacle, Gaussian, mixed with a uniform; no-return beams are skipped.

#include <Eigen/Core>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/localization/range_field.h"

namespace classmate::localization {

/// The beams of one scan a filter update uses, in the laser frame.
struct BeamSet {
  std::vector<Eigen::Vector2d> directions;  ///< unit
  std::vector<double> ranges;               ///< m; z_max for no return
  double z_max = 0.0;
  bool empty() const { return ranges.empty(); }
};

/// Up to `count` beams evenly spread over the scan. A reading closer than
/// range_min (NaN) is dropped; no return (+inf, or beyond range_max) reads z_max.
/// `z_max` <= 0: the scan's range_max.
BeamSet SelectBeams(const LaserScan& scan, int count, double z_max = 0.0);

struct SeedBeamParams {
  double q1 = 0.4, q2 = 0.3, q3 = 0.2, q4 = 0.1;  ///< seed 000's weights
  double delta = 0.05;                            ///< m: U1's standard deviation
  double lambda = 1.0;                            ///< 1/m: U2's rate
  double exponent = 0.5;                          ///< tempering of the beams' independence
  /// A reading within this of z_max counts as "no return" for U3 (m).
  double max_band = 0.01;
  /// U1 is taken as zero where the reading is more than this many delta
  /// from the expected range (at 6 delta it is below 1e-7, against the at
  /// least q4 / z_max that U4 adds): a beam whose reading cannot be that
  /// near any wall, or that would meet no wall that soon, casts no ray that
  /// far. 0 turns the shortcut off (every beam cast in full).
  double u1_cutoff = 6.0;
};

class SeedBeamModel {
 public:
  explicit SeedBeamModel(const SeedBeamParams& params = {}) : p_(params) {}
  const SeedBeamParams& params() const { return p_; }

  double U1(double z, double z_star, double z_max) const;
  double U2(double z, double z_max) const;
  double U3(double z, double z_max) const;
  double U4(double z, double z_max) const;
  /// q . [U1..U4]
  double BeamProbability(double z, double z_star, double z_max) const {
    return p_.q1 * U1(z, z_star, z_max) + p_.q2 * U2(z, z_max) + p_.q3 * U3(z, z_max) +
           p_.q4 * U4(z, z_max);
  }
  /// q2 U2 + q3 U3 + q4 U4 per beam: what does not depend on the pose,
  /// computed once per scan (`Prepare`) rather than once per particle.
  std::vector<double> Prepare(const BeamSet& beams) const;
  /// log U of the whole scan from `map_from_laser`; `prepared` from Prepare(beams).
  double LogLikelihood(const RangeField& field, const Rigid2& map_from_laser, const BeamSet& beams,
                       const std::vector<double>& prepared) const;
  double LogLikelihood(const RangeField& field, const Rigid2& map_from_laser,
                       const BeamSet& beams) const {
    return LogLikelihood(field, map_from_laser, beams, Prepare(beams));
  }

 private:
  SeedBeamParams p_;
};

struct LikelihoodFieldParams {
  double z_hit = 0.9, z_rand = 0.1;
  double sigma = 0.1;  ///< m (AMCL's laser_sigma_hit 0.2 at its 0.05 m maps; ours are sharper)
  double max_distance = 2.0;  ///< m: the field is clipped here (AMCL's laser_likelihood_max_dist)
  double exponent = 0.5;
};

class LikelihoodFieldModel {
 public:
  explicit LikelihoodFieldModel(const LikelihoodFieldParams& params = {}) : p_(params) {}
  double LogLikelihood(const RangeField& field, const Rigid2& map_from_laser,
                       const BeamSet& beams) const;

 private:
  LikelihoodFieldParams p_;
};

}  // namespace classmate::localization
