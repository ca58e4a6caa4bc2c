#include "engine/nav/astar_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace classmate::nav {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
constexpr std::int64_t kUnit = 1000000;  // fixed-point cost of one cardinal step on a free cell
constexpr std::int64_t kDiagonalUnit = 1414214;

// Heap order: smallest f first; among equal f the larger g (nearer the goal).
struct Later {
  template <typename T>
  bool operator()(const T& a, const T& b) const { return a.f > b.f || (a.f == b.f && a.g < b.g); }
};

std::int64_t OctileUnits(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return std::max(dx, dy) * kUnit + std::min(dx, dy) * (kDiagonalUnit - kUnit);
}

}  // namespace

double OctileDistance(const Eigen::Array2i& a, const Eigen::Array2i& b) {
  const int dx = std::abs(a.x() - b.x()), dy = std::abs(a.y() - b.y());
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

void AStarPlanner::Reset(std::size_t cells) {
  if (cells_.size() != cells) {
    cells_.assign(cells, CellState{});
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: forget every old mark
    for (CellState& c : cells_) c.touched = c.closed = 0;
    generation_ = 1;
  }
  open_.clear();
}

GridPath AStarPlanner::Plan(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal) {
  GridPath path;
  const MapLimits& limits = costmap.limits;
  path.status = CheckEnds(costmap, start, goal, options_);
  if (path.status != PlanStatus::kFound) return path;
  Reset(limits.num_cells());
  // Step costs by cell cost, in fixed point; 0 marks an impassable cell.
  std::int64_t cardinal[256], diagonal[256];
  for (int c = 0; c < 256; ++c) {
    const double w = CostWeight(c, options_);
    cardinal[c] = PassableCost(c, options_) ? std::llround(static_cast<double>(kUnit) * w) : 0;
    diagonal[c] = PassableCost(c, options_) ? std::llround(static_cast<double>(kDiagonalUnit) * w) : 0;
  }
  const int width = limits.width, height = limits.height;
  const std::uint8_t* cost = costmap.cost.data();
  const auto index_of = [width](int x, int y) { return static_cast<std::int32_t>(y * width + x); };
  const std::int32_t start_index = index_of(start.x(), start.y());
  const std::int32_t goal_index = index_of(goal.x(), goal.y());
  const int gx = goal.x(), gy = goal.y();

  CellState* cells = cells_.data();
  cells[start_index].g = 0;
  cells[start_index].parent = -1;
  cells[start_index].touched = generation_;
  open_.push_back({OctileUnits(start.x() - gx, start.y() - gy), 0, start_index});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool reached = false;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), Later{});
    const Open top = open_.back();
    open_.pop_back();
    CellState& here = cells[top.index];
    if (here.closed == generation_ || top.g > here.g) continue;  // stale entry
    here.closed = generation_;
    ++path.expansions;
    if (top.index == goal_index) {
      reached = true;
      break;
    }
    const int x = top.index % width, y = top.index / width;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
      const std::int32_t n = index_of(nx, ny);
      const std::uint8_t c = cost[n];
      std::int64_t step = cardinal[c];
      if (step == 0) continue;
      if (k >= 4) {
        // No corner cutting: both orthogonal neighbours of a diagonal step are passable.
        if (cardinal[cost[index_of(nx, y)]] == 0 || cardinal[cost[index_of(x, ny)]] == 0) continue;
        step = diagonal[c];
      }
      CellState& next = cells[n];
      if (next.closed == generation_) continue;
      const std::int64_t g = top.g + step;
      if (next.touched == generation_ && g >= next.g) continue;
      next.touched = generation_;
      next.g = g;
      next.parent = top.index;
      open_.push_back({g + OctileUnits(nx - gx, ny - gy), g, n});
      std::push_heap(open_.begin(), open_.end(), Later{});
    }
  }
  if (!reached) {
    path.status = PlanStatus::kNoPath;
    return path;
  }
  for (std::int32_t i = goal_index; i != -1; i = cells[i].parent) path.cells.emplace_back(i % width, i / width);
  std::reverse(path.cells.begin(), path.cells.end());
  path.status = PlanStatus::kFound;
  path.cost = static_cast<double>(cells[goal_index].g) / static_cast<double>(kUnit);
  path.length = PathLength(path.cells);
  path.grid_length = path.length;
  return path;
}

}  // namespace classmate::nav
