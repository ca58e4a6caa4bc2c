#pragma once
// Global planners: a path over the costmap from a start cell to a goal cell.
// One interface so that the navigator, the benchmark (`classmate plan`) and
// the console choose a planner by name: A* (astar_planner.h) and seed 001's
// genetic algorithm (genetic_planner.h).
//
// Cells follow MapLimits; a path is the sequence of cell centres from start
// to goal inclusive. Moves are 8-connected; a diagonal move never cuts a
// corner (both orthogonal neighbours must be passable), the Moving AI
// benchmark's rule.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/nav/costmap.h"

namespace classmate::nav {

struct PlannerOptions {
  /// Cells with a cost at or above this are impassable (Nav2: inscribed).
  int impassable_cost = kInscribedObstacle;
  bool allow_unknown = false;  ///< cross kNoInformation cells (as free)
  /// Each step costs its length x (1 + cost_weight x cost / 252): 0 plans the
  /// shortest path; larger values keep away from costly cells.
  double cost_weight = 0.0;
  /// Seed of a randomised planner (the GA): the same seed, the same plan.
  /// Deterministic planners ignore it.
  std::uint64_t seed = 1;
};

enum class PlanStatus { kFound, kStartBlocked, kGoalBlocked, kOutsideMap, kNoPath };
const char* ToString(PlanStatus status);

struct GridPath {
  PlanStatus status = PlanStatus::kNoPath;
  /// Cells visited, start first (empty unless kFound). For a planner that
  /// returns straight segments between waypoints, these are the waypoints.
  std::vector<Eigen::Array2i> cells;
  double length = 0.0;    ///< in cells (a diagonal step is sqrt 2)
  /// The same path as 8-connected moves without corner cutting, in cells:
  /// = length for a planner that moves on the grid; for straight segments
  /// between waypoints, the length of GridMovesAlong (segment_check.h). The
  /// figure to compare with an 8-connected optimum.
  double grid_length = 0.0;
  double cost = 0.0;      ///< what the planner minimised
  long expansions = 0;    ///< nodes expanded (or fitness evaluations)
  bool found() const { return status == PlanStatus::kFound; }
};

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual const char* name() const = 0;
  virtual GridPath Plan(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal) = 0;
};

/// "astar" or "ga"; nullptr for an unknown name.
std::unique_ptr<GlobalPlanner> MakePlanner(const std::string& name, const PlannerOptions& options);

/// Whether a cell of cost `c` is passable.
inline bool PassableCost(int c, const PlannerOptions& options) {
  return c == kNoInformation ? options.allow_unknown : c < options.impassable_cost;
}
/// The multiplier a step onto a cell of cost `c` pays (1 on free cells).
inline double CostWeight(int c, const PlannerOptions& options) {
  return c == kNoInformation ? 1.0 : 1.0 + options.cost_weight * c / kMaxNonObstacle;
}
/// kFound when start and goal are passable cells inside the costmap, else
/// why not: what every planner checks first.
PlanStatus CheckEnds(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal,
                     const PlannerOptions& options);
/// Whether the planner may stand on `cell`.
bool Passable(const Costmap& costmap, const Eigen::Array2i& cell, const PlannerOptions& options);
/// The multiplier a step onto `cell` pays (1 on free cells).
double StepWeight(const Costmap& costmap, const Eigen::Array2i& cell, const PlannerOptions& options);
/// Length of a cell path (straight segments between consecutive cells).
double PathLength(const std::vector<Eigen::Array2i>& cells);

}  // namespace classmate::nav
