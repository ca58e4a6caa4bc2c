#pragma once
// Straight segments between cell centres on the costmap: whether the robot
// may follow one, what it costs, and the same path as 8-connected grid moves.
//
// A segment is walked cell by cell with exact integer arithmetic. Every cell
// whose interior it crosses must be passable; where it passes exactly
// through a grid corner, all four cells around that corner must be
// passable. That is the A*'s no-corner-cutting rule (a diagonal step is the
// shortest such segment), so a segment is allowed exactly when the A* could
// walk along it.
//
// A polyline of such segments is "any-angle": it can be up to 8 % shorter
// than the best 8-connected path (a straight line at 22.5 degrees against
// its octile staircase). GridMovesAlong turns it into 8-connected moves so
// that its length compares with the Moving AI optimum on equal terms.

#include <vector>

#include <Eigen/Core>

#include "engine/nav/global_planner.h"

namespace classmate::nav {

struct SegmentCheck {
  /// Impassable cells the segment enters, counting the cells beside a
  /// corner it passes through (0: the segment is collision free).
  int blocked = 0;
  double length = 0.0;  ///< Euclidean, in cells
  /// length weighted cell by cell by StepWeight: each cell contributes the
  /// part of the segment inside it (= length when cost_weight is 0).
  double cost = 0.0;
};

/// Checks the segment from the centre of `from` to the centre of `to`. The
/// cell `from` itself is not checked (callers check each vertex once);
/// `to` is. Both cells must lie inside the costmap.
SegmentCheck CheckSegment(const Costmap& costmap, const Eigen::Array2i& from, const Eigen::Array2i& to,
                          const PlannerOptions& options);

/// Whether every segment of `waypoints` is collision free and every waypoint
/// passable.
bool PolylineIsFree(const Costmap& costmap, const std::vector<Eigen::Array2i>& waypoints,
                    const PlannerOptions& options);

/// The cells a collision-free polyline crosses, as 8-connected moves with no
/// corner cutting: the crossed cells in order, with each pair of orthogonal
/// steps that turns a corner merged into a diagonal step where the corner
/// rule allows it. Its PathLength is at least the 8-connected optimum and
/// equals the octile distance for a straight segment in free space.
std::vector<Eigen::Array2i> GridMovesAlong(const Costmap& costmap, const std::vector<Eigen::Array2i>& waypoints,
                                           const PlannerOptions& options);

}  // namespace classmate::nav
