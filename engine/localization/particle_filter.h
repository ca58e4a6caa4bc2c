#pragma once
// The Bayes filter of seed 000 as a particle filter (Monte Carlo
// localization, Thrun et al., Probabilistic Robotics ch. 8):
//   bel(p_k) = eta P(z_k | p_k, m) \int P(p_k | p_{k-1}, u_{k-1}) bel(p_{k-1})
// with the arc motion model for P(p_k | p_{k-1}, u) and whatever observation
// models the caller weighs with (laser, visual, both: their log-likelihoods
// add, so the fused P(z|o,m) = U V is a sum in the log domain and weights
// never underflow). On top of plain MCL:
//   - KLD sampling (Fox 2003): the number of particles drawn at a resampling
//     is what bounds the error of the sample-based belief with probability
//     1 - delta, between min_particles and max_particles;
//   - augmented MCL: short- and long-term averages of the observation
//     likelihood; when the short-term one falls below the long-term one,
//     particles are drawn uniformly in the free map, and when it stays far
//     below for a while the filter restarts global localization (a kidnapping);
//   - global localization: particles uniform over the known-free cells and
//     every heading, annealed (tempered weights, a floor on the count)
//     until the belief first converges;
//   - a pose estimate from the heaviest mode, with its covariance and the
//     share of the belief it holds (the confidence).
// Not thread-safe.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/localization/motion_model.h"
#include "engine/localization/range_field.h"

namespace classmate::localization {

struct Particle {
  Rigid2 pose;  ///< map_from_base
  double log_weight = 0.0;
};

struct ParticleFilterConfig {
  int min_particles = 500;
  int max_particles = 5000;      ///< KLD's bound while tracking
  int global_particles = 20000;  ///< drawn for global localization
  /// While localizing globally (until the belief first converges): at least
  /// this many particles, and every log-likelihood scaled by this (annealing:
  /// a sparse uniform sample weighed at full strength collapses onto the
  /// best few particles, which in a symmetric room are often the wrong ones).
  int global_min_particles = 3000;
  double global_tempering = 0.25;
  double kld_epsilon = 0.05;  ///< KLD's error bound ...
  double kld_z = 2.33;        ///< ... with probability 1 - delta = 0.99
  double bin_size = 0.2;      ///< m, KLD's histogram bins
  double bin_angle = 10.0 * M_PI / 180.0;
  double alpha_slow = 0.001, alpha_fast = 0.1;  ///< augmented MCL's averages
  /// Random particles are drawn with probability 1 - ratio / random_ratio
  /// when ratio = w_fast / w_slow falls below it (AMCL: 1 - ratio, which
  /// keeps drawing a few at every update from the noise of the averages).
  double random_ratio = 0.8;
  /// Restart global localization when w_fast / w_slow stays below this for
  /// `reset_after` updates.
  double reset_ratio = 0.25;
  int reset_after = 10;
  /// Resample when the effective sample size falls below this share.
  double resample_threshold = 0.5;
  /// The estimate: particles within these of the heaviest mode.
  double mode_radius = 0.5;
  double mode_angle = 30.0 * M_PI / 180.0;
  /// Converged: the mode holds this share of the belief, within this spread.
  double converged_share = 0.9;
  double converged_sigma = 0.15;  ///< m
  double free_clearance = 0.1;    ///< m from obstacles for uniformly drawn particles
  ArcMotionNoise motion;
  std::uint64_t seed = 1;
};

struct PoseEstimate {
  Rigid2 pose;                                           ///< map_from_base
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< x, y, theta
  double confidence = 0.0;                               ///< share of the belief in the mode
  bool converged = false;
  int particles = 0;
};

class ParticleFilter {
 public:
  using LogLikelihood = std::function<double(const Rigid2& map_from_base)>;

  /// @throws std::invalid_argument for a bad configuration or a map without free cells.
  ParticleFilter(std::shared_ptr<const RangeField> field, const ParticleFilterConfig& config);

  /// Gaussian around `mean` (sigma: x, y in m, theta in rad).
  void InitializeAt(const Rigid2& mean, const Eigen::Vector3d& sigma, int count = 0);
  /// Uniform over the free map and every heading.
  void InitializeGlobal();
  /// InitializeGlobal() because the belief was found wrong (counted in global_restarts()).
  void RestartGlobal() {
    ++global_restarts_;
    InitializeGlobal();
  }
  /// Replaces `share` of the particles (every k-th) with a Gaussian sample
  /// around `pose`, at the mean weight: a proposal from the observation
  /// (Mixture MCL) while localizing globally.
  void Propose(const Rigid2& pose, const Eigen::Vector3d& sigma, double share);
  /// Every particle moved by a sample of the arc model for the odometry's
  /// motion `a_from_b` over `dt` s.
  void Predict(const Rigid2& a_from_b, double dt);
  /// Multiplies every weight by exp(log_likelihood(pose)); `units` (beams,
  /// features: > 0) scales the per-unit averages augmented MCL tracks.
  /// Observations weighed between two Resample() calls multiply: the fused model.
  /// `track_average` false: this observation does not feed augmented MCL's
  /// averages (a fused filter tracks the laser's alone: the number and
  /// quality of a frame's matches vary too much from frame to frame).
  void Weigh(const LogLikelihood& log_likelihood, double units, bool track_average = true);
  /// Resamples when the weights call for it (KLD count; random particles
  /// per augmented MCL; a global restart after a lasting collapse). Returns
  /// true when it resampled.
  bool Resample();

  PoseEstimate Estimate() const;
  const std::vector<Particle>& particles() const { return particles_; }
  /// w_fast / w_slow (1 before any observation).
  double LikelihoodRatio() const { return w_slow_ > 0.0 ? w_fast_ / w_slow_ : 1.0; }
  int global_restarts() const { return global_restarts_; }
  /// Localizing globally: started so, or restarted, and not converged since.
  bool exploring() const { return exploring_; }
  const RangeField& field() const { return *field_; }

 private:
  Rigid2 RandomFreePose();
  void Normalize();
  int KldCount(int bins) const;

  std::shared_ptr<const RangeField> field_;
  ParticleFilterConfig config_;
  std::vector<Eigen::Vector2d> free_cells_;
  std::vector<Particle> particles_;
  std::mt19937_64 rng_;
  double w_slow_ = 0.0, w_fast_ = 0.0;
  double pending_log_average_ = 0.0, pending_units_ = 0.0;
  int low_updates_ = 0, global_restarts_ = 0;
  bool exploring_ = false;
};

}  // namespace classmate::localization
