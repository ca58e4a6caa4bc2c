#pragma once
// The sparse stage of RGB-D odometry: ORB matches between two prepared
// frames and the rigid motion most of them agree on (RANSAC over Umeyama's
// closed form on 3-point samples). Internal to engine/rgbd.

#include <Eigen/Geometry>
#include <vector>

#include "engine/rgbd/prepared_frame.h"

namespace classmate::rgbd {

struct SparseResult {
  bool ok = false;
  Eigen::Isometry3d i_from_j = Eigen::Isometry3d::Identity();
  int matches = 0;  ///< ratio-tested, mutual matches
  int inliers = 0;
  bool wide = false;  ///< the answer of the wide pass (the quick one found too few)
};

/// Matches j's features to i's and finds i_from_j: the quick pass, then
/// the wide one if the quick one fails. Deterministic (a fixed seed).
/// With a `prior` (wheel odometry), only motions near it are hypotheses.
SparseResult AlignFeatures(const PreparedFrame& i, const PreparedFrame& j,
                           const OdometryConfig& config, const Eigen::Isometry3d* prior = nullptr);

/// Whether `t` lies within the prior gate of OdometryConfig around `prior`.
bool NearPrior(const Eigen::Isometry3d& t, const Eigen::Isometry3d& prior,
               const OdometryConfig& config);

/// Least-squares rigid motion dst ≈ T * src (Umeyama without scale); the
/// identity for fewer than 3 points.
Eigen::Isometry3d FitRigid(const std::vector<Eigen::Vector3f>& src,
                           const std::vector<Eigen::Vector3f>& dst);

}  // namespace classmate::rgbd
