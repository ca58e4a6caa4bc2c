#include "engine/experiment/free_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "engine/experiment/geometry.h"

namespace classmate::experiment {

FreeSpace::FreeSpace(const sim::ClearanceMap& clearance, double radius)
    : clearance_(clearance),
      radius_(radius),
      limits_(clearance.resolution(), clearance.origin(), clearance.width(), clearance.height()) {
  free_.assign(limits_.num_cells(), 0);
  for (int r = 0; r < limits_.height; ++r) {
    for (int c = 0; c < limits_.width; ++c) free_[limits_.Index({c, r})] = clearance.at(c, r) >= radius;
  }
}

void FreeSpace::Block(const nav::Polygon2& polygon) {
  if (polygon.size() < 3) return;
  Eigen::Vector2d lo = polygon.front(), hi = polygon.front();
  for (const Eigen::Vector2d& v : polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector2d grow(radius_ + limits_.resolution, radius_ + limits_.resolution);
  const Eigen::Array2i a = limits_.CellOf(lo - grow).max(Eigen::Array2i(0, 0));
  const Eigen::Array2i b = limits_.CellOf(hi + grow).min(Eigen::Array2i(limits_.width - 1, limits_.height - 1));
  for (int y = a.y(); y <= b.y(); ++y) {
    for (int x = a.x(); x <= b.x(); ++x) {
      // A disc touching the polygon's boundary overlaps it (distance 0).
      if (PolygonDiscDistance(polygon, limits_.CenterOf({x, y}), radius_) <= 0.0) free_[limits_.Index({x, y})] = 0;
    }
  }
  component_.clear();
}

bool FreeSpace::Free(const Eigen::Vector2d& p) const { return FreeCell(limits_.CellOf(p)); }

void FreeSpace::Label() const {
  component_.assign(free_.size(), -1);
  int next = 0;
  std::vector<int> stack;
  for (std::size_t seed = 0; seed < free_.size(); ++seed) {
    if (!free_[seed] || component_[seed] >= 0) continue;
    component_[seed] = next;
    stack.assign(1, static_cast<int>(seed));
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const Eigen::Array2i c(i % limits_.width, i / limits_.width);
      // 4-connected: a region never leaks through a diagonal corner.
      const Eigen::Array2i next_cells[4] = {c + Eigen::Array2i(1, 0), c - Eigen::Array2i(1, 0),
                                            c + Eigen::Array2i(0, 1), c - Eigen::Array2i(0, 1)};
      for (const Eigen::Array2i& n : next_cells) {
        if (!FreeCell(n) || component_[limits_.Index(n)] >= 0) continue;
        component_[limits_.Index(n)] = next;
        stack.push_back(static_cast<int>(limits_.Index(n)));
      }
    }
    ++next;
  }
}

int FreeSpace::Component(const Eigen::Vector2d& p) const {
  const Eigen::Array2i c = limits_.CellOf(p);
  if (!FreeCell(c)) return -1;
  if (component_.empty()) Label();
  return component_[limits_.Index(c)];
}

bool FreeSpace::Connected(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const int ca = Component(a);
  return ca >= 0 && ca == Component(b);
}

bool FreeSpace::LineOfSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // Both ways: where the segment passes exactly through a cell corner, the
  // traversal steps into one of the two cells beside it, and the reverse one
  // into the other, so together they check both (and the test is symmetric).
  bool clear = FreeCell(limits_.CellOf(a)) && FreeCell(limits_.CellOf(b));
  TraverseRay(limits_, a, b, [&](const Eigen::Array2i& c) { clear = clear && FreeCell(c); });
  if (clear) TraverseRay(limits_, b, a, [&](const Eigen::Array2i& c) { clear = clear && FreeCell(c); });
  return clear;
}

FreePath FreeSpace::ShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  if (!Connected(from, to)) return {};
  const Eigen::Array2i goal = limits_.CellOf(to);
  return Search(from, &to, [&](const Eigen::Vector2d& p) { return (limits_.CellOf(p) == goal).all(); });
}

FreePath FreeSpace::ShortestPathTo(const Eigen::Vector2d& from,
                                   const std::function<bool(const Eigen::Vector2d&)>& target) const {
  return Search(from, nullptr, target);
}

FreePath FreeSpace::Search(const Eigen::Vector2d& from, const Eigen::Vector2d* goal,
                           const std::function<bool(const Eigen::Vector2d&)>& target) const {
  const Eigen::Array2i start = limits_.CellOf(from);
  if (!FreeCell(start)) return {};
  const std::size_t n = limits_.num_cells();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  const auto centre = [&](int i) { return limits_.CenterOf({i % limits_.width, i / limits_.width}); };
  const auto h = [&](int i) { return goal ? (centre(i) - *goal).norm() : 0.0; };
  using Entry = std::pair<double, int>;  // f, cell index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int s = static_cast<int>(limits_.Index(start));
  g[s] = 0.0;
  parent[s] = s;
  open.push({h(s), s});
  int reached = -1;
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    if (target(centre(i))) {
      reached = i;
      break;
    }
    const Eigen::Array2i c(i % limits_.width, i / limits_.width);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Array2i nc = c + Eigen::Array2i(dx, dy);
        if ((dx == 0 && dy == 0) || !FreeCell(nc)) continue;
        // No corner cutting on a diagonal step.
        if (dx != 0 && dy != 0 && (!FreeCell(c + Eigen::Array2i(dx, 0)) || !FreeCell(c + Eigen::Array2i(0, dy)))) continue;
        const int j = static_cast<int>(limits_.Index(nc));
        if (closed[j]) continue;
        // Theta*: through the parent when it sees the neighbour, else through this cell.
        const int p = parent[i];
        int via = i;
        if (p != i && LineOfSight(centre(p), centre(j))) via = p;
        const double candidate = g[via] + (centre(via) - centre(j)).norm();
        if (candidate < g[j]) {
          g[j] = candidate;
          parent[j] = via;
          open.push({candidate + h(j), j});
        }
      }
    }
  }
  if (reached < 0) return {};
  FreePath path;
  path.found = true;
  for (int i = reached; ; i = parent[i]) {
    path.points.push_back(centre(i));
    if (parent[i] == i) break;
  }
  std::reverse(path.points.begin(), path.points.end());
  if (path.points.size() == 1) path.points.push_back(path.points.front());
  path.points.front() = from;
  if (goal) path.points.back() = *goal;
  path.points = Tauten(path.points);
  for (std::size_t k = 1; k < path.points.size(); ++k) path.length += (path.points[k] - path.points[k - 1]).norm();
  return path;
}

std::vector<Eigen::Vector2d> FreeSpace::Tauten(std::vector<Eigen::Vector2d> points) const {
  // Theta*'s turning points are cell centres, and it may turn where the taut
  // path would not: pull the path tight like a string. Points every two cells
  // along it; each moves towards the straight line between its neighbours as
  // far as both stay in sight; points that add nothing go.
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> p{points.front()};
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Eigen::Vector2d d = points[k] - points[k - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / (2.0 * limits_.resolution))));
    for (int i = 1; i <= steps; ++i) p.push_back(points[k - 1] + d * (static_cast<double>(i) / steps));
  }
  for (int round = 0; round < 100; ++round) {
    double moved = 0.0;
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
      const Eigen::Vector2d& a = p[k - 1];
      const Eigen::Vector2d& b = p[k + 1];
      const Eigen::Vector2d ab = b - a;
      const double t = ab.squaredNorm() > 0.0 ? std::clamp((p[k] - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const Eigen::Vector2d target = a + t * ab;
      const auto sees = [&](const Eigen::Vector2d& q) { return LineOfSight(a, q) && LineOfSight(q, b); };
      Eigen::Vector2d q = target;
      if (!sees(q)) {  // the largest step towards the target that keeps both in sight
        double lo = 0.0, hi = 1.0;
        for (int i = 0; i < 8; ++i) {
          const double mid = 0.5 * (lo + hi);
          (sees(p[k] + mid * (target - p[k])) ? lo : hi) = mid;
        }
        q = p[k] + lo * (target - p[k]);
      }
      moved = std::max(moved, (q - p[k]).norm());
      p[k] = q;
    }
    if (moved < 1e-4) break;
  }
  std::vector<Eigen::Vector2d> taut{p.front()};
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    if (!LineOfSight(taut.back(), p[k + 1])) taut.push_back(p[k]);
  }
  taut.push_back(p.back());
  return taut;
}

std::vector<Eigen::Vector2d> FreeSpace::FreeCells(double min_clearance) const {
  std::vector<Eigen::Vector2d> cells;
  for (int r = 0; r < limits_.height; ++r) {
    for (int c = 0; c < limits_.width; ++c) {
      if (free_[limits_.Index({c, r})] && clearance_.at(c, r) >= min_clearance) cells.push_back(limits_.CenterOf({c, r}));
    }
  }
  return cells;
}

}  // namespace classmate::experiment
