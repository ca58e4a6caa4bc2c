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

// Heap order: smallest f first; among equal f the smaller h (the larger g,
// nearer the goal).
struct Later {
  template <typename T>
  bool operator()(const T& a, const T& b) const { return a.f > b.f || (a.f == b.f && a.h > b.h); }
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
  if (stamp_.size() != cells) {
    stamp_.assign(cells, 0);
    nodes_.assign(cells, Node{});
    generation_ = 0;
  }
  if (++generation_ > 127) {  // 2 x generation + 1 would not fit a byte: forget every old mark
    std::fill(stamp_.begin(), stamp_.end(), std::uint8_t{0});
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

  const auto touched = static_cast<std::uint8_t>(2 * generation_);
  const auto closed = static_cast<std::uint8_t>(touched + 1);
  const auto saturated = [](std::int64_t h) {
    return static_cast<std::uint32_t>(std::min<std::int64_t>(h, std::numeric_limits<std::uint32_t>::max()));
  };
  std::uint8_t* stamp = stamp_.data();
  Node* nodes = nodes_.data();
  nodes[start_index] = {0, -1};
  stamp[start_index] = touched;
  const std::int64_t start_h = OctileUnits(start.x() - gx, start.y() - gy);
  open_.push_back({start_h, saturated(start_h), start_index});
  bool reached = false;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), Later{});
    const Open top = open_.back();
    open_.pop_back();
    const Node& here = nodes[top.index];
    // A cell's later entries are stale: an entry is pushed only when its g
    // falls, so its best one, of the smallest f, comes out first (the
    // heuristic is consistent).
    if (stamp[top.index] == closed) continue;
    stamp[top.index] = closed;
    ++path.expansions;
    if (top.index == goal_index) {
      reached = true;
      break;
    }
    const int x = top.index % width, y = top.index / width;
    const std::int64_t here_g = here.g;
    const auto relax = [&](int dx, int dy, std::int64_t step) {
      const std::int32_t n = top.index + dy * width + dx;
      if (stamp[n] == closed) return;
      const std::int64_t g = here_g + step;
      if (stamp[n] == touched && g >= nodes[n].g) return;
      stamp[n] = touched;
      nodes[n] = {g, top.index};
      const std::int64_t h = OctileUnits(x + dx - gx, y + dy - gy);
      open_.push_back({g + h, saturated(h), n});
      std::push_heap(open_.begin(), open_.end(), Later{});
    };
    // The four side steps (east, west, north, south); 0 where impassable or
    // off the map. A diagonal step needs both side steps beside it (no
    // corner cutting), and is then on the map.
    const std::int32_t i = top.index;
    const std::int64_t east = x + 1 < width ? cardinal[cost[i + 1]] : 0;
    const std::int64_t west = x > 0 ? cardinal[cost[i - 1]] : 0;
    const std::int64_t north = y + 1 < height ? cardinal[cost[i + width]] : 0;
    const std::int64_t south = y > 0 ? cardinal[cost[i - width]] : 0;
    if (east != 0) relax(1, 0, east);
    if (west != 0) relax(-1, 0, west);
    if (north != 0) relax(0, 1, north);
    if (south != 0) relax(0, -1, south);
    const auto relax_diagonal = [&](int dx, int dy) {
      if (const std::int64_t step = diagonal[cost[i + dy * width + dx]]; step != 0) relax(dx, dy, step);
    };
    if (east != 0 && north != 0) relax_diagonal(1, 1);
    if (east != 0 && south != 0) relax_diagonal(1, -1);
    if (west != 0 && north != 0) relax_diagonal(-1, 1);
    if (west != 0 && south != 0) relax_diagonal(-1, -1);
  }
  if (!reached) {
    path.status = PlanStatus::kNoPath;
    return path;
  }
  for (std::int32_t i = goal_index; i != -1; i = nodes[i].parent) path.cells.emplace_back(i % width, i / width);
  std::reverse(path.cells.begin(), path.cells.end());
  path.status = PlanStatus::kFound;
  path.cost = static_cast<double>(nodes[goal_index].g) / static_cast<double>(kUnit);
  path.length = PathLength(path.cells);
  path.grid_length = path.length;
  return path;
}

}  // namespace classmate::nav
