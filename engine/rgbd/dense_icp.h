#pragma once
// The dense stage of RGB-D odometry: point-to-plane ICP with projective data
// association (KinectFusion, Newcombe et al. 2011) on the depth pyramid,
// coarse to fine, Gauss-Newton with Huber weights. Internal to engine/rgbd.

#include <Eigen/Geometry>

#include "engine/rgbd/prepared_frame.h"

namespace classmate::rgbd {

struct DenseResult {
  Eigen::Isometry3d i_from_j = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  int correspondences = 0;  ///< at full resolution, final pose
  double overlap = 0.0;     ///< correspondences / j's valid pixels sampled
  double rms_m = 0.0;
  /// Of j's points that land where i measured depth, the share lying in
  /// front of i's surface (in space i saw empty) by more than the noise: a
  /// wrong motion puts many there, a right one few (occlusions only).
  double free_space = 0.0;
};

/// `near_start`: the start is the sparse stage's answer, within a few
/// centimetres of the truth for what is static; ICP then uses Tukey's
/// biweight (OdometryConfig::tukey) and ignores what moved. From a mere
/// prior it uses Huber's, whose basin is wider. `mask_movers`: the start is
/// also within the prior's gate; points farther than mover_gate from their
/// partner at a level's start stay out of that level.
DenseResult RefineDense(const PreparedFrame& i, const PreparedFrame& j,
                        const Eigen::Isometry3d& start, const OdometryConfig& config,
                        bool near_start = true, bool mask_movers = false);

}  // namespace classmate::rgbd
