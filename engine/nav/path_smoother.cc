#include "engine/nav/path_smoother.h"

#include <algorithm>
#include <cmath>

namespace classmate::nav {
namespace {

// The costliest cell a straight line from a to b crosses (kNoInformation
// and lethal count as the most costly).
int MaxCostAlong(const Costmap& costmap, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const MapLimits& limits = costmap.limits;
  int worst = costmap.at(limits.CellOf(b));
  TraverseRay(limits, a, b, [&](const Eigen::Array2i& cell) { worst = std::max<int>(worst, costmap.at(cell)); });
  return worst;
}

}  // namespace

double PolylineLength(const std::vector<Eigen::Vector2d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

std::vector<Eigen::Vector2d> SmoothPath(const Costmap& costmap, const std::vector<Eigen::Array2i>& cells,
                                        double spacing) {
  const MapLimits& limits = costmap.limits;
  std::vector<Eigen::Vector2d> corners;
  if (cells.empty()) return corners;
  std::size_t i = 0;
  corners.push_back(limits.CenterOf(cells[0]));
  while (i + 1 < cells.size()) {
    // Extend the shortcut from cells[i] while the straight line is no worse
    // than the grid path it replaces.
    std::size_t best = i + 1;
    int path_worst = std::max<int>(costmap.at(cells[i]), costmap.at(cells[i + 1]));
    for (std::size_t j = i + 2; j < cells.size(); ++j) {
      path_worst = std::max<int>(path_worst, costmap.at(cells[j]));
      const int line = MaxCostAlong(costmap, limits.CenterOf(cells[i]), limits.CenterOf(cells[j]));
      if (line >= kInscribedObstacle || line > path_worst) {
        if (j > best + 8) break;  // well past the last good one: stop looking
        continue;
      }
      best = j;
    }
    corners.push_back(limits.CenterOf(cells[best]));
    i = best;
  }
  std::vector<Eigen::Vector2d> out;
  out.push_back(corners.front());
  for (std::size_t k = 1; k < corners.size(); ++k) {
    const Eigen::Vector2d a = corners[k - 1], b = corners[k];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int s = 1; s <= n; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / n));
  }
  return out;
}

}  // namespace classmate::nav
