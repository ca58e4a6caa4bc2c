// EstimateOdometry(): the sparse stage decides whether the frames share a
// view and where to start; the dense stage refines; the checks between them
// turn a doubtful answer into a failure with its reason.

#include "engine/rgbd/rgbd_odometry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/rgbd/dense_icp.h"
#include "engine/rgbd/sparse_alignment.h"

namespace classmate::rgbd {
namespace {

double AngleDeg(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle() * 180.0 / M_PI; }

}  // namespace

std::string OdometryConfig::Validate() const {
  std::ostringstream why;
  if (!(min_depth >= 0.0 && max_depth > min_depth)) why << "need 0 <= min_depth < max_depth; ";
  if (max_features < 0 || fast_threshold < 1)
    why << "max_features must be >= 0, fast_threshold >= 1; ";
  if (!(ratio_test > 0.0 && ratio_test <= 1.0)) why << "ratio_test must be in (0, 1]; ";
  if (ransac_iterations < 1) why << "ransac_iterations must be >= 1; ";
  if (!(inlier_distance > 0.0) || depth_noise < 0.0)
    why << "inlier_distance must be > 0, depth_noise >= 0; ";
  if (min_inliers < 3 || wide_min_inliers < 3)
    why << "min_inliers and wide_min_inliers must be >= 3; ";
  if (quick_features < 0 || !(wide_ratio_test > 0.0 && wide_ratio_test <= 1.0))
    why << "quick_features must be >= 0, wide_ratio_test in (0, 1]; ";
  if (pyramid_levels < 1 || pyramid_levels > 6) why << "pyramid_levels must be in 1..6; ";
  if (iterations_coarse < 1 || finest_stride < 1)
    why << "iterations_coarse and finest_stride must be >= 1; ";
  if (!(mover_gate >= 0.0)) why << "mover_gate must be >= 0; ";
  if (!(tukey >= 0.0) || !(photometric >= 0.0)) why << "tukey and photometric must be >= 0; ";
  if (!(prior_gate_m > 0.0) || !(prior_gate_fraction >= 0.0) || !(prior_gate_deg > 0.0))
    why << "prior_gate_m and prior_gate_deg must be > 0, prior_gate_fraction >= 0; ";
  if (!(max_correspondence > 0.0) || !(huber > 0.0))
    why << "max_correspondence and huber must be > 0; ";
  if (!(max_normal_angle_deg > 0.0 && max_normal_angle_deg <= 180.0))
    why << "max_normal_angle_deg must be in (0, 180]; ";
  if (!(min_overlap >= 0.0 && min_overlap <= 1.0)) why << "min_overlap must be in [0, 1]; ";
  if (!(max_free_space >= 0.0 && max_free_space <= 1.0))
    why << "max_free_space must be in [0, 1]; ";
  if (!(min_constraint >= 0.0)) why << "min_constraint must be >= 0; ";
  if (!(max_refinement_m > 0.0) || !(max_refinement_deg > 0.0))
    why << "max_refinement_m/deg must be > 0; ";
  std::string s = why.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

OdometryResult EstimateOdometry(const PreparedFrame& i, const PreparedFrame& j,
                                const OdometryConfig& config, const Eigen::Isometry3d* prior) {
  if (const std::string bad = config.Validate(); !bad.empty())
    throw std::invalid_argument("rgbd: " + bad);
  OdometryResult result;
  const SparseResult sparse = AlignFeatures(i, j, config, prior);
  result.feature_matches = sparse.matches;
  result.inliers = sparse.inliers;
  Eigen::Isometry3d start;
  if (sparse.ok) {
    start = sparse.i_from_j;
  } else if (prior != nullptr) {
    start = *prior;
    result.used_prior = true;
  } else {
    std::ostringstream why;
    why << "the frames share no view: " << sparse.inliers << " of " << sparse.matches
        << " feature matches agree on a motion (" << config.wide_min_inliers << " needed)";
    result.failure = why.str();
    return result;
  }

  const DenseResult dense = RefineDense(i, j, start, config, !result.used_prior, prior != nullptr);
  result.i_from_j = dense.i_from_j;
  result.information = dense.information;
  result.overlap = dense.overlap;
  result.rms_m = dense.rms_m;
  result.free_space = dense.free_space;
  const Eigen::Isometry3d moved = start.inverse() * dense.i_from_j;
  const double moved_m = moved.translation().norm(), moved_deg = AngleDeg(moved.linear());
  std::ostringstream why;
  if (dense.overlap < config.min_overlap) {
    why << "too little overlap: " << dense.overlap << " of the pixels find a partner ("
        << config.min_overlap << " needed)";
  } else if (prior != nullptr && !NearPrior(dense.i_from_j, *prior, config)) {
    const Eigen::Isometry3d off = prior->inverse() * dense.i_from_j;
    why << "the motion disagrees with the prior by " << off.translation().norm() << " m, "
        << AngleDeg(off.linear()) << " deg";
  } else if (dense.free_space > config.max_free_space) {
    why << "the motion puts " << dense.free_space
        << " of the points in space the other view saw empty (at most " << config.max_free_space
        << ")";
  } else if (moved_m > config.max_refinement_m || moved_deg > config.max_refinement_deg) {
    why << "ICP moved " << moved_m << " m, " << moved_deg << " deg from its start (at most "
        << config.max_refinement_m << " m, " << config.max_refinement_deg
        << " deg): a degenerate surface";
  } else {
    // Six well-constrained directions: the smallest eigenvalue of the
    // normalised information matrix is not negligible.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(
        dense.information / static_cast<double>(std::max(1, dense.correspondences)));
    if (!(eig.eigenvalues()(0) > config.min_constraint))
      why << "the geometry does not constrain every direction (eigenvalue " << eig.eigenvalues()(0)
          << ")";
  }
  result.failure = why.str();
  result.ok = result.failure.empty();
  return result;
}

}  // namespace classmate::rgbd
