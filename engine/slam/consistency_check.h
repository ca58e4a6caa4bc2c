#pragma once
// Whether a pose graph agrees with new constraints (a confirmed pair of loop
// closures): they are added tentatively, the graph is optimised with them,
// and they stay only if no constraint that held before is broken by them and
// they hold themselves; otherwise they are removed and every pose is put
// back. Internal to engine/slam (GlobalSlam's check of global closures).
//
// Why the graph decides: a true correction after long drift, spread over
// the many constraints of the trajectory since the place was last seen,
// moves each of them a little; a false one (a corridor that looks like
// another, seen from its other end, aliases alike at every step along it,
// so two such matches agree with each other) can only be met by breaking
// the stiff constraints of local SLAM or an odometry link beyond its
// uncertainty, or not at all. The idea is RRR's (Latif, Cadena and Neira
// 2013: keep loop closures the optimised graph stays consistent with), made
// with the graph's own standard deviations.

#include <vector>

#include "engine/slam/pose_graph.h"

namespace classmate::slam {

struct ConsistencyCheck {
  /// A constraint "holds" while its residual is within this many standard
  /// deviations (PoseGraph::NormalizedResidual).
  double outlier_sigmas = 3.0;
  /// A constraint that held before is broken when it ends beyond
  /// outlier_sigmas and this much worse than it was (one beside the limit
  /// may cross it by a hair).
  double min_worsening_sigmas = 1.0;
  int settle_iterations = 10;  ///< optimisation before (the graph as it stands)
  int iterations = 50;         ///< optimisation with the new constraints
};

struct ConsistencyResult {
  bool accepted = false;
  std::vector<int> ids;        ///< the new constraints' ids when accepted
  int broken = 0;              ///< constraints that held before and no longer do
  double worst_new = 0.0;      ///< largest residual of the new constraints, sigmas
};

/// Adds `constraints` to `graph` if it agrees with them (see above);
/// otherwise leaves the graph's constraints and poses as they were after
/// the settling optimisation.
/// @throws std::invalid_argument for a constraint naming a missing vertex
/// (nothing is added then).
ConsistencyResult AddIfConsistent(PoseGraph* graph, const std::vector<PoseConstraint>& constraints,
                                  const ConsistencyCheck& check);

}  // namespace classmate::slam
