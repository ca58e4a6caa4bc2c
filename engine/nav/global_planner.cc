#include "engine/nav/global_planner.h"

#include <cmath>

#include "engine/nav/astar_planner.h"
#include "engine/nav/genetic_planner.h"

namespace classmate::nav {

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound: return "found";
    case PlanStatus::kStartBlocked: return "start is not passable";
    case PlanStatus::kGoalBlocked: return "goal is not passable";
    case PlanStatus::kOutsideMap: return "start or goal outside the map";
    case PlanStatus::kNoPath: return "no path";
  }
  return "unknown";
}

std::unique_ptr<GlobalPlanner> MakePlanner(const std::string& name, const PlannerOptions& options) {
  if (name == "astar") return std::make_unique<AStarPlanner>(options);
  if (name == "ga") {
    GeneticPlannerOptions ga;
    ga.planner = options;
    return std::make_unique<GeneticPlanner>(ga);
  }
  return nullptr;
}

PlanStatus CheckEnds(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal,
                     const PlannerOptions& options) {
  if (!costmap.limits.Contains(start) || !costmap.limits.Contains(goal)) return PlanStatus::kOutsideMap;
  if (!Passable(costmap, start, options)) return PlanStatus::kStartBlocked;
  if (!Passable(costmap, goal, options)) return PlanStatus::kGoalBlocked;
  return PlanStatus::kFound;
}

bool Passable(const Costmap& costmap, const Eigen::Array2i& cell, const PlannerOptions& options) {
  return costmap.limits.Contains(cell) && PassableCost(costmap.at(cell), options);
}

double StepWeight(const Costmap& costmap, const Eigen::Array2i& cell, const PlannerOptions& options) {
  return CostWeight(costmap.at(cell), options);
}

double PathLength(const std::vector<Eigen::Array2i>& cells) {
  double length = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i) length += (cells[i] - cells[i - 1]).cast<double>().matrix().norm();
  return length;
}

}  // namespace classmate::nav
