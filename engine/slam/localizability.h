#pragma once
// How well a scan pins down the robot's position: the scatter of its
// surfaces' normals (the degeneracy measure of Zhang, Kaess & Singh, ICRA
// 2016, and of X-ICP, Tuna et al., T-RO 2023, taken from the geometry rather
// than from the matcher's Hessian). A wall constrains the position only
// across itself; a bare corridor's two walls leave the direction along it
// free, and the grid's cell texture then gives the matcher false minima
// there. Local SLAM takes the motion along such an axis from its prediction
// (odometry), and global SLAM weighs the node's scan-match along it as
// knowing nothing, so odometry and the camera's constraints decide it.

#include <Eigen/Core>

#include "engine/common/rigid2.h"
#include "engine/slam/submap.h"  // PointCloud

namespace classmate::slam {

struct Localizability {
  /// Unit vector, in the points' frame, of the direction the normals
  /// constrain least.
  Eigen::Vector2d weak_axis = Eigen::Vector2d::UnitX();
  /// Share of the normals' scatter along `weak_axis`: lambda_min / (lambda_min
  /// + lambda_max) of sum n n^T, in [0, 0.5]. About 0 for two parallel walls,
  /// 0.5 for a round room.
  double weak_share = 0.5;
  int normals = 0;  ///< points whose neighbourhood fitted a line
};

/// Normals from each point's neighbours in the cloud's order (a scan's
/// order, which VoxelFilter keeps) within `radius`; a neighbourhood that is
/// not line-like (a corner, clutter) gives none. Fewer than `min_normals`
/// normals: weak_share 0.5 (too little to call the scene degenerate).
Localizability ScanLocalizability(const PointCloud& points, double radius = 0.25,
                                  int min_normals = 20);

/// The weak axis (base frame) of a scan whose normals leave less than
/// `max_weak_share` of their scatter along it; zero when none does (or
/// max_weak_share is 0: the check is off).
Eigen::Vector2d DegenerateAxis(const PointCloud& points, double max_weak_share, double radius);
/// The same from a scan's localizability already computed.
Eigen::Vector2d DegenerateAxis(const Localizability& l, double max_weak_share);

/// A scan match `matched` (frame_from_base) with its translation along
/// `weak_axis` (base frame) taken from `prior`: Zhang et al.'s solution
/// remapping, for the one direction the scan cannot see.
Rigid2 KeepPriorAlong(const Rigid2& matched, const Rigid2& prior, const Eigen::Vector2d& weak_axis);

}  // namespace classmate::slam
