#pragma once
// Random walks for the genetic planner's initial population: a depth-first
// walk over the A*'s moves (8-connected, no corner cutting) that steps to
// the unvisited neighbour nearest its target, the distances blurred by
// noise, and steps back when it is stuck. It is not a shortest-path search
// (it expands no frontier and keeps no costs); it reaches the target
// whenever the target is in the start's region and the step budget lasts,
// and it has searched the whole region when it gives up without running out
// of steps. ChainAlong turns the walk into a chromosome: via-points along it
// with collision-free segments between them.

#include <vector>

#include <Eigen/Core>

#include "engine/nav/global_planner.h"
#include "engine/nav/planner_random.h"

namespace classmate::nav {

struct RandomWalk {
  std::vector<Eigen::Array2i> cells;  ///< start to target; empty when the walk did not get there
  /// The walk stepped back to the start: no path from start to target exists.
  bool exhausted = false;
};

/// Walks from `start` to `target` (passable cells inside the costmap) in at
/// most `max_steps` steps forward or back. `noise` (cells) blurs the
/// distances that order the neighbours: 0 walks greedily.
RandomWalk WalkTowards(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& target,
                       const PlannerOptions& options, double noise, long max_steps, PlannerRandom* random);

/// Via-points along a connected cell path, start and end included: each
/// next one the last cell of the path that a collision-free segment still
/// reaches (segment_check.h).
std::vector<Eigen::Array2i> ChainAlong(const Costmap& costmap, const std::vector<Eigen::Array2i>& cells,
                                       const PlannerOptions& options);

}  // namespace classmate::nav
