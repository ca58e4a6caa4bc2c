#pragma once
// RGB-D odometry (seed 001, "pairwise 6D transforms between RGB-D frames by
// RANSAC"): the rigid motion of the camera between two registered colour +
// depth frames, in two stages.
//
// 1. Sparse: ORB features (OpenCV) on both grey images, matched by Hamming
//    distance with Lowe's ratio test and a mutual check, lifted to 3D with
//    their depth; RANSAC on minimal 3-point samples (Umeyama's closed form)
//    finds the motion most matches agree on. This stage answers "do the two
//    frames see the same thing at all": too few agreeing matches is a
//    failure, never a pose (Open3D's dense odometry reports success with a
//    wrong pose for views that share nothing).
// 2. Dense: point-to-plane ICP with projective data association on a depth
//    pyramid (KinectFusion's scheme), started from the sparse motion. The
//    geometric term was chosen over a photometric one because depth is what
//    both our sensors (the simulator's and a D455) deliver reliably under a
//    classroom's changing light; ICP refines to the millimetre where the
//    sparse stage, limited by keypoint localisation and depth noise at the
//    keypoint, gives centimetres.
//
// A frame is prepared once (pyramids, normals, features) and then serves as
// either side of any number of pairs. Frames are in the optical convention
// (z forward, x right, y down); a negative fy (ICL-NUIM) is handled.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "engine/common/sensor_data.h"

namespace classmate::rgbd {

struct OdometryConfig {
  double min_depth = 0.2;  ///< m; nearer readings are ignored
  double max_depth = 4.0;  ///< m; further readings are ignored (noise grows with z^2)
  // sparse stage
  // Two passes: the quick one (the strongest features, mutual matches) serves
  // frames close in time; when it finds too few, the wide one (every
  // feature, the ratio test alone) looks for a wide baseline's few true
  // matches among many false ones.
  int max_features = 3000;   ///< ORB keypoints per frame
  int quick_features = 800;  ///< the strongest of them, off depth edges, for the quick pass
  /// ORB's FAST corner threshold (OpenCV's default 20 finds too few on bare walls).
  int fast_threshold = 10;
  double ratio_test = 0.8;       ///< best / second-best Hamming distance, quick pass
  double wide_ratio_test = 0.9;  ///< wide pass
  int ransac_iterations = 500;
  double inlier_distance = 0.02;  ///< m, plus the depth noise term below
  double depth_noise = 0.005;     ///< 1/m: sigma = depth_noise * z^2 (D455, PrimeSense alike)
  int min_inliers = 20;           ///< quick pass: fewer agreeing matches, try the wide pass
  int wide_min_inliers = 12;      ///< wide pass: fewer agreeing matches, the frames share no view
  // dense stage
  int pyramid_levels = 3;
  int iterations_coarse = 6;         ///< at the coarsest level; halves (at least 1) per finer level
  int finest_stride = 1;             ///< pixel step at full resolution
  double max_correspondence = 0.07;  ///< m between a point and its projective partner
  double huber = 0.01;               ///< m: residuals above weigh less (ICP from a prior)
  /// m: from the sparse answer ICP uses Tukey's biweight, residuals above
  /// this count nothing (a child walking through the view); 0: Huber always.
  double tukey = 0.03;
  /// m: with a prior, from the sparse answer, points farther than this from
  /// their partner at a level's start stay out of that level (what moved);
  /// 0: none.
  double mover_gate = 0.01;
  /// Weight of the photometric term (at the coarser pyramid levels), metres
  /// per grey level (0..1): 0.05 makes a tenth of the grey range count as
  /// 5 mm of depth. 0: geometry only.
  double photometric = 0.05;
  // With a prior (wheel odometry): motions further from it than this are
  // not hypotheses, and a result further from it fails. A child filling a
  // quarter of the view and walking with the robot otherwise outvotes the
  // room, in features and in depth alike.
  double prior_gate_m = 0.03;        ///< m ...
  double prior_gate_fraction = 0.1;  ///< ... plus this share of the prior's translation
  double prior_gate_deg = 2.0;
  double max_normal_angle_deg = 60.0;
  double min_overlap = 0.15;  ///< share of valid pixels that must find a partner
  /// At most this share of j's points may lie in space i saw empty (a
  /// repeating floor pattern agrees on a false motion; visibility does not).
  double max_free_space = 0.03;
  /// The dense result may not move further than this from the sparse one:
  /// farther means ICP slid along a degenerate surface.
  double max_refinement_m = 0.10;
  double max_refinement_deg = 5.0;
  /// Smallest eigenvalue of the information matrix per correspondence:
  /// below it some direction is unconstrained (a single plane leaves two
  /// translations and a rotation free; its normals' noise gives ~1e-4).
  double min_constraint = 1e-3;

  /// Empty when valid, else what is wrong.
  std::string Validate() const;
};

/// One frame, prepared (opaque: OpenCV inside).
class PreparedFrame;

/// Throws std::invalid_argument for a frame whose buffers do not match its
/// intrinsics or whose intrinsics are degenerate.
std::shared_ptr<const PreparedFrame> Prepare(const RgbdFrame& frame, const OdometryConfig& config);

struct OdometryResult {
  bool ok = false;
  std::string failure;  ///< why not, when !ok
  /// The pose of camera j in camera i: a point in j's optical frame, mapped
  /// into i's (T_world_i^-1 * T_world_j).
  Eigen::Isometry3d i_from_j = Eigen::Isometry3d::Identity();
  /// J^T J of the final point-to-plane residuals (per metre^2), in the order
  /// (rx, ry, rz, tx, ty, tz), as Open3D's information matrix.
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  int feature_matches = 0;  ///< matches with depth at both ends
  int inliers = 0;          ///< of those, agreeing with the sparse motion
  double overlap = 0.0;     ///< share of j's valid pixels with a partner in i
  double rms_m = 0.0;       ///< point-to-plane RMS at full resolution
  double free_space = 0.0;  ///< share of j's points in space i saw empty (a visibility check)
  bool used_prior = false;  ///< the sparse stage failed and the prior started ICP
};

/// The motion between prepared frames i and j. `prior` (i_from_j from
/// wheel odometry), when given, gates the hypotheses (prior_gate_*) and
/// starts ICP where the sparse stage finds too few matches (a bare wall);
/// without one such a pair fails. Throws
/// std::invalid_argument for a configuration Validate() refuses.
OdometryResult EstimateOdometry(const PreparedFrame& i, const PreparedFrame& j,
                                const OdometryConfig& config,
                                const Eigen::Isometry3d* prior = nullptr);

}  // namespace classmate::rgbd
