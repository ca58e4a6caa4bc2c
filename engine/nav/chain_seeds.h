#pragma once
// The genetic planner's initial chains, none from a shortest-path search:
// random walks (random_walk.h) from the start to the goal, from the goal
// back to the start, and by way of random cells, each made into a chain by
// line of sight; then RRT-Connect chains (random_tree.h). The walks reach
// the goal whenever it is in the start's region (within their step budget)
// and the RRT-Connect chains give ways through other gaps.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "engine/nav/global_planner.h"
#include "engine/nav/planner_random.h"
#include "engine/nav/random_tree.h"

namespace classmate::nav {

struct ChainSeedOptions {
  int walks = 4;              ///< 1st start -> goal, 2nd goal -> start, the rest by way of a random cell
  double walk_noise = 2.0;    ///< cells of noise on the distances that steer a walk
  long max_walk_steps = 0;    ///< per walk (the GA's reroutes too); 0: four times the costmap's cells
  int trees = 4;              ///< RRT-Connect chains
  RandomTreeOptions random_tree;
};

struct ChainSeeds {
  std::vector<std::vector<Eigen::Array2i>> chains;  ///< start, via-points..., goal; collision free
  int walks_found = 0;
  int trees_found = 0;
  long segment_checks = 0;      ///< by the random trees
  bool no_path_proved = false;  ///< the first walk searched the start's whole region
};

/// Chains from `start` to `goal` (passable, distinct cells inside the
/// costmap). `out_of_time` is asked before each walk and tree.
ChainSeeds SeedChains(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal,
                      const PlannerOptions& planner_options, const ChainSeedOptions& options, PlannerRandom* random,
                      const std::function<bool()>& out_of_time);

}  // namespace classmate::nav
