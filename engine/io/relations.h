#pragma once
// Ground-truth relations and the metric of Kümmerle et al., "On measuring the
// accuracy of SLAM algorithms" (Autonomous Robots, 2009), as
// ../shared/data/README.md defines it: for each relation (ts1, ts2, reference
// motion), error = inv(T1)·T2 − reference, component-wise; translational
// error |(dx, dy)|, rotational error |normalised dyaw|.

#include <string>
#include <vector>

#include "engine/io/trajectory_io.h"

namespace classmate::io {

struct Relation {
  double stamp1 = 0.0;
  double stamp2 = 0.0;
  Rigid2 motion;  ///< pose at stamp2 in the frame of the pose at stamp1
};

/// Reads `ts1 ts2 x y z roll pitch yaw` lines. Throws std::runtime_error.
std::vector<Relation> ReadRelations(const std::string& path);

struct RelationError {
  double trans_mean_m = 0.0;
  double trans_std_m = 0.0;
  double rot_mean_deg = 0.0;
  double rot_std_deg = 0.0;
  int matched = 0;    ///< relations whose two stamps were both found
  int relations = 0;  ///< relations given
  /// Systematic errors, a diagnostic beyond Kümmerle's metric: the least-
  /// squares fit of estimated = scale * reference + (R(reference yaw) - I) *
  /// offset over the matched relations' translations. scale < 1: motions
  /// come out short; offset: where the estimated frame sits in the
  /// reference's (a frame ahead of the reference's has offset_x > 0).
  double fit_scale = 1.0;
  double fit_offset_x_m = 0.0;
  double fit_offset_y_m = 0.0;
};

/// Matches each stamp to the trajectory's nearest pose within
/// `stamp_tolerance` seconds (relations files round stamps to 10 µs).
RelationError EvaluateRelations(const std::vector<StampedPose>& trajectory,
                                const std::vector<Relation>& relations, double stamp_tolerance = 5e-4);

}  // namespace classmate::io
