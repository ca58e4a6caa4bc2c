#pragma once
// RRT-Connect (Kuffner & LaValle, ICRA 2000) on the costmap: two random
// trees, one from the start and one from the goal, grown towards random
// cells with collision-free straight segments (segment_check.h) until a
// segment joins them. It finds a collision-free chain of cells quickly and
// far from the shortest: the genetic planner's initial population, where
// independent runs give chains through different gaps.

#include <vector>

#include <Eigen/Core>

#include "engine/nav/global_planner.h"
#include "engine/nav/planner_random.h"

namespace classmate::nav {

struct RandomTreeOptions {
  int max_samples = 3000;  ///< random cells drawn before giving up
  int max_step = 24;       ///< longest edge a tree grows by, in cells (halved down to 1 when blocked)
};

/// A chain start, via-points..., goal whose segments are collision free, or
/// empty when `options.max_samples` samples did not join the trees. Start
/// and goal must be passable cells inside the costmap. `segment_checks`,
/// when given, is increased by the segments checked.
std::vector<Eigen::Array2i> RandomTreeChain(const Costmap& costmap, const Eigen::Array2i& start,
                                            const Eigen::Array2i& goal, const PlannerOptions& planner_options,
                                            const RandomTreeOptions& options, PlannerRandom* random,
                                            long* segment_checks = nullptr);

/// A passable cell drawn uniformly (up to 64 draws; `fallback` if none was).
Eigen::Array2i RandomPassableCell(const Costmap& costmap, const PlannerOptions& options, PlannerRandom* random,
                                  const Eigen::Array2i& fallback);

}  // namespace classmate::nav
