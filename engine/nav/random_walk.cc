#include "engine/nav/random_walk.h"

#include <cmath>
#include <cstdint>

#include "engine/nav/segment_check.h"

namespace classmate::nav {

RandomWalk WalkTowards(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& target,
                       const PlannerOptions& options, double noise, long max_steps, PlannerRandom* random) {
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  RandomWalk walk;
  const MapLimits& limits = costmap.limits;
  std::vector<std::uint8_t> visited(limits.num_cells(), 0);
  const auto passable = [&](int x, int y) { return Passable(costmap, Eigen::Array2i(x, y), options); };
  std::vector<Eigen::Array2i>& path = walk.cells;
  path.push_back(start);
  visited[limits.Index(start)] = 1;
  for (long step = 0; step < max_steps; ++step) {
    const Eigen::Array2i here = path.back();
    if ((here == target).all()) return walk;
    int best = -1;
    double best_score = 0.0;
    for (int k = 0; k < 8; ++k) {
      const int nx = here.x() + kDx[k], ny = here.y() + kDy[k];
      if (!passable(nx, ny) || visited[limits.Index({nx, ny})] != 0) continue;
      if (k >= 4 && (!passable(nx, here.y()) || !passable(here.x(), ny))) continue;  // no corner cutting
      const double score = std::hypot(target.x() - nx, target.y() - ny) + noise * random->Uniform();
      if (best < 0 || score < best_score) {
        best = k;
        best_score = score;
      }
    }
    if (best < 0) {  // stuck: step back
      path.pop_back();
      if (path.empty()) {
        walk.exhausted = true;
        return walk;
      }
      continue;
    }
    const Eigen::Array2i next(here.x() + kDx[best], here.y() + kDy[best]);
    visited[limits.Index(next)] = 1;
    path.push_back(next);
  }
  if (!(path.back() == target).all()) path.clear();
  return walk;
}

std::vector<Eigen::Array2i> ChainAlong(const Costmap& costmap, const std::vector<Eigen::Array2i>& cells,
                                       const PlannerOptions& options) {
  std::vector<Eigen::Array2i> chain;
  if (cells.empty()) return chain;
  chain.push_back(cells.front());
  for (std::size_t j = 1; j < cells.size(); ++j) {
    // cells[j - 1] is reachable from the last via-point; one move reaches cells[j] from it.
    if (CheckSegment(costmap, chain.back(), cells[j], options).blocked > 0) chain.push_back(cells[j - 1]);
  }
  if (cells.size() > 1) chain.push_back(cells.back());
  return chain;
}

}  // namespace classmate::nav
