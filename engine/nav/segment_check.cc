#include "engine/nav/segment_check.h"

#include <cmath>
#include <cstdlib>

namespace classmate::nav {
namespace {

// Walks the segment between the centres of `from` and `to` in exact integer
// arithmetic. On the way it calls
//   enter(cell, t_entry)        for each cell entered (t in [0, 1] along the segment),
//   corner(side_a, side_b)      where it passes exactly through a grid corner,
//                               with the two cells beside that corner.
// A crossing of the vertical line between columns happens at
// t = (2i + 1) / (2 dx) for the i-th one, of a horizontal line at
// (2j + 1) / (2 dy); comparing (2i + 1) dy with (2j + 1) dx orders them
// without rounding, and equality is a corner.
template <typename Enter, typename Corner>
void Walk(const Eigen::Array2i& from, const Eigen::Array2i& to, Enter&& enter, Corner&& corner) {
  const long dx = std::abs(to.x() - from.x()), dy = std::abs(to.y() - from.y());
  const int sx = to.x() > from.x() ? 1 : -1, sy = to.y() > from.y() ? 1 : -1;
  Eigen::Array2i cell = from;
  long i = 0, j = 0;
  while (i < dx || j < dy) {
    const long cross_x = 2 * i + 1, cross_y = 2 * j + 1;
    const long order = i >= dx ? 1 : j >= dy ? -1 : cross_x * dy - cross_y * dx;  // < 0: x line first
    double t;
    if (order < 0) {
      t = static_cast<double>(cross_x) / static_cast<double>(2 * dx);
      cell.x() += sx;
      ++i;
    } else if (order > 0) {
      t = static_cast<double>(cross_y) / static_cast<double>(2 * dy);
      cell.y() += sy;
      ++j;
    } else {
      t = static_cast<double>(cross_x) / static_cast<double>(2 * dx);
      corner(Eigen::Array2i(cell.x() + sx, cell.y()), Eigen::Array2i(cell.x(), cell.y() + sy));
      cell += Eigen::Array2i(sx, sy);
      ++i;
      ++j;
    }
    enter(static_cast<const Eigen::Array2i&>(cell), t);
  }
}

bool Orthogonal(const Eigen::Array2i& step) { return std::abs(step.x()) + std::abs(step.y()) == 1; }

}  // namespace

SegmentCheck CheckSegment(const Costmap& costmap, const Eigen::Array2i& from, const Eigen::Array2i& to,
                          const PlannerOptions& options) {
  SegmentCheck check;
  check.length = (to - from).cast<double>().matrix().norm();
  double t_here = 0.0;
  double weight_here = StepWeight(costmap, from, options);
  const auto count = [&](const Eigen::Array2i& cell) {
    if (!Passable(costmap, cell, options)) ++check.blocked;
  };
  Walk(
      from, to,
      [&](const Eigen::Array2i& cell, double t) {
        check.cost += (t - t_here) * weight_here;
        t_here = t;
        weight_here = StepWeight(costmap, cell, options);
        count(cell);
      },
      [&](const Eigen::Array2i& a, const Eigen::Array2i& b) {
        count(a);
        count(b);
      });
  check.cost = (check.cost + (1.0 - t_here) * weight_here) * check.length;
  return check;
}

bool PolylineIsFree(const Costmap& costmap, const std::vector<Eigen::Array2i>& waypoints,
                    const PlannerOptions& options) {
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (!Passable(costmap, waypoints[k], options)) return false;
    if (k > 0 && CheckSegment(costmap, waypoints[k - 1], waypoints[k], options).blocked > 0) return false;
  }
  return !waypoints.empty();
}

std::vector<Eigen::Array2i> GridMovesAlong(const Costmap& costmap, const std::vector<Eigen::Array2i>& waypoints,
                                           const PlannerOptions& options) {
  std::vector<Eigen::Array2i> crossed;
  if (waypoints.empty()) return crossed;
  crossed.push_back(waypoints.front());
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    Walk(
        waypoints[k - 1], waypoints[k], [&](const Eigen::Array2i& cell, double) { crossed.push_back(cell); },
        [](const Eigen::Array2i&, const Eigen::Array2i&) {});
  }
  // Merge "one step along x, then one along y" (or the reverse) into a
  // diagonal where the other cell beside the corner is passable too.
  std::vector<Eigen::Array2i> moves;
  moves.reserve(crossed.size());
  moves.push_back(crossed.front());
  for (std::size_t k = 1; k < crossed.size(); ++k) {
    const Eigen::Array2i& here = moves.back();
    if (k + 1 < crossed.size()) {
      const Eigen::Array2i first = crossed[k] - here, second = crossed[k + 1] - crossed[k];
      if (Orthogonal(first) && Orthogonal(second) && (first.x() == 0) != (second.x() == 0) &&
          Passable(costmap, here + second, options)) {
        moves.push_back(crossed[k + 1]);
        ++k;
        continue;
      }
    }
    moves.push_back(crossed[k]);
  }
  return moves;
}

}  // namespace classmate::nav
