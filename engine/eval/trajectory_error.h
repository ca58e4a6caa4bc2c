#pragma once
// Absolute trajectory error (ATE) of an estimated trajectory against ground
// truth, as Sturm et al. define it for the TUM RGB-D benchmark ("A benchmark
// for the evaluation of RGB-D SLAM systems", IROS 2012, eq. 7 and 8), in the
// plane: the ground truth is interpolated at every estimated stamp and the
// position error is |p_estimate - p_truth|, both as the poses are and after
// the rigid motion that best aligns the estimate to the truth (Horn 1987 /
// Umeyama 1991 without scale). Definitions in docs/evaluation.md.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/io/trajectory_io.h"

namespace classmate::eval {

/// Summary of a set of non-negative errors; all 0 for an empty set.
struct ErrorStats {
  double rmse = 0.0;    ///< sqrt(mean of squares)
  double mean = 0.0;
  double median = 0.0;  ///< the middle value; the mean of the two middle values for an even count
  double max = 0.0;
};
ErrorStats Summarize(std::vector<double> errors);

/// The reference pose at `stamp`: linear in x and y and in yaw (the short way
/// round) between the reference poses just before and after it, exact at a
/// reference stamp. Empty outside the reference's time span, or when the two
/// poses around `stamp` are more than `max_gap` seconds apart.
/// `reference` must be sorted by stamp.
std::optional<Rigid2> InterpolatePose(const std::vector<io::StampedPose>& reference, double stamp,
                                      double max_gap);

/// The rigid motion S minimising sum_i |S * from_i - to_i|^2 (Umeyama without
/// scale, in closed form in the plane). When the `from` points do not spread
/// (fewer than two distinct positions) no rotation is defined by them: S then
/// rotates by the circular mean of (to_heading_i - from_heading_i).
Rigid2 AlignRigid(const std::vector<Rigid2>& from, const std::vector<Rigid2>& to);

struct AteOptions {
  /// true: the estimate's map frame is the robot's true start pose (where a
  /// SLAM that starts at the identity puts it), so the truth is compared as
  /// inverse(truth at its first stamp) * truth. false: the estimate is in the
  /// truth's (world) frame.
  bool anchor_at_start = true;
  double max_gap = 0.5;  ///< s; see InterpolatePose
};

struct TrajectoryError {
  int matched = 0;    ///< estimated poses with a ground truth
  int unmatched = 0;  ///< estimated poses outside the truth's span or in a gap
  ErrorStats translation_m;       ///< as is
  double rotation_rmse_deg = 0.0;
  ErrorStats aligned_translation_m;  ///< after `alignment`
  double aligned_rotation_rmse_deg = 0.0;
  Rigid2 alignment;  ///< truth ~ alignment * estimate
};

TrajectoryError EvaluateTrajectory(const std::vector<io::StampedPose>& estimate,
                                   const std::vector<io::StampedPose>& ground_truth, const AteOptions& options = {});

}  // namespace classmate::eval
