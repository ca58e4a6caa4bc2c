#include "engine/nav/chain_seeds.h"

#include <algorithm>

#include "engine/nav/random_walk.h"

namespace classmate::nav {

ChainSeeds SeedChains(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal,
                      const PlannerOptions& planner_options, const ChainSeedOptions& options, PlannerRandom* random,
                      const std::function<bool()>& out_of_time) {
  ChainSeeds seeds;
  const long steps =
      options.max_walk_steps > 0 ? options.max_walk_steps : 4 * static_cast<long>(costmap.limits.num_cells());
  const auto walk = [&](const Eigen::Array2i& from, const Eigen::Array2i& to) {
    return WalkTowards(costmap, from, to, planner_options, options.walk_noise, steps, random);
  };
  for (int k = 0; k < options.walks && !out_of_time(); ++k) {
    std::vector<Eigen::Array2i> cells;
    if (k == 0) {
      RandomWalk first = walk(start, goal);
      if (first.exhausted) {  // no chain can be collision free: nothing more to try
        seeds.no_path_proved = true;
        return seeds;
      }
      cells = std::move(first.cells);
    } else if (k == 1) {
      cells = walk(goal, start).cells;
      std::reverse(cells.begin(), cells.end());
    } else {
      const Eigen::Array2i via = RandomPassableCell(costmap, planner_options, random, goal);
      cells = walk(start, via).cells;
      const std::vector<Eigen::Array2i> rest = cells.empty() ? cells : walk(via, goal).cells;
      if (rest.empty()) continue;
      cells.insert(cells.end(), rest.begin() + 1, rest.end());
    }
    if (cells.empty()) continue;
    seeds.chains.push_back(ChainAlong(costmap, cells, planner_options));
    ++seeds.walks_found;
  }
  for (int k = 0; k < options.trees && !out_of_time(); ++k) {
    std::vector<Eigen::Array2i> chain =
        RandomTreeChain(costmap, start, goal, planner_options, options.random_tree, random, &seeds.segment_checks);
    if (chain.empty()) break;  // the budget did not suffice once: it will not the next time
    seeds.chains.push_back(std::move(chain));
    ++seeds.trees_found;
  }
  return seeds;
}

}  // namespace classmate::nav
