#pragma once
// A sparse 2D pose graph optimised with Ceres (seed 001, Algorithm 1 step 12).
// Vertices are poses in the map frame (graph nodes of scans, submap origins,
// and later RGB-D keyframes); constraints are measured relative poses between
// two vertices, weighted by their standard deviations, with an optional Huber
// loss so that a false loop closure cannot wreck the map. Vertices can be
// removed (a trimmed submap and its nodes) and held fixed (the gauge, or a
// frozen map). Ceres stays out of this header. Not thread-safe.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate::slam {

struct PoseConstraint {
  int from = 0;             ///< vertex id
  int to = 0;               ///< vertex id
  Rigid2 from_from_to;      ///< measured pose of `to` in the frame of `from`
  double translation_sigma = 0.05;  ///< metres
  double rotation_sigma = 0.01;     ///< radians
  double huber_scale = 0.0;         ///< > 0: Huber loss, in standard deviations
  std::string kind;                 ///< "local", "odometry", "loop", "visual", ...
  /// Unit vector in `from`'s frame along which the translation is known only
  /// to `weak_sigma` (a scan match in a bare corridor knows nothing along
  /// it); zero: translation_sigma in every direction.
  Eigen::Vector2d weak_axis = Eigen::Vector2d::Zero();
  double weak_sigma = 0.0;  ///< metres, along weak_axis when it is set
};

class PoseGraph {
 public:
  PoseGraph();
  ~PoseGraph();
  PoseGraph(const PoseGraph&) = delete;
  PoseGraph& operator=(const PoseGraph&) = delete;

  /// Adds a vertex at `map_pose`; returns its id (0, 1, 2, ... in order of
  /// addition, never reused). The first vertex is held fixed (it anchors the
  /// gauge freedom), and so is any vertex added with `fixed`.
  int AddVertex(const Rigid2& map_pose, bool fixed = false);
  /// Holds a vertex fixed or lets it move (the first vertex stays fixed).
  void SetFixed(int vertex, bool fixed);
  /// Removes a vertex and every constraint that touches it.
  void RemoveVertex(int vertex);
  bool HasVertex(int vertex) const;
  int num_vertices() const;  ///< vertices present (added minus removed)

  /// Adds a constraint between existing vertices; returns its id (0, 1,
  /// 2, ... in order of addition, never reused).
  /// @throws std::invalid_argument for a missing vertex or from == to.
  int AddConstraint(const PoseConstraint& constraint);
  /// Removes a constraint (a tentative one that did not verify).
  /// @throws std::out_of_range for a constraint not present.
  void RemoveConstraint(int id);
  int num_constraints() const;
  /// The constraints present, in order of addition.
  std::vector<PoseConstraint> constraints() const;
  /// Ids of the constraints present, in order of addition.
  std::vector<int> constraint_ids() const;
  /// The residual of a constraint at the current poses in standard
  /// deviations: |(e_x / sigma_t, e_y / sigma_t, e_theta / sigma_r)|, the
  /// translation split along and across weak_axis when it is set.
  /// @throws std::out_of_range for a constraint not present.
  double NormalizedResidual(int id) const;

  /// Every vertex's pose, to undo a tentative change (RestorePoses).
  std::vector<std::pair<int, Rigid2>> SavePoses() const;
  /// Puts back poses SavePoses returned (vertices removed since are skipped).
  void RestorePoses(const std::vector<std::pair<int, Rigid2>>& poses);

  /// Runs sparse Levenberg-Marquardt (SPARSE_NORMAL_CHOLESKY) for at most
  /// `max_iterations`. Returns the final cost.
  double Optimize(int max_iterations);

  /// @throws std::out_of_range for a missing vertex.
  Rigid2 pose(int vertex) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::slam
