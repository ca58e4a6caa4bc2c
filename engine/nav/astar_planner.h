#pragma once
// A* on the costmap: 8-connected, no corner cutting, octile heuristic (exact
// on free cells, admissible and consistent while step weights are >= 1), so
// the path is optimal for the step costs of PlannerOptions. Costs are fixed
// point (a cell step is 10^6 units) so that equal costs compare equal and
// ties break exactly towards the goal. Buffers are kept
// between queries and reset by a generation counter, so a query touches only
// the cells it expands. Not thread-safe: one planner per thread.

#include <cstdint>
#include <vector>

#include "engine/nav/global_planner.h"

namespace classmate::nav {

class AStarPlanner : public GlobalPlanner {
 public:
  explicit AStarPlanner(PlannerOptions options = {}) : options_(options) {}
  const char* name() const override { return "astar"; }
  GridPath Plan(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal) override;

 private:
  // 16 bytes each, so that a 512 x 512 query's working set stays small.
  struct Open {
    std::int64_t f;
    std::uint32_t h;  ///< heuristic (saturated): ties on f go to the smaller h, nearer the goal
    std::int32_t index;
  };
  struct Node {
    std::int64_t g = 0;
    std::int32_t parent = -1;
  };
  void Reset(std::size_t cells);

  PlannerOptions options_;
  /// Per cell, one byte (the test a step makes most, kept dense in cache):
  /// 2 x generation_ when g/parent were set in this query, + 1 once expanded.
  std::vector<std::uint8_t> stamp_;
  std::vector<Node> nodes_;  ///< g and parent, valid where the stamp is this query's
  std::vector<Open> open_;
  std::uint8_t generation_ = 0;  ///< 1..127; the stamps are cleared when it wraps
};

/// Octile distance between two cells (the cost of the shortest 8-connected
/// path on an empty grid).
double OctileDistance(const Eigen::Array2i& a, const Eigen::Array2i& b);

}  // namespace classmate::nav
