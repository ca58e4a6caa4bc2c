#pragma once
// What the navigation tests share: maps, an independent Dijkstra with the
// A*'s moves, and a check that a cell path is 8-connected without corner
// cutting on free cells.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "engine/nav/costmap.h"

namespace classmate::nav::testing {

inline Costmap FreeMap(int width, int height) {
  return Costmap(MapLimits(0.05, Eigen::Vector2d::Zero(), width, height), kFreeSpace);
}

/// A query on a random grid: `blocked` of the cells lethal, start and goal
/// drawn uniformly and freed.
struct RandomQuery {
  Costmap map;
  Eigen::Array2i start, goal;
};
inline RandomQuery RandomGridQuery(std::mt19937* rng, int width, int height, double blocked) {
  RandomQuery q{FreeMap(width, height), {}, {}};
  std::bernoulli_distribution is_blocked(blocked);
  for (auto& c : q.map.cost) c = is_blocked(*rng) ? kLethalObstacle : kFreeSpace;
  std::uniform_int_distribution<int> ux(0, width - 1), uy(0, height - 1);
  q.start = Eigen::Array2i(ux(*rng), uy(*rng));
  q.goal = Eigen::Array2i(ux(*rng), uy(*rng));
  q.map.set(q.start, kFreeSpace);
  q.map.set(q.goal, kFreeSpace);
  return q;
}

// Reference: Dijkstra with the same moves (8-connected, no corner cutting)
// in doubles, written independently of the planners.
inline double DijkstraLength(const Costmap& map, const Eigen::Array2i& s, const Eigen::Array2i& g) {
  const int w = map.limits.width, h = map.limits.height;
  const auto free = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && map.at({x, y}) == kFreeSpace; };
  std::vector<double> dist(static_cast<std::size_t>(w) * h, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[s.y() * w + s.x()] = 0.0;
  queue.push({0.0, s.y() * w + s.x()});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const int x = i % w, y = i / w;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        if ((dx == 0 && dy == 0) || !free(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && (!free(x + dx, y) || !free(x, y + dy))) continue;
        const double nd = d + ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        const int n = (y + dy) * w + (x + dx);
        if (nd < dist[n]) {
          dist[n] = nd;
          queue.push({nd, n});
        }
      }
    }
  }
  return dist[g.y() * w + g.x()];
}

/// Every cell free, every step one of the 8 moves, no diagonal past a blocked cell.
inline void ExpectConnected(const std::vector<Eigen::Array2i>& cells, const Costmap& map) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(map.at(cells[i]), kFreeSpace) << "step " << i;
    if (i == 0) continue;
    const Eigen::Array2i d = cells[i] - cells[i - 1];
    EXPECT_LE(std::abs(d.x()), 1) << "step " << i;
    EXPECT_LE(std::abs(d.y()), 1) << "step " << i;
    EXPECT_FALSE(d.x() == 0 && d.y() == 0) << "step " << i;
    if (d.x() != 0 && d.y() != 0) {  // no corner cut
      EXPECT_EQ(map.at({cells[i - 1].x() + d.x(), cells[i - 1].y()}), kFreeSpace) << "step " << i;
      EXPECT_EQ(map.at({cells[i - 1].x(), cells[i - 1].y() + d.y()}), kFreeSpace) << "step " << i;
    }
  }
}

}  // namespace classmate::nav::testing
